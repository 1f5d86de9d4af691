#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/radiometry/blackbody.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad;

TEST_CASE("sigma and b computed from the SI constants match CODATA 2018", "[radiometry][blackbody][validation]") {
  // CODATA 2018: sigma = 5.670374419e-8 W m^-2 K^-4, b = 2.897771955e-3 m K (10 digits, exact inputs).
  CHECK(stefan_boltzmann_constant() == Approx(5.670374419e-8).epsilon(1e-10));
  CHECK(wien_displacement_constant() == Approx(2.897771955e-3).epsilon(2e-10));
}

TEST_CASE("exitance by integration reproduces sigma T^4, tails reported", "[radiometry][blackbody]") {
  for (double T : {300.0, 1000.0, 2856.0, 5772.0, 20000.0}) {
    const BlackbodyIntegral r = blackbody_exitance_by_integration(T);
    INFO("T = " << T << ": band " << r.in_band << " tails " << r.tail_below << " " << r.tail_above);
    CHECK(r.total() == Approx(blackbody_exitance(T)).epsilon(1e-10));
    CHECK(r.tail_above > 0.0);
  }
  // At 300 K half a percent of the power lies beyond 100 um: far more than the 1e-10
  // agreement above, so the tail is really accounted for, not dropped.
  const BlackbodyIntegral cold = blackbody_exitance_by_integration(300.0);
  CHECK(cold.tail_above / cold.total() > 1e-3);
}

TEST_CASE("band exitance: additive, complete, and equal to an independent quadrature", "[radiometry][blackbody]") {
  const double T = 3000.0, inf = std::numeric_limits<double>::infinity();
  CHECK(blackbody_band_exitance(T, 0, inf) == Approx(blackbody_exitance(T)).epsilon(1e-13));
  CHECK(blackbody_band_exitance(T, 0, 700) + blackbody_band_exitance(T, 700, inf) ==
        Approx(blackbody_exitance(T)).epsilon(1e-13));
  // 400-700 nm by a 20-point rule on 1 nm panels of pi L (independent of the series).
  const auto& g = numeric::gauss_legendre(20);
  double s = 0.0;
  for (int p = 400; p < 700; ++p)
    for (std::size_t k = 0; k < g.nodes.size(); ++k)
      s += 0.5 * g.weights[k] * constants::kPi * planck_radiance_per_nm(p + 0.5 + 0.5 * g.nodes[k], T);
  CHECK(blackbody_band_exitance(T, 400, 700) == Approx(s).epsilon(1e-12));
  // Both branches of the fractional function meet (switch at x = c2 / (lambda T) = 0.5).
  const double lam = constants::kC2 / (0.5 * T) * 1e9;
  CHECK(blackbody_band_exitance(T, 0, lam * (1 - 1e-9)) ==
        Approx(blackbody_band_exitance(T, 0, lam * (1 + 1e-9))).epsilon(1e-8));
}

TEST_CASE("blackbody bad input", "[radiometry][blackbody][bad-input]") {
  CHECK_THROWS_AS(blackbody_exitance(0.0), InputError);
  CHECK_THROWS_AS(blackbody_exitance(-1.0), InputError);
  CHECK_THROWS_AS(blackbody_peak_nm(std::nan("")), InputError);
  CHECK_THROWS_AS(blackbody_band_exitance(3000, 700, 400), InputError);
}

TEST_CASE("blackbody luminous efficacy and chromaticity", "[radiometry][blackbody][photometry]") {
  // Efficacy = K_m integral M V / M, with M = pi L: check against an independent sum.
  const Observer& o = observer(ObserverId::Cie1931_2);
  for (double T : {2000.0, 2856.0, 6500.0}) {
    double s = 0.0;
    const auto& g = numeric::gauss_legendre(12);
    for (int p = 360; p < 830; ++p)
      for (std::size_t k = 0; k < g.nodes.size(); ++k) {
        const double nm = p + 0.5 + 0.5 * g.nodes[k];
        s += 0.5 * g.weights[k] * constants::kPi * planck_radiance_per_nm(nm, T) * o.y(nm);
      }
    CHECK(blackbody_luminous_efficacy(T) == Approx(683.0 * s / blackbody_exitance(T)).epsilon(1e-10));
  }
  // The efficacy of thermal radiation peaks near 6600 K at about 95 lm/W.
  CHECK(blackbody_luminous_efficacy(6600) > blackbody_luminous_efficacy(5000));
  CHECK(blackbody_luminous_efficacy(6600) > blackbody_luminous_efficacy(8500));
  // A is a Planckian radiator with c2/T = 1.435e-2 / 2848 K (CIE 15 eq. 3.1), i.e. 2855.54 K
  // with c2 = 1.4388e-2: its white point, CIE 15 Table T.3, to the 3.5e-5 of tristimulus_test.
  const xyY p = blackbody_chromaticity(2848.0 * constants::kC2Cie / 1.435e-2);
  CHECK(p.x == Approx(0.44758).epsilon(0).margin(3.5e-5));
  CHECK(p.y == Approx(0.40745).epsilon(0).margin(3.5e-5));
}

TEST_CASE("photometric constants: 540 THz, 555.016 nm in air, K_m at V's peak",
          "[radiometry][photometry][validation]") {
  CHECK(km_reference_wavelength_vacuum_nm() == Approx(299792458.0 / 540e12 * 1e9).epsilon(1e-15));
  // CIE: 540 THz is 555.016 nm in standard air (3 decimals). Birch & Downs' dry air at
  // 15 C, 101.325 kPa gives n - 1 = 2.774e-4 and 555.0171 nm; the CIE's figure implies
  // n - 1 = 2.79e-4 (an older standard air): 2e-3 nm covers rounding and that difference.
  CHECK(km_reference_wavelength_air_nm() == Approx(555.016).epsilon(0).margin(2e-3));
  const double km = km_for_v_peak();
  CHECK(km > 683.0);
  CHECK(km == Approx(683.002).epsilon(0).margin(5e-4));  // 683.002 with the CIE's 1 nm V (3 decimals)
}

TEST_CASE("photons: E = h c / lambda and photon counts", "[radiometry][photons]") {
  // hc = 1239.841984 eV nm (CODATA 2018, exact inputs), e = 1.602176634e-19 C (exact).
  CHECK(photon_energy_J(500.0) / 1.602176634e-19 == Approx(1239.841984 / 500.0).epsilon(1e-9));
  // 1 W/nm flat over [500, 501] nm: integral lambda / (hc) = (501^2 - 500^2)/2 * 1e-9 / (hc).
  const Spectrum flat = constant_spectrum(1.0);
  const double hc = constants::kPlanck * constants::kSpeedOfLight;
  CHECK(photon_total(flat, 500, 501) == Approx(0.5 * (501.0 * 501.0 - 500.0 * 500.0) * 1e-9 / hc).epsilon(1e-12));
  CHECK(photometric_total(flat) == Approx(683.0 *
                                          [] {
                                            const Observer& o = observer(ObserverId::Cie1931_2);
                                            double s = 0.0;
                                            const auto v = o.y.values();
                                            const auto x = o.y.grid().nm();
                                            for (std::size_t i = 0; i + 1 < v.size();
                                                 ++i)  // trapezoid = exact for linear
                                              s += 0.5 * (x[i + 1] - x[i]) * (v[i] + v[i + 1]);
                                            return s;
                                          }())
                                       .epsilon(1e-12));
  CHECK(std::string(units_of(RadiometricQuantity::Radiance).photometric) == "cd m^-2");
}
