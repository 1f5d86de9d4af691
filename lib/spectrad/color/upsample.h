#pragma once
// RGB -> spectrum upsampling: turning an RGB reflectance of the 3-sample model into a
// reflectance spectrum the spectral model can use.
//
// Smits 1999 (B. Smits, "An RGB-to-Spectrum Conversion for Reflectances", J. Graphics
// Tools 4(4) 11-22, doi:10.1080/10867651.1999.10487511): seven basis spectra (white,
// cyan, magenta, yellow, red, green, blue; spectra/smits1999_basis.csv, Table 1 of the
// paper), piecewise constant on 10 equal bins of 34 nm over 380-720 nm. An RGB triple is
// written as  min * white  +  (mid - min) * (secondary of the two largest channels)
//            +  (max - mid) * (primary of the largest channel),
// so every coefficient is >= 0 and they sum to max(r, g, b). Outside 380-720 nm the edge
// bins are held (the CMFs there weigh < 0.02 % of Y).
//
// Jakob & Hanika 2019 (W. Jakob, J. Hanika, "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling", Computer Graphics Forum 38(2), 147-155 (2019),
// doi:10.1111/cgf.13626): R(lambda) = S(c0 t^2 + c1 t + c2), the model, its rules (greys
// flat, the tail above 760 nm bounded by the largest channel) and its solver in
// color/sigmoid.h. Here the per-colour fit, in any working space: continuation from grey,
// under that space's RGB model. Inputs must lie in [0, 1]; 0 and 1 are approached to the
// sigmoid's limit and the residual is reported. Textures use the tables (color/sigmoid.h).
//
// The Smits basis was fitted for primaries (0.64, 0.33), (0.30, 0.60), (0.15, 0.06), i.e. the
// Rec. 709 / sRGB primaries, so its input is linear Rec. 709 RGB reflectance (other spaces are
// refused). The
// round trip goes back through the project's RGB model (color/rgb_model.h: the
// reflectance's linear RGB under the space's reference white, normalised so the perfect
// diffuser is (1, 1, 1)); its error is what the method costs, reported, not hidden.
#include <Eigen/Core>
#include <string_view>

#include "spectrad/color/observer.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

enum class UpsampleMethod { Smits1999, JakobHanika2019 };
/// The vocabulary "upsample-method".
const Vocabulary<UpsampleMethod>& upsample_method_names();
UpsampleMethod parse_upsample_method(std::string_view name, const std::string& option = "method");
const char* to_string(UpsampleMethod m);

/// The reflectance spectrum for linear RGB reflectance `rgb` of `space` (each channel
/// finite and >= 0; InputError naming `field` otherwise). Dimensionless, wavelengths in nm.
Spectrum upsample_rgb(const Eigen::Vector3d& rgb, UpsampleMethod method = UpsampleMethod::Smits1999,
                      const std::string& field = "rgb", RgbSpace space = RgbSpace::LinRec709);

/// Jakob & Hanika 2019 coefficients (c0, c1, c2) for `rgb` (each in [0, 1]; InputError
/// naming `field` otherwise), and the CIE 1976 Delta E of the fit in the solver's model.
struct SigmoidFit {
  SigmoidPolynomial spectrum;    ///< the fitted reflectance (flat for greys; the tail rule)
  Eigen::Vector3d coefficients;  ///< its coefficients (a grey's: 0, 0, S^-1(v))
  double delta_e76 = 0;
  int iterations = 0;
};
/// Fits are cached per exact input for the process (at most 65536, emptied when full): the
/// same colour is solved once.
SigmoidFit fit_jakob_hanika(const Eigen::Vector3d& rgb, const std::string& field = "rgb",
                            RgbSpace space = RgbSpace::LinRec709);
/// Empties fit_jakob_hanika's cache (its results do not change: this only frees memory).
void clear_jakob_hanika_cache();
/// R(lambda) for coefficients c (t = (lambda - 360) / 470), without the tail rule.
Spectrum sigmoid_polynomial_spectrum(const Eigen::Vector3d& c);

struct UpsampleRoundTrip {
  Eigen::Vector3d input;     ///< linear RGB reflectance given (the space's)
  Eigen::Vector3d output;    ///< the RGB model's reflectance of the upsampled spectrum
  double max_abs_error = 0;  ///< max_c |output_c - input_c|
  double delta_e2000 = 0;    ///< CIEDE2000 between the two, CIELAB under the space's white (perfect diffuser = white)
};

/// The round trip of an already upsampled `spectrum` of `rgb` (no second solve).
UpsampleRoundTrip round_trip(const Eigen::Vector3d& rgb, const Spectrum& spectrum,
                             ObserverId obs = ObserverId::Cie1931_2, RgbSpace space = RgbSpace::LinRec709);

/// Upsample `rgb`, then take the spectrum back to RGB with the project's RGB model.
UpsampleRoundTrip upsample_round_trip(const Eigen::Vector3d& rgb, UpsampleMethod method = UpsampleMethod::Smits1999,
                                      ObserverId obs = ObserverId::Cie1931_2, RgbSpace space = RgbSpace::LinRec709);

}  // namespace spectrad
