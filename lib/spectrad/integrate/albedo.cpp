#include "spectrad/integrate/albedo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "spectrad/error.h"
#include "spectrad/integrate/detail/error.h"
#include "spectrad/integrate/detail/nested_rule.h"
#include "spectrad/integrate/detail/peak_rule.h"
#include "spectrad/integrate/detail/sampled_estimators.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sequences.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators {
namespace {

using brdf::Vec2;
using brdf::Vec3;
using constants::kPi;

SampledSpectrum gauss(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, int n, long& evals) {
  const auto& r = numeric::gauss_legendre(n);
  const int m = 2 * n;
  const auto k = static_cast<Eigen::Index>(l.size());
  // Every node at once (Brdf::eval_many), then summed in the order of the nodes.
  std::vector<Vec3> wi;
  wi.reserve(static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double mu = 0.5 * (r.nodes[i] + 1.0);
    for (int j = 0; j < m; ++j) wi.push_back(warp::spherical(mu, 2.0 * kPi * (j + 0.5) / m));
  }
  std::vector<double> fv(wi.size() * l.size());
  f.eval_many(wi, wo, l, fv);
  SampledSpectrum sum = SampledSpectrum::Zero(k);
  for (int i = 0; i < n; ++i) {
    const double mu = 0.5 * (r.nodes[i] + 1.0), w_mu = 0.5 * r.weights[i];
    for (int j = 0; j < m; ++j) {
      const std::size_t q = static_cast<std::size_t>(i) * m + j;
      sum += Eigen::Map<const SampledSpectrum>(fv.data() + q * l.size(), k) * (mu * w_mu);
      ++evals;
    }
  }
  return sum * (2.0 * kPi / m);
}

// What a rule cannot see between its outermost node and the edge of its domain: the
// integral over that strip of |h(x) - h(x_node)|, h the integrand along the axis at the
// node's other coordinates, on 13 points graded geometrically towards the edge (distance
// d 4^-k, k = 0..12; trapezoid, the last piece held). A rule takes the integrand in the strip
// as what its outermost node sees; a steep layer or a cut within the strip (a lobe's tail
// leaving the hemisphere, the Phong maps' power laws, a microfacet lobe at the horizon) shows
// here and nowhere in |G(n) - G(n/2)|.
template <class H>
SampledSpectrum strip_deviation(const H& h, double node, double edge, Eigen::Index k) {
  const SampledSpectrum at_node = h(node);
  const double d = std::abs(node - edge), dir = edge < node ? -1.0 : 1.0;
  SampledSpectrum dev = SampledSpectrum::Zero(k), prev = SampledSpectrum::Zero(k);
  double x_prev = d;
  for (int q = 1; q <= 12; ++q) {
    const double x = d * std::ldexp(1.0, -2 * q);
    const SampledSpectrum cur = (h(edge - dir * x) - at_node).abs();
    dev += 0.5 * (prev + cur) * (x_prev - x);
    prev = cur;
    x_prev = x;
  }
  return dev + prev * x_prev;
}

// h-adaptive cubature over (mu, phi) in [0,1] x [0, 2 pi).
SampledSpectrum adaptive(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o,
                         SampledSpectrum& err, long& evals) {
  // Cells live in a growing list: their sums are heap arrays (SampledSpectrum's inline capacity of
  // kMaxWavelengths would make each cell 16 KB to move).
  struct Cell {
    double m0, m1, p0, p1;
    Eigen::ArrayXd g8, g4, layer;  ///< layer: the horizon strip's estimate (cells at mu = 0)
    double e;
  };
  const auto& r8 = numeric::gauss_legendre(8);
  const auto& r4 = numeric::gauss_legendre(4);
  // A cell's product rule: its nodes' values in one Brdf::eval_many, summed in the nodes' order.
  std::vector<Vec3> dirs;
  std::vector<double> vals;
  auto rule = [&](const numeric::GaussLegendreRule& r, double m0, double m1, double p0, double p1) {
    SampledSpectrum s = SampledSpectrum::Zero(l.size());
    const int n = static_cast<int>(r.nodes.size());
    dirs.clear();
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        dirs.push_back(warp::spherical(0.5 * (m0 + m1) + 0.5 * (m1 - m0) * r.nodes[a],
                                       0.5 * (p0 + p1) + 0.5 * (p1 - p0) * r.nodes[b]));
    vals.resize(dirs.size() * l.size());
    f.eval_many(dirs, wo, l, vals);
    const auto k = static_cast<Eigen::Index>(l.size());
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const double mu = 0.5 * (m0 + m1) + 0.5 * (m1 - m0) * r.nodes[a];
        const std::size_t q = static_cast<std::size_t>(a) * n + b;
        s += Eigen::Map<const SampledSpectrum>(vals.data() + q * l.size(), k) * (mu * r.weights[a] * r.weights[b]);
        ++evals;
      }
    return SampledSpectrum(s * (0.25 * (m1 - m0) * (p1 - p0)));
  };
  const auto nk = static_cast<Eigen::Index>(l.size());
  auto make = [&](double m0, double m1, double p0, double p1) {
    Cell c{m0, m1, p0, p1, rule(r8, m0, m1, p0, p1), rule(r4, m0, m1, p0, p1), Eigen::ArrayXd::Zero(nk), 0.0};
    if (m0 == 0.0) {
      // A cell on the horizon: the layer between mu = 0 and its lowest mu node.
      const double mu_node = 0.5 * m1 * (1.0 - r8.nodes.back());
      for (int b = 0; b < 8; ++b) {
        const double ph = 0.5 * (p0 + p1) + 0.5 * (p1 - p0) * r8.nodes[b];
        const auto h = [&](double mu) {
          ++evals;
          return SampledSpectrum(f.eval(warp::spherical(mu, ph), wo, l) * mu);
        };
        c.layer += (strip_deviation(h, mu_node, 0.0, nk) * (0.5 * (p1 - p0) * r8.weights[b])).matrix().array();
      }
    }
    c.e = ((c.g8 - c.g4).abs() + c.layer).maxCoeff();
    return c;
  };
  std::vector<Cell> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 8; ++j)
      cells.push_back(make(i / 4.0, (i + 1) / 4.0, 2.0 * kPi * j / 8, 2.0 * kPi * (j + 1) / 8));
  // Lobe probes: deterministic points of the BRDF's sampling map give directions inside its
  // lobes; the cells holding them are split down to 1/1024 of the domain so that no narrow
  // lobe can fall between the nodes of the initial rules.
  auto children = [&](const Cell& c) {
    const double mm = 0.5 * (c.m0 + c.m1), pm = 0.5 * (c.p0 + c.p1);
    return std::array<Cell, 4>{make(c.m0, mm, c.p0, pm), make(mm, c.m1, c.p0, pm), make(c.m0, mm, pm, c.p1),
                               make(mm, c.m1, pm, c.p1)};
  };
  auto split = [&](std::size_t i) {
    const Cell c = std::move(cells[i]);
    cells[i] = std::move(cells.back());  // order is irrelevant: O(1) removal
    cells.pop_back();
    for (Cell& k : children(c)) cells.push_back(std::move(k));
  };
  // The probes: the 8 x 8 cell centres of the map, and its tails (u[0] within 1e-1, 1e-2,
  // 1e-3 of either end, where a lobe's far reaches are: a microfacet lobe at grazing
  // incidence stretches in azimuth along the horizon).
  std::vector<double> u0s;
  u0s.reserve(8 + 6);
  for (int a = 0; a < 8; ++a) u0s.push_back((a + 0.5) / 8);
  for (double t : {1e-1, 1e-2, 1e-3}) {
    u0s.push_back(t);
    u0s.push_back(1.0 - t);
  }
  for (double a : u0s)
    for (int b = 0; b < 8; ++b) {
      const brdf::Sample smp = f.sample(wo, Vec2(a, (b + 0.5) / 8), l);
      if (!smp.valid || smp.delta || smp.wi.z() <= 0.0) continue;
      double ph = std::atan2(smp.wi.y(), smp.wi.x());
      if (ph < 0) ph += 2.0 * kPi;
      const double mu = smp.wi.z();
      for (int guard = 0; guard < 64 && evals < o.max_evaluations; ++guard) {
        std::size_t k = 0;
        while (k < cells.size() && !(mu >= cells[k].m0 && mu <= cells[k].m1 && ph >= cells[k].p0 && ph <= cells[k].p1))
          ++k;
        if (k == cells.size() ||
            (cells[k].m1 - cells[k].m0 <= 1.0 / 1024 && cells[k].p1 - cells[k].p0 <= 2.0 * kPi / 1024))
          break;
        split(k);
      }
    }
  // Refinement: the cells in a max-heap on their error and the total kept as a running sum
  // (re-added exactly whenever it reaches the tolerance, so that rounding in the running sum
  // cannot end the loop), so a split costs O(log n) rather than two scans of every cell.
  auto total_err = [&] {
    double t = 0.0;
    for (const auto& c : cells) t += c.e;
    return t;
  };
  const auto by_error = [](const Cell& a, const Cell& b) { return a.e < b.e; };
  std::make_heap(cells.begin(), cells.end(), by_error);
  double total = total_err();
  while (evals < o.max_evaluations) {
    if (total <= o.tolerance) {
      total = total_err();
      if (total <= o.tolerance) break;
    }
    std::pop_heap(cells.begin(), cells.end(), by_error);
    const Cell c = std::move(cells.back());
    cells.pop_back();
    total -= c.e;
    for (Cell& k : children(c)) {
      total += k.e;
      cells.push_back(std::move(k));
      std::push_heap(cells.begin(), cells.end(), by_error);
    }
  }
  SampledSpectrum v = SampledSpectrum::Zero(l.size());
  err = SampledSpectrum::Zero(l.size());
  for (const auto& c : cells) {
    v += c.g8;
    err += (c.g8 - c.g4).abs() + c.layer;
  }
  return v;
}

