#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectrad/error.h"
#include "spectrad/light/delta.h"
#include "spectrad/light/infinite.h"
#include "spectrad/light/shape_light.h"
#include "spectrad/numeric/random.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad;
using namespace spectrad::light;

namespace {
constexpr double kPi = 3.14159265358979323846;
const SampledWavelengths k550 = SampledWavelengths::single(550.0);

Emission grey(double v) { return Emission(constant_spectrum(v)); }

geometry::Shape quad(const Vec3& corner, const Vec3& u, const Vec3& v) {
  geometry::Shape s;
  s.kind = geometry::ShapeKind::Quad;
  s.p = corner;
  s.u = u;
  s.v = v;
  return s;
}

struct MeanSe {
  double mean, se;
};
}  // namespace

TEST_CASE("lights: sample, pdf and radiance agree for every non-delta light", "[light]") {
  const Vec3 p(0.1, -0.2, 0.0);
  const std::vector<LightPtr> lights = {
      make_disk_light({0.3, 0.2, 1.0}, {0, 0, -1}, 0.5, grey(2.0)),
      make_sphere_light({1.0, 0.5, 2.0}, 0.6, grey(2.0)),
      make_polygon_light({{-0.3, 0.6, 1.0}, {0.5, 0.6, 1.2}, {0.5, -0.2, 1.2}, {-0.3, -0.2, 1.0}}, grey(2.0)),
      std::make_shared<ConeLight>(Vec3(0.2, 0, 1), 0.4, grey(2.0)),
      std::make_shared<EnvironmentLight>(grey(2.0)),
      std::make_shared<ShapeLight>(
          std::vector<geometry::Shape>{quad({-1, -1, 2}, {2, 0, 0}, {0, 1, 0}), quad({-1, 0, 2}, {2, 0, 0}, {0, 1, 0})},
          grey(2.0), true),
  };
  numeric::Rng rng(7);
  for (const auto& L : lights)
    for (int i = 0; i < 200; ++i) {
      const LightSample s = L->sample(p, rng.uv(), k550);
      REQUIRE(s.valid);
      INFO(L->name() << " sample " << i);
      CHECK(std::abs(s.wi.norm() - 1.0) < 1e-12);
      CHECK(L->pdf(p, s.wi) == Approx(s.pdf).epsilon(1e-9));
      CHECK(L->radiance(p, s.wi, k550)[0] == s.L[0]);
    }
}

TEST_CASE("lights: light-sampled irradiance equals the closed forms (t-test, 4 sigma)", "[light][statistics]") {
  // E = integral L cos(theta) d omega, estimated by mean(L cos / pdf) with the light's own
  // sampling, against radiometry/analytic_sources.h (independent closed forms).
  const Vec3 p(0.0, 0.0, 0.0), n(0.0, 0.0, 1.0);
  const double L = 2.0;
  const std::vector<Vec3> poly = {{-0.3, 0.6, 1.0}, {0.5, 0.6, 1.2}, {0.5, -0.2, 1.2}, {-0.3, -0.2, 1.0}};
  struct Case {
    std::string name;
    LightPtr light;
    double E;
  };
  const std::vector<Case> cases = {
      {"disk", make_disk_light({0.3, 0.2, 1.0}, {0, 0, -1}, 0.5, grey(L)),
       irradiance_disk(L, {0.3, 0.2, 1.0}, {0, 0, -1}, 0.5, p, n)},
      {"sphere (partly below the horizon)", make_sphere_light({1.0, 0.5, 0.3}, 0.6, grey(L)),
       irradiance_sphere(L, {1.0, 0.5, 0.3}, 0.6, p, n)},
      {"polygon", make_polygon_light(poly, grey(L)), irradiance_polygon(L, poly, p, n)},
      {"cone", std::make_shared<ConeLight>(Vec3(0, 0, 1), 0.4, grey(L)), kPi * L * std::pow(std::sin(0.4), 2)},
      {"environment", std::make_shared<EnvironmentLight>(grey(L)), kPi * L},
  };
  for (const auto& c : cases) {
    numeric::Rng rng(2026);
    const int N = 40000;
    double s1 = 0.0, s2 = 0.0;
    for (int i = 0; i < N; ++i) {
      const LightSample s = c.light->sample(p, rng.uv(), k550);
      const double v = s.valid && s.pdf > 0.0 ? s.L[0] * std::max(0.0, n.dot(s.wi)) / s.pdf : 0.0;
      s1 += v;
      s2 += v * v;
    }
    const double mean = s1 / N, se = std::sqrt(std::max(0.0, s2 / N - mean * mean) / (N - 1));
    INFO(c.name << ": MC " << mean << " +- " << se << ", closed form " << c.E);
    CHECK(std::abs(mean - c.E) <= 4.0 * se + 1e-12);
    // The light's own closed form is the radiometry one.
    const auto E = c.light->irradiance(p, n, k550);
    REQUIRE(E.has_value());
    CHECK((*E)[0] == Approx(c.E).epsilon(1e-9));
  }
}

