#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/color/cct.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"
#include "support/reference_data.h"

using namespace spectrad;

TEST_CASE("the fast Planckian locus equals the general exact integrator", "[color][cct]") {
  const Observer& o = observer(ObserverId::Cie1931_2);
  for (double T : {1000.0, 2856.0, 6504.0, 25000.0}) {
    const Spectrum s = blackbody_spectrum(T, constants::kC2Cie);
    const Spectrum* fx[] = {&s, &o.x};
    const Spectrum* fy[] = {&s, &o.y};
    const Spectrum* fz[] = {&s, &o.z};
    const XYZ c{integrate_product(fx, 360, 830), integrate_product(fy, 360, 830), integrate_product(fz, 360, 830)};
    CHECK(planckian_uv(T).u == Approx(to_uv1960(c).u).epsilon(1e-12));
    CHECK(planckian_uv(T).v == Approx(to_uv1960(c).v).epsilon(1e-12));
  }
}

TEST_CASE("Ohno CCT covers its whole documented range, 1000 K to 1e6 K, and refuses beyond", "[color][cct]") {
  // Issue 17: 1000-1005 K were refused (the nearest point of the 1% table was its first).
  for (double T : {1000.0, 1001.0, 1003.0, 1005.0, 1010.0, 5e5, 9.95e5, 1e6}) {
    const CctResult o = cct_from_uv(planckian_uv(T), CctMethod::Ohno2013);
    INFO(T << " K: " << o.cct_K);
    CHECK(o.cct_K == Approx(T).epsilon(1e-6));
    CHECK(o.duv == Approx(0.0).epsilon(0).margin(1e-7));
  }
  for (double T : {990.0, 950.0, 1.02e6, 1.08e6})
    CHECK_THROWS_WITH(cct_from_uv(planckian_uv(T), CctMethod::Ohno2013), Catch::Contains("outside 1000 K - 1e6 K"));
}

TEST_CASE("CCT of a Planckian radiator is its temperature, Duv 0 (both methods)", "[color][cct]") {
  for (double T : {1700.0, 2000.0, 2856.0, 4000.0, 6500.0, 10000.0, 20000.0}) {
    const UV1960 p = planckian_uv(T);
    const CctResult o = cct_from_uv(p, CctMethod::Ohno2013);
    CHECK(o.cct_K == Approx(T).epsilon(1e-6));
    CHECK(o.duv == Approx(0.0).epsilon(0).margin(1e-7));
    const CctResult r = cct_from_uv(p, CctMethod::Robertson1968);
    // Robertson interpolates linearly in mired between lines 10-25 mired apart.
    CHECK(r.cct_K == Approx(T).epsilon(2e-3));
  }
}

TEST_CASE("Duv: a point offset perpendicular to the locus has that Duv and the locus CCT", "[color][cct]") {
  for (double T : {3000.0, 5000.0, 8000.0})
    for (double duv : {-0.02, -0.004, 0.001, 0.01, 0.03}) {
      const UV1960 a = planckian_uv(T * 0.9999), b = planckian_uv(T * 1.0001), p = planckian_uv(T);
      const double du = b.u - a.u, dv = b.v - a.v, n = std::hypot(du, dv);
      // Unit normal to the locus pointing to larger v (above the locus = positive Duv).
      double nu = -dv / n, nv = du / n;
      if (nv < 0) {
        nu = -nu;
        nv = -nv;
      }
      const UV1960 q{p.u + duv * nu, p.v + duv * nv};
      const CctResult r = cct_from_uv(q, CctMethod::Ohno2013);
      INFO("T = " << T << ", Duv = " << duv);
      CHECK(r.duv == Approx(duv).epsilon(0).margin(1e-6));
      CHECK(r.cct_K == Approx(T).epsilon(1e-5));
    }
}

TEST_CASE("Robertson's isotemperature lines computed from the data match the 1968 table", "[color][cct][validation]") {
  const auto t = test::load_reference("robertson1968_isotemperature.csv");
  const auto& lines = robertson_isotemperature_lines();
  REQUIRE(lines.size() == t.rows.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("mired " << lines[i].mired << ": u " << lines[i].u << " v " << lines[i].v << " t " << lines[i].t);
    CHECK(lines[i].mired == t.num(i, "mired"));
    // Published to 5 decimals (5e-6). Robertson's 1968 computation is not documented
    // to the summation interval and c2 used; the table and our locus agree to 1e-5 up to
    // 450 mired and drift to 3.4e-5 in u at 575-600 mired (T < 1750 K), where the
    // locus depends most on the CMFs' red tail: 5e-5 covers rounding plus that method
    // difference. The slope t is a derivative; near 600 mired it is -116 and changes by
    // 80 % per 25 mired, so it is checked to 1 %.
    CHECK(lines[i].u == Approx(t.num(i, "u")).epsilon(0).margin(5e-5));
    CHECK(lines[i].v == Approx(t.num(i, "v")).epsilon(0).margin(5e-5));
    CHECK(lines[i].t == Approx(t.num(i, "t")).epsilon(1e-2));
  }
}

TEST_CASE("CIE 15 CCTs of illuminants A, D65 and F1-F12", "[color][cct][validation]") {
  // CIE 15:2004: A 2856 K; D65 6504 K (nominal 6500 K on the 1967 scale).
  CHECK(cct_of_spectrum(resolve_spectrum("A")).cct_K == Approx(2856.0).epsilon(0).margin(1.0));
  CHECK(cct_of_spectrum(resolve_spectrum("D65")).cct_K == Approx(6504.0).epsilon(0).margin(1.0));
  const auto t = test::load_reference("cie15_fluorescent.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    // F10 included: colord's table (4988 K) carries transcription errors; the CIE's gives
    // 5000 K (tests/spectrum/cie_tables_test.cpp).
    const CctResult r = cct_of_spectrum(resolve_spectrum(t.str(i, "illuminant")));
    INFO(t.str(i, "illuminant") << ": " << r.cct_K << " K, Duv " << r.duv);
    // Published rounded to 10 K (5 K), from chromaticities we reproduce to 8e-5
    // (tristimulus_test.cpp), which moves the CCT by up to 2.5 K near 4000 K: 7.5 K.
    CHECK(r.cct_K == Approx(t.num(i, "cct_K")).epsilon(0).margin(7.5));
    CHECK(r.meaningful);
  }
}

TEST_CASE("CCT bad input: NaN, far from the locus, out of range", "[color][cct][bad-input]") {
  CHECK_THROWS_AS(cct_from_uv(UV1960{std::nan(""), 0.3}), InputError);
  CHECK_THROWS_AS(cct_from_uv(planckian_uv(800.0), CctMethod::Ohno2013), InputError);
  CHECK_THROWS_AS(cct_from_uv(planckian_uv(1200.0), CctMethod::Robertson1968), InputError);
  CHECK_FALSE(cct_from_uv(UV1960{0.25, 0.40}).meaningful);
  CHECK_THROWS_AS(parse_cct_method("mccamy"), InputError);
}
