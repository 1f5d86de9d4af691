// The CIE tables of spectra/ against colord-data's (both ways: where they must agree they do,
// and colord's known differences are found exactly where they are, so a colord update cannot
// change results silently), and the published values they must reproduce.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/cri.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/spectrum/catalog.h"
#include "support/reference_data.h"

using namespace spectrad;

namespace {

std::vector<Spectrum> colord(const char* table, const char* quantity) {
  return cgats_spectra(embedded_table(table), Extrapolation::Clamp, {"", quantity, "1", ""});
}

// The value of a tabulated spectrum at one of its knots (no interpolation).
double knot(const Spectrum& s, double nm) {
  const auto g = s.grid().nm();
  for (std::size_t i = 0; i < g.size(); ++i)
    if (std::abs(g[i] - nm) < 1e-9) return s.values()[i];
  FAIL("no knot at " << nm << " nm in " << s.name());
  return 0.0;
}

}  // namespace

TEST_CASE("colord's 5 nm colour-matching tables are the CIE 1 nm tables' 5 nm points, exactly",
          "[cie-tables][observer][validation]") {
  const std::pair<const char*, ObserverId> pairs[] = {{"cmf/CIE1931-2deg-XYZ", ObserverId::Cie1931_2},
                                                      {"cmf/CIE1964-10deg-XYZ", ObserverId::Cie1964_10}};
  for (const auto& [table, id] : pairs) {
    const auto c = colord(table, "colour-matching function");
    REQUIRE(c.size() == 3);
    const Observer& o = observer(id);
    REQUIRE(o.y.grid().is_regular());
    CHECK(o.y.grid().step() == 1.0);
    CHECK(o.min_nm() == 360.0);
    CHECK(o.max_nm() == 830.0);
    const Spectrum* mine[] = {&o.x, &o.y, &o.z};
    int compared = 0;
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < c[k].grid().size(); ++i) {
        const double nm = c[k].grid()[i];
        INFO(table << " component " << k << " at " << nm << " nm");
        CHECK(knot(*mine[k], nm) == c[k].values()[i]);
        ++compared;
      }
    CHECK(compared == 3 * 95);
  }
}

TEST_CASE("colord's F1-F12 are the CIE table / 100 except at its six known transcription errors",
          "[cie-tables][catalog][validation]") {
  // colord-data value, CIE 15:2004 Table T.6 value (the latter also in colour-science and luxpy).
  const std::map<std::pair<int, int>, std::pair<double, double>> known = {
      {{5, 690}, {1.43, 1.48}},  {{6, 625}, {8.96, 8.95}},  {{9, 530}, {10.76, 10.78}},
      {{10, 385}, {0.63, 0.80}}, {{10, 605}, {8.81, 8.31}}, {{12, 390}, {0.45, 0.40}}};
  std::set<std::pair<int, int>> found;
  for (int n = 1; n <= 12; ++n) {
    const std::string name = "F" + std::to_string(n);
    const Spectrum cie = resolve_spectrum(name);
    const auto c = colord(("illuminant/CIE-" + name).c_str(), "relative spectral power");
    REQUIRE(c.size() == 1);
    REQUIRE(c[0].grid().size() == 81);
    REQUIRE(cie.grid().size() == 81);
    for (std::size_t i = 0; i < 81; ++i) {
      const double nm = c[0].grid()[i], ours = knot(cie, nm), theirs = 100.0 * c[0].values()[i];
      if (std::abs(ours - theirs) > 1e-9) {
        found.insert({n, static_cast<int>(nm)});
        const auto k = known.find({n, static_cast<int>(nm)});
        INFO(name << " at " << nm << " nm: colord " << theirs << ", CIE " << ours);
        REQUIRE(k != known.end());
        CHECK(theirs == Approx(k->second.first).epsilon(1e-12));
        CHECK(ours == Approx(k->second.second).epsilon(1e-12));
      }
    }
  }
  CHECK(found.size() == known.size());
  // FL1..FL12 are the CIE 15:2018 names of the same tables.
  CHECK(resolve_spectrum("FL10").name() == "F10");
  CHECK(knot(resolve_spectrum("FL10"), 605.0) == 8.31);
}

