#pragma once
// h-adaptive cubature of a vector-valued function over the unit square.
//
// Each cell is integrated by the tensor product of the (5, 11) Gauss-Kronrod pair
// (numeric/quadrature.h gauss_kronrod(5)): 121 evaluations give the 11 x 11 Kronrod value and,
// from the 5 x 5 Gauss nodes among them, the embedded Gauss value; the cell's error estimate is
// |K - G| per component (the QUADPACK idea, Piessens et al. 1983, in two dimensions, as in the
// product rules of Genz and Malik 1980). The cell whose weighted error sum_c w_c |K_c - G_c| is
// largest is split into four until the weighted total falls below the tolerance or the
// evaluation budget is spent. |K - G| is the error of the lower-order rule, so it bounds the
// Kronrod value's error generously for a smooth integrand; a kink inside a cell (a horizon
// crossing) is seen as a cell that does not converge, and refined.
#include <functional>
#include <span>
#include <vector>

namespace spectrad::numeric {

/// f(u, v, out): writes the m components of the integrand at (u, v) in [0, 1]^2.
using SquareIntegrand = std::function<void(double u, double v, std::span<double> out)>;

struct CubatureOptions {
  double tolerance = 1e-9;         ///< target for sum_c w_c error_c (absolute)
  long max_evaluations = 2000000;  ///< budget of integrand evaluations
  int initial_split = 2;           ///< the square starts as initial_split^2 cells
};

struct CubatureResult {
  std::vector<double> value;  ///< per component
  std::vector<double> error;  ///< per component: the cells' estimates summed, plus rounding
  long evaluations = 0;
  int cells = 0;
  bool converged = false;  ///< the weighted error met the tolerance within the budget
};

/// Integrates the m components of f over [0, 1]^2. `weights` (size m, >= 0) weigh the
/// components' errors for the refinement and the stopping test.
CubatureResult adaptive_cubature(const SquareIntegrand& f, int m, std::span<const double> weights,
                                 const CubatureOptions& options);

}  // namespace spectrad::numeric
