#pragma once
// Spectrum -> XYZ as one small matrix-vector product, for hot loops.
//
// For a fixed wavelength set lambda_1..N (e.g. a 5 nm table's grid) the tristimulus sums of
// CIE 15:2004 eq. 7.1 or an exact piecewise-linear integral are linear in the spectrum's
// values: XYZ = W s with a 3 x N weight matrix W computed once per set (the CMFs times the
// quadrature weights, times an illuminant and the normalisation k for reflectances). The
// product is 6N flops (N multiply-adds per row); W is stored row-major so that each row is
// one contiguous dot product with the values, which vectorises at any SIMD width (a 3 x N
// column-major product packs 3 doubles per column and wastes 8-wide vectors).
#include <span>

#include <Eigen/Core>

#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/wavelength_grid.h"

namespace spectrad {

class TristimulusWeights {
 public:
  enum class Rule { Cie15Sum, Trapezoid };
  /// Emissive weights (X = K_m sum w_i s_i x-bar_i): values in W m^-2 sr^-1 nm^-1 give cd m^-2.
  static TristimulusWeights emissive(const WavelengthGrid& grid, const Observer& obs, Rule rule = Rule::Trapezoid);
  /// Reflective weights under `illuminant` (Y = 100 for the perfect diffuser, CIE 15 eq. 7.2).
  static TristimulusWeights reflective(const WavelengthGrid& grid, const Spectrum& illuminant, const Observer& obs,
                                       Rule rule = Rule::Cie15Sum);
  /// XYZ of the values on the grid (values.size() == size(); std::invalid_argument otherwise).
  XYZ apply(std::span<const double> values) const;
  std::size_t size() const { return static_cast<std::size_t>(W_.cols()); }
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>& matrix() const { return W_; }

 private:
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> W_;
};

}  // namespace spectrad
