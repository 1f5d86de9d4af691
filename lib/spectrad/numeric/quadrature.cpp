#include "spectrad/numeric/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <Eigen/Dense>

#include "spectrad/numeric/constants.h"

namespace spectrad::numeric {
namespace {
GaussLegendreRule compute_rule(int n) {
  GaussLegendreRule r;
  r.nodes.resize(n);
  r.weights.resize(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Initial guess (Tricomi), then Newton on P_n.
    double x = std::cos(constants::kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = (n == 1) ? x : p1;
      const double pnm1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    if (n == 1) {
      x = 0.0;
      dp = 1.0;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    r.nodes[i] = -x;
    r.nodes[n - 1 - i] = x;
    r.weights[i] = r.weights[n - 1 - i] = w;
  }
  return r;
}
// Legendre P_0 .. P_deg at x (the three-term recurrence), in extended precision.
std::vector<long double> legendre_values(long double x, int deg) {
  std::vector<long double> p{1.0L, x};
  p.reserve(static_cast<std::size_t>(deg) + 2);
  for (int k = 2; k <= deg; ++k) p.push_back(((2.0L * k - 1.0L) * x * p.back() - (k - 1.0L) * p[p.size() - 2]) / k);
  p.resize(static_cast<std::size_t>(deg) + 1);
  return p;
}

// The Kronrod extension, in long double and in the Legendre basis: E_{n+1} = P_{n+1} +
// sum_j a_j P_{n+1-2j} (j = 1..m). Its conditions, integral of E P_n P_k = 0 for k <= n (the odd
// k carry them, the even ones hold by parity), take the triple products of Legendre
// polynomials in closed form (Adams 1878): with 2s = i + j + k even and the triangle
// inequalities, integral P_i P_j P_k = 2 / (2s + 1) A(s-i) A(s-j) A(s-k) / A(s),
// A(q) = (2q)! / (2^q q!)^2. Evaluated by the Legendre recurrence E keeps its digits near its
// zeros, which its monomial form lost (1e-14 in the 21-point nodes).
GaussKronrodRule compute_kronrod(int n) {
  using Ld = long double;
  using MatrixL = Eigen::Matrix<Ld, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorL = Eigen::Matrix<Ld, Eigen::Dynamic, 1>;
  const GaussLegendreRule& g = gauss_legendre(n);
  std::vector<Ld> a_q(static_cast<std::size_t>(3 * n + 3), 1.0L);
  for (std::size_t q = 1; q < a_q.size(); ++q)
    a_q[q] = a_q[q - 1] * static_cast<Ld>(2 * q - 1) / static_cast<Ld>(2 * q);
  auto triple = [&](int i, int j, int k) -> Ld {
    const int sum = i + j + k;
    if (sum % 2 || k > i + j || i > j + k || j > i + k) return 0.0L;
    const int s2 = sum / 2;
    auto at = [&](int q) { return a_q[static_cast<std::size_t>(q)]; };
    return 2.0L / static_cast<Ld>(sum + 1) * at(s2 - i) * at(s2 - j) * at(s2 - k) / at(s2);
  };
  const int m = (n + 1) / 2;
  MatrixL a(m, m);
  VectorL b(m);
  for (int r = 0; r < m; ++r) {
    const int k = 2 * r + 1;
    for (int j = 1; j <= m; ++j) a(r, j - 1) = triple(n + 1 - 2 * j, n, k);
    b(r) = -triple(n + 1, n, k);
  }
  const VectorL c = a.fullPivLu().solve(b);
  auto stieltjes = [&](Ld x) {
    const std::vector<Ld> p = legendre_values(x, n + 1);
    const auto top = static_cast<std::size_t>(n) + 1;
    Ld e = p[top];
    for (int j = 1; j <= m; ++j) e += c(j - 1) * p[top - 2 * static_cast<std::size_t>(j)];
    return e;
  };
  // One zero of E in each gap of [-1, g_1, ..., g_n, 1].
  std::vector<Ld> nodes;
  for (int i = 0; i <= n; ++i) {
    Ld lo = i == 0 ? -1.0L : g.nodes[static_cast<std::size_t>(i - 1)];
    Ld hi = i == n ? 1.0L : g.nodes[static_cast<std::size_t>(i)];
    const bool neg_lo = stieltjes(lo) < 0.0L;
    for (int it = 0; it < 200; ++it) {
      const Ld mid = 0.5L * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      ((stieltjes(mid) < 0.0L) == neg_lo ? lo : hi) = mid;
    }
    nodes.push_back(0.5L * (lo + hi));
    if (i < n) nodes.push_back(g.nodes[static_cast<std::size_t>(i)]);
  }
  // The interpolatory weights: sum_i w_i P_k(x_i) = 2 [k = 0], k = 0 .. 2n.
  const int size = 2 * n + 1;
  MatrixL v(size, size);
  for (int i = 0; i < size; ++i) {
    const std::vector<Ld> p = legendre_values(nodes[static_cast<std::size_t>(i)], size - 1);
    for (int k = 0; k < size; ++k) v(k, i) = p[static_cast<std::size_t>(k)];
  }
  VectorL rhs = VectorL::Zero(size);
  rhs(0) = 2.0L;
  const VectorL w = v.fullPivLu().solve(rhs);
  GaussKronrodRule r;
  r.gauss_weights.assign(static_cast<std::size_t>(size), 0.0);
  for (int i = 0; i < size; ++i) {
    // Symmetrised: the rule is symmetric, the solves leave rounding-level asymmetry.
    const auto lo = static_cast<std::size_t>(i), hi = static_cast<std::size_t>(size - 1 - i);
    r.nodes.push_back(static_cast<double>(0.5L * (nodes[lo] - nodes[hi])));
    r.kronrod_weights.push_back(static_cast<double>(0.5L * (w(i) + w(size - 1 - i))));
  }
  for (int i = 0; i < n; ++i)
    r.gauss_weights[2 * static_cast<std::size_t>(i) + 1] = g.weights[static_cast<std::size_t>(i)];
  return r;
}
}  // namespace

const GaussKronrodRule& gauss_kronrod(int n) {
  if (n < 1 || n > 20) throw std::invalid_argument("gauss_kronrod: n must be in [1, 20]");
  static std::array<std::unique_ptr<GaussKronrodRule>, 21> cache;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cache[n]) cache[n] = std::make_unique<GaussKronrodRule>(compute_kronrod(n));
  return *cache[n];
}

const GaussLegendreRule& gauss_legendre(int n) {
  if (n < 1 || n > 64) throw std::invalid_argument("gauss_legendre: n must be in [1, 64]");
  static std::array<std::unique_ptr<GaussLegendreRule>, 65> cache;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cache[n]) cache[n] = std::make_unique<GaussLegendreRule>(compute_rule(n));
  return *cache[n];
}

}  // namespace spectrad::numeric
