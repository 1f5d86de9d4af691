#pragma once
// Spectrum -> XYZ as weights at wavelength nodes: the one tristimulus path of spectrad.
//
// Every tristimulus value (color/tristimulus.h, the RGB model, CCT, CRI, the renderer's
// light colours and its wavelength tables, the plan) is XYZ = W s: the spectrum s sampled
// at the nodes lambda_k of a quadrature rule, times a 3 x N weight matrix
//   W(:, k) = w_k [S(lambda_k)] (x-bar, y-bar, z-bar)(lambda_k) * norm
// (w_k the rule's weight [nm], S an illuminant for reflectances, norm K_m for absolute
// emission or 100 / sum_k w_k S y-bar for reflectances, so the perfect diffuser has Y = 100,
// CIE 15:2004 eqs. 7.1-7.3). The rule is
//   Cie15Sum  the CMF table's points at the data's interval, each weighted by the step
//             (CIE 15:2004 eq. 7.1: how the CIE defines and publishes tristimulus values):
//             5 nm when every tabulated spectrum lies on the 5 nm lattice (the CIE 5 nm
//             tables are the 1 nm tables' every fifth value), 1 nm when they lie on the
//             1 nm lattice (the CIE's 1 nm summation), 5 nm with interpolated data otherwise;
//   Exact     Gauss-Legendre nodes between the breakpoints of every spectrum involved
//             (spectrum/integrate.h product_rule), so the piecewise-linear product is
//             integrated exactly (analytic spectra: 12 points per nm);
//   Auto      resolved once for all the spectra of one computation (sample, illuminant and
//             white together): Cie15Sum when every tabulated one lies on the CMFs' 1 nm
//             lattice (5 nm data included), Exact otherwise. A white is therefore integrated like the samples measured
//             against it: a flat reflectance has exactly the white's chromaticity and
//             Y = 100 (docs/conventions.md).
// W is stored row-major so each row is one contiguous dot product with the values, which
// vectorises at any SIMD width (issue 6's measurement: 93 % of the SSE2 bound).
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/wavelength_grid.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

/// AstmE308: the tristimulus weighting factors of ASTM E308 computed by ASTM E2022 for the
/// data's own interval (color/astm_e2022.h); chosen explicitly, never by Auto.
enum class TristimulusMethod { Auto, Exact, Cie15Sum, AstmE308 };
const char* to_string(TristimulusMethod m);
/// The vocabulary "tristimulus-method".
const Vocabulary<TristimulusMethod>& tristimulus_method_names();
/// "auto" | "exact" | "cie15-sum" | "astm-e308"; InputError naming `option` otherwise.
TristimulusMethod parse_tristimulus_method(std::string_view text, const std::string& option = "method");

/// The interval [nm] of the CIE summation for these spectra together: 5 when every tabulated
/// one lies on the CMFs' 5 nm lattice, 1 when on the 1 nm lattice, 0 when neither (or an
/// analytic spectrum other than a constant is involved).
double summation_step(std::span<const Spectrum* const> spectra, const Observer& obs);

/// The grid the ASTM E308 weights are for: the one grid of the tabulated spectra among
/// `samples` (InputError if they differ or there is none).
const WavelengthGrid& astm_data_grid(std::span<const Spectrum* const> samples);

/// The method Auto resolves to for these spectra together (header comment).
TristimulusMethod resolve_method(TristimulusMethod m, std::span<const Spectrum* const> spectra, const Observer& obs);
TristimulusMethod resolve_method(TristimulusMethod m, std::initializer_list<const Spectrum*> spectra,
                                 const Observer& obs);

/// The wavelength range [nm] the integrals use: the CMF table (360-830 nm) intersected with
/// the domain of every spectrum whose extrapolation is Error; it must include 380-780 nm
/// (CIE 15:2004 Sec. 7.1, the minimum range for colorimetry), else InputError.
std::pair<double, double> tristimulus_range(std::span<const Spectrum* const> spectra, const Observer& obs);
std::pair<double, double> tristimulus_range(std::initializer_list<const Spectrum*> spectra, const Observer& obs);

class TristimulusWeights {
 public:
  enum class Rule { Cie15Sum, Trapezoid };

