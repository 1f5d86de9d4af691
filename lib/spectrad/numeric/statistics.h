#pragma once
// Statistics for the sampling tests.

#include <vector>

namespace spectrad::numeric {

/// Regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a)
/// (series for x < a + 1, Lentz continued fraction otherwise; Numerical Recipes 3rd ed.
/// Sec. 6.2).
double gamma_q(double a, double x);

/// p-value of a chi-square statistic with `dof` degrees of freedom: Q(dof/2, chi2/2).
double chi2_p_value(double chi2, double dof);

/// Regularised incomplete beta function I_x(a, b) (Lentz continued fraction with the
/// symmetry I_x(a, b) = 1 - I_{1-x}(b, a) for x > (a + 1) / (a + b + 2); Numerical Recipes
/// 3rd ed. Sec. 6.4).
double beta_i(double a, double b, double x);

/// Upper tail P(F > f) of Fisher's F distribution with (d1, d2) degrees of freedom:
/// I_{d2 / (d2 + d1 f)}(d2 / 2, d1 / 2) (Abramowitz & Stegun 26.6.2).
double f_p_value(double f, double d1, double d2);

/// The standard normal quantile z with P(Z > z) = p (upper tail), for p in (0, 1): Newton on
/// erfc from a bisection start, to about 1e-12 (A&S 26.2.2).
double normal_upper_quantile(double p);

/// The chi-square quantile x with P(X < x) = p for `dof` degrees of freedom (bisection on
/// gamma_q to 1e-12 relative).
double chi2_lower_quantile(double p, double dof);

/// The Benjamini-Hochberg step-up threshold (Benjamini & Hochberg 1995, J. R. Stat. Soc. B
/// 57(1)): the largest p_(k) with p_(k) <= k q / m over the m p-values sorted ascending, 0
/// when there is none. Rejecting every p <= it keeps the expected share of false
/// discoveries among the rejections at most q (independent tests).
double benjamini_hochberg(std::vector<double> p, double q);

/// Sidak-corrected per-test significance for `tests` tests at family-wise level alpha:
/// 1 - (1 - alpha)^(1/tests).
double sidak(double alpha, int tests);

}  // namespace spectrad::numeric
