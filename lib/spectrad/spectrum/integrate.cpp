#include "spectrad/spectrum/integrate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "spectrad/error.h"
#include "spectrad/numeric/quadrature.h"

namespace spectrad {

WavelengthRule product_rule(std::span<const Spectrum* const> factors, double lo, double hi,
                            std::span<const double> extra_breaks, int extra_tabulated) {
  if (!(hi >= lo)) throw InputError({"integral", 0, "range"}, "the upper limit is below the lower one");
  WavelengthRule r;
  if (hi == lo) return r;
  for (const Spectrum* f : factors)
    if (f && !f->defined_on(lo, hi))
      throw RangeError("spectrum '" + f->name() + "' is defined on [" + std::to_string(f->domain_min()) + ", " +
                       std::to_string(f->domain_max()) + "] nm but the integral needs [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "] nm");

  std::vector<double> bp{lo, hi};
  int tabulated = extra_tabulated;
  bool any_analytic = false;
  for (double x : extra_breaks)
    if (x > lo && x < hi) bp.push_back(x);
  for (const Spectrum* f : factors) {
    if (!f) continue;
    if (f->is_tabulated()) {
      ++tabulated;
      for (double x : f->grid().nm())
        if (x > lo && x < hi) bp.push_back(x);
    } else {
      any_analytic = true;
      for (double x : f->knots())
        if (x > lo && x < hi) bp.push_back(x);
      // Domain ends of analytic factors are kinks (extrapolation starts there).
      if (f->domain_min() > lo && f->domain_min() < hi) bp.push_back(f->domain_min());
      if (f->domain_max() > lo && f->domain_max() < hi) bp.push_back(f->domain_max());
    }
  }
  std::sort(bp.begin(), bp.end());
  bp.erase(std::unique(bp.begin(), bp.end(), [](double a, double b) { return b - a < 1e-12; }), bp.end());

  // K tabulated factors are linear between breakpoints, so their product is a polynomial of
  // degree <= K, integrated exactly by ceil((K + 1) / 2) Gauss-Legendre points. Analytic
  // factors get 12 points on pieces of at most 1 nm.
  const int n_points = any_analytic ? 12 : std::max(1, (tabulated + 2) / 2);
  const auto& rule = numeric::gauss_legendre(n_points);
  const double max_len = any_analytic ? 1.0 : std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < bp.size(); ++s) {
    const double a = bp[s], b = bp[s + 1];
    const int pieces = std::isfinite(max_len) ? std::max(1, static_cast<int>(std::ceil((b - a) / max_len))) : 1;
    const double h = (b - a) / pieces;
    for (int p = 0; p < pieces; ++p) {
      const double half = 0.5 * h, mid = a + p * h + half;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        r.nodes.push_back(mid + half * rule.nodes[k]);
        r.weights.push_back(half * rule.weights[k]);
      }
    }
  }
  return r;
}

WavelengthRule summation_rule(const WavelengthGrid& grid) {
  if (!grid.is_regular()) throw InputError({"integral", 0, "grid"}, "the CIE summation needs a regular grid");
  WavelengthRule r;
  r.nodes.assign(grid.nm().begin(), grid.nm().end());
  r.weights.assign(grid.size(), grid.step());
  return r;
}

double integrate_product(std::span<const Spectrum* const> factors, double lo, double hi) {
  if (!(hi >= lo)) throw InputError({"integral", 0, "range"}, "the upper limit is below the lower one");
  if (hi == lo || factors.empty()) return 0.0;
  const WavelengthRule r = product_rule(factors, lo, hi);
  numeric::CompensatedSum total;
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    double prod = r.weights[k];
    for (const Spectrum* f : factors) prod *= (*f)(r.nodes[k]);
    total.add(prod);
  }
  return total.value();
}

double integrate(const Spectrum& s, double lo, double hi) {
  const Spectrum* f[] = {&s};
  return integrate_product(f, lo, hi);
}

double sum_product_on_grid(std::span<const Spectrum* const> factors, const WavelengthGrid& grid) {
  const WavelengthRule r = summation_rule(grid);
  numeric::CompensatedSum sum;
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    double prod = 1.0;
    for (const Spectrum* f : factors) prod *= (*f)(r.nodes[k]);
    sum.add(prod);
  }
  return sum.value() * grid.step();
}

}  // namespace spectrad
