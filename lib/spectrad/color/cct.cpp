#include "spectrad/color/cct.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/spectrum/analytic.h"

namespace spectrad {
namespace {

constexpr double kOhnoMin = 1000.0, kOhnoMax = 1e6;  // the documented range
// The table reaches beyond the range, so a CCT at its ends (1000-1005 K) is bracketed by
// three table points; results outside the range are refused after the search.
constexpr double kTableMin = 900.0, kTableMax = 1.1e6;

double dist(const UV1960& a, const UV1960& b) { return std::hypot(a.u - b.u, a.v - b.v); }

// uv of the locus as a function of mired (m = 0 is the T = inf limit).
UV1960 locus_at_mired(double m) { return planckian_uv(m <= 0.0 ? std::numeric_limits<double>::infinity() : 1e6 / m); }

}  // namespace

UV1960 planckian_uv(double T, TristimulusMethod locus) {
  // On each 1 nm segment of the CMF table the CMFs are linear and Planck's law is smooth
  // (analytic, no zero crossings), so a 3-point Gauss-Legendre rule (exact to degree 5; the
  // next term is ~(1 nm / lambda)^6 relative) reaches rounding level; the weights are built
  // once (the CMFs times the rule) and Planck is evaluated once per node.
  // tests/color/cct_test.cpp checks this against integrate_product() to 1e-12. Cie15Sum: the
  // CMF table's points (CIE 15 eq. 7.1).
  static const TristimulusWeights exact = [] {
    const Observer& o = observer(ObserverId::Cie1931_2);
    const auto& g = o.y.grid();
    const auto& rule = numeric::gauss_legendre(3);
    std::vector<double> nodes, weights;
    for (std::size_t i = 0; i + 1 < g.size(); ++i) {
      const double half = 0.5 * (g[i + 1] - g[i]), mid = 0.5 * (g[i] + g[i + 1]);
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        nodes.push_back(mid + half * rule.nodes[k]);
        weights.push_back(rule.weights[k] * half);
      }
    }
    return TristimulusWeights::emissive(std::move(nodes), weights, o);
  }();
  static const TristimulusWeights sum = TristimulusWeights::emissive(
      observer(ObserverId::Cie1931_2).y.grid(), observer(ObserverId::Cie1931_2), TristimulusWeights::Rule::Cie15Sum);
  const TristimulusWeights& w = locus == TristimulusMethod::Cie15Sum ? sum : exact;
  const bool inf = std::isinf(T);
  std::vector<double> v(w.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double nm = w.nodes()[k];
    v[k] = inf ? 1e12 / (nm * nm * nm * nm) : planck_radiance_per_nm(nm, T, constants::kC2Cie);
  }
  return to_uv1960(w.apply(v));
}

const std::vector<IsotemperatureLine>& robertson_isotemperature_lines() {
  static const std::vector<IsotemperatureLine> lines = [] {
    std::vector<double> mireds;
    for (int m = 0; m <= 100; m += 10) mireds.push_back(m);
    for (int m = 125; m <= 600; m += 25) mireds.push_back(m);
    std::vector<IsotemperatureLine> out;
    const double h = 0.5;  // mired; central differences (one-sided, 2nd order, at 0)
    for (double m : mireds) {
      const UV1960 p = locus_at_mired(m);
      double du, dv;
      if (m == 0.0) {
        const UV1960 p1 = locus_at_mired(h), p2 = locus_at_mired(2 * h);
        du = (-3 * p.u + 4 * p1.u - p2.u) / (2 * h);
        dv = (-3 * p.v + 4 * p1.v - p2.v) / (2 * h);
      } else {
        const UV1960 a = locus_at_mired(m - h), b = locus_at_mired(m + h);
        du = (b.u - a.u) / (2 * h);
        dv = (b.v - a.v) / (2 * h);
      }
      // Isotemperature line: perpendicular to the locus in (u, v).
      out.push_back({m, p.u, p.v, -du / dv});
    }
    return out;
  }();
  return lines;
}