TEST_CASE("colord's TCS01-TCS14 are the CIE 13.3 values rounded to 2 decimals (TCS09 unrounded)",
          "[cie-tables][catalog][validation]") {
  const auto c = colord("ref/CIE-TCS", "reflectance");
  REQUIRE(c.size() == 15);
  const auto& tcs = cie_test_colour_samples();
  REQUIRE(tcs.size() == 15);
  for (int k = 0; k < 14; ++k) {
    INFO(tcs[k].name());
    REQUIRE(tcs[k].name() == c[k].name());
    REQUIRE(tcs[k].grid().size() == 95);  // 360-830 nm at 5 nm
    int differ = 0;
    for (std::size_t i = 0; i < 95; ++i) {
      const double ours = tcs[k].values()[i], theirs = c[k].values()[i];
      CHECK(std::abs(1000.0 * ours - std::round(1000.0 * ours)) < 1e-9);  // the CIE's 3 decimals
      if (k == 8) {
        CHECK(ours == theirs);
      } else {
        CHECK(std::abs(100.0 * theirs - std::round(100.0 * theirs)) < 1e-9);  // colord: 2 decimals
        CHECK(std::abs(ours - theirs) <= 0.005 + 1e-12);
      }
      differ += ours != theirs;
    }
    if (k != 8) CHECK(differ > 70);  // at least 74 of 95 samples per colour are rounded
  }
  // TCS15 (not CIE 13.3) is colord's.
  CHECK(tcs[14].name() == "TCS15");
  CHECK(tcs[14].values()[40] == c[14].values()[40]);
}

TEST_CASE("what colord's rounding of the test colours costs: the figures colour-science gives",
          "[cie-tables][validation]") {
  // Issue 17 measured, with colour-science 0.4.6 on the same two tables, the largest CIEDE2000
  // between colord's and the CIE's TCS01-14: 0.71 under D65, 0.94 under A, 1.16 under F11.
  const auto c = colord("ref/CIE-TCS", "reflectance");
  const auto& tcs = cie_test_colour_samples();
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const std::pair<const char*, double> expected[] = {{"D65", 0.71}, {"A", 0.94}, {"F11", 1.16}};
  for (const auto& [name, de] : expected) {
    const Spectrum S = resolve_spectrum(name);
    double worst = 0.0;
    for (int k = 0; k < 14; ++k) {
      const XYZ w = white_point(S, obs);
      const double d =
          delta_e_2000(to_Lab(reflectance_xyz(c[k], S, obs), w), to_Lab(reflectance_xyz(tcs[k], S, obs), w));
      worst = std::max(worst, d);
    }
    INFO(name << ": worst Delta E2000 " << worst);
    CHECK(worst == Approx(de).epsilon(0).margin(0.005));  // the 2 decimals
  }
}

TEST_CASE("the 1 nm observers reproduce the CIE's 1 nm summation exactly", "[cie-tables][observer][validation]") {
  // CIE 15:2004 Sec. 7.1: X = k sum S(l) R(l) x-bar(l) dl at 1 nm, k = 100 / sum S y-bar dl.
  // A 1 nm reflectance (a smooth ramp) under illuminant A (a 1 nm table): the sum written
  // out over the tables' knots, against the library.
  std::vector<double> nm, r;
  for (int l = 360; l <= 830; ++l) {
    nm.push_back(l);
    r.push_back(0.2 + 0.6 * (l - 360) / 470.0 + 0.05 * std::sin(l / 17.0));
  }
  const Spectrum R(WavelengthGrid::irregular(nm), r, Extrapolation::Error, {"ramp", "reflectance", "1", "test"});
  const Spectrum A = resolve_spectrum("A");
  for (const ObserverId id : {ObserverId::Cie1931_2, ObserverId::Cie1964_10}) {
    const Observer& o = observer(id);
    double X = 0, Y = 0, Z = 0, N = 0;
    for (std::size_t i = 0; i < nm.size(); ++i) {
      const double s = knot(A, nm[i]);
      X += s * r[i] * knot(o.x, nm[i]);
      Y += s * r[i] * knot(o.y, nm[i]);
      Z += s * r[i] * knot(o.z, nm[i]);
      N += s * knot(o.y, nm[i]);
    }
    const XYZ got = reflectance_xyz(R, A, o);
    INFO(o.name);
    CHECK(got.X == Approx(100.0 * X / N).epsilon(1e-14));
    CHECK(got.Y == Approx(100.0 * Y / N).epsilon(1e-14));
    CHECK(got.Z == Approx(100.0 * Z / N).epsilon(1e-14));
    CHECK(summation_step(std::initializer_list<const Spectrum*>{&A, &R}, o) == 1.0);
  }
}

