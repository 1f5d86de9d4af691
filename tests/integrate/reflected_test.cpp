#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/integrate/reflected.h"
#include "spectrad/light/delta.h"
#include "spectrad/light/infinite.h"
#include "spectrad/light/shape_light.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/spectrum/analytic.h"

using namespace spectrad;
using namespace spectrad::integrators;
using brdf::Vec3;
using light::LightPtr;

namespace {
Spectrum c(double v) { return constant_spectrum(v); }
const SampledWavelengths k550 = SampledWavelengths::single(550.0);
constexpr double kPi = warp::kPi;
}  // namespace

TEST_CASE("Lambertian surface under area lights: every method against the closed-form irradiance",
          "[integrate][lights]") {
  // L_r = (rho / pi) E, with E from radiometry/analytic_sources (independent closed forms).
  const double rho = 0.7, L = 2.0;
  const auto f = brdf::make_lambert(c(rho));
  const Vec3 n(0, 0, 1), o(0, 0, 0);
  const std::vector<Vec3> quad = {{-0.3, -0.2, 1.0}, {0.5, -0.2, 1.2}, {0.5, 0.6, 1.2}, {-0.3, 0.6, 1.0}};
  const std::vector<Vec3> quad_facing_down(quad.rbegin(), quad.rend());
  struct Case {
    const char* name;
    LightPtr light;
    double E;
  };
  const std::vector<Case> cases = {
      {"disk", light::make_disk_light({0.3, 0.2, 1.0}, {0, 0, -1}, 0.5, c(L)),
       irradiance_disk(L, {0.3, 0.2, 1.0}, {0, 0, -1}, 0.5, o, n)},
      {"sphere", light::make_sphere_light({1.0, 0.5, 2.0}, 0.6, c(L)),
       irradiance_sphere(L, {1.0, 0.5, 2.0}, 0.6, o, n)},
      {"polygon", light::make_polygon_light(quad_facing_down, c(L)), irradiance_polygon(L, quad, o, n)},
      {"cone", std::make_shared<light::ConeLight>(Vec3(0, 0, 1), 0.4, c(L)), kPi * L * std::pow(std::sin(0.4), 2)},
      {"environment", std::make_shared<light::EnvironmentLight>(c(L)), kPi * L},
  };
  for (const auto& cs : cases)
    for (ReflectMethod m :
         {ReflectMethod::McBrdf, ReflectMethod::McLight, ReflectMethod::MisBalance, ReflectMethod::MisPower}) {
      if (std::string(cs.name) == "environment" && m == ReflectMethod::McLight) continue;
      ReflectOptions ro;
      ro.method = m;
      ro.samples = 20000;
      const auto e = reflected_radiance(*f, *cs.light, {0.2, 0.1, 0.97}, k550, ro);
      const double truth = rho / kPi * cs.E;
      INFO(cs.name << " " << e.method << ": " << e.value[0] << " +- " << e.error[0] << " vs " << truth);
      CHECK(std::abs(e.value[0] - truth) <= e.error[0] + 1e-12);
      CHECK(e.error[0] < 0.1 * truth + 1e-12);
    }
}

TEST_CASE("delta lights are summed exactly", "[integrate][lights]") {
  const auto f = brdf::make_lambert(c(0.5));
  const auto d = reflected_radiance(*f, light::DirectionalLight({0, 1, 1}, c(10.0)), {0, 0, 1}, k550, {});
  CHECK(d.value[0] == Approx(0.5 / kPi * 10.0 / std::sqrt(2.0)).epsilon(1e-14));
  CHECK(d.error[0] == 0.0);
  const auto p = reflected_radiance(*f, light::PointLight({0, 0, 2}, c(8.0)), {0, 0, 1}, k550, {});
  CHECK(p.value[0] == Approx(0.5 / kPi * 8.0 / 4.0).epsilon(1e-14));
}

TEST_CASE("MIS beats BRDF sampling for a small light and light sampling for a sharp lobe", "[integrate][lights]") {
  // Small disk light over a diffuse surface: light sampling wins, MIS follows it.
  const auto lam = brdf::make_lambert(c(0.5));
  const LightPtr small_light = light::make_disk_light({0, 0, 5}, {0, 0, -1}, 0.2, c(100.0));
  const light::Light& small = *small_light;
  ReflectOptions ro;
  ro.samples = 20000;
  ro.method = ReflectMethod::McBrdf;
  const double v_brdf = reflected_radiance(*lam, small, {0, 0, 1}, k550, ro).variance[0];
  ro.method = ReflectMethod::MisPower;
  const double v_mis = reflected_radiance(*lam, small, {0, 0, 1}, k550, ro).variance[0];
  CHECK(v_mis < 0.1 * v_brdf);
  // Sharp GGX lobe under a large light: BRDF sampling wins, MIS follows it.
  brdf::MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.02;
  const brdf::Microfacet g(p);
  const light::ConeLight big({0, 0, 1}, 1.2, c(1.0));
  const Vec3 wo = warp::spherical(std::cos(0.5), 0.0);
  ro.method = ReflectMethod::McLight;
  const auto el = reflected_radiance(g, big, wo, k550, ro);
  ro.method = ReflectMethod::MisPower;
  const auto em = reflected_radiance(g, big, wo, k550, ro);
  CHECK(em.variance[0] < 0.1 * el.variance[0]);
  CHECK(std::abs(em.value[0] - el.value[0]) <= em.error[0] + el.error[0]);
}

TEST_CASE("a light set sums its lights", "[integrate][lights]") {
  const auto f = brdf::make_lambert(c(0.5));
  const std::vector<LightPtr> set = {std::make_shared<light::DirectionalLight>(Vec3(0, 0, 1), c(2.0)),
                                     std::make_shared<light::EnvironmentLight>(c(1.0))};
  const auto e = reflected_radiance(*f, set, {0, 0, 1}, k550, {});
  CHECK(std::abs(e.value[0] - (0.5 / kPi * 2.0 + 0.5)) <= e.error[0] + 1e-12);
}