TEST_CASE("lights: a one-sided area light sends nothing backwards; a two-sided one does", "[light]") {
  const geometry::Shape q = quad({-0.5, -0.5, 1.0}, {1, 0, 0}, {0, 1, 0});  // normal +z: front faces up
  const ShapeLight one({q}, grey(1.0), false), two({q}, grey(1.0), true);
  const Vec3 below(0, 0, 0);
  CHECK(one.radiance(below, Vec3::UnitZ(), k550)[0] == 0.0);
  CHECK(two.radiance(below, Vec3::UnitZ(), k550)[0] == 1.0);
  CHECK(one.sample(below, Vec2(0.3, 0.4), k550).L[0] == 0.0);
  CHECK((*one.irradiance(below, Vec3::UnitZ(), k550))[0] == 0.0);
  CHECK(
      (*two.irradiance(below, Vec3::UnitZ(), k550))[0] ==
      Approx(irradiance_polygon(1.0, std::vector<Vec3>{{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}},
                                below, Vec3::UnitZ()))
          .epsilon(1e-12));
  // A hit handed in by a caller (the path tracer) gives the same density as the light's own
  // intersection.
  const Vec3 w = Vec3(0.1, 0.2, 1.0).normalized();
  const auto h = geometry::intersect(q, geometry::Ray{below, w});
  REQUIRE(h);
  const SurfacePoint sp{h->p, h->ng, 0};
  CHECK(two.pdf(below, w, &sp) == Approx(two.pdf(below, w)).epsilon(1e-12));
  CHECK(two.pdf(below, -w) == 0.0);
}

TEST_CASE("delta lights: the lecture's attenuation, spot falloff and the closed forms", "[light]") {
  const PointLight phys({0, 0, 2}, grey(8.0));
  const LightSample s = phys.sample(Vec3::Zero(), Vec2(0.5, 0.5), k550);
  CHECK(s.delta);
  CHECK(s.pdf == 1.0);
  CHECK(s.L[0] == Approx(8.0 / 4.0).epsilon(1e-15));  // I / r^2
  CHECK((*phys.irradiance(Vec3::Zero(), Vec3::UnitZ(), k550))[0] ==
        Approx(irradiance_point(8.0, {0, 0, 2}, Vec3::Zero(), Vec3::UnitZ())).epsilon(1e-14));
  // 1 / (a + b r + c r^2) with a = 1, b = 0.5, c = 0.25 at r = 2: 1 / 3.
  const PointLight lecture({0, 0, 2}, grey(3.0), std::nullopt, Attenuation{1.0, 0.5, 0.25});
  CHECK(lecture.sample(Vec3::Zero(), Vec2(0.5, 0.5), k550).L[0] == Approx(1.0).epsilon(1e-15));
  CHECK_THROWS_AS(PointLight({0, 0, 1}, grey(1.0), std::nullopt, Attenuation{0, 0, 0}), InputError);
  // A spot pointing down with a 30 deg cone and 10 deg falloff: full inside 20 deg, half-way
  // (smoothstep 0.5) at the middle of the falloff in cosine.
  SpotCone cone{-Vec3::UnitZ(), std::cos(20.0 * kPi / 180.0), std::cos(30.0 * kPi / 180.0)};
  const double mid = 0.5 * (cone.cos_inner + cone.cos_outer);
  CHECK(cone.factor(-Vec3::UnitZ()) == 1.0);
  CHECK(cone.factor(Vec3(std::sqrt(1 - mid * mid), 0, -mid)) == Approx(0.5).epsilon(1e-12));
  CHECK(cone.factor(Vec3(1, 0, 0)) == 0.0);
  const DirectionalLight d({0, 1, 1}, grey(10.0));
  CHECK(d.sample(Vec3::Zero(), Vec2(0.1, 0.9), k550).wi.isApprox(Vec3(0, 1, 1).normalized()));
  CHECK((*d.irradiance(Vec3::Zero(), Vec3::UnitZ(), k550))[0] == Approx(10.0 / std::sqrt(2.0)).epsilon(1e-14));
}

TEST_CASE("emission: both colour models, lines at their slots, and nothing evaluated in the wrong model", "[light]") {
  const Emission spectral(constant_spectrum(1.5), {{589.0, 4.0}, {589.0, 1.0}}, Eigen::Vector3d(0.2, 0.3, 0.4));
  SampledWavelengths l;
  l.add(500.0, 0.01);
  l.add(589.0, 1.0, true);
  const SampledSpectrum v = spectral.at(l);
  CHECK(v[0] == 1.5);
  CHECK(v[1] == 5.0);  // the two lines at 589 nm, integrated values
  CHECK(spectral.at(SampledWavelengths::rgb())[2] == 0.4);
  const Emission no_rgb(constant_spectrum(1.0));
  CHECK_THROWS_AS(no_rgb.at(SampledWavelengths::rgb()), std::logic_error);
  CHECK_THROWS_AS(Emission::rgb_only(Eigen::Vector3d::Ones()).at(k550), std::logic_error);
}

TEST_CASE("an emission's lookup table: the blackbody within 1e-6, exact outside the table", "[light]") {
  const Spectrum bb = blackbody_spectrum(3000.0);
  const Emission exact(bb);
  const Emission fast = exact.with_lookup_table(380.0, 780.0);
  SampledWavelengths l = SampledWavelengths::at({380.0, 455.3, 587.77, 779.9, 300.0, 900.0});
  const SampledSpectrum a = exact.at(l), b = fast.at(l);
  for (Eigen::Index i = 0; i < 4; ++i) CHECK(std::abs(b[i] / a[i] - 1.0) < 1e-6);
  CHECK(b[4] == a[4]);  // outside the table: the function itself
  CHECK(b[5] == a[5]);
  CHECK(b[0] == a[0]);  // a node: the function's value
  // A tabulated emission has no table to build: the same values.
  const Emission d65(resolve_spectrum("D65"));
  CHECK((d65.with_lookup_table(380.0, 780.0).at(l) == d65.at(l)).all());
}