namespace {

CctResult robertson(const UV1960& uv) {
  const auto& L = robertson_isotemperature_lines();
  auto signed_distance = [&](const IsotemperatureLine& l) {
    return ((uv.v - l.v) - l.t * (uv.u - l.u)) / std::sqrt(1.0 + l.t * l.t);
  };
  double d_prev = signed_distance(L[0]);
  for (std::size_t i = 1; i < L.size(); ++i) {
    const double d = signed_distance(L[i]);
    if ((d_prev <= 0.0 && d > 0.0) || (d_prev >= 0.0 && d < 0.0) || d == 0.0) {
      const double f = d_prev / (d_prev - d);
      const double mired = L[i - 1].mired + f * (L[i].mired - L[i - 1].mired);
      CctResult r;
      r.cct_K = mired > 0.0 ? 1e6 / mired : std::numeric_limits<double>::infinity();
      const UV1960 p = planckian_uv(r.cct_K);
      r.duv = std::copysign(dist(uv, p), uv.v - p.v);
      r.meaningful = std::abs(r.duv) <= 0.05;
      return r;
    }
    d_prev = d;
  }
  throw InputError({"cct", 0, "uv"}, "chromaticity outside Robertson's isotemperature lines (0-600 mired, T > 1667 K)");
}

CctResult ohno(const UV1960& uv, TristimulusMethod locus) {
  // Ohno 2014 Sec. 3: a Planckian table in 1% steps over [kTableMin, kTableMax]; the
  // nearest entry m brackets the solution in [T(m-1), T(m+1)]; cascade: re-tabulate
  // that bracket in 10 steps, repeatedly, until its relative width is < 1e-9. Because
  // the locus here is computed exactly (not interpolated from a table), the cascade can
  // run that far, and the final triangular / parabolic step (Ohno eqs. 6-15) is done in
  // coordinates normalised to the bracket, where it is well conditioned.
  // The 1% table does not depend on the input: computed once.
  struct Table {
    std::vector<double> T;
    std::vector<UV1960> P;
  };
  auto make_table = [](TristimulusMethod lm) {
    Table t;
    const int n = static_cast<int>(std::ceil(std::log(kTableMax / kTableMin) / std::log(1.01)));
    const double ratio = std::pow(kTableMax / kTableMin, 1.0 / n);
    for (int j = 0; j <= n; ++j) {
      t.T.push_back(j == n ? kTableMax : kTableMin * std::pow(ratio, j));
      t.P.push_back(planckian_uv(t.T.back(), lm));
    }
    return t;
  };
  static const Table exact_table = make_table(TristimulusMethod::Exact);
  static const Table sum_table = make_table(TristimulusMethod::Cie15Sum);
  const bool summed = locus == TristimulusMethod::Cie15Sum;
  const Table& first = summed ? sum_table : exact_table;
  double lo = kTableMin, hi = kTableMax;
  int n = static_cast<int>(first.T.size()) - 1;
  std::vector<double> T, d;
  std::vector<UV1960> P;
  std::size_t m = 0;
  for (int pass = 0; pass < 40; ++pass) {
    if (pass == 0) {
      T = first.T;
      P = first.P;
    } else {
      T.assign(n + 1, 0.0);
      P.assign(n + 1, {});
      const double ratio = std::pow(hi / lo, 1.0 / n);
      for (int j = 0; j <= n; ++j) {
        T[j] = j == n ? hi : lo * std::pow(ratio, j);
        P[j] = planckian_uv(T[j], locus);
      }
    }
    d.assign(n + 1, 0.0);
    for (int j = 0; j <= n; ++j) d[j] = dist(uv, P[j]);
    m = 0;
    for (std::size_t j = 1; j < d.size(); ++j)
      if (d[j] < d[m]) m = j;
    if ((m == 0 && lo == kTableMin) || (m + 1 == d.size() && hi == kTableMax))
      throw InputError({"cct", 0, "uv"}, "chromaticity's nearest Planckian point is outside 1000 K - 1e6 K");
    m = std::min(std::max<std::size_t>(m, 1), d.size() - 2);
    if (T[m + 1] / T[m - 1] - 1.0 < 1e-9) break;
    lo = T[m - 1];
    hi = T[m + 1];
    n = 10;
  }
  // Parabolic vertex of d(T) through the three points, in t = (T - T1) / h.
  const double T1 = T[m], h = T[m + 1] - T[m];
  const double t0 = (T[m - 1] - T1) / h, t2 = 1.0;
  const double d0 = d[m - 1], d1 = d[m], d2 = d[m + 1];
  // d(t) = A t^2 + B t + d1 through (t0, d0), (0, d1), (t2, d2).
  const double A = ((d2 - d1) / t2 - (d0 - d1) / t0) / (t2 - t0);
  const double B = (d2 - d1) / t2 - A * t2;
  const double tx = A > 0.0 ? std::clamp(-B / (2.0 * A), t0, t2) : 0.0;
  CctResult r;
  r.cct_K = T1 + tx * h;
  // The range's ends with the search's relative resolution (1e-9) to spare.
  if (r.cct_K < kOhnoMin * (1.0 - 1e-8) || r.cct_K > kOhnoMax * (1.0 + 1e-8))
    throw InputError({"cct", 0, "uv"}, "chromaticity's nearest Planckian point is outside 1000 K - 1e6 K");
  const UV1960 p = planckian_uv(r.cct_K, locus);
  r.duv = std::copysign(dist(uv, p), uv.v - p.v);
  r.meaningful = std::abs(r.duv) <= 0.05;
  return r;
}

}  // namespace

CctResult cct_from_uv(const UV1960& uv, CctMethod method, TristimulusMethod locus) {
  if (!std::isfinite(uv.u) || !std::isfinite(uv.v))
    throw InputError({"cct", 0, "uv"}, "chromaticity is not finite (a black or invalid spectrum?)");
  if (locus != TristimulusMethod::Cie15Sum) locus = TristimulusMethod::Exact;
  return method == CctMethod::Ohno2013 ? ohno(uv, locus) : robertson(uv);
}

CctResult cct_of_spectrum(const Spectrum& spd, CctMethod method) {
  const XYZ c = emission_xyz_relative(spd, observer(ObserverId::Cie1931_2));
  return cct_from_uv(to_uv1960(c), method);
}

const Vocabulary<CctMethod>& cct_method_names() {
  static constexpr Entry<CctMethod> kTerms[] = {
      {CctMethod::Ohno2013,
       {"ohno2013", "Ohno's cascade search and parabolic vertex (LEUKOS 10(1), 2014), 1000 K - 1e6 K", "ohno"}},
      {CctMethod::Robertson1968,
       {"robertson1968", "Robertson's 31 isotemperature lines (JOSA 58(11), 1968), 1667 K - inf", "robertson"}},
  };
  static constexpr Vocabulary<CctMethod> kVocabulary("cct-method", "a CCT method",
                                                     "correlated colour temperature from chromaticity", kTerms);
  return kVocabulary;
}

CctMethod parse_cct_method(std::string_view name, const std::string& option) {
  return cct_method_names().parse(name, "cct", option);
}

const char* to_string(CctMethod m) { return cct_method_names().name_of(m); }

}  // namespace spectrad