// The weight f cos / pdf of the BRDF's sample at u (0 where it finds no direction).
SampledSpectrum map_weight(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Vec2& u,
                           long& evals) {
  const brdf::Sample smp = f.sample(wo, u, l);
  ++evals;
  if (smp.valid && !smp.delta && smp.wi.z() > 0.0 && smp.weight.allFinite()) return smp.weight;
  return SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
}

// Quadrature over the BRDF's sampling map: product Gauss-Legendre on each u[0] segment
// between the model's lobe breaks. `strip_error`, when given, receives strip_deviation for
// the strips between each segment's ends and its outermost u[0] nodes (it catches a lobe tail
// whose samples leave the hemisphere near the map's edge: GGX alpha 0.01, 1e-4 of the albedo).
SampledSpectrum lobe(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, int n, long& evals,
                     SampledSpectrum* strip_error = nullptr) {
  std::vector<double> edges{0.0};
  for (double b : f.sample_breaks())
    if (b > 0.0 && b < 1.0) edges.push_back(b);
  edges.push_back(1.0);
  const auto& r = numeric::gauss_legendre(n);
  const auto k = static_cast<Eigen::Index>(l.size());
  SampledSpectrum s = SampledSpectrum::Zero(k);
  if (strip_error) *strip_error = SampledSpectrum::Zero(k);
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double a = edges[e], b = edges[e + 1];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec2 u(0.5 * (a + b) + 0.5 * (b - a) * r.nodes[i], 0.5 + 0.5 * r.nodes[j]);
        s += map_weight(f, wo, l, u, evals) * (0.5 * (b - a) * r.weights[i] * 0.5 * r.weights[j]);
      }
    if (!strip_error) continue;
    const double d = 0.5 * (b - a) * (1.0 - r.nodes[static_cast<std::size_t>(n - 1)]);
    for (int j = 0; j < n; ++j) {
      const double u1 = 0.5 + 0.5 * r.nodes[j];
      const auto h = [&](double u0) { return map_weight(f, wo, l, Vec2(u0, u1), evals); };
      *strip_error += (strip_deviation(h, a + d, a, k) + strip_deviation(h, b - d, b, k)) * (0.5 * r.weights[j]);
    }
  }
  return s;
}

}  // namespace

