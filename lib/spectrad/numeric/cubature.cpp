#include "spectrad/numeric/cubature.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "spectrad/numeric/quadrature.h"

namespace spectrad::numeric {
namespace {

struct Cell {
  double u0, v0, size;
  std::vector<double> k, e;  // Kronrod values and their error estimates
  double weighted_error = 0.0;
};

struct ByError {
  bool operator()(const Cell& a, const Cell& b) const { return a.weighted_error < b.weighted_error; }
};

}  // namespace

CubatureResult adaptive_cubature(const SquareIntegrand& f, int m, std::span<const double> weights,
                                 const CubatureOptions& o) {
  if (m < 1 || static_cast<int>(weights.size()) != m)
    throw std::invalid_argument("adaptive_cubature: need m >= 1 components and m weights");
  if (o.initial_split < 1) throw std::invalid_argument("adaptive_cubature: initial_split must be >= 1");
  const GaussKronrodRule& rule = gauss_kronrod(5);
  const int n = static_cast<int>(rule.nodes.size());
  std::vector<double> out(static_cast<std::size_t>(m));
  CubatureResult r;

  std::vector<double> values(static_cast<std::size_t>(n) * n * m), g(m), abs_k(m), asc(m);
  constexpr double eps = std::numeric_limits<double>::epsilon();
  auto integrate = [&](double u0, double v0, double size) {
    Cell c{u0, v0, size, std::vector<double>(m, 0.0), std::vector<double>(m, 0.0)};
    std::fill(g.begin(), g.end(), 0.0);
    std::fill(abs_k.begin(), abs_k.end(), 0.0);
    std::fill(asc.begin(), asc.end(), 0.0);
    const double h = 0.5 * size, area = h * h;
    for (int i = 0; i < n; ++i) {
      const double u = u0 + h * (rule.nodes[i] + 1.0);
      for (int j = 0; j < n; ++j) {
        const double v = v0 + h * (rule.nodes[j] + 1.0);
        f(u, v, out);
        const double wk = rule.kronrod_weights[i] * rule.kronrod_weights[j] * area;
        const double wg = rule.gauss_weights[i] * rule.gauss_weights[j] * area;
        for (int k = 0; k < m; ++k) {
          values[(static_cast<std::size_t>(i) * n + j) * m + k] = out[k];
          c.k[k] += wk * out[k];
          g[k] += wg * out[k];
          abs_k[k] += wk * std::abs(out[k]);
        }
      }
    }
    // QUADPACK's error (dqk15): with resasc = the rule's integral of |f - mean|,
    // err = resasc min(1, (200 |K - G| / resasc)^1.5), and at least 50 eps resabs.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double wk = rule.kronrod_weights[i] * rule.kronrod_weights[j] * area;
        for (int k = 0; k < m; ++k)
          asc[k] += wk * std::abs(values[(static_cast<std::size_t>(i) * n + j) * m + k] - c.k[k] / (4.0 * area));
      }
    r.evaluations += static_cast<long>(n) * n;
    for (int k = 0; k < m; ++k) {
      double e = std::abs(c.k[k] - g[k]);
      if (asc[k] != 0.0 && e != 0.0) e = asc[k] * std::min(1.0, std::pow(200.0 * e / asc[k], 1.5));
      c.e[k] = std::max(e, 50.0 * eps * abs_k[k]);
      c.weighted_error += weights[k] * c.e[k];
    }
    return c;
  };

  std::priority_queue<Cell, std::vector<Cell>, ByError> queue;
  const double s0 = 1.0 / o.initial_split;
  double total_error = 0.0;
  for (int a = 0; a < o.initial_split; ++a)
    for (int b = 0; b < o.initial_split; ++b) {
      Cell c = integrate(a * s0, b * s0, s0);
      total_error += c.weighted_error;
      queue.push(std::move(c));
    }
  const long per_split = 4L * n * n;
  while (total_error > o.tolerance && r.evaluations + per_split <= o.max_evaluations) {
    Cell worst = queue.top();
    queue.pop();
    total_error -= worst.weighted_error;
    const double s = 0.5 * worst.size;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        Cell c = integrate(worst.u0 + a * s, worst.v0 + b * s, s);
        total_error += c.weighted_error;
        queue.push(std::move(c));
      }
  }
  // Sum the cells afresh (the running total drifts by cancellation) with compensated sums.
  std::vector<CompensatedSum> value(m), error(m);
  double weighted = 0.0;
  r.cells = static_cast<int>(queue.size());
  while (!queue.empty()) {
    const Cell& c = queue.top();
    for (int k = 0; k < m; ++k) {
      value[k].add(c.k[k]);
      error[k].add(c.e[k]);
    }
    weighted += c.weighted_error;
    queue.pop();
  }
  r.value.resize(m);
  r.error.resize(m);
  for (int k = 0; k < m; ++k) {
    r.value[k] = value[k].value();
    // Rounding of the compensated sum over the cells (Higham 2002): a few eps |value|.
    r.error[k] = error[k].value() + 8.0 * eps * std::abs(r.value[k]);
  }
  r.converged = weighted <= o.tolerance;
  return r;
}

}  // namespace spectrad::numeric
