#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"

using namespace spectrad;

TEST_CASE("Planck: per-nm is the per-m density times 1e-9", "[spectrum][planck]") {
  for (double T : {300.0, 2856.0, 6504.0, 20000.0})
    for (double nm : {250.0, 555.0, 10000.0})
      CHECK(planck_radiance_per_nm(nm, T) == Approx(planck_radiance_per_m(nm, T) * 1e-9).epsilon(1e-15));
}

TEST_CASE("Planck: Wien's displacement law (CODATA 2018 b = 2.897771955e-3 m K)", "[spectrum][planck]") {
  // Locate the peak numerically by golden-section search; compare with b / T.
  constexpr double b = 2.897771955e-3;  // CODATA 2018 Wien wavelength displacement law constant
  for (double T : {1000.0, 3000.0, 5772.0, 10000.0}) {
    double lo = 100.0, hi = 10000.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double a = hi - g * (hi - lo), c = lo + g * (hi - lo);
      if (planck_radiance_per_m(a, T) > planck_radiance_per_m(c, T))
        hi = c;
      else
        lo = a;
    }
    CHECK(0.5 * (lo + hi) == Approx(b / T * 1e9).epsilon(1e-7));
  }
}

TEST_CASE("Planck: radiance integrated over wavelength is sigma T^4 / pi (Stefan-Boltzmann)", "[spectrum][planck]") {
  constexpr double sigma = 5.670374419e-8;  // CODATA 2018, W m^-2 K^-4
  const auto& r = numeric::gauss_legendre(20);
  for (double T : {300.0, 2856.0, 6000.0}) {
    // Log-spaced panels from 1 nm to 1e8 nm, 20-point rule each (independent of the
    // library's integrator).
    double total = 0.0;
    for (int p = 0; p < 400; ++p) {
      const double a = std::pow(10.0, p * 8.0 / 400), b = std::pow(10.0, (p + 1) * 8.0 / 400);
      for (std::size_t k = 0; k < r.nodes.size(); ++k) {
        const double nm = 0.5 * (a + b) + 0.5 * (b - a) * r.nodes[k];
        total += 0.5 * (b - a) * r.weights[k] * planck_radiance_per_nm(nm, T);
      }
    }
    CHECK(total == Approx(sigma * std::pow(T, 4) / constants::kPi).epsilon(1e-9));
  }
}

TEST_CASE("Planck: edge cases give 0 or NaN, never Inf", "[spectrum][planck]") {
  CHECK(planck_radiance_per_nm(500, 0.0) == 0.0);
  CHECK(planck_radiance_per_nm(500, -10.0) == 0.0);
  CHECK(planck_radiance_per_nm(0.0, 5000) == 0.0);
  CHECK(planck_radiance_per_nm(1e-3, 300) == 0.0);  // exp overflow region
  CHECK(std::isnan(planck_radiance_per_nm(std::nan(""), 5000)));
  CHECK(std::isfinite(planck_radiance_per_nm(1e9, 1e6)));
  CHECK_THROWS(blackbody_spectrum(-1));
  CHECK_THROWS(blackbody_spectrum(std::nan("")));
}

TEST_CASE("colord's illuminant A table matches the CIE 15 defining formula", "[spectrum][validation]") {
  // The table holds 6 significant digits; it is normalised to 1 at 560 nm (CIE: 100).
  const Spectrum table = resolve_spectrum("A");
  const Spectrum formula = cie_illuminant_a_formula(table.grid());
  for (std::size_t i = 0; i < table.grid().size(); ++i)
    CHECK(table.values()[i] == Approx(formula.values()[i] / 100.0).epsilon(6e-6));
}

TEST_CASE("daylight generator reproduces the CIE D65 table from S0, S1, S2", "[spectrum][validation][daylight]") {
  // CIE 15:2004 Sec. 3.1: D65 is S0 + M1 S1 + M2 S2 at CCT 6504 K with M rounded to 3
  // decimals. The table is published to 3 decimals (colord stores it / 100): half a
  // unit (5e-6 here) at the 10 nm points; the 5 nm points are interpolated from the
  // rounded 10 nm values and rounded again, so twice that.
  const double cct = 6500.0 * constants::kC2Cie / constants::kC2Daylight1967;
  const Spectrum gen = daylight_spectrum(cct, true);
  const Spectrum table = resolve_spectrum("D65");
  REQUIRE(gen.grid().size() == table.grid().size());
  for (std::size_t i = 0; i < gen.grid().size(); ++i) {
    const bool ten = static_cast<long>(std::lround(gen.grid()[i])) % 10 == 0;
    INFO(gen.grid()[i] << " nm");
    CHECK(std::abs(gen.values()[i] / 100.0 - table.values()[i]) <= (ten ? 5e-6 : 1e-5) + 1e-12);
  }
}

