#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "support/reference_data.h"

using namespace spectrad;

TEST_CASE("CIE 15 Table T.3 white points, both observers", "[color][tristimulus][validation]") {
  const auto t = test::load_reference("cie15_whites.csv");
  REQUIRE(t.rows.size() == 12);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const Observer& obs = observer(parse_observer(t.str(i, "observer")));
    const Spectrum s = resolve_spectrum(t.str(i, "illuminant"));
    const xyY p = to_xyY(white_point(s, obs));
    INFO(t.str(i, "illuminant") << " " << obs.name << ": x = " << p.x << ", y = " << p.y);
    // Published to 5 decimals (+-5e-6) from the CIE's 1 nm tables; with the 5 nm
    // tables colord ships, the same sums move by up to 2.2e-5 (D65 from 5 nm data gives
    // y = 0.329008, as colour-science also found, colour-science/colour issue #220):
    // 5e-6 + 3e-5.
    CHECK(p.x == Approx(t.num(i, "x")).epsilon(0).margin(3.5e-5));
    CHECK(p.y == Approx(t.num(i, "y")).epsilon(0).margin(3.5e-5));
  }
}

TEST_CASE("CIE 15 chromaticities of F1-F12 (5 nm summation, as the CIE defines them)",
          "[color][tristimulus][validation]") {
  const auto t = test::load_reference("cie15_fluorescent.csv");
  const Observer& obs = observer(ObserverId::Cie1931_2);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    // F10: the CIE's published chromaticity (0.3458, 0.3588) is not that of its own
    // published F10 table, from which we (and colour-science: x = 0.34609) compute
    // x = 0.34609; see docs/validation.md. Its CCT and Ra are checked elsewhere.
    if (t.str(i, "illuminant") == "F10") continue;
    const Spectrum s = resolve_spectrum(t.str(i, "illuminant"));
    CHECK(resolve_method(TristimulusMethod::Auto, {&s}, obs) == TristimulusMethod::Cie15Sum);
    const xyY p = to_xyY(white_point(s, obs));
    INFO(t.str(i, "illuminant") << ": x = " << p.x << ", y = " << p.y);
    // Published to 4 decimals (5e-5), plus the 5 nm vs 1 nm table effect above (3e-5).
    CHECK(p.x == Approx(t.num(i, "x")).epsilon(0).margin(8e-5));
    CHECK(p.y == Approx(t.num(i, "y")).epsilon(0).margin(8e-5));
  }
}

TEST_CASE("perfect diffuser: Y = 100 exactly under any illuminant; white is normalised", "[color][tristimulus]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum one = constant_spectrum(1.0);
  for (const char* n : {"A", "D65", "F11", "E"}) {
    const Spectrum s = resolve_spectrum(n);
    CHECK(reflectance_xyz(one, s, obs).Y == Approx(100.0).epsilon(1e-14));
    const XYZ w = white_point(s, obs), r = reflectance_xyz(one, s, obs);
    CHECK(r.X == Approx(w.X).epsilon(1e-14));
    CHECK(r.Z == Approx(w.Z).epsilon(1e-14));
    // A 50 % grey is half the white.
    CHECK(reflectance_xyz(constant_spectrum(0.5), s, obs).Y == Approx(50.0).epsilon(1e-14));
  }
}

TEST_CASE("emissive XYZ is linear in the radiance and uses K_m = 683 lm/W", "[color][tristimulus]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  // A narrow line at 555 nm carrying 1 W m^-2 sr^-1 in total: Y = 683 * ybar(555)
  // (ybar(555) = 1.0 in the CIE 1931 table) to the Gaussian's curvature correction.
  const double sigma = 0.05;
  const Spectrum line = gaussian_spectrum(555.0, sigma, 1.0 / (sigma * std::sqrt(2.0 * constants::kPi)));
  const XYZ c = emissive_xyz(line, obs);
  CHECK(c.Y == Approx(683.0 * obs.y(555.0)).epsilon(1e-4));
  const XYZ c2 = emissive_xyz(line.scaled(3.0), obs);
  CHECK(c2.Y == Approx(3.0 * c.Y).epsilon(1e-14));
  // Relative emission: Y normalised.
  CHECK(emission_xyz_relative(line, obs, 42.0).Y == Approx(42.0));
}

TEST_CASE("Exact and summation methods agree for smooth spectra and differ for line spectra", "[color][tristimulus]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum bb = blackbody_spectrum(3000.0);
  const xyY e = to_xyY(white_point(bb, obs, {TristimulusMethod::Exact}));
  const xyY s = to_xyY(white_point(bb, obs, {TristimulusMethod::Cie15Sum}));
  CHECK(e.x == Approx(s.x).epsilon(0).margin(2e-5));
  const Spectrum f1 = resolve_spectrum("F1");
  const xyY fe = to_xyY(white_point(f1, obs, {TristimulusMethod::Exact}));
  const xyY fs = to_xyY(white_point(f1, obs, {TristimulusMethod::Cie15Sum}));
  CHECK(std::abs(fe.y - fs.y) > 1e-4);  // the reason Auto uses the CIE's summation for 5 nm tables
}

TEST_CASE("user spectra must cover 380-780 nm; mismatched ranges are input errors", "[color][tristimulus][bad-input]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum narrow(WavelengthGrid::irregular({400, 700}), {1, 1}, Extrapolation::Error,
                        {"narrow", "", "", "n.csv"});
  CHECK_THROWS_WITH(reflectance_xyz(narrow, resolve_spectrum("D65"), obs),
                    Catch::Contains("narrow") && Catch::Contains("380-780"));
  const Spectrum ok(WavelengthGrid::irregular({380, 780}), {1, 1}, Extrapolation::Error, {"ok", "", "", "ok.csv"});
  CHECK(reflectance_xyz(ok, resolve_spectrum("D65"), obs).Y == Approx(100.0));
  CHECK_THROWS_AS(white_point(constant_spectrum(0.0), obs), InputError);
}