// A deterministic rule can miss what its nodes never see (a lobe narrower than the node
// spacing) and then report a small difference between two such misses. Cross-check with
// 4096 BRDF-sampled MC samples and widen the error to cover any disagreement.
void widen_by_sampling_check(Estimate& e, const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l,
                             const Options& o, bool weak) {
  if (!o.sampling_check) {
    if (!weak) {
      e.error_basis += "; without the sampling check (a lobe between the nodes goes unseen)";
      e.error_is_bound = false;
    }
    return;
  }
  Options mc = o;
  mc.method = Method::McBrdf;
  mc.samples = weak ? std::max(4096, o.samples) : 4096;
  Estimate m = directional_albedo(f, wo, l, mc);
  e.evaluations += m.evaluations;
  // A deterministic rule that disagrees with the check beyond both errors may have missed a
  // lobe, or the check (3 standard errors of a heavy-tailed weight, e.g. the lecture's Phong
  // with its 1/cos) may have landed in its tail. A second, independent check with four times
  // the samples tells them apart: the two are pooled (sample-weighted mean; variance of the
  // mean (n1^2 v1 + n2^2 v2) / (n1 + n2)^2, error 3 sigma), and only a disagreement the pooled
  // check still shows widens the error. A missed lobe persists; a tail excursion does not.
  bool disagrees = false;
  for (Eigen::Index i = 0; i < e.value.size() && !weak; ++i)
    disagrees = disagrees || std::abs(e.value[i] - m.value[i]) > e.error[i] + m.error[i];
  if (disagrees && m.variance.size() == e.value.size()) {
    Options again = mc;
    again.samples = 4 * mc.samples;
    again.seed = mc.seed ^ 0x9e3779b97f4a7c15ULL;
    const Estimate m2 = directional_albedo(f, wo, l, again);
    e.evaluations += m2.evaluations;
    const double n1 = mc.samples, n2 = again.samples, w = n1 + n2;
    for (Eigen::Index i = 0; i < e.value.size(); ++i) {
      const double v = (n1 * n1 * m.variance[i] + n2 * n2 * m2.variance[i]) / (w * w);
      m.value[i] = (n1 * m.value[i] + n2 * m2.value[i]) / w;
      // (No less than the larger check's own error, which also holds its floor for the mass
      // no sample has seen.)
      m.error[i] = std::max(3.0 * std::sqrt(v), m2.error[i] * std::sqrt(n2 / w));
      m.variance[i] = v;
    }
    mc.samples += again.samples;
  }
  for (Eigen::Index i = 0; i < e.value.size(); ++i) {
    // |value - truth| <= |value - check| + |check - truth|: with the check's own error that
    // bounds the method's error. A deterministic rule keeps its (much smaller) estimate unless
    // the disagreement is significant; a weak estimator's variance cannot be trusted on a
    // concentrated integrand, so the bound is its error.
    const double d = std::abs(e.value[i] - m.value[i]), bound = d + m.error[i];
    if (weak ? bound > e.error[i] : d > e.error[i] + m.error[i]) {
      e.error[i] = bound;
      if (e.method.find("widened") == std::string::npos) e.method += " (error widened by the sampling check)";
    }
  }
  e.error_basis += weak ? "; bounded by a BRDF-sampled check with " + std::to_string(mc.samples) + " samples"
                        : "; checked against " + std::to_string(mc.samples) + " BRDF samples";
}

