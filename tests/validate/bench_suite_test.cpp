#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "spectrad/brdf/brdf.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/validate/bench_suite.h"

using namespace spectrad;
using namespace spectrad::perf;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("bench: the graded reference quadrature reproduces closed forms", "[perf][bench]") {
  // Lambert: rho; normalised Phong at normal incidence: k_s (its lobe is the cosine power
  // about the normal, (n + 2)/(2 pi) * 2 pi / (n + 2) = 1); a cosine power about an
  // off-normal axis fully above the horizon integrates to 2 pi / (n + 1).
  double err = 0.0;
  // A constant 0.8/pi over the hemisphere (no cosine) integrates to 0.8/pi * 2 pi.
  CHECK(reference_albedo([](double, double) { return 0.8 / kPi; }, 1.0, &err) == Approx(0.8 * 2.0).epsilon(1e-13));
  for (double n : {10.0, 1e4}) {
    const auto f = brdf::make_phong_normalized(constant_spectrum(0.0), constant_spectrum(1.0), n);
    const SampledWavelengths l = SampledWavelengths::single(550.0);
    const brdf::Vec3 wo(0, 0, 1);
    const double v = reference_albedo(
        [&](double t, double p) {
          const brdf::Vec3 wi(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
          return f->eval(wi, wo, l)[0] * wi.z();
        },
        0.0, &err);
    INFO("n " << n << " error " << err);
    CHECK(v == Approx(1.0).epsilon(1e-10));
    CHECK(err < 1e-10);
  }
  // cos^n of the angle to an axis at 30 degrees (n = 500: the lobe stays above the horizon).
  const double ta = 30.0 * kPi / 180.0;
  const brdf::Vec3 axis(std::sin(ta), 0, std::cos(ta));
  const double v = reference_albedo(
      [&](double t, double p) {
        const brdf::Vec3 w(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
        return std::pow(std::max(0.0, w.dot(axis)), 500.0);
      },
      ta, &err);
  // Its mirror centre is at phi = pi in the reference's convention; an axis at phi = 0 is
  // graded only in theta, which the rule must still integrate: 2 pi / 501.
  CHECK(v == Approx(2.0 * kPi / 501.0).epsilon(1e-8));
}

TEST_CASE("bench: suite rows carry true errors against independent references", "[perf][bench]") {
  SuiteOptions o;
  o.quick = true;
  o.cases = {"lambert_t60", "ggx_a0.1_t60", "xyz_f11"};
  o.methods = {"lobe", "mc-brdf", "cie-sum", "mc-stratified"};
  o.min_time_s = 0.0;
  const SuiteResult r = run_integral_suite(o);
  REQUIRE(r.cases.size() == 3);
  CHECK(r.cases[0].reference == 0.8);
  CHECK(r.cases[0].reference_source == "closed form");
  CHECK(r.cases[1].reference_error < 1e-9 * r.cases[1].reference);
  // xyz_f11: the exact integral and the 0.01 nm trapezoid agree.
  CHECK(r.cases[2].reference_error < 1e-6 * r.cases[2].reference);
  // The CIE 5 nm sum of F11 x TCS09 as an independent figure: CIE 15 relative Y.
  const XYZ y = reflectance_xyz(resolve_spectrum("TCS09"), resolve_spectrum("F11"), observer(ObserverId::Cie1931_2),
                                {TristimulusMethod::Exact});
  CHECK(r.cases[2].reference == Approx(y.Y).epsilon(1e-9));
  int rows = 0;
  for (const auto& row : r.rows) {
    ++rows;
    CHECK(row.error == Approx(std::abs(row.value - row.reference) / std::abs(row.reference)));
    CHECK(row.evaluations > 0);
    if (row.case_name == "lambert_t60" && row.method == "lobe") CHECK(row.error < 1e-13);  // cosine map: exact
  }
  CHECK(rows >= 10);
  const auto front = pareto_front(r.rows);
  CHECK(!front.empty());
  const std::string svg = error_time_svg("ggx_a0.1_t60", r.rows);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("Pareto") != std::string::npos);
}

TEST_CASE("xyz kernel: the weight matrix reproduces the CIE sums", "[perf][color]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const WavelengthGrid g = WavelengthGrid::regular(360.0, 830.0, 5.0);
  const Spectrum D65 = resolve_spectrum("D65"), R = resolve_spectrum("TCS05");
  const TristimulusWeights W = TristimulusWeights::reflective(g, D65, obs, TristimulusWeights::Rule::Cie15Sum);
  std::vector<double> v(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) v[i] = R(g[i]);
  const XYZ a = W.apply(v);
  const XYZ b = reflectance_xyz(R, D65, obs, {TristimulusMethod::Cie15Sum});
  CHECK(a.X == Approx(b.X).epsilon(1e-12));
  CHECK(a.Y == Approx(b.Y).epsilon(1e-12));
  CHECK(a.Z == Approx(b.Z).epsilon(1e-12));
  std::vector<double> white(g.size(), 1.0);
  CHECK(W.apply(white).Y == Approx(100.0).epsilon(1e-13));
  CHECK_THROWS(W.apply(std::vector<double>(3, 1.0)));
}
