#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"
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
    // F10 included: from the CIE's own table (spectra/cie15_fl.csv) it is x = 0.34579;
    // colord's table, with two transcription errors, gave 0.34608 (cie_tables_test.cpp).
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

TEST_CASE("a 1 nm perfect diffuser is the white under every catalogue illuminant (auto: one method for both)",
          "[color][tristimulus]") {
  // Issue 13: Auto used to resolve the method separately for the sample (1 nm: exact) and the
  // white (5 nm: CIE summation), giving Y = 99.944 and Delta E 0.37 under F11. Issue 17: a
  // 1 nm sample makes it the 1 nm summation for both; an off-lattice one, exact for both.
  const auto flat = [](double offset, const char* name) {
    std::vector<double> nm, ones;
    for (int x = 360; x < 830; ++x) {
      nm.push_back(x + offset);
      ones.push_back(1.0);
    }
    return Spectrum(WavelengthGrid::irregular(nm), ones, Extrapolation::Clamp, {name, "reflectance", "1", "test"});
  };
  std::vector<std::string> names = {"A", "C", "D50", "D55", "D65", "D75", "E"};
  for (int i = 1; i <= 12; ++i) names.push_back("F" + std::to_string(i));
  for (const auto& [white1, expected] : {std::pair{flat(0.0, "white 1 nm"), TristimulusMethod::Cie15Sum},
                                         std::pair{flat(0.5, "white off-lattice"), TristimulusMethod::Exact}})
    for (const ObserverId id : all_observers())
      for (const auto& name : names) {
        const Observer& obs = observer(id);
        const Spectrum S = resolve_spectrum(name);
        const TristimulusWeights w = TristimulusWeights::reflectance(S, {&white1}, obs);
        const XYZ c = w.apply(white1), wp = w.white();
        INFO(name << " " << obs.name << " " << white1.name() << ": Y = " << c.Y << " (" << to_string(w.method())
                  << ")");
        CHECK(w.method() == expected);  // the 1 nm sample decides for both
        CHECK(c.Y == Approx(100.0).epsilon(1e-13));
        CHECK(std::abs(c.X - wp.X) < 1e-12 * wp.X);
        CHECK(std::abs(c.Z - wp.Z) < 1e-12 * std::max(wp.Z, 1.0));
        // The convenience function resolves for both too.
        CHECK(reflectance_xyz(white1, S, obs).Y == Approx(100.0).epsilon(1e-13));
      }
}

TEST_CASE("tristimulus weights: exact rules integrate products of the spectra they were built for exactly",
          "[color][tristimulus]") {
  // Reference: integrate_product (spectrum/integrate.h, itself checked against closed forms in
  // tests/spectrum/integrate_test.cpp) of the sample, the illuminant and each CMF.
  const Observer& obs = observer(ObserverId::Cie1931_2);
  std::vector<double> nm, v;
  for (double x = 360.0; x <= 830.0; x += 1.7) {
    nm.push_back(x);
    v.push_back(0.5 + 0.4 * std::sin(x / 37.0));
  }
  const Spectrum R(WavelengthGrid::irregular(nm), v, Extrapolation::Clamp, {"wavy", "reflectance", "1", "test"});
  const Spectrum S = resolve_spectrum("F11");
  const TristimulusWeights w = TristimulusWeights::reflectance(S, {&R}, obs);
  REQUIRE(w.method() == TristimulusMethod::Exact);
  const Spectrum* fy[] = {&S, &obs.y};
  const double k = 100.0 / integrate_product(fy, 360.0, 830.0);
  const Spectrum* fx[] = {&R, &S, &obs.x};
  const Spectrum* fz[] = {&R, &S, &obs.z};
  const XYZ c = w.apply(R);
  CHECK(c.X == Approx(k * integrate_product(fx, 360.0, 830.0)).epsilon(1e-12));
  CHECK(c.Z == Approx(k * integrate_product(fz, 360.0, 830.0)).epsilon(1e-12));
  // Binned integrals add up to the whole (the bands of the renderer, the plan's bins).
  const std::vector<XYZ> bins = binned_tristimulus(&S, obs, 400.0, 700.0, 37);
  double sum = 0.0;
  for (const XYZ& b : bins) sum += b.Y;
  const Spectrum* fs[] = {&S, &obs.y};
  CHECK(sum == Approx(integrate_product(fs, 400.0, 700.0)).epsilon(1e-12));
}
