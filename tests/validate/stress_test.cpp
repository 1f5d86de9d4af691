#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/error.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/validate/stress.h"

using namespace spectrad;

TEST_CASE("stress: the quick sweep runs >= 1e4 cases with no failure, NaN or Inf", "[stress]") {
  stress::Options o;
  o.quick = true;
  const stress::Report r = stress::run(o);
  for (const auto& f : r.families) {
    INFO(f.name << ": " << (f.examples.empty() ? std::string() : f.examples.front()));
    CHECK(f.failures == 0);
    CHECK(f.cases > 0);
  }
  CHECK(r.cases >= 10000);
  CHECK(r.nan == 0);
  CHECK(r.inf == 0);
  CHECK_THROWS_AS(stress::run(stress::Options{true, "no-such-family", 1}), InputError);
}

// Regression tests for what the sweep found (each failed before its fix).
TEST_CASE("stress findings: BRDFs at a denormal cosine are finite", "[stress][brdf]") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const brdf::Vec3 graze(1.0, 0.0, tiny), wo(0.8660254037844386, 0.0, 0.5), wo2(-1.0, 0.0, 1e-6);
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  brdf::MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.5;
  for (const brdf::BrdfPtr& f :
       {brdf::make_microfacet(p), brdf::make_ward(constant_spectrum(0.3), constant_spectrum(0.6), 0.5, 0.5),
        brdf::make_phong_classic(constant_spectrum(0.3), constant_spectrum(0.6), 10.0),
        brdf::make_oren_nayar(constant_spectrum(0.8), 0.3)}) {
    INFO(f->name());
    for (const auto& o : {wo, wo2, graze}) {
      CHECK(std::isfinite(f->eval(graze, o, l)[0]));
      CHECK(std::isfinite(f->pdf(graze, o)));
    }
  }
}

TEST_CASE("stress findings: microfacet Fresnel is reciprocal to the last bit near grazing", "[stress][brdf]") {
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10));
  brdf::MicrofacetParams p;
  p.alpha_x = p.alpha_y = 1.0;
  p.fresnel = brdf::FresnelSpec::conductor(n, k);
  const auto f = brdf::make_microfacet(p);
  const brdf::Vec3 a = brdf::Vec3(1.0, 0.0, 9.9999999958385301e-13).normalized(),
                   b = brdf::Vec3(-1.0, 1e-7, 1e-12).normalized();
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  CHECK(f->eval(a, b, l)[0] == f->eval(b, a, l)[0]);
}

TEST_CASE("stress findings: Fresnel at matched indices, n < 1 conductors, nearby indices at their critical angle",
          "[stress][optics]") {
  // Matched indices: no interface, R = 0 even at grazing incidence (was 1 for the
  // dielectric and NaN for the conductor).
  CHECK(fresnel_dielectric(0.0, 1.5, 1.5).R == 0.0);
  CHECK(fresnel_conductor(0.0, 1.0, {1.0, 0.0}).R == 0.0);
  // n = 0.05, k = 0 beyond its critical angle: total reflection, R <= 1 (was 1 + 4e-16).
  CHECK(fresnel_conductor(0.5, 1.0, {0.05, 0.0}).R <= 1.0);
  // eta_i / eta_t = 1 + 1e-9 just inside the critical angle: against the Fresnel equations in
  // long double with cos^2(theta_t) formed without cancellation (Hecht, eqs. 4.42-4.43).
  const double ni = 1.0 + 1e-9, nt = 1.0;
  const long double s = static_cast<long double>(nt) / ni;
  const double c = static_cast<double>(std::sqrt(1.0L - s * s)) + 1e-12;
  const long double ci = c, a = ni, b = nt, ct = std::sqrt(((a * ci) * (a * ci) - (a - b) * (a + b)) / (b * b));
  const long double rs = (a * ci - b * ct) / (a * ci + b * ct), rp = (b * ci - a * ct) / (b * ci + a * ct);
  const FresnelResult r = fresnel_dielectric(c, ni, nt);
  CHECK_FALSE(r.total_internal_reflection);
  CHECK(r.R == Approx(static_cast<double>(0.5L * (rs * rs + rp * rp))).epsilon(0).margin(1e-9));
  // A direction a rounding below the surface still refracts to the other side.
  const Refraction t = refract(Vec3(1.0, 0.0, -1e-17), Vec3::UnitZ(), 1.0, 1.0);
  REQUIRE_FALSE(t.total_internal_reflection);
  CHECK(t.direction.z() <= 0.0);
}
