#include "spectrad/validate/stress.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/visible.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::stress {

namespace {

using brdf::Vec2;
using brdf::Vec3;
namespace I = integrators;

using constants::kPi;
constexpr double kDenormal = 4.9406564584124654e-324;  // the smallest positive double
const double kOneMinus = 1.0 - 0x1.0p-53;              // the largest double below 1

// One family's tally.
class Tally {
 public:
  explicit Tally(Family& f) : f_(f) {}
  // A value that must be finite (and, with `non_negative`, >= 0).
  bool finite(double v, const std::string& what, bool non_negative = false) {
    ++f_.cases;
    if (std::isnan(v)) {
      ++f_.nan;
      return fail(what + ": NaN");
    }
    if (std::isinf(v)) {
      ++f_.inf;
      return fail(what + ": Inf");
    }
    if (non_negative && v < 0.0) return fail(what + ": negative (" + num(v) + ")");
    return true;
  }
  bool in_range(double v, double lo, double hi, const std::string& what) {
    if (!finite(v, what)) return false;
    if (v < lo || v > hi) return fail(what + ": " + num(v) + " outside [" + num(lo) + ", " + num(hi) + "]");
    return true;
  }
  // |got - ref| <= rel |ref| + abs; the relative error enters worst_rel_error.
  bool near(double got, double ref, double rel, double abs, const std::string& what) {
    if (!finite(got, what)) return false;
    const double d = std::abs(got - ref);
    if (ref != 0.0) f_.worst_rel_error = std::max(f_.worst_rel_error, d / std::abs(ref));
    if (d > rel * std::abs(ref) + abs) return fail(what + ": " + num(got) + " vs reference " + num(ref));
    return true;
  }
  bool check(bool ok, const std::string& what) {
    ++f_.cases;
    return ok ? true : fail(what);
  }
  void clear_error() {
    ++f_.cases;
    ++f_.clear_errors;
  }
  bool fail(const std::string& what) {
    ++f_.failures;
    if (f_.examples.size() < 8) f_.examples.push_back(what);
    return false;
  }
  Family& family() { return f_; }
  static std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }

 private:
  Family& f_;
};

// A direction from its cosine (any double, also slightly negative or denormal) and azimuth.
Vec3 dir(double c, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  return {s * std::cos(phi), s * std::sin(phi), c};
}

// The cosines at the edges: grazing, exactly 0, negative from rounding, denormal.
std::vector<double> edge_cosines(bool quick) {
  std::vector<double> c = {1.0, kOneMinus, 0.5, 1e-6, 1e-12, 1e-300, kDenormal, 0.0, -1e-17, -1e-300};
  if (!quick)
    for (double x : {0.99, 0.9, 0.7, 0.3, 0.1, 1e-2, 1e-3, 1e-9, 1e-15, 1e-200, 2.2e-308}) c.push_back(x);
  return c;
}
std::vector<double> edge_u(bool quick) {
  std::vector<double> u = {0.0, kDenormal, 0.5, kOneMinus};
  if (!quick)
    for (double x : {1e-300, 1e-12, 0.25, 0.75, 1.0 - 1e-12}) u.push_back(x);
  return u;
}

// ---------------------------------------------------------------------------------------
// warp: sample values 0 and 1 - 2^-53 and denormals give unit directions and finite pdfs.
void warps(Family& f, const Options& o) {
  Tally t(f);
  f.tolerance = "unit length to 1e-12; pdf finite and >= 0";
  const auto us = edge_u(o.quick);
  for (double a : us)
    for (double b : us) {
      const Vec2 u(a, b);
      const std::string at = " at u = (" + Tally::num(a) + ", " + Tally::num(b) + ")";
      const Vec3 h = warp::uniform_hemisphere(u), c = warp::cosine_hemisphere(u);
      for (const auto& [w, name] : {std::pair{h, "uniform_hemisphere"}, std::pair{c, "cosine_hemisphere"}}) {
        for (int k = 0; k < 3; ++k) t.finite(w[k], std::string(name) + at);
        t.near(w.norm(), 1.0, 0.0, 1e-12, std::string(name) + " |w|" + at);
        t.check(w.z() >= 0.0, std::string(name) + ": below the horizon" + at);
      }
      t.finite(warp::cosine_hemisphere_pdf(c), "cosine_hemisphere_pdf" + at, true);
      const Vec2 d = warp::concentric_disk(u);
      t.finite(d.x(), "concentric_disk" + at);
      t.check(d.norm() <= 1.0 + 1e-15, "concentric_disk: outside the disk" + at);
    }
}

