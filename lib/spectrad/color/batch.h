#pragma once
// Many colours at once: the XYZ of N spectra sampled on one wavelength grid, and the colour
// differences of N pairs, threaded (the Python module's arrays and `spectrad color xyz` with
// a file of many spectra).
//
// A spectrum tabulated on a grid g is piecewise linear between its samples (spectrum.h), so
// its tristimulus values are linear in the samples v: XYZ = W s (xyz_kernel.h) with s the
// spectrum at W's nodes, and a node at lambda in the segment [g_i, g_{i+1}] takes
// (1 - t) v_i + t v_{i+1}, t = (lambda - g_i) / (g_{i+1} - g_i). Hence XYZ = W_g v with the
// 3 x L matrix
//   W_g(:, i) = sum_k W(:, k) h_i(lambda_k),     h_i the hat function of sample i,
// built once per grid, illuminant, observer and method. Each spectrum then costs 3 L
// multiply-adds in one pass over its values, and gives what TristimulusWeights gives it alone
// (the same nodes, weights and method: the method is resolved for the grid and the
// illuminant together, as for one spectrum on that grid), to rounding.
//
// Extrapolation as for any spectrum (spectrum.h): Error (the default for user data) needs the
// grid to cover the integration range (CIE 15:2004 Sec. 7.1: at least 380-780 nm); Clamp
// extends the end values (CIE 15:2004 Sec. 7.2.2.1); Zero takes 0 outside.
#include <cstddef>
#include <span>
#include <string_view>
#include <utility>

#include <Eigen/Core>

#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/wavelength_grid.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

class GridTristimulus {
 public:
  /// Emission: absolute weights (K_m = 683 lm/W times the integral; values per nm in
  /// W m^-2 sr^-1 nm^-1 give cd m^-2). InputError when the grid has fewer than 2 samples or
  /// does not cover the range its extrapolation needs.
  /// AstmE308: the E308 weights of the grid itself (optionally with `bandpass` correction),
  /// whose range rule (the outside added to the ends) replaces `extrapolation`.
  static GridTristimulus emissive(const WavelengthGrid& grid, const Observer& obs,
                                  TristimulusMethod method = TristimulusMethod::Auto,
                                  Extrapolation extrapolation = Extrapolation::Error, bool bandpass = false);
  /// Reflectances (or transmittances) under `illuminant`: Y = 100 for the perfect diffuser.
  static GridTristimulus reflective(const WavelengthGrid& grid, const Spectrum& illuminant, const Observer& obs,
                                    TristimulusMethod method = TristimulusMethod::Auto,
                                    Extrapolation extrapolation = Extrapolation::Error, bool bandpass = false);

  /// out[3 r + c] = XYZ component c of spectrum r, for `rows` spectra of size() values each,
  /// spectrum r starting at values[r * row_stride]. `relative`: each row scaled to Y = 100
  /// (a row without luminance is an InputError naming it). Threads as numeric/parallel.h
  /// (0: all) for large batches. Non-finite values are an InputError naming row and column.
  void apply(const double* values, std::size_t rows, std::size_t row_stride, double* out, bool relative = false,
             int threads = 0) const;
  XYZ apply(std::span<const double> values) const;

  std::size_t size() const { return static_cast<std::size_t>(W_.cols()); }
  const WavelengthGrid& grid() const { return grid_; }
  /// The 3 x L matrix W_g (header comment).
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>& matrix() const { return W_; }
  /// Reflective: the illuminant's white (Y = 100); emissive: the XYZ of the constant 1.
  XYZ white() const { return white_; }
  TristimulusMethod method() const { return method_; }
  /// The integration range [nm] (xyz_kernel.h tristimulus_range).
  std::pair<double, double> range() const { return range_; }

 private:
  GridTristimulus(const WavelengthGrid& grid, const TristimulusWeights& w, Extrapolation e,
                  std::pair<double, double> range);
  WavelengthGrid grid_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> W_;
  XYZ white_;
  TristimulusMethod method_ = TristimulusMethod::Exact;
  std::pair<double, double> range_{0.0, 0.0};
};

enum class DeltaEFormula { Cie76, Cie94, Ciede2000 };
/// The vocabulary "delta-e-formula".
const Vocabulary<DeltaEFormula>& delta_e_formula_names();
/// "76" | "94" | "2000" (also "cie76", "cie94", "ciede2000"); InputError naming `field`.
DeltaEFormula parse_delta_e_formula(std::string_view name, const std::string& field = "formula");
const char* to_string(DeltaEFormula f);

struct DeltaEBatchOptions {
  DeltaEFormula formula = DeltaEFormula::Ciede2000;
  DeltaE94Params cie94;
  DeltaE2000Params ciede2000;
  int threads = 0;  ///< 0: all hardware threads (large batches only)
};
/// out[i] = Delta E(lab1 row i, lab2 row i) for n pairs of (L*, a*, b*) rows; a stride of 3
/// walks the rows, a stride of 0 repeats one colour (one reference against many). CIE94 takes
/// lab1 as the reference. Non-finite input is an InputError naming the row. CIEDE2000 runs in
/// the vectorised kernel (color/detail/color_kernels.h) on the widest vector unit of the CPU:
/// within 1e-12 of delta_e_2000 pair by pair, and the same bits on every CPU.
void delta_e_batch(const double* lab1, std::size_t stride1, const double* lab2, std::size_t stride2, std::size_t n,
                   double* out, const DeltaEBatchOptions& o = {});

/// CIELAB (CIE 15:2004 eqs. 8.1-8.6) and CIELUV (eqs. 8.9-8.11) of n rows of XYZ relative to
/// `white`, threaded, in the vectorised kernels: as to_Lab / to_Luv (color/coordinates.h)
/// row by row to a few ulp of the cube roots, the same bits on every CPU. NaN in, NaN out.
void lab_batch(const double* xyz, std::size_t n, const XYZ& white, double* out, int threads = 0);
void luv_batch(const double* xyz, std::size_t n, const XYZ& white, double* out, int threads = 0);

}  // namespace spectrad
