#include "spectrad/integrate/detail/nested_rule.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "spectrad/integrate/detail/peak_rule.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators::detail {

using brdf::Vec3;
using constants::kPi;

namespace {

// One-dimensional globally adaptive Gauss-Kronrod quadrature of an array-valued h over
// [breaks.front(), breaks.back()] (QUADPACK's QAG, Piessens et al. 1983): every interval by
// the 15-point Kronrod rule with its embedded 7-point Gauss rule; the interval with the
// largest error bisected until the errors sum to at most `tol` or `max_evals` evaluations are
// spent. An interval's error is QUADPACK's: from e = |K - G| and the rule's integral of
// |h - mean|, r, it is r min(1, (200 e / r)^1.5) (K converges much faster than G, so e itself
// overstates K's error on smooth stretches), and at least 50 u times the integral of |h|.
// Per component; the largest of the first `drive` components' errors drives the refinement,
// the rest are integrated alongside (the nested rule's row errors). `count_nodes` false: h's
// evaluations count themselves (the outer rule, whose nodes are rows); the budget is `evals`.
struct GkResult {
  Eigen::ArrayXd value, error;
};

template <class H>
GkResult gauss_kronrod_adaptive(const H& h, const std::vector<double>& breaks, double tol, long max_evals,
                                Eigen::Index size, Eigen::Index drive, long& evals, bool count_nodes = true) {
  const auto& r = numeric::gauss_kronrod(7);
  struct Interval {
    double a, b;
    Eigen::ArrayXd value, error;
    double e;  ///< the driving components' largest error; -1: too narrow to split
  };
  const double u = std::numeric_limits<double>::epsilon() / 2.0;
  const std::size_t nodes = r.nodes.size();
  std::vector<Eigen::ArrayXd> fv(nodes, Eigen::ArrayXd::Zero(size));
  auto rule = [&](double a, double b) {
    const double c = 0.5 * (a + b), hl = 0.5 * (b - a);
    Eigen::ArrayXd kr = Eigen::ArrayXd::Zero(size), g = Eigen::ArrayXd::Zero(size), absk = Eigen::ArrayXd::Zero(size);
    for (std::size_t i = 0; i < nodes; ++i) {
      fv[i] = h(c + hl * r.nodes[i]);
      if (count_nodes) ++evals;  // the outer rule's nodes are rows: their evaluations count inside
      kr += r.kronrod_weights[i] * fv[i];
      if (r.gauss_weights[i] != 0.0) g += r.gauss_weights[i] * fv[i];
      absk += r.kronrod_weights[i] * fv[i].abs();
    }
    const Eigen::ArrayXd mean = 0.5 * kr;
    Eigen::ArrayXd asc = Eigen::ArrayXd::Zero(size);
    for (std::size_t i = 0; i < nodes; ++i) asc += r.kronrod_weights[i] * (fv[i] - mean).abs();
    const double ahl = std::abs(hl);
    asc *= ahl;
    Eigen::ArrayXd err = ((kr - g) * hl).abs();
    for (Eigen::Index w = 0; w < size; ++w) {
      if (asc[w] != 0.0 && err[w] != 0.0) err[w] = asc[w] * std::min(1.0, std::pow(200.0 * err[w] / asc[w], 1.5));
      err[w] = std::max(err[w], 50.0 * u * absk[w] * ahl);
    }
    const bool narrow = b - a <= 64.0 * u * std::max({1.0, std::abs(a), std::abs(b)});
    const double e = err.head(drive).maxCoeff();
    return Interval{a, b, Eigen::ArrayXd(kr * hl), std::move(err), narrow ? -1.0 : e};
  };
  auto driving = [drive](const Interval& c) { return c.error.head(drive).maxCoeff(); };
  std::vector<Interval> cells;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
    if (breaks[i + 1] > breaks[i]) cells.push_back(rule(breaks[i], breaks[i + 1]));
  const auto by_error = [](const Interval& x, const Interval& y) { return x.e < y.e; };
  auto total_err = [&] {
    double t = 0.0;
    for (const auto& c : cells) t += driving(c);
    return t;
  };
  std::make_heap(cells.begin(), cells.end(), by_error);
  double total = total_err();
  while (!cells.empty() && evals < max_evals) {
    if (total <= tol) {
      total = total_err();  // the running sum re-added exactly, as the adaptive cubature does
      if (total <= tol) break;
    }
    if (cells.front().e < 0.0) break;  // what remains is on intervals too narrow to split
    std::pop_heap(cells.begin(), cells.end(), by_error);
    const Interval c = std::move(cells.back());
    cells.pop_back();
    total -= driving(c);
    const double mid = 0.5 * (c.a + c.b);
    for (Interval& child : std::array<Interval, 2>{rule(c.a, mid), rule(mid, c.b)}) {
      total += driving(child);
      cells.push_back(std::move(child));
      std::push_heap(cells.begin(), cells.end(), by_error);
    }
  }
  GkResult out{Eigen::ArrayXd::Zero(size), Eigen::ArrayXd::Zero(size)};
  for (const auto& c : cells) {
    out.value += c.value;
    out.error += c.error;
  }
  return out;
}

// Breaks graded geometrically about a peak at c of half-width w in [lo, hi]: c +- w / 2,
// c +- 2 w, c +- 8 w, ... inside the interval, so a narrow lobe starts resolved instead of
// found by a dozen bisections per row (each level of which costs two 15-point rules). The
// peak is the centre of an interval, which the Kronrod rule evaluates: a lobe narrower than
// find_peak's width is still seen (at a break no node sees it, the rule's outermost node
// being 0.4 % of the interval away; Beckmann alpha 0.01 at 85 deg was missed entirely).
std::vector<double> graded_breaks(double lo, double hi, double c, double w) {
  std::vector<double> b{lo, hi};
  for (double d = 0.5 * std::max(w, 1e-9 * (hi - lo)); d < hi - lo; d *= 4.0)
    for (double x : {c - d, c + d})
      if (x > lo && x < hi) b.push_back(x);
  std::sort(b.begin(), b.end());
  return b;
}

// Nested adaptive quadrature (method "nested"): the adaptive Gauss-Kronrod rule above in phi,
// round the circle from opposite the peak's azimuth (detail::find_peak), of each row's integral
// over mu in [0, 1] by the same rule, both from breaks graded about the peak by its
// half-maximum widths. As in scipy's nquad, each row's mu integral adapts to its own profile
// and the outer one to the rows'. Tolerances: tol / 2 for the outer integral, tol / (4 pi)
// for each row, so the rows' errors integrate to at most tol / 2 over the circle. The reported
// error is the outer rule's plus the rows' errors integrated by it (carried as extra
// components of the outer integrand). Like every rule, it misses a lobe narrower than its
// node spacing that find_peak did not see; the sampling check is there for that.
}  // namespace

