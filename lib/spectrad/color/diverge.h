#pragma once
// RGB vs spectral divergence for reflectances under illuminants.
//
// Spectral truth: XYZ_true = integral S R cmf / integral S y-bar (Y = 1 for the perfect
// diffuser under S), exactly integrated.
//
// The 3-sample (RGB) model is the one of color/rgb_model.h (reflectance rho under the
// space's reference white, light e, reflected rho (x) e). Delta E 2000 is taken in CIELAB
// relative to the illuminant's own white XYZ(S)/Y(S) (for which both models agree exactly).
//
// Display colours (srgb_*) are the IEC 61966-2-1 encodings of the two XYZ, through the
// D65 interchange without adaptation (what a camera without white balance records)
// unless `display_adaptation` adapts from S's white to D65 first; values outside
// [0, 1] are kept, not clipped.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/adaptation.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

class OcioPipeline;

struct DivergeOptions {
  std::vector<Spectrum> illuminants;
  std::vector<Spectrum> samples;
  RgbSpace space = RgbSpace::LinRec709;
  ObserverId observer = ObserverId::Cie1931_2;
  AdaptationMethod display_adaptation = AdaptationMethod::None;
  /// When set, display encodings go through this OCIO config's "srgb" colour space
  /// (float32); otherwise through the double-precision path of color_space.h.
  const OcioPipeline* display = nullptr;
};

struct DivergeRow {
  std::string sample, illuminant;
  XYZ xyz_spectral, xyz_rgb;  ///< Y = 1 for the illuminant's white
  Lab lab_spectral, lab_rgb;  ///< relative to the illuminant's white
  double delta_e2000 = 0.0;
  RGB rgb_spectral, rgb_model;  ///< linear, working space
  std::array<double, 3> srgb_spectral{}, srgb_rgb{};
};

struct DivergeStats {
  double mean = 0.0, max = 0.0;
  std::string worst;  ///< sample with the maximum
};

struct DivergeReport {
  std::vector<DivergeRow> rows;
  std::vector<std::pair<std::string, DivergeStats>> by_illuminant;  ///< in input order
  DivergeStats overall;
  std::string reference_white;  ///< name of S_W
  std::string display_transform;
};

DivergeReport diverge(const DivergeOptions& options);

/// The same comparison for every pixel of a spectral reflectance image: `values` holds
/// `pixels` rows of nm.size() samples (piecewise linear between them, held beyond: a spectral
/// texture's reading, texture/texture.h); XYZ with Y = 1 for the illuminant's white, CIEDE2000
/// relative to that white. A pixel's RGB model is its spectrum's RGB-model reflectance, or
/// `stored_rgb` (3 linear working-space values per pixel) when given. Both sides are linear in
/// the samples (one 3 x L matrix each, built once: color/batch.h's GridTristimulus, the
/// reflectances of the samples' hat functions), so a 600 x 400 image costs milliseconds;
/// threaded as numeric/parallel.h. The tristimulus method is diverge()'s (Auto), so each pixel
/// has the numbers diverge() gives its spectrum as a sample.
struct PixelDivergence {
  std::vector<XYZ> spectral, rgb;
  std::vector<double> delta_e2000;
  XYZ white;  ///< the illuminant's (Y = 1)
};
PixelDivergence diverge_pixels(const float* values, std::size_t pixels, const std::vector<double>& nm,
                               const Spectrum& illuminant, RgbSpace space, ObserverId obs,
                               const float* stored_rgb = nullptr);

/// Default inputs of `spectrad diverge`: TCS01..TCS14 and D65, A, F2, F7, F11.
std::vector<Spectrum> default_diverge_samples();
std::vector<Spectrum> default_diverge_illuminants();

}  // namespace spectrad