const Vocabulary<Method>& method_names() {
  static constexpr Entry<Method> kTerms[] = {
      {Method::Gauss, {"gauss", "product Gauss-Legendre in cos(theta) x periodic trapezoid in phi", ""}},
      {Method::Adaptive, {"adaptive", "h-adaptive (8 x 8, 4 x 4) Gauss-Legendre cubature, lobe cells split first", ""}},
      {Method::Nested, {"nested", "nested adaptive Gauss-Kronrod (7, 15), QUADPACK's QAG as scipy's nquad", ""}},
      {Method::Lobe, {"lobe", "Gauss-Legendre over the BRDF's own sampling map (lobe-aligned)", ""}},
      {Method::Peak, {"peak", "peak-centred quadrature: graded panels about the integrand's peak", ""}},
      {Method::McUniform, {"mc-uniform", "Monte Carlo, uniform hemisphere sampling", ""}},
      {Method::McCosine, {"mc-cosine", "Monte Carlo, cosine-weighted sampling", ""}},
      {Method::McBrdf, {"mc-brdf", "Monte Carlo, the BRDF's own sampling", ""}},
      {Method::Mis, {"mis", "one BRDF and one cosine sample per iteration, power heuristic (Veach 1997)", ""}},
      {Method::QmcSobol, {"qmc-sobol", "randomised QMC: Owen-scrambled Sobol', 8 replicas", ""}},
      {Method::QmcHalton, {"qmc-halton", "randomised QMC: Cranley-Patterson-rotated Halton, 8 replicas", ""}},
  };
  static constexpr Vocabulary<Method> kVocabulary("albedo-method", "an albedo method",
                                                  "integrators of the hemispherical reflection integral", kTerms);
  return kVocabulary;
}

