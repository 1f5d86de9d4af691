#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/optics.h"

using namespace spectrad;
using constants::kPi;

TEST_CASE("reflect: R = 2 (N.V) N - V keeps the angle and the plane", "[optics]") {
  const Vec3 n(0, 0, 1), v = Vec3(1, 2, 3).normalized();
  const Vec3 r = reflect(v, n);
  CHECK(r.dot(n) == Approx(v.dot(n)));
  CHECK(r.x() == Approx(-v.x()));
  CHECK(r.norm() == Approx(1.0));
}

TEST_CASE("refract: Snell's law, reversibility, TIR reported without NaN", "[optics]") {
  const Vec3 n(0, 0, 1);
  for (double deg : {0.0, 10.0, 45.0, 80.0, 89.9}) {
    const double t = deg * kPi / 180;
    const Vec3 wi(std::sin(t), 0, std::cos(t));
    const Refraction r = refract(wi, n, 1.0, 1.5);
    REQUIRE_FALSE(r.total_internal_reflection);
    const double sin_t = std::sqrt(1 - r.cos_t * r.cos_t);
    CHECK(1.0 * std::sin(t) == Approx(1.5 * sin_t).epsilon(0).margin(1e-14));
    CHECK(r.direction.z() == Approx(-r.cos_t));
    // Reversibility: refracting back recovers the incident direction.
    // Reversibility: light arriving from the glass side along wt (normal -n on that side)
    // leaves along wi.
    const Refraction back = refract(r.direction, -n, 1.5, 1.0);
    REQUIRE_FALSE(back.total_internal_reflection);
    CHECK((back.direction - wi).norm() == Approx(0.0).epsilon(0).margin(1e-12));
  }
  const double crit = *critical_angle(1.5, 1.0);
  CHECK(crit == Approx(std::asin(1 / 1.5)));
  const Vec3 beyond(std::sin(crit + 1e-9), 0, std::cos(crit + 1e-9));
  const Refraction tir = refract(beyond, n, 1.5, 1.0);
  CHECK(tir.total_internal_reflection);
  CHECK(std::isfinite(tir.direction.x()));
  CHECK_FALSE(refract(Vec3(std::sin(crit - 1e-9), 0, std::cos(crit - 1e-9)), n, 1.5, 1.0).total_internal_reflection);
  CHECK_FALSE(critical_angle(1.0, 1.5).has_value());
  CHECK(snell(crit + 1e-9, 1.5, 1.0).total_internal_reflection);
  // cos slightly above 1 from rounding: no NaN.
  const Refraction r1 = refract(Vec3(0, 0, 1.0 + 1e-16), n, 1.0, 1.33);
  CHECK(std::isfinite(r1.cos_t));
  CHECK_THROWS_AS(refract(Vec3(0, 0, 1), n, -1.0, 1.5), InputError);
}

TEST_CASE("Fresnel dielectric: normal incidence, Brewster, R + T = 1, grazing, TIR, n -> 1", "[optics][fresnel]") {
  const FresnelResult f0 = fresnel_dielectric(1.0, 1.0, 1.5);
  CHECK(f0.R == Approx(0.04).epsilon(1e-14));  // ((1.5 - 1) / (1.5 + 1))^2
  CHECK(f0.Rs == Approx(f0.Rp));
  const double b = brewster_angle(1.0, 1.5);
  CHECK(b == Approx(std::atan(1.5)));
  CHECK(fresnel_dielectric(std::cos(b), 1.0, 1.5).Rp == Approx(0.0).epsilon(0).margin(1e-15));
  for (double c : {1.0, 0.8, 0.5, 0.1, 1e-6, 0.0}) {
    const FresnelResult f = fresnel_dielectric(c, 1.0, 1.5);
    CHECK(f.R + f.T == Approx(1.0).epsilon(1e-15));
    CHECK(f.Rs >= f.Rp - 1e-15);
  }
  CHECK(fresnel_dielectric(0.0, 1.0, 1.5).R == Approx(1.0));  // grazing
  const FresnelResult t = fresnel_dielectric(0.1, 1.5, 1.0);
  CHECK(t.total_internal_reflection);
  CHECK(t.R == 1.0);
  CHECK(t.T == 0.0);
  CHECK(fresnel_dielectric(0.7, 1.0, 1.0 + 1e-9).R < 1e-18);
  CHECK_THROWS_AS(fresnel_dielectric(1.5, 1.0, 1.5), InputError);
  CHECK_THROWS_AS(fresnel_dielectric(std::nan(""), 1.0, 1.5), InputError);
}