TEST_CASE("daylight generator: chromaticity follows the daylight locus; validity range", "[spectrum][daylight]") {
  // The CIE's own D65 (Table T.3: 0.31272, 0.32903) sits 1e-4 from the locus formula
  // (eqs. 3.2-3.3 at 6504 K: 0.31272, 0.32913); generated spectra must do as well.
  for (double T : {4500.0, 5503.0, 6504.0, 7504.0, 12000.0, 20000.0}) {
    const auto [x, y] = daylight_chromaticity(T);
    const Spectrum d = daylight_spectrum(T, false);
    const auto& o = spectrad::observer(ObserverId::Cie1931_2);
    const xyY p = to_xyY(white_point(d, o));
    INFO(T << " K: locus " << x << ", " << y << "; spectrum " << p.x << ", " << p.y);
    CHECK(std::abs(p.x - x) < 1.5e-4);
    CHECK(std::abs(p.y - y) < 1.5e-4);
  }
  CHECK_THROWS_AS(daylight_chromaticity(3999.0), InputError);
  CHECK_THROWS_AS(daylight_chromaticity(25001.0), InputError);
  CHECK_THROWS_AS(daylight_chromaticity(std::nan("")), InputError);
}

TEST_CASE("lookup table of an analytic spectrum: within its tolerance everywhere, or none", "[spectrum][analytic]") {
  // Planck at 1000 K (steep in the blue), 2000 K, 3000 K and 6500 K, a broad Gaussian and a
  // narrow one (more nodes than the cap, so none): where there is a table, its linear
  // interpolation against the function itself at 20 000 points of a fixed-seed sequence (not
  // the points the table was checked at).
  const std::pair<Spectrum, bool> cases[] = {
      {blackbody_spectrum(1000.0), true},          {blackbody_spectrum(2000.0), true},
      {blackbody_spectrum(3000.0), true},          {blackbody_spectrum(6500.0), true},
      {gaussian_spectrum(550.0, 60.0, 2.0), true}, {gaussian_spectrum(550.0, 2.0, 2.0), false}};
  for (const auto& [s, expected] : cases) {
    const auto t = lookup_table(s, 300.0, 1100.0, 1e-6);
    CHECK(t.has_value() == expected);
    if (!t) continue;
    CHECK(t->is_tabulated());
    CHECK(t->domain_min() == 300.0);
    CHECK(t->domain_max() == Approx(1100.0).epsilon(1e-12));
    double peak = 0.0;
    for (const double v : t->values()) peak = std::max(peak, std::abs(v));
    double worst = 0.0;
    std::uint64_t x = 12345;
    for (int i = 0; i < 20000; ++i) {
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      const double nm = 300.0 + 799.999 * static_cast<double>(x >> 11) * 0x1.0p-53;
      const double exact = s(nm);
      worst = std::max(worst, std::abs((*t)(nm)-exact) / std::max(std::abs(exact), 1e-6 * peak));
    }
    CHECK(worst < 1.2e-6);  // the checked points bound the error near the midpoints; 20 % margin
  }
  // Tabulated input, a kink off the nodes, an empty range: no table.
  CHECK_FALSE(lookup_table(resolve_spectrum("D65"), 300.0, 800.0).has_value());
  CHECK_FALSE(lookup_table(Spectrum::analytic([](double nm) { return std::abs(nm - 500.3); }, 300.0, 800.0,
                                              Extrapolation::Zero, {}, {500.3}),
                           300.0, 800.0)
                  .has_value());
  CHECK_FALSE(lookup_table(blackbody_spectrum(3000.0), 800.0, 300.0).has_value());
  // Not finite between the nodes (a NaN at 500.25 nm, a quarter point of the 1 nm grid).
  CHECK_FALSE(lookup_table(Spectrum::analytic([](double nm) { return nm == 500.25 ? std::nan("") : 1.0; }, 300.0, 800.0,
                                              Extrapolation::Zero),
                           300.0, 800.0)
                  .has_value());
  // A cap on the nodes it may take: a 1000 K blackbody at 1e-12 needs more than 1000.
  CHECK_FALSE(lookup_table(blackbody_spectrum(1000.0), 300.0, 1100.0, 1e-12, 1000).has_value());
}
