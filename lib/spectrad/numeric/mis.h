#pragma once
// Multiple importance sampling weights (E. Veach, "Robust Monte Carlo Methods for Light
// Transport Simulation", PhD thesis, Stanford 1997, Sec. 9.2): the weight of a sample drawn
// with density `a` when another strategy would have drawn it with density `b` (both with
// respect to the same measure). 0 when both densities are 0.
namespace spectrad::numeric {

/// The balance heuristic a / (a + b) (Veach 1997, eq. 9.12).
inline double balance_heuristic(double a, double b) { return a + b > 0.0 ? a / (a + b) : 0.0; }

/// The power heuristic with beta = 2, a^2 / (a^2 + b^2) (Veach 1997, eq. 9.13).
inline double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

}  // namespace spectrad::numeric