  /// Absolute emission (X = K_m integral s x-bar): values in W m^-2 sr^-1 nm^-1 give cd m^-2.
  /// The method is resolved for `spectra` together, the nodes integrate each of them exactly.
  /// `interval_nm` > 0 fixes the CIE summation's interval (e.g. CIE 13.3's 5 nm); 0 takes it
  /// from the data (summation_step). AstmE308 gives astm_e308's weights for the one grid of
  /// the tabulated spectra (`bandpass`: its correction; ignored by the other methods).
  static TristimulusWeights emission(std::initializer_list<const Spectrum*> spectra, const Observer& obs,
                                     TristimulusMethod method = TristimulusMethod::Auto, double interval_nm = 0.0,
                                     bool bandpass = false);
  /// Reflectances under `illuminant`, normalised so the perfect diffuser has Y = 100; the
  /// method is resolved for the illuminant and `samples` together.
  static TristimulusWeights reflectance(const Spectrum& illuminant, std::initializer_list<const Spectrum*> samples,
                                        const Observer& obs, TristimulusMethod method = TristimulusMethod::Auto,
                                        double interval_nm = 0.0, bool bandpass = false);
  /// Absolute emission weights on a fixed grid (hot loops over many spectra sampled on it).
  static TristimulusWeights emissive(const WavelengthGrid& grid, const Observer& obs, Rule rule = Rule::Trapezoid);
  /// Reflective weights on a fixed grid under `illuminant` (Y = 100 for the perfect diffuser).
  static TristimulusWeights reflective(const WavelengthGrid& grid, const Spectrum& illuminant, const Observer& obs,
                                       Rule rule = Rule::Cie15Sum);
  /// ASTM E308 weighting factors for data tabulated on `data` (a regular grid with an integer
  /// step >= 2 nm on the 1 nm lattice), by the method of ASTM E2022 (color/astm_e2022.h):
  /// reflective under `illuminant` (Y = 100 for the perfect diffuser), or absolute emission
  /// (K_m) when `illuminant` is null; `bandpass`: with the triangular-bandpass correction of
  /// ASTM E308 Sec. 7.4 folded in (data not corrected for the instrument's bandpass).
  static TristimulusWeights astm_e308(const Spectrum* illuminant, const WavelengthGrid& data, const Observer& obs,
                                      bool bandpass = false);
  /// Absolute emission weights for any quadrature `rule` (e.g. one with breakpoints at bin
  /// edges, so its nodes can be grouped by bin).
  static TristimulusWeights emissive(std::vector<double> nodes, const std::vector<double>& weights,
                                     const Observer& obs);

  /// XYZ of the values at the nodes (values.size() == size(); std::invalid_argument otherwise).
  XYZ apply(std::span<const double> values) const;
  /// XYZ of a spectrum (evaluated at the nodes).
  XYZ apply(const Spectrum& s) const;
  /// XYZ of the constant 1: the white (Y = 100 for reflectance weights).
  XYZ white() const;

  std::size_t size() const { return nodes_.size(); }
  std::span<const double> nodes() const { return nodes_; }
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>& matrix() const { return W_; }
  /// The factor the weights carry beyond the rule and the CMFs: K_m for emission weights,
  /// 100 / sum_k w_k S y-bar for reflectance weights (so apply(R) / scale() is the
  /// un-normalised integral of S R cmf).
  double scale() const { return scale_; }
  /// The method the weights realise (Cie15Sum or Exact; the fixed-grid builders report Exact
  /// for the trapezoid rule).
  TristimulusMethod method() const { return method_; }

 private:
  std::vector<double> nodes_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> W_;
  TristimulusMethod method_ = TristimulusMethod::Exact;
  double scale_ = 1.0;
};

/// The integrals of e(lambda) (x-bar, y-bar, z-bar)(lambda) over each of `bins` equal bins
/// of [lo_nm, hi_nm] (no K_m; e = nullptr: the CMFs alone), exactly for piecewise-linear e:
/// the rule's breakpoints include the bin edges, so every node lies in one bin. The
/// renderer's band weights and wavelength density and the plan's range come from it.
std::vector<XYZ> binned_tristimulus(const Spectrum* e, const Observer& obs, double lo_nm, double hi_nm, int bins);

}  // namespace spectrad
