// Honest error estimates (issue 13): over a matrix of models x roughness / exponent x theta_o
// (normal incidence to grazing) x budgets, every albedo method's own error estimate must
// cover its true error in at least 95 % of the cases, and where it does not, the true error
// may exceed the estimate by at most a factor 3. Truth: the closed forms, or the graded
// reference quadrature of the bench (validate/bench_suite.h), whose own error is checked to
// be negligible against the tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/validate/bench_suite.h"

using namespace spectrad;
namespace I = spectrad::integrators;

namespace {

struct Case {
  std::string name;
  brdf::BrdfPtr f;
  double theta_deg;
  std::optional<double> closed_form;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const std::vector<double> thetas = {0.0, 30.0, 60.0, 85.0, 89.0};
  for (double t : thetas) {
    out.push_back({"lambert", brdf::make_lambert(Param(0.8)), t, 0.8});
    for (double n : {10.0, 100.0, 1e4}) {
      out.push_back({"phong-normalized_n" + std::to_string(static_cast<int>(n)),
                     brdf::make_phong_normalized(Param(0.0), Param(1.0), n), t,
                     t == 0.0 ? std::optional<double>(1.0) : std::nullopt});
      out.push_back({"blinn-phong_n" + std::to_string(static_cast<int>(n)),
                     brdf::make_blinn_phong(Param(0.0), Param(1.0), n), t, std::nullopt});
    }
    out.push_back({"phong-normalized_kd0.3_ks0.6_n100", brdf::make_phong_normalized(Param(0.3), Param(0.6), 100.0), t,
                   t == 0.0 ? std::optional<double>(0.9) : std::nullopt});
    out.push_back({"ward_a0.1", brdf::make_ward(Param(0.2), Param(0.7), 0.1, 0.1), t, std::nullopt});
    for (const auto d : {brdf::Distribution::GGX, brdf::Distribution::Beckmann})
      for (double a : {0.5, 0.1, 0.01}) {
        brdf::MicrofacetParams p;
        p.distribution = d;
        p.alpha_x = p.alpha_y = a;
        char name[64];
        std::snprintf(name, sizeof name, "%s_a%g", d == brdf::Distribution::GGX ? "ggx" : "beckmann", a);
        out.push_back({name, brdf::make_microfacet(p), t, std::nullopt});
      }
  }
  return out;
}

struct Budget {
  I::Method method;
  double budget;  ///< nodes, samples or tolerance
};

std::vector<Budget> budgets() {
  std::vector<Budget> b;
  for (double n : {8.0, 16.0, 32.0, 64.0}) {
    b.push_back({I::Method::Gauss, n});
    b.push_back({I::Method::Lobe, n});
    b.push_back({I::Method::Peak, n});
  }
  for (double t : {1e-3, 1e-5, 1e-7}) {
    b.push_back({I::Method::Adaptive, t});
    b.push_back({I::Method::Nested, t});
  }
  for (double n : {256.0, 4096.0, 65536.0})
    for (const auto m : {I::Method::McUniform, I::Method::McCosine, I::Method::McBrdf, I::Method::Mis})
      b.push_back({m, n});
  for (double n : {256.0, 4096.0})
    for (const auto m : {I::Method::QmcSobol, I::Method::QmcHalton}) b.push_back({m, n});
  return b;
}

// The graded reference quadrature of f's albedo at theta_o (validate/bench_suite.h), sharing
// no code with the rules under test; its own error into ref_error.
double reference_of(const brdf::Brdf& f, double theta_o_rad, const SampledWavelengths& l, double& ref_error) {
  const brdf::Vec3 wo(std::sin(theta_o_rad), 0.0, std::cos(theta_o_rad));
  return perf::reference_albedo(
      [&](double th, double ph) {
        const brdf::Vec3 wi(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        return f.eval(wi, wo, l)[0] * wi.z();
      },
      theta_o_rad, &ref_error);
}

}  // namespace

TEST_CASE("albedo error estimates cover the true error (>= 95 %, never below a third)", "[integrate][error]") {
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  struct Tally {
    int cases = 0, covered = 0;
    double worst_ratio = 0.0;  ///< max true error / estimate
    std::string worst;
  };
  std::map<std::string, Tally> by_method;
  std::uint64_t seed = 4242;
  for (const Case& c : cases()) {
    const double to = c.theta_deg * warp::kPi / 180.0;
    const brdf::Vec3 wo(std::sin(to), 0.0, std::cos(to));
    double truth = 0.0, ref_error = 0.0;
    if (c.closed_form) {
      truth = *c.closed_form;
    } else {
      truth = reference_of(*c.f, to, l, ref_error);
    }
    for (const Budget& b : budgets()) {
      I::Options o;
      o.method = b.method;
      o.seed = seed++;
      if (b.method == I::Method::Gauss || b.method == I::Method::Lobe || b.method == I::Method::Peak)
        o.gauss_n = static_cast<int>(b.budget);
      else if (b.method == I::Method::Adaptive || b.method == I::Method::Nested)
        o.tolerance = b.budget;
      else
        o.samples = static_cast<int>(b.budget);
      const I::Estimate e = I::directional_albedo(*c.f, wo, l, o);
      const double err = std::abs(e.value[0] - truth), est = e.error[0];
      // The truth is known to ref_error (the reference rule's own |I(24) - I(12)|); an
      // estimate must cover what can be resolved.
      REQUIRE(ref_error <= 1e-6 * std::abs(truth) + 1e-12);
      const double resolved = std::max(0.0, err - ref_error);
      Tally& t = by_method[I::to_string(b.method)];
      ++t.cases;
      if (resolved <= est) ++t.covered;
      const double ratio =
          est > 0.0 ? resolved / est : (resolved > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
      if (ratio > t.worst_ratio) {
        t.worst_ratio = ratio;
        char d[256];
        std::snprintf(d, sizeof d, "%s theta %g budget %g: value %.12g, truth %.12g, error %.3g, estimate %.3g",
                      c.name.c_str(), c.theta_deg, b.budget, e.value[0], truth, err, est);
        t.worst = d;
      }
      if (ratio > 3.0) {
        INFO(I::to_string(b.method) << " on " << c.name << " at theta_o " << c.theta_deg << ", budget " << b.budget
                                    << ": value " << e.value[0] << ", truth " << truth << ", error " << err
                                    << ", estimate " << est);
        CHECK(ratio <= 3.0);
      }
    }
  }
  for (const auto& [name, t] : by_method) {
    const double coverage = static_cast<double>(t.covered) / t.cases;
    INFO(name << ": " << t.covered << " / " << t.cases << " covered; worst true/estimate " << t.worst_ratio << " ("
              << t.worst << ")");
    CHECK(coverage >= 0.95);
    std::printf("%-11s %4d/%4d covered (%.1f %%), worst error / estimate %.3g: %s\n", name.c_str(), t.covered, t.cases,
                100.0 * coverage, t.worst_ratio, t.worst.c_str());
  }
}

// Issue 14's target for the deterministic rules: GGX alpha 0.1 at theta_o 60 deg to a relative
// error of 1e-6 within 10^4 evaluations (the rule alone, as spectrad bench times it), against
// the graded reference quadrature in (theta, phi) (validate/bench_suite.h), which shares no
// code with the peak rule. The narrow lobe at normal incidence (alpha 0.01), where the
// adaptive cubature needed 2.5e6 evaluations for 1e-4, converges too.
TEST_CASE("the peak rule reaches 1e-6 on narrow GGX lobes within its budget", "[integrate][peak]") {
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  struct Target {
    double alpha, theta_deg, rel;
    int n;
    long budget;
  };
  for (const Target& t : {Target{0.1, 60.0, 1e-6, 32, 10'000}, Target{0.01, 0.0, 1e-6, 32, 20'000}}) {
    brdf::MicrofacetParams p;
    p.alpha_x = p.alpha_y = t.alpha;
    const brdf::BrdfPtr f = brdf::make_microfacet(p);
    const double to = t.theta_deg * warp::kPi / 180.0;
    const brdf::Vec3 wo(std::sin(to), 0.0, std::cos(to));
    double ref_error = 0.0;
    const double truth = reference_of(*f, to, l, ref_error);
    // The reference's own error (its |I(24) - I(12)|, 1.5e-7 at alpha 0.01) counts against
    // the tolerance: what is asserted is what can be resolved.
    REQUIRE(ref_error < t.rel * truth);
    I::Options o;
    o.method = I::Method::Peak;
    o.gauss_n = t.n;
    o.sampling_check = false;
    const I::Estimate e = I::directional_albedo(*f, wo, l, o);
    INFO("alpha " << t.alpha << " theta_o " << t.theta_deg << ": value " << e.value[0] << ", truth " << truth
                  << ", evaluations " << e.evaluations);
    CHECK(std::abs(e.value[0] - truth) <= t.rel * truth + ref_error);
    CHECK(e.evaluations <= t.budget);
    // Its own estimate covers the error (the contract above); resting on the n/2 rule's
    // difference it is that rule's error, which is still below 1e-3.
    CHECK(std::abs(e.value[0] - truth) <= e.error[0] + ref_error);
    CHECK(e.error[0] <= 1e-3 * truth);
  }
}

// The nested Gauss-Kronrod rule where the product rules converge slowest: microfacet lobes at
// grazing incidence, cut by the horizon and stretched along it (GGX alpha 0.1 and 0.01 and
// Beckmann alpha 0.01 at 85 deg, where the peak rule needs n = 64 for 1.2e-6). The rule alone
// (no sampling check) at tolerance 1e-6 against the graded reference quadrature, which shares
// no code with it; its estimate must cover the error and the budget stays below the 2 x 10^5
// evaluations scipy's nquad spends on them at 1e-7 (bench/scipy_side_by_side.py).
TEST_CASE("the nested Gauss-Kronrod rule reaches 1e-6 on grazing microfacet lobes", "[integrate][nested]") {
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  struct Target {
    brdf::Distribution d;
    double alpha;
  };
  for (const Target& t : {Target{brdf::Distribution::GGX, 0.1}, Target{brdf::Distribution::GGX, 0.01},
                          Target{brdf::Distribution::Beckmann, 0.01}}) {
    brdf::MicrofacetParams p;
    p.distribution = t.d;
    p.alpha_x = p.alpha_y = t.alpha;
    const brdf::BrdfPtr f = brdf::make_microfacet(p);
    const double to = 85.0 * warp::kPi / 180.0;
    const brdf::Vec3 wo(std::sin(to), 0.0, std::cos(to));
    double ref_error = 0.0;
    const double truth = reference_of(*f, to, l, ref_error);
    REQUIRE(ref_error < 1e-7 * truth);
    I::Options o;
    o.method = I::Method::Nested;
    o.tolerance = 1e-6;
    o.sampling_check = false;
    const I::Estimate e = I::directional_albedo(*f, wo, l, o);
    INFO(f->name() << " alpha " << t.alpha << ": value " << e.value[0] << ", truth " << truth << ", estimate "
                   << e.error[0] << ", evaluations " << e.evaluations);
    CHECK(std::abs(e.value[0] - truth) <= 1e-6 * truth + ref_error);
    CHECK(std::abs(e.value[0] - truth) <= e.error[0] + ref_error);
    CHECK(e.error[0] <= 1e-6);
    CHECK(e.evaluations <= 200'000);
  }
}

TEST_CASE("the sampling check does not widen an exact rule over one heavy-tailed excursion; a missed lobe still widens",
          "[integrate][error]") {
  // The student's case (issue 27): the lecture's Phong, k_d = k_s = 0.5, n = 20, theta_o = 30
  // deg. Its BRDF-sampled weight is heavy-tailed (the 1/cos of the lecture's form), so a 4096
  // sample check can land 3.4 sigma off; the Gauss rule is exact to ~1e-12 here.
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  const auto f = brdf::make_phong_classic(Param(0.5), Param(0.5), 20.0);
  const brdf::Vec3 wo = warp::spherical(std::cos(30.0 * std::acos(-1.0) / 180.0), 0.0);
  integrators::Options ref;
  ref.method = integrators::Method::Nested;
  ref.tolerance = 1e-12;
  ref.sampling_check = false;
  const double truth = integrators::directional_albedo(*f, wo, l, ref).value[0];
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    integrators::Options o;
    o.seed = seed;
    const integrators::Estimate e = integrators::directional_albedo(*f, wo, l, o);
    INFO("seed " << seed << ": " << e.value[0] << " +- " << e.error[0] << " (" << e.method << ")");
    CHECK(std::abs(e.value[0] - truth) <= e.error[0] + 1e-13);
    CHECK(e.error[0] < 1e-6);  // not the +- 0.036 a single excursion gave
  }
  // A Gauss rule far too coarse for a sharp lobe is still caught: its error is widened to
  // cover the truth.
  const auto sharp = brdf::make_phong_classic(Param(0.0), Param(0.9), 2000.0);
  const double sharp_truth = integrators::directional_albedo(*sharp, wo, l, ref).value[0];
  integrators::Options coarse;
  coarse.gauss_n = 4;
  const integrators::Estimate c = integrators::directional_albedo(*sharp, wo, l, coarse);
  INFO(c.value[0] << " +- " << c.error[0] << " against " << sharp_truth << " (" << c.method << ")");
  CHECK(std::abs(c.value[0] - sharp_truth) <= c.error[0]);
}
