// ASTM E2022 weighting factors against ASTM E308-15 Table 5, and what they are for: 10 and 20 nm
// data giving the 1 nm result.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "spectrad/color/astm_e2022.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "support/reference_data.h"

using namespace spectrad;

namespace {

Spectrum on_grid(double start, double end, double step, double (*f)(double), const char* name) {
  std::vector<double> nm, v;
  for (double l = start; l <= end + 1e-9; l += step) {
    nm.push_back(l);
    v.push_back(f(l));
  }
  return Spectrum(WavelengthGrid::irregular(nm), v, Extrapolation::Error, {name, "reflectance", "1", "test"});
}

// A smooth reflectance with structure (a sigmoid edge and a bump), 0 < r < 1.
double smooth(double l) {
  return 0.15 + 0.6 / (1.0 + std::exp(-(l - 560.0) / 18.0)) + 0.12 * std::exp(-std::pow((l - 450.0) / 25.0, 2));
}

}  // namespace

TEST_CASE("E2022 Lagrange coefficients: its published tables for a 10 nm interval", "[color][astm]") {
  // ASTM E2022 (as tabulated in colour-science's tests, LAGRANGE_COEFFICIENTS_A / _B): r = 0.1 ... 0.9.
  const double inner[9][4] = {
      {-0.0285, 0.9405, 0.1045, -0.0165}, {-0.0480, 0.8640, 0.2160, -0.0320}, {-0.0595, 0.7735, 0.3315, -0.0455},
      {-0.0640, 0.6720, 0.4480, -0.0560}, {-0.0625, 0.5625, 0.5625, -0.0625}, {-0.0560, 0.4480, 0.6720, -0.0640},
      {-0.0455, 0.3315, 0.7735, -0.0595}, {-0.0320, 0.2160, 0.8640, -0.0480}, {-0.0165, 0.1045, 0.9405, -0.0285}};
  const double boundary[9][3] = {{0.8550, 0.1900, -0.0450}, {0.7200, 0.3600, -0.0800}, {0.5950, 0.5100, -0.1050},
                                 {0.4800, 0.6400, -0.1200}, {0.3750, 0.7500, -0.1250}, {0.2800, 0.8400, -0.1200},
                                 {0.1950, 0.9100, -0.1050}, {0.1200, 0.9600, -0.0800}, {0.0550, 0.9900, -0.0450}};
  for (int i = 0; i < 9; ++i) {
    const double r = (i + 1) / 10.0;
    const auto a = astm_e2022_inner_coefficients(r);
    const auto b = astm_e2022_boundary_coefficients(r);
    for (int k = 0; k < 4; ++k) CHECK(a[k] == Approx(inner[i][k]).epsilon(0).margin(1e-12));
    for (int k = 0; k < 3; ++k) CHECK(b[k] == Approx(boundary[i][k]).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("ASTM E2022 weights reproduce ASTM E308-15 Table 5 (A 10 deg at 10 and 20 nm, D65 2 deg at 20 nm)",
          "[color][astm][validation]") {
  const auto t = test::load_reference("astm_e308_table5.csv");
  REQUIRE(t.rows.size() == 48 + 24 + 24);
  std::map<std::tuple<std::string, std::string, int>, std::vector<std::size_t>> tables;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    tables[{t.str(i, "illuminant"), t.str(i, "observer"), static_cast<int>(t.num(i, "interval_nm"))}].push_back(i);
  REQUIRE(tables.size() == 3);
  double worst = 0.0;
  for (const auto& [key, rows] : tables) {
    const auto& [ill, obs_name, step] = key;
    const double end = 360.0 + step * static_cast<double>(rows.size() - 1);
    const WavelengthGrid g = WavelengthGrid::regular(360.0, end, step);
    const Spectrum S = resolve_spectrum(ill);
    const TristimulusWeights w = TristimulusWeights::astm_e308(&S, g, observer(parse_observer(obs_name)));
    REQUIRE(w.size() == rows.size());
    CHECK(w.matrix().row(1).sum() == Approx(100.0).epsilon(1e-13));
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const std::size_t i = rows[j];
      REQUIRE(w.nodes()[j] == t.num(i, "wavelength_nm"));
      const double pub[3] = {t.num(i, "Wx"), t.num(i, "Wy"), t.num(i, "Wz")};
      for (int c = 0; c < 3; ++c) {
        const double ours = w.matrix()(c, static_cast<Eigen::Index>(j));
        INFO(ill << " " << obs_name << " " << step << " nm at " << t.num(i, "wavelength_nm") << " nm, component " << c
                 << ": ours " << ours << ", published " << pub[c]);
        // Published to 3 decimals (5e-4); A is our 1 nm table (6 digits), D65 the CIE 5 nm
        // table interpolated linearly to 1 nm, as the published weights were computed.
        CHECK(std::abs(ours - pub[c]) <= 5e-4 + 1e-9);
        worst = std::max(worst, std::abs(ours - pub[c]));
      }
    }
  }
  INFO("worst deviation " << worst);
  CHECK(worst < 5e-4);
}

TEST_CASE("ASTM weights are the 1 nm sum of the data's Lagrange interpolation, and beat linear interpolation",
          "[color][astm]") {
  const Spectrum D65 = resolve_spectrum("D65"), A = resolve_spectrum("A");
  const Observer& obs = observer(ObserverId::Cie1931_2);
  for (const Spectrum* S : {&D65, &A}) {
    const Spectrum fine = on_grid(360, 830, 1, smooth, "1 nm");
    const XYZ truth = reflectance_xyz(fine, *S, obs);  // the CIE 1 nm summation
    const XYZ white = white_point(*S, obs, {TristimulusMethod::Cie15Sum, 1.0});
    const Lab lt = to_Lab(truth, white);
    for (double step : {10.0, 20.0}) {
      const double end = step == 10.0 ? 830 : 820;
      const Spectrum coarse = on_grid(360, end, step, smooth, "coarse");
      const XYZ astm = reflectance_xyz(coarse, *S, obs, {TristimulusMethod::AstmE308});
      // The definition, written the other way round: interpolate the data to 1 nm (cubic
      // Lagrange inside, quadratic in the end intervals, E2022 Sec. 6), then sum at 1 nm.
      const auto v = coarse.values();
      const std::size_t n = v.size();
      std::vector<double> nm1, r1;
      for (int l = 360; l <= 830; ++l) {
        const double x = std::min<double>(l, end);  // beyond the last point: its value (E308 7.3)
        const auto j = std::min<std::size_t>(static_cast<std::size_t>((x - 360) / step), n - 2);
        const double t = (x - 360 - step * static_cast<double>(j)) / step;
        double r = 0.0;
        if (t == 0.0) {
          r = v[j];
        } else if (j == 0) {  // Newton form of the quadratic through points 0, 1, 2
          r = v[0] + t * (v[1] - v[0]) + t * (t - 1) / 2 * (v[2] - 2 * v[1] + v[0]);
        } else if (j == n - 2) {
          const double u = 1.0 - t;  // from the right end
          r = v[n - 1] + u * (v[n - 2] - v[n - 1]) + u * (u - 1) / 2 * (v[n - 3] - 2 * v[n - 2] + v[n - 1]);
        } else {  // Newton form of the cubic through j-1 .. j+2, s = t + 1 from j-1
          const double s = t + 1, d1 = v[j] - v[j - 1], d2 = v[j + 1] - 2 * v[j] + v[j - 1],
                       d3 = v[j + 2] - 3 * v[j + 1] + 3 * v[j] - v[j - 1];
          r = v[j - 1] + s * d1 + s * (s - 1) / 2 * d2 + s * (s - 1) * (s - 2) / 6 * d3;
        }
        nm1.push_back(l);
        r1.push_back(r);
      }
      const Spectrum interpolated(WavelengthGrid::irregular(nm1), r1, Extrapolation::Error,
                                  {"interp", "reflectance", "1", "test"});
      const XYZ def = reflectance_xyz(interpolated, *S, obs);
      INFO(S->name() << " " << step << " nm");
      CHECK(astm.X == Approx(def.X).epsilon(1e-12));
      CHECK(astm.Y == Approx(def.Y).epsilon(1e-12));
      CHECK(astm.Z == Approx(def.Z).epsilon(1e-12));
      // Against the truth: better than linear interpolation of the same data (the default).
      const double de = delta_e_2000(lt, to_Lab(astm, white));
      const double lin = delta_e_2000(lt, to_Lab(reflectance_xyz(coarse, *S, obs), white));
      INFO("Delta E2000 to the 1 nm truth: astm-e308 " << de << ", linear " << lin);
      CHECK(de < lin);
      if (step == 10.0) CHECK(de < 0.01);
    }
  }
}

TEST_CASE("ASTM weights: a limited range adds the outside to its ends; bandpass keeps the white", "[color][astm]") {
  const Spectrum D65 = resolve_spectrum("D65");
  const Observer& obs = observer(ObserverId::Cie1964_10);
  // A flat 380-730 nm instrument reading: Y = 50 exactly, at the white's chromaticity, with or
  // without the bandpass correction (its rows sum to 1).
  const Spectrum grey = on_grid(
      380, 730, 10, [](double) { return 0.5; }, "grey");
  const XYZ w = white_point(D65, obs, {TristimulusMethod::AstmE308});
  for (bool bandpass : {false, true}) {
    TristimulusOptions o{TristimulusMethod::AstmE308};
    o.bandpass = bandpass;
    const XYZ g = reflectance_xyz(grey, D65, obs, o);
    CHECK(g.Y == Approx(50.0).epsilon(1e-13));
    CHECK(g.X == Approx(0.5 * w.X).epsilon(1e-13));
    CHECK(g.Z == Approx(0.5 * w.Z).epsilon(1e-13));
  }
  // The correction is C^T W: applied to data R it equals the plain weights applied to C R.
  const Spectrum r = on_grid(380, 730, 10, smooth, "r");
  std::vector<double> corrected(r.values().begin(), r.values().end());
  const auto v = r.values();
  const std::size_t n = v.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double a = kAstmBandpassA;
    if (j == 0)
      corrected[j] = (1 + a) * v[0] - a * v[1];
    else if (j + 1 == n)
      corrected[j] = (1 + a) * v[n - 1] - a * v[n - 2];
    else
      corrected[j] = (1 + 2 * a) * v[j] - a * (v[j - 1] + v[j + 1]);
  }
  const Spectrum rc(r.grid(), corrected, Extrapolation::Error, r.info());
  TristimulusOptions bp{TristimulusMethod::AstmE308};
  bp.bandpass = true;
  const XYZ x1 = reflectance_xyz(r, D65, obs, bp), x2 = reflectance_xyz(rc, D65, obs, {TristimulusMethod::AstmE308});
  CHECK(x1.X == Approx(x2.X).epsilon(1e-13));
  CHECK(x1.Y == Approx(x2.Y).epsilon(1e-13));
  CHECK(x1.Z == Approx(x2.Z).epsilon(1e-13));
  // Bad grids are input errors.
  const Spectrum irregular(WavelengthGrid::irregular({380, 390, 405, 420}), {1, 1, 1, 1}, Extrapolation::Error,
                           {"irr", "reflectance", "1", "test"});
  CHECK_THROWS_AS(reflectance_xyz(irregular, D65, obs, {TristimulusMethod::AstmE308}), InputError);
  CHECK_THROWS_AS(reflectance_xyz(constant_spectrum(0.5), D65, obs, {TristimulusMethod::AstmE308}), InputError);
}
