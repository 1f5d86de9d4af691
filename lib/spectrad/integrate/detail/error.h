#pragma once
// The pieces of the integrators' error estimates that are not one method's own (albedo.h,
// reflected.h); tests/integrate/error_estimates_test.cpp checks the result over a matrix of
// models, angles and budgets against independent references.
#include <algorithm>
#include <cmath>
#include <limits>

#include "spectrad/spectrum/sampled.h"

namespace spectrad::integrators {

/// The error of a rule's value I(n) from I(n/2) and I(n/4): |I(n) - I(n/2)| when the
/// differences fall at least 16-fold and the coarsest rule has 4 nodes or more (the rule
/// converges: its error is below that difference), else the larger difference (slow, algebraic
/// convergence of an integrand with a cut or a kink, where two consecutive rules can agree by
/// chance; a 2- or 3-node rule is too coarse to show a rate).
inline SampledSpectrum converged_difference(const SampledSpectrum& n, const SampledSpectrum& half,
                                            const SampledSpectrum& quarter, int quarter_nodes) {
  const SampledSpectrum d1 = (n - half).abs(), d2 = (half - quarter).abs();
  if (quarter_nodes < 4) return d1.max(d2);
  return (d1 * 16.0 <= d2).select(d1, d1.max(d2));
}

/// A rule's value at n nodes and its error from the n, n/2 and n/4 rules (converged_difference,
/// above): the one place that rule is written. rule(m) is called for m = n, max(1, n/2) and
/// max(1, n/4), in that order.
template <class Rule>
SampledSpectrum halving_estimate(Rule&& rule, int n, SampledSpectrum& error) {
  const int h = std::max(1, n / 2), q = std::max(1, n / 4);
  SampledSpectrum value = rule(n);
  const SampledSpectrum half = rule(h);
  const SampledSpectrum quarter = rule(q);
  error = converged_difference(value, half, quarter, q);
  return value;
}

/// What N samples cannot have seen: a part of the sampling measure with probability p < ln(100)
/// / N goes unobserved with probability > 1 %, and where the integrand is 0 there (samples that
/// leave the hemisphere: a lobe's tail below the horizon) the sample mean is off by p |mean|.
/// The sample variance knows nothing of it (it is 0 for a constant weight), so the error is at
/// least 4.6 |mean| / N (the "rule of three" at 99 %; Hanley & Lippman-Hand 1983).
inline SampledSpectrum unobserved(const SampledSpectrum& mean, double n) { return mean.abs() * (std::log(100.0) / n); }

/// Rounding: a sum of N terms carries up to (N - 1) u sum |x_i| (Higham, Accuracy and
/// Stability of Numerical Algorithms, 2nd ed. 2002, Sec. 4.2), so no estimate is below
/// N u |value| (an exact rule or a zero-variance sample is exact only to rounding).
inline SampledSpectrum rounding_floor(const SampledSpectrum& value, long evaluations) {
  const double u = std::numeric_limits<double>::epsilon() / 2.0;
  return value.abs() * (u * static_cast<double>(evaluations > 1 ? evaluations : 1));
}

}  // namespace spectrad::integrators
