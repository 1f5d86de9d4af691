#pragma once
// Gauss-Legendre nodes and weights on [-1, 1], computed (Newton iteration on the
// Legendre recurrence, Golub-Welsch-free; see Press et al., Numerical Recipes 3rd ed.,
// Sec. 4.6.1) rather than pasted. An n-point rule integrates polynomials of degree
// 2n - 1 exactly, which is what makes the spectral product integrals exact.
#include <span>
#include <vector>

namespace spectrad::numeric {

struct GaussLegendreRule {
  std::vector<double> nodes;    ///< on [-1, 1], ascending
  std::vector<double> weights;  ///< sum to 2
};

/// The n-point rule (1 <= n <= 64). Results are cached per n (immutable after creation).
const GaussLegendreRule& gauss_legendre(int n);

/// The (2n + 1)-point Gauss-Kronrod rule on [-1, 1] (Kronrod 1964): the n Gauss-Legendre nodes
/// and the n + 1 zeros of the Stieltjes polynomial E_{n+1} between them, exact for polynomials
/// of degree 3n + 1 (3n + 2 for odd n, by symmetry), with the embedded n-point Gauss rule for the
/// error estimate |K - G| of the adaptive rules (QUADPACK, Piessens et al. 1983). Computed, not
/// pasted: E_{n+1} = x^{n+1} + c_1 x^{n-1} + ... from its orthogonality to P_n x^k (k < n + 1;
/// the odd k carry the conditions), its zeros by bisection between consecutive Gauss nodes
/// (they interlace: Szego 1935), the weights as the interpolatory rule's (exact on P_0 ..
/// P_2n). tests/numeric/quadrature_test.cpp checks n = 7 and 10 against QUADPACK's qk15 and
/// qk21 tables.
struct GaussKronrodRule {
  std::vector<double> nodes;            ///< 2n + 1 nodes on [-1, 1], ascending
  std::vector<double> kronrod_weights;  ///< sum to 2
  std::vector<double> gauss_weights;    ///< 0 at the Kronrod nodes; at the Gauss nodes (odd index) their weights
};

/// The rule for n Gauss nodes (1 <= n <= 20), cached per n like gauss_legendre.
const GaussKronrodRule& gauss_kronrod(int n);

/// Neumaier's improved Kahan summation (Neumaier 1974, ZAMM 54, 39-51).
class CompensatedSum {
 public:
  void add(double x) noexcept {
    const double t = sum_ + x;
    if ((sum_ >= 0 ? sum_ : -sum_) >= (x >= 0 ? x : -x))
      comp_ += (sum_ - t) + x;
    else
      comp_ += (x - t) + sum_;
    sum_ = t;
  }
  double value() const noexcept { return sum_ + comp_; }

 private:
  double sum_ = 0.0;
  double comp_ = 0.0;
};

}  // namespace spectrad::numeric