// ---------------------------------------------------------------------------------------
// BRDFs: every model at its edges.
struct Model {
  std::string name;
  brdf::BrdfPtr f;
};

// Every model of the registry (brdf/registry.h) at the edge cases it declares, in the
// spectral model; measured models need a file and are left to their own tests.
std::vector<Model> models(bool quick) {
  std::vector<Model> m;
  for (const brdf::ModelSpec& spec : brdf::models()) {
    if (spec.measured) continue;
    for (const auto& e : spec.edges)
      if (e.quick || !quick) m.push_back({spec.name + e.suffix, brdf::build_from_text(spec, e.values, false).outside});
  }
  return m;
}

void brdf_family(Family& f, const Model& m, const Options& o) {
  Tally t(f);
  f.tolerance =
      "values finite and >= 0; unit sampled directions (1e-9); reciprocity 1e-9 relative; albedo <= 1 + its error";
  const brdf::Brdf& b = *m.f;
  const unsigned flags = b.flags();
  const SampledWavelengths l = SampledWavelengths::at({kVisibleMinNm, 550.0, kVisibleMaxNm});
  const auto cs = edge_cosines(o.quick);
  const std::vector<double> phis = o.quick ? std::vector<double>{0.0, 2.0} : std::vector<double>{0.0, 0.7, 2.0, kPi};
  numeric::Rng rng{o.seed};  // the random direction pairs
  auto values = [&](const SampledSpectrum& v, const std::string& what) {
    for (Eigen::Index q = 0; q < v.size(); ++q) t.finite(v[q], what, true);
  };
  std::vector<Vec3> dirs;
  for (double c : cs)
    for (double p : phis) dirs.push_back(dir(c, p));
  // Near-mirror partners probe the peak of sharp lobes.
  auto near_mirror = [](const Vec3& wo, double eps) { return Vec3(-wo.x() + eps, -wo.y(), wo.z()).normalized(); };
  for (const Vec3& wo : dirs) {
    std::vector<Vec3> partners = dirs;
    for (double e : {0.0, 1e-9, 1e-6, 1e-3}) partners.push_back(near_mirror(wo, e));
    for (int r = 0; r < (o.quick ? 4 : 16); ++r)
      partners.push_back(dir(2.0 * rng.uniform() - 1.0, 2.0 * kPi * rng.uniform()));
    for (const Vec3& wi : partners) {
      const SampledSpectrum a = b.eval(wi, wo, l);
      const std::string pair = " at wi (" + Tally::num(wi.x()) + ", " + Tally::num(wi.y()) + ", " + Tally::num(wi.z()) +
                               "), wo (" + Tally::num(wo.x()) + ", " + Tally::num(wo.y()) + ", " + Tally::num(wo.z()) +
                               ")";
      values(a, m.name + " eval" + pair);
      t.finite(b.pdf(wi, wo), m.name + " pdf" + pair, true);
      if ((flags & brdf::kReciprocal) && (flags & brdf::kDelta) == 0) {
        const SampledSpectrum r = b.eval(wo, wi, l);
        const double scale = std::max(a.abs().maxCoeff(), r.abs().maxCoeff());
        if (std::isfinite(scale)) {
          const bool ok =
              t.check((a - r).abs().maxCoeff() <= 1e-9 * scale,
                      m.name + ": f(wi, wo) != f(wo, wi) at cos " + Tally::num(wi.z()) + ", " + Tally::num(wo.z()));
          if (!ok) ++f.reciprocity_errors;
        }
      }
    }
    for (double u0 : edge_u(o.quick))
      for (double u1 : edge_u(o.quick)) {
        const brdf::Sample s = b.sample(wo, Vec2(u0, u1), l);
        if (!s.valid) continue;  // no direction: nothing to check (and not counted as a case)
        const std::string at =
            m.name + " sample at cos_o " + Tally::num(wo.z()) + ", u (" + Tally::num(u0) + ", " + Tally::num(u1) + ")";
        values(s.weight, at + " weight");
        t.finite(s.pdf, at + " pdf", true);
        t.near(s.wi.norm(), 1.0, 0.0, 1e-9, at + " |wi|");
        if (!s.delta) t.check(s.pdf > 0.0 || s.weight.maxCoeff() == 0.0, at + ": pdf 0 with a non-zero weight");
      }
  }
  // Energy: the directional albedo, by BRDF-sampled Monte Carlo (exact for delta models),
  // at normal, oblique and grazing incidence.
  for (double deg : {0.0, 60.0, 89.9, 89.9999}) {
    I::Options io;
    io.method = I::Method::McBrdf;
    io.samples = o.quick ? 2048 : 16384;
    io.sampling_check = false;
    const Vec3 wo = dir(std::cos(deg * constants::kDegree), 0.3);
    const I::Estimate e = I::directional_albedo(b, wo, l, io);
    for (Eigen::Index q = 0; q < e.value.size(); ++q) {
      if (!t.finite(e.value[q], m.name + " albedo", true)) continue;
      if (e.value[q] - e.error[q] > 1.0 + 1e-12) {
        if (flags & brdf::kEnergyConserving) {
          ++f.energy_violations;
          t.fail(m.name + ": albedo " + Tally::num(e.value[q]) + " +- " + Tally::num(e.error[q]) + " > 1 at theta_o " +
                 Tally::num(deg));
        } else {
          ++f.documented_energy_violations;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Integrators: every method's error estimate must cover a closed-form reference.
void integrator_family(Family& f, const Options& o) {
  Tally t(f);
  // The error-estimate contract: an estimate may miss (statistical estimates do, 0.3 % of the
  // time at 3 sigma), but never by more than a factor 3; coverage itself is tested over a
  // matrix in tests/integrate/error_estimates_test.cpp.
  f.tolerance = "|value - reference| <= 3 x the method's error estimate + 1e-12";
  struct Case {
    std::string name;
    brdf::BrdfPtr f;
    double theta_deg, reference;
  };
  std::vector<Case> cases;
  for (double deg : {0.0, 60.0, 89.9})
    cases.push_back({"lambert", brdf::make_lambert(constant_spectrum(0.8)), deg, 0.8});
  cases.push_back({"oren-nayar_s0", brdf::make_oren_nayar(constant_spectrum(0.7), 0.0), 45.0, 0.7});
  // Normalised Phong at normal incidence: the lobe (n + 2) / (2 pi) cos^n lies wholly above
  // the horizon and integrates to k_s; with k_d the albedo is k_d + k_s.
  for (double n : {10.0, 1e3, 1e6})
    cases.push_back({"phong-normalized_n" + Tally::num(n),
                     brdf::make_phong_normalized(constant_spectrum(0.1), constant_spectrum(0.8), n), 0.0, 0.9});
  cases.push_back({"mirror", brdf::make_mirror(constant_spectrum(0.9)), 30.0, 0.9});
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  for (const Case& c : cases)
    for (I::Method m : {I::Method::Gauss, I::Method::Adaptive, I::Method::Nested, I::Method::Lobe, I::Method::Peak,
                        I::Method::McUniform, I::Method::McCosine, I::Method::McBrdf, I::Method::Mis,
                        I::Method::QmcSobol, I::Method::QmcHalton}) {
      I::Options io;
      io.method = m;
      io.samples = o.quick ? 4096 : 65536;
      io.max_evaluations = o.quick ? 400'000 : 4'000'000;
      const I::Estimate e = I::directional_albedo(*c.f, dir(std::cos(c.theta_deg * constants::kDegree), 0.0), l, io);
      const std::string what = c.name + " at " + Tally::num(c.theta_deg) + " deg by " + I::to_string(m);
      if (!t.finite(e.value[0], what) || !t.finite(e.error[0], what + " error", true)) continue;
      const double d = std::abs(e.value[0] - c.reference);
      f.worst_rel_error = std::max(f.worst_rel_error, d / c.reference);
      if (!t.check(d <= 3.0 * e.error[0] + 1e-12, what + ": " + Tally::num(e.value[0]) + " +- " +
                                                      Tally::num(e.error[0]) + " misses " + Tally::num(c.reference) +
                                                      " by more than 3 error estimates"))
        ++f.integrator_failures;
    }
}

// ---------------------------------------------------------------------------------------
// Fresnel and refraction.
std::vector<std::pair<double, double>> index_pairs(bool quick) {
  std::vector<double> r = {1.0 + 1e-9, 1.33, 1.5, 10.0};
  if (!quick)
    for (double x : {1.0 + 1e-12, 1.0 + 1e-6, 1.0001, 2.4, 4.0}) r.push_back(x);
  std::vector<std::pair<double, double>> p;
  for (double x : r) {
    p.emplace_back(1.0, x);
    p.emplace_back(x, 1.0);
  }
  p.emplace_back(1.0, 1.0);
  return p;
}

// Cosines near the critical angle of eta_i > eta_t: cos_c +- 1e-12 (cos_c computed in long
// double, independently of the routines).
std::vector<std::pair<double, bool>> tir_boundary(double eta_i, double eta_t) {
  if (!(eta_i > eta_t)) return {};
  const long double s = static_cast<long double>(eta_t) / eta_i;
  const double cc = static_cast<double>(std::sqrt(1.0L - s * s));
  std::vector<std::pair<double, bool>> out;
  if (cc + 1e-12 <= 1.0) out.emplace_back(cc + 1e-12, false);  // just inside: refracts
  if (cc - 1e-12 >= 0.0) out.emplace_back(cc - 1e-12, true);   // just beyond: TIR
  return out;
}

void fresnel_family(Family& f, const Options& o) {
  Tally t(f);
  f.tolerance =
      "R, Rs, Rp in [0, 1]; normal incidence vs ((n1 - n2)/(n1 + n2))^2 to 1e-6 rel + 1e-18; long-double Fresnel to "
      "1e-9; Stokes R(i) = R(t) to 1e-9 rel + 1e-12; "
      "conductor k = 0 vs dielectric to 1e-12; TIR flag on the right side of cos_c +- 1e-12";
  for (const auto& [ni, nt] : index_pairs(o.quick)) {
    std::vector<std::pair<double, int>> cs;  // cosine, expected TIR (-1: no expectation)
    for (double c : edge_cosines(o.quick)) cs.emplace_back(c, -1);
    for (const auto& [c, tir] : tir_boundary(ni, nt)) cs.emplace_back(c, tir ? 1 : 0);
    const std::string pair = " (" + Tally::num(ni) + " -> " + Tally::num(nt) + ")";
    for (const auto& [c, tir] : cs) {
      const std::string at = "fresnel_dielectric at cos " + Tally::num(c) + pair;
      const FresnelResult r = fresnel_dielectric(c, ni, nt);
      double cond = 0.0;
      t.in_range(r.R, 0.0, 1.0, at + " R");
      t.in_range(r.Rs, 0.0, 1.0, at + " Rs");
      t.in_range(r.Rp, 0.0, 1.0, at + " Rp");
      t.in_range(r.T, 0.0, 1.0, at + " T");
      if (tir >= 0)
        t.check(r.total_internal_reflection == (tir == 1), at + ": TIR flag on the wrong side of the critical angle");
      // The Fresnel equations in long double, written here independently (Hecht, Optics,
      // eqs. 4.42-4.43): the routine must agree to 1e-9 everywhere, incl. at cos_c + 1e-12.
      {
        const long double ci = std::clamp(static_cast<long double>(c), 0.0L, 1.0L), a = ni, b = nt;
        const long double ct2 = ((a * ci) * (a * ci) - (a - b) * (a + b)) / (b * b);  // 1 - sin^2(theta_t)
        long double R = 1.0L;
        if (a == b)
          R = 0.0L;
        else if (ct2 > 0.0L) {
          const long double ct = std::sqrt(ct2);
          const long double rs = (a * ci - b * ct) / (a * ci + b * ct), rp = (b * ci - a * ct) / (b * ci + a * ct);
          R = 0.5L * (rs * rs + rp * rp);
        }
        // Tolerance: 1e-9 plus the first-order rounding bound of the double input near the
        // critical angle, where dR/d cos_t is finite but d cos_t / d cos^2_t = 1 / (2 cos_t):
        // 64 eps (eta_i cos_i / eta_t)^2 / cos_t.
        const double ctd = ct2 > 0.0L ? static_cast<double>(std::sqrt(ct2)) : 1.0;
        const double ac = ni * std::clamp(c, 0.0, 1.0) / nt;
        cond = 64.0 * std::numeric_limits<double>::epsilon() * ac * ac / std::max(ctd, 1e-300);
        t.near(r.R, static_cast<double>(R), 0.0, 1e-9 + cond, at + " vs the long-double Fresnel equations");
      }
      if (c == 1.0) {
        const double r0 = (ni - nt) / (ni + nt);
        t.near(r.R, r0 * r0, 1e-6, 1e-18, at + " vs the normal-incidence closed form");
      }
      // Stokes' relation: the reflectance is the same from either side along a refracted pair.
      if (c > 1e-6 && !r.total_internal_reflection) {
        const long double s2 =
            (static_cast<long double>(ni) / nt) * (ni / nt) * (1.0L - static_cast<long double>(c) * c);
        const double ct = static_cast<double>(std::sqrt(1.0L - s2));
        if (ct > 1e-6)
          t.near(fresnel_dielectric(ct, nt, ni).R, r.R, 1e-9, 1e-12 + 2.0 * cond, at + " Stokes reciprocity");
      }
      const double s = fresnel_schlick(c, ni, nt);
      t.in_range(s, 0.0, 1.0, "fresnel_schlick at cos " + Tally::num(c) + pair);
      // Refraction of a direction at this cosine.
      for (double phi : {0.0, 2.5}) {
        const Vec3 wi = dir(c, phi), n = Vec3::UnitZ();
        const std::string ra = "refract at cos " + Tally::num(c) + pair;
        const Refraction rf = refract(wi, n, ni, nt);
        const Vec3 rv = reflect(wi, n);
        t.near(rv.norm(), wi.norm(), 0.0, 1e-12, "reflect |R|");
        t.near(rv.z(), wi.z(), 0.0, 1e-15, "reflect R . n");
        const long double sin2 = (static_cast<long double>(ni) / nt) * (ni / nt) *
                                 (1.0L - std::clamp(static_cast<long double>(c), 0.0L, 1.0L) *
                                             std::clamp(static_cast<long double>(c), 0.0L, 1.0L));
        if (tir >= 0)
          t.check(rf.total_internal_reflection == (tir == 1), ra + ": TIR flag");
        else if (std::abs(sin2 - 1.0L) > 1e-15L)
          t.check(rf.total_internal_reflection == (sin2 > 1.0L), ra + ": TIR flag");
        if (rf.total_internal_reflection) continue;
        const Vec3& w = rf.direction;
        for (int k = 0; k < 3; ++k) t.finite(w[k], ra);
        t.near(w.norm(), 1.0, 0.0, 1e-12, ra + " |wt|");
        t.check(w.z() <= 0.0, ra + ": the transmitted direction is on the incident side");
        const double si = std::sqrt(std::max(0.0, 1.0 - std::clamp(c, 0.0, 1.0) * std::clamp(c, 0.0, 1.0)));
        const double st = std::hypot(w.x(), w.y());
        t.near(nt * st, ni * si, 1e-9, 1e-12, ra + " Snell residual");
      }
    }
  }
  // Conductors, n + i k.
  const std::vector<double> ns =
      o.quick ? std::vector<double>{0.05, 1.0, 1.5, 10.0} : std::vector<double>{0.05, 0.2, 1.0, 1.5, 3.0, 10.0};
  const std::vector<double> ks =
      o.quick ? std::vector<double>{0.0, 1e-9, 3.0, 10.0} : std::vector<double>{0.0, 1e-9, 0.5, 3.0, 10.0};
  for (double n : ns)
    for (double k : ks)
      for (double c : edge_cosines(o.quick)) {
        const std::string at =
            "fresnel_conductor at cos " + Tally::num(c) + " (n " + Tally::num(n) + ", k " + Tally::num(k) + ")";
        const FresnelResult r = fresnel_conductor(c, 1.0, {n, k});
        t.in_range(r.R, 0.0, 1.0, at + " R");
        t.in_range(r.Rs, 0.0, 1.0, at + " Rs");
        t.in_range(r.Rp, 0.0, 1.0, at + " Rp");
        if (c == 1.0)  // Born & Wolf 14.2: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2)
          t.near(r.R, ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k), 1e-12, 1e-18,
                 at + " vs the normal-incidence closed form");
        if (k == 0.0 && n >= 1.0)
          t.near(r.R, fresnel_dielectric(c, 1.0, n).R, 1e-9, 1e-12, at + " vs the dielectric formula");
      }
}

// ---------------------------------------------------------------------------------------
// Spectra at and beyond their ranges, Planck at the extremes.
void spectrum_family(Family& f, const Options& o) {
  Tally t(f);
  f.tolerance = "finite and >= 0, or a clear error; Planck increasing in T";
  std::vector<double> nms = {kVisibleMinNm,
                             kVisibleMinNm - 1e-9,
                             kVisibleMinNm + 1e-9,
                             555.0,
                             kVisibleMaxNm,
                             kVisibleMaxNm - 1e-9,
                             kVisibleMaxNm + 1e-9,
                             300.0,
                             1000.0,
                             0.0,
                             -1.0,
                             1e9,
                             kDenormal};
  if (!o.quick)
    for (double x : {380.0, 780.0, 100.0, 2500.0, 1e-300}) nms.push_back(x);
  for (const ObserverId id : {ObserverId::Cie1931_2, ObserverId::Cie1964_10}) {
    const Observer& obs = observer(id);
    for (double nm : nms)
      for (const Spectrum* s : {&obs.x, &obs.y, &obs.z}) {
        try {
          t.finite((*s)(nm), "CMF " + s->info().name + " at " + Tally::num(nm) + " nm", true);
        } catch (const Error&) {
          t.clear_error();
        }
      }
  }
  std::vector<std::string> names = {"D65", "A", "F2", "F11", "D50", "E"};
  if (!o.quick) names = builtin_spectrum_names();
  for (const std::string& name : names) {
    Spectrum s;
    try {
      s = resolve_spectrum(name);
    } catch (const Error&) {
      continue;  // a name that needs parameters
    }
    for (double nm : nms) {
      try {
        t.finite(s(nm), name + " at " + Tally::num(nm) + " nm");
      } catch (const Error&) {
        t.clear_error();
      }
    }
  }
  const std::vector<double> ts = {1e-3, 1.0, 300.0, 1000.0, 6504.0, 1e5, 1e9};
  std::vector<double> ls = {1e-3, 1.0, kVisibleMinNm, 555.0, kVisibleMaxNm, 1e4, 1e9};
  for (double nm : ls) {
    double prev = 0.0;
    for (double T : ts) {
      const double v = planck_radiance_per_nm(nm, T);
      const std::string at = "planck at " + Tally::num(nm) + " nm, " + Tally::num(T) + " K";
      if (!t.finite(v, at, true)) continue;
      t.check(v >= prev, at + ": not increasing with temperature");
      prev = v;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Colour: linearity over 60 decades, Lab invariance, round trips, float vs double.
void color_family(Family& f, const Options& o) {
  Tally t(f);
  f.tolerance =
      "XYZ(k s) = k XYZ(s) to 1e-12; Lab of (k c, k white) to 1e-9; sRGB round trip 1e-12; OCIO float vs double 2e-4 "
      "of the largest channel";
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum d65 = resolve_spectrum("D65");
  std::vector<Spectrum> spectra = {d65, resolve_spectrum("F11"), resolve_spectrum("A")};
  std::vector<double> scales = {1e-30, 1e-20, 1e-10, 1e-3, 1.0, 1e3, 1e10, 1e20, 1e30};
  if (!o.quick)
    for (double k : {1e-300, 1e-100, 1e100, 1e300}) scales.push_back(k);
  const OcioPipeline ocio = OcioPipeline::builtin();
  const XYZ white = emissive_xyz(d65, obs);
  for (const Spectrum& s : spectra) {
    const XYZ base = emissive_xyz(s, obs);
    const Lab lab = to_Lab(base, white);
    for (double k : scales) {
      const std::string at = s.info().name + " x " + Tally::num(k);
      const XYZ c = emissive_xyz(s.scaled(k), obs);
      t.near(c.X, k * base.X, 1e-12, 0.0, at + " X");
      t.near(c.Y, k * base.Y, 1e-12, 0.0, at + " Y");
      t.near(c.Z, k * base.Z, 1e-12, 0.0, at + " Z");
      const Lab l2 = to_Lab(c, {k * white.X, k * white.Y, k * white.Z});
      t.near(l2.L, lab.L, 0.0, 1e-9, at + " L*");
      t.near(l2.a, lab.a, 0.0, 1e-9, at + " a*");
      t.near(l2.b, lab.b, 0.0, 1e-9, at + " b*");
      t.near(delta_e_2000(l2, lab), 0.0, 0.0, 1e-6, at + " dE2000 to itself");
      const xyY y = to_xyY(c);
      t.finite(y.x, at + " x");
      t.finite(y.y, at + " y");
      // The same conversion in float (OCIO, for images) and double (numerical reports).
      if (k >= 1e-30 && k <= 1e30) {  // float's range (OCIO's CPU path is float32)
        const XYZ rel{c.X / (k * white.Y), c.Y / (k * white.Y), c.Z / (k * white.Y)};
        const XYZ fk{rel.X * k, rel.Y * k, rel.Z * k};
        const std::array<double, 3> fo = ocio.from_xyz(fk, "lin_rec709");
        const RGB d = xyz_to_rgb(fk, RgbSpace::LinRec709);
        const double m = std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)});
        t.near(fo[0], d.r, 0.0, 2e-4 * m, at + " OCIO float vs double r");
        t.near(fo[1], d.g, 0.0, 2e-4 * m, at + " OCIO float vs double g");
        t.near(fo[2], d.b, 0.0, 2e-4 * m, at + " OCIO float vs double b");
      }
    }
  }
  // Pairs of nearby colours: Delta E 2000 symmetric and finite, also at black and denormals.
  numeric::Rng rng{o.seed ^ 0x5eed};
  const int pairs = o.quick ? 2000 : 20000;
  for (int i = 0; i < pairs; ++i) {
    const double scale = std::pow(10.0, -30.0 * rng.uniform());
    const XYZ a{rng.uniform() * scale, rng.uniform() * scale, rng.uniform() * scale};
    const XYZ b{a.X * (1 + 1e-3 * rng.uniform()), a.Y, a.Z * (1 - 1e-3 * rng.uniform())};
    const Lab la = to_Lab(a, white), lb = to_Lab(b, white);
    const double e1 = delta_e_2000(la, lb), e2 = delta_e_2000(lb, la);
    if (t.finite(e1, "dE2000", true)) t.near(e2, e1, 1e-9, 1e-12, "dE2000 symmetry");
  }
  for (const XYZ& z : {XYZ{0, 0, 0}, XYZ{kDenormal, kDenormal, kDenormal}, XYZ{1e-310, 0, 0}}) {
    const Lab l = to_Lab(z, white);
    t.finite(l.L, "Lab of a black/denormal colour");
    t.finite(delta_e_2000(l, to_Lab(XYZ{0, 0, 0}, white)), "dE2000 at black", true);
  }
  for (double v : {0.0, kDenormal, 1e-300, 1e-10, 0.0031308, 0.04045, 0.5, 1.0, 100.0, 1e30}) {
    const double e = srgb_encode(v);
    t.finite(e, "srgb_encode " + Tally::num(v), true);
    t.near(srgb_decode(e), v, 1e-12, 1e-300, "sRGB round trip of " + Tally::num(v));
  }
}

struct FamilyDef {
  std::string name;
  std::function<void(Family&, const Options&)> run;
};

std::vector<FamilyDef> definitions(bool quick) {
  std::vector<FamilyDef> d;
  d.push_back({"warp", warps});
  for (const Model& m : models(quick))
    d.push_back({"brdf." + m.name, [m](Family& f, const Options& o) { brdf_family(f, m, o); }});
  d.push_back({"integrator", integrator_family});
  d.push_back({"optics.fresnel_refraction", fresnel_family});
  d.push_back({"spectrum", spectrum_family});
  d.push_back({"color", color_family});
  return d;
}

}  // namespace

std::vector<std::string> family_names() {
  std::vector<std::string> n;
  for (const auto& d : definitions(false)) n.push_back(d.name);
  return n;
}

Report run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  bool any = false;
  for (const FamilyDef& d : definitions(o.quick)) {
    if (d.name.rfind(o.family, 0) != 0) continue;
    any = true;
    Family f;
    f.name = d.name;
    try {
      d.run(f, o);
    } catch (const std::exception& e) {
      // A routine that throws on input inside its domain is a failure of the sweep.
      ++f.cases;
      ++f.failures;
      f.examples.push_back(std::string("threw: ") + e.what());
    }
    r.cases += f.cases;
    r.failures += f.failures;
    r.nan += f.nan;
    r.inf += f.inf;
    r.families.push_back(std::move(f));
  }
  if (!any)
    throw InputError({"stress", 0, "family"},
                     "no stress family starts with '" + o.family + "' (list_families() names them)");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace spectrad::stress