SampledSpectrum nested_rule(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, double tolerance,
                            long max_evaluations, SampledSpectrum& err, long& evals) {
  const auto k = static_cast<Eigen::Index>(l.size());
  const detail::Peak p = detail::find_peak(f, wo, l, evals);
  const std::vector<double> mu_breaks = graded_breaks(0.0, 1.0, p.mu, p.w_mu);
  // find_peak's d_phi is 4 half-maximum half-widths (peak_rule.h).
  const std::vector<double> phi_breaks = graded_breaks(p.phi - kPi, p.phi + kPi, p.phi, 0.25 * p.d_phi);
  const double row_tol = tolerance / (4.0 * kPi);
  const auto row = [&](double phi) {
    // A SampledSpectrum, not the product expression: that would refer to eval's destroyed result.
    const auto h = [&](double mu) -> SampledSpectrum { return f.eval(warp::spherical(mu, phi), wo, l) * mu; };
    const GkResult g = gauss_kronrod_adaptive(h, mu_breaks, row_tol, max_evaluations, k, k, evals);
    Eigen::ArrayXd both(2 * k);
    both << g.value, g.error;
    return both;
  };
  const GkResult outer =
      gauss_kronrod_adaptive(row, phi_breaks, 0.5 * tolerance, max_evaluations, 2 * k, k, evals, false);
  err = outer.error.head(k) + outer.value.tail(k).abs();
  return outer.value.head(k);
}

}  // namespace spectrad::integrators::detail