TEST_CASE("Fresnel conductor: k = 0 reduces to the dielectric; normal incidence closed form", "[optics][fresnel]") {
  for (double c : {1.0, 0.6, 0.2})
    CHECK(fresnel_conductor(c, 1.0, {1.5, 0.0}).R == Approx(fresnel_dielectric(c, 1.0, 1.5).R).epsilon(1e-13));
  // Normal incidence: R = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) (Born & Wolf eq. 14.2.16).
  const std::complex<double> au(0.2, 3.0);
  CHECK(fresnel_conductor(1.0, 1.0, au).R == Approx((0.8 * 0.8 + 9.0) / (1.2 * 1.2 + 9.0)).epsilon(1e-14));
  CHECK(fresnel_conductor(0.0, 1.0, au).R == Approx(1.0).epsilon(1e-12));
  CHECK_THROWS_AS(fresnel_conductor(1.0, 1.0, {0.2, -1.0}), InputError);
}

TEST_CASE("Fresnel conductor in real arithmetic equals the complex amplitudes", "[optics][fresnel]") {
  // The renderer's real form (a^2 + b^2 of eta cos_t) against |r_s|^2, |r_p|^2 from the complex
  // amplitudes (an independent derivation), over metals (Au, Cu, Al-like), a dielectric
  // (k = 0, also seen from the dense side past its critical angle), a large k and an index
  // near 1, from normal to grazing incidence.
  const std::complex<double> indices[] = {{0.2, 3.0}, {0.27, 2.78}, {1.2, 7.0},         {1.5, 0.0}, {0.6667, 0.0},
                                          {2.5, 0.3}, {0.05, 12.0}, {1.0 + 1e-6, 1e-7}, {3.9, 0.02}};
  double worst = 0.0;
  for (const auto& eta : indices)
    for (int i = 0; i <= 200; ++i) {
      const double c = i / 200.0;
      const double ref = fresnel_conductor(c, 1.0, eta).R;
      const double fast = fresnel_conductor_reflectance(c, eta.real(), eta.imag());
      worst = std::max(worst, std::abs(fast - ref));
      CHECK(fast >= 0.0);
      CHECK(fast <= 1.0);
    }
  CHECK(worst < 1e-13);
  // Normal incidence: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) (Born & Wolf eq. 14.2.16); grazing: 1.
  CHECK(fresnel_conductor_reflectance(1.0, 0.2, 3.0) == Approx((0.8 * 0.8 + 9.0) / (1.2 * 1.2 + 9.0)).epsilon(1e-14));
  CHECK(fresnel_conductor_reflectance(0.0, 0.2, 3.0) == Approx(1.0).epsilon(1e-14));
  CHECK(fresnel_conductor_reflectance(0.0, 1.0, 0.0) == 1.0);
}

TEST_CASE("Schlick's approximation: exact at 0 and 90 degrees, close in between", "[optics][fresnel]") {
  CHECK(fresnel_schlick(1.0, 1.0, 1.5) == Approx(0.04));
  CHECK(fresnel_schlick(0.0, 1.0, 1.5) == Approx(1.0));
  double worst = 0.0;
  for (int i = 0; i <= 90; ++i) {
    const double c = std::cos(i * kPi / 180);
    worst = std::max(worst, std::abs(fresnel_schlick(c, 1.0, 1.5) - fresnel_dielectric(c, 1.0, 1.5).R));
  }
  // An approximation: not exact in between, and its error for glass stays a few percent
  // (0.036 at n = 1.5, near 80 degrees; docs/validation.md).
  CHECK(worst > 1e-3);
  CHECK(worst < 0.05);
  CHECK(fresnel_schlick(0.1, 1.5, 1.0) == 1.0);
}

TEST_CASE("Sellmeier glasses reproduce the makers' indices at the Fraunhofer lines",
          "[optics][dispersion][validation]") {
  // SCHOTT N-BK7 data sheet: n_d 1.51680, n_F 1.52238, n_C 1.51432, n_e 1.51872, nu_d 64.17 (5 decimals).
  const SellmeierGlass& bk7 = glass("BK7");
  CHECK(bk7.index(587.5618) == Approx(1.51680).epsilon(0).margin(5e-6));
  CHECK(bk7.index(486.1327) == Approx(1.52238).epsilon(0).margin(5e-6));
  CHECK(bk7.index(656.2725) == Approx(1.51432).epsilon(0).margin(5e-6));
  CHECK(bk7.index(546.0740) == Approx(1.51872).epsilon(0).margin(5e-6));
  CHECK(abbe_number(bk7) == Approx(64.17).epsilon(0).margin(0.005));
  // Malitson 1965 Table 1: fused silica n = 1.45846 at 587.56 nm, 1.46313 at 486.13 nm, 1.45637 at 656.27 nm.
  const SellmeierGlass& fs = glass("fused-silica");
  CHECK(fs.index(587.5618) == Approx(1.45846).epsilon(0).margin(5e-5));
  CHECK(fs.index(486.1327) == Approx(1.46313).epsilon(0).margin(5e-5));
  CHECK(fs.index(656.2725) == Approx(1.45637).epsilon(0).margin(5e-5));
  CHECK_THROWS_AS(bk7.index(250.0), InputError);
  CHECK_THROWS_AS(glass("unobtainium"), InputError);
  const CauchyModel c{1.5, 0.004, 0.0};
  CHECK(c.index(500.0) == Approx(1.5 + 0.004 / 0.25));
}