Method parse_method(std::string_view n) { return method_names().parse(n, "albedo", "method"); }

const char* to_string(Method m) { return method_names().name_of(m); }

namespace {
Estimate directional_albedo_of(const brdf::Brdf& f, const Vec3& wo_in, const SampledWavelengths& l, const Options& o);
}  // namespace

Estimate directional_albedo(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o) {
  Estimate e = directional_albedo_of(f, wo, l, o);
  // The delta models' albedo is their closed form, exact; every other value is a sum.
  if (!(f.flags() & brdf::kDelta) && e.error.size() == e.value.size())
    e.error = e.error.max(rounding_floor(e.value, e.evaluations));
  return e;
}

namespace {
// ---- The estimator families: fixed rules (gauss, lobe, peak) and adaptive cubatures
// (adaptive, nested) here; Monte Carlo (mc-uniform, mc-cosine, mc-brdf, mis) and randomised QMC
// in sampled_estimators.cpp. Each fills the estimate `e` (method named, evaluations counted)
// with its value and its own error.

// The fixed rules: the value at gauss_n nodes, the error from the n, n/2 and n/4 rules.
Estimate by_rule(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o, Estimate e) {
  const int n = o.gauss_n;
  switch (o.method) {
    case Method::Gauss:
      e.value = halving_estimate([&](int m) { return gauss(f, wo, l, m, e.evaluations); }, n, e.error);
      e.error_basis = "differences of the n, n/2 and n/4 rules";
      widen_by_sampling_check(e, f, wo, l, o);
      return e;
    case Method::Lobe: {
      // The edge strips of the sampling map, measured by the finest rule.
      SampledSpectrum strips;
      e.value = halving_estimate([&](int m) { return lobe(f, wo, l, m, e.evaluations, m == n ? &strips : nullptr); }, n,
                                 e.error);
      e.error = e.error.max(strips);
      e.error_basis = "differences of the n, n/2 and n/4 rules over the sampling map, and its edge strips";
      return e;
    }
    default: {  // Peak
      const detail::Peak p = detail::find_peak(f, wo, l, e.evaluations);
      e.value = halving_estimate([&](int m) { return detail::peak_rule(f, wo, l, p, m, e.evaluations); }, n, e.error);
      e.error_basis = "differences of the n, n/2 and n/4 peak-centred rules";
      widen_by_sampling_check(e, f, wo, l, o);
      return e;
    }
  }
}

// The adaptive cubatures, to Options::tolerance (absolute).
Estimate by_cubature(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o, Estimate e) {
  if (!(o.tolerance > 0.0))
    throw InputError({"albedo options", 0, "tolerance"}, std::to_string(o.tolerance) + ": must be > 0");
  if (o.method == Method::Adaptive) {
    e.value = adaptive(f, wo, l, o, e.error, e.evaluations);
    e.error_basis = "sum over cells of |G8 - G4| and the horizon layers";
  } else {
    e.value = detail::nested_rule(f, wo, l, o.tolerance, o.max_evaluations, e.error, e.evaluations);
    e.error_basis = "QUADPACK's Gauss-Kronrod (7, 15) estimates of the outer rule and of every row";
  }
  widen_by_sampling_check(e, f, wo, l, o);
  return e;
}

Estimate directional_albedo_of(const brdf::Brdf& f, const Vec3& wo_in, const SampledWavelengths& l, const Options& o) {
  l.check_size("directional_albedo");
  if (o.samples < 2 || o.samples > 100'000'000)
    throw InputError({"albedo options", 0, "samples"}, std::to_string(o.samples) + ": must be in [2, 1e8]");
  if (o.gauss_n < 2 || o.gauss_n > 64)
    throw InputError({"albedo options", 0, "gauss_n"}, std::to_string(o.gauss_n) + ": must be in [2, 64]");
  const Vec3 wo = wo_in.normalized();
  Estimate e;
  e.method = to_string(o.method);
  const std::size_t k = l.size();
  if (f.flags() & brdf::kDelta) {
    // No integral: the delta component's weight (reflection only) is the albedo.
    e.method += " (delta: exact)";
    e.error_basis = "exact: the delta component's closed-form weight";
    auto a = f.albedo(wo, l);
    e.value = a ? *a : SampledSpectrum::Zero(k);
    e.error = SampledSpectrum::Zero(k);
    e.evaluations = 1;
    return e;
  }
  if (wo.z() <= 0.0) {
    e.value = e.error = SampledSpectrum::Zero(k);
    return e;
  }
  switch (o.method) {
    case Method::Gauss:
    case Method::Lobe:
    case Method::Peak: return by_rule(f, wo, l, o, std::move(e));
    case Method::Adaptive:
    case Method::Nested: return by_cubature(f, wo, l, o, std::move(e));
    case Method::McUniform:
    case Method::McCosine:
    case Method::McBrdf:
    case Method::Mis: return detail::by_monte_carlo(f, wo, l, o, std::move(e));
    case Method::QmcSobol:
    case Method::QmcHalton: return detail::by_qmc(f, wo, l, o, std::move(e));
  }
  return e;
}

}  // namespace