TEST_CASE("F1-F12 from the CIE table: F10's published chromaticity is reproduced", "[cie-tables][validation]") {
  // CIE 15:2004 Table T.7: F10 x, y = 0.3458, 0.3588, 5000 K (colord's table gave 0.34608).
  const xyY p = to_xyY(white_point(resolve_spectrum("F10"), observer(ObserverId::Cie1931_2)));
  CHECK(p.x == Approx(0.3458).epsilon(0).margin(5e-5));  // the table's 4 decimals
  CHECK(p.y == Approx(0.3588).epsilon(0).margin(5e-5));
  // ...and from colord's table, the 2.9e-4 discrepancy docs/validation.md used to report.
  const auto c = colord("illuminant/CIE-F10", "relative spectral power");
  const xyY q = to_xyY(white_point(c.at(0), observer(ObserverId::Cie1931_2)));
  CHECK(q.x - 0.3458 > 2.5e-4);
}

TEST_CASE("the CIE 15:2018 illuminants: names and published chromaticities", "[cie-tables][validation]") {
  const auto t = test::load_reference("cie15_2018_illuminants.csv");
  REQUIRE(t.rows.size() == 29);
  const auto names = builtin_spectrum_names();
  const Observer& obs = observer(ObserverId::Cie1931_2);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string name = t.str(i, "illuminant");
    const Spectrum s = resolve_spectrum(name);
    CHECK(s.name() == name);
    CHECK(std::count(names.begin(), names.end(), name) == 1);
    CHECK(s.grid().front() == 380.0);
    CHECK(s.grid().back() == 780.0);
    const xyY p = to_xyY(white_point(s, obs));
    INFO(name << ": x = " << p.x << ", y = " << p.y);
    // Published to 4 decimals (5e-5), computed by the CIE with settings the table does not
    // state: its 380-780 nm range instead of the catalogue's extension to 360-830 nm by end
    // values moves the chromaticities by up to 2.7e-5 (FL3.15), as for the F series
    // (tristimulus_test.cpp): 8e-5. Measured: 7.3e-5 (FL3.15 y), 5.2e-5 over 380-780 nm.
    CHECK(p.x == Approx(t.num(i, "x")).epsilon(0).margin(8e-5));
    CHECK(p.y == Approx(t.num(i, "y")).epsilon(0).margin(8e-5));
  }
}

TEST_CASE("the CIE 2015 observers: 390-830 nm at 1 nm, equal-energy white at (1/3, 1/3)",
          "[cie-tables][observer][validation]") {
  for (const ObserverId id : {ObserverId::Cie2015_2, ObserverId::Cie2015_10}) {
    const Observer& o = observer(id);
    INFO(o.name);
    CHECK(parse_observer(o.name) == id);
    CHECK(o.min_nm() == 390.0);
    CHECK(o.max_nm() == 830.0);
    CHECK(o.y.grid().step() == 1.0);
    // CIE 170-2:2015 chooses the XYZ functions so that the sums of x-bar, y-bar, z-bar over
    // the 1 nm table are equal: the equal-energy spectrum, tabulated at 1 nm, sits at
    // x = y = 1/3 (to the tables' 7 significant digits).
    std::vector<double> nm1, one;
    for (int l = 390; l <= 830; ++l) {
      nm1.push_back(l);
      one.push_back(1.0);
    }
    const Spectrum E1(WavelengthGrid::irregular(nm1), one, Extrapolation::Error, {"E 1 nm", "1", "1", "test"});
    const xyY e = to_xyY(white_point(E1, o));
    CHECK(e.x == Approx(1.0 / 3.0).epsilon(0).margin(2e-6));
    CHECK(e.y == Approx(1.0 / 3.0).epsilon(0).margin(2e-6));
    // Colorimetry within the table: a 380-780 nm measurement is enough (390-780 nm needed).
    std::vector<double> nm, v;
    for (int l = 390; l <= 780; l += 5) {
      nm.push_back(l);
      v.push_back(0.5);
    }
    const Spectrum R(WavelengthGrid::irregular(nm), v, Extrapolation::Error, {"grey", "reflectance", "1", "test"});
    CHECK(reflectance_xyz(R, resolve_spectrum("D65"), o).Y == Approx(50.0).epsilon(1e-12));
  }
  CHECK_THROWS_AS(parse_observer("cie2015"), InputError);
}