Estimate hemispherical_albedo(const brdf::Brdf& f, const SampledWavelengths& l, const Options& o) {
  l.check_size("hemispherical_albedo");
  bool bound = true;
  auto outer = [&](int n, SampledSpectrum& err_sum, long& evals) {
    const auto& r = numeric::gauss_legendre(n);
    constexpr int kPhi = 8;
    SampledSpectrum s = SampledSpectrum::Zero(l.size());
    err_sum = SampledSpectrum::Zero(l.size());
    for (int i = 0; i < n; ++i) {
      const double mu = 0.5 * (r.nodes[i] + 1.0), w = 0.5 * r.weights[i];
      for (int j = 0; j < kPhi; ++j) {
        const Estimate d = directional_albedo(f, warp::spherical(mu, 2.0 * kPi * (j + 0.5) / kPhi), l, o);
        s += d.value * (mu * w);
        err_sum += d.error * (mu * w);
        evals += d.evaluations;
        bound = bound && d.error_is_bound;
      }
    }
    // (1/pi) * (2 pi / kPhi per phi node) * the mu rule.
    err_sum *= 2.0 / kPhi;
    return SampledSpectrum(s * (2.0 / kPhi));
  };
  Estimate e;
  e.method = std::string("hemispherical (") + to_string(o.method) + ")";
  e.error_basis = "the cosine-weighted mean of the directional estimates' errors and the outer rule's |I(12) - I(6)|";
  SampledSpectrum err_fine, err_coarse;
  e.value = outer(12, err_fine, e.evaluations);
  const SampledSpectrum coarse = outer(6, err_coarse, e.evaluations);
  e.error = err_fine + (e.value - coarse).abs();
  e.error_is_bound = bound;
  return e;
}

SampledSpectrum reflected_directional(const brdf::Brdf& f, const Vec3& wi, const Vec3& wo, const SampledSpectrum& E,
                                      const SampledWavelengths& l) {
  l.check_size("reflected_directional");
  const Vec3 a = wi.normalized();
  if (a.z() <= 0.0) return SampledSpectrum::Zero(l.size());
  return f.eval(a, wo.normalized(), l) * E * a.z();
}

}  // namespace spectrad::integrators
