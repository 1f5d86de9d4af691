// Jakob-Hanika sigmoid tables (color/sigmoid.h). Truths used: the flat spectrum of a grey
// (exact by construction, no table), the round trip through the RGB model computed by an
// independent path (color/rgb_model.h: the library's exact integration of the spectrum, not
// the fit's 1 nm trapezoid), the per-colour fit (a different solver path: continuation from
// grey), a fresh fit of table chains against the embedded table, and the stated tail bound.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/error.h"

using namespace spectrad;

namespace {

constexpr RgbSpace kSpaces[] = {RgbSpace::LinRec709, RgbSpace::AcesCg, RgbSpace::LinRec2020, RgbSpace::LinP3D65};

// CIEDE2000 between two linear RGB reflectances of `space`, CIELAB white = the perfect diffuser.
double de2000(const Eigen::Vector3d& a, const Eigen::Vector3d& b, RgbSpace space) {
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(space);
  auto xyz = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d x = N * v;
    return XYZ{x.x(), x.y(), x.z()};
  };
  const XYZ w = xyz(Eigen::Vector3d::Ones());
  return delta_e_2000(to_Lab(xyz(a), w), to_Lab(xyz(b), w));
}

}  // namespace

TEST_CASE("sigmoid tables: greys are exactly flat, in the table and in the fit", "[sigmoid]") {
  for (const RgbSpace sp : kSpaces) {
    const SigmoidTable& t = SigmoidTable::builtin(sp);
    for (const double g : {0.0, 1e-6, 0.18, 0.5, 0.999999, 1.0}) {
      const Eigen::Vector3d grey = Eigen::Vector3d::Constant(g);
      for (const SigmoidPolynomial& s : {t.lookup(grey), SigmoidModel::of(sp).fit(grey).spectrum}) {
        for (double nm = 360; nm <= 830; nm += 7.3) REQUIRE(s(nm) == g);
        CHECK(rgb_model_reflectance(s.spectrum(), sp).isApprox(grey, 1e-12));
      }
    }
    // (1, 1, 1) is white in every space, not tinted (pbrt-v4 #54).
    const Eigen::Vector3d w = rgb_model_reflectance(t.lookup(Eigen::Vector3d::Ones()).spectrum(), sp);
    CHECK((w - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("sigmoid tables: the round trip over a dense grid of reachable colours", "[sigmoid]") {
  // A colour is reachable when the per-colour fit reproduces it in the library's own exact
  // integration (color/rgb_model.h) to Delta E2000 1e-4: the sigmoid family cannot reach a
  // channel of exactly 0 with the others apart beyond its limit, nor the wide gamuts'
  // saturated corners, which lie outside every reflectance's colour.
  constexpr int kSteps = 12;
  for (const RgbSpace sp : kSpaces) {
    const SigmoidTable& t = SigmoidTable::builtin(sp);
    const SigmoidModel& m = SigmoidModel::of(sp);
    double worst = 0, worst_raw = 0, worst_fit_agreement = 0;
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    int reachable = 0, total = 0;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; j <= kSteps; ++j)
        for (int k = 0; k <= kSteps; ++k) {
          const Eigen::Vector3d rgb(i / double(kSteps), j / double(kSteps), k / double(kSteps));
          ++total;
          const SigmoidModel::Fit f = m.fit(rgb);
          const Eigen::Vector3d fit_back = rgb_model_reflectance(f.spectrum.spectrum(), sp);
          if (!(de2000(rgb, fit_back, sp) < 1e-4)) continue;
          ++reachable;
          const Eigen::Vector3d back = rgb_model_reflectance(t.upsample(rgb).spectrum.spectrum(), sp);
          const double de = de2000(rgb, back, sp);
          if (de > worst) {
            worst = de;
            where = rgb;
          }
          worst_raw = std::max(worst_raw, de2000(rgb, m.rgb(t.lookup(rgb)), sp));
          // The table against the per-colour fit, in the renderer's currency: the RGB model's value.
          worst_fit_agreement = std::max(worst_fit_agreement, (back - fit_back).cwiseAbs().maxCoeff());
        }
    INFO(to_string(sp) << ": " << reachable << " of " << total << " grid colours reachable; worst Delta E2000 " << worst
                       << " at (" << where.transpose() << "); table vs fit " << worst_fit_agreement
                       << "; unpolished lookup " << worst_raw);
    CHECK(reachable > total * 2 / 3);  // ACEScg: 72 %; the D65 spaces more
    CHECK(worst < 1e-3);
    CHECK(worst_fit_agreement < 1e-4);
    // The polish is needed: the interpolated coefficients alone are far off somewhere.
    CHECK(worst_raw > 1e-2);
  }
}

TEST_CASE("sigmoid tables: the table holds what a fresh fit of its chains gives", "[sigmoid]") {
  // Regenerate a slice (chains of every largest channel, at the grid's corners and inside)
  // and compare with the embedded table: a stale or corrupt table fails here.
  for (const RgbSpace sp : kSpaces) {
    const SigmoidTable& t = SigmoidTable::builtin(sp);
    const int res = t.resolution();
    REQUIRE(res == SigmoidTable::kDefaultResolution);
    for (int k = 0; k < res; ++k) CHECK(t.z_node(k) == Approx(sigmoid_table_z(k / (res - 1.0))).epsilon(1e-7));
    for (int l = 0; l < 3; ++l)
      for (const auto& [j, i] : {std::pair{0, 0}, std::pair{res - 1, res - 1}, std::pair{17, 40}, std::pair{63, 5}}) {
        const auto chain = SigmoidTable::fit_chain(sp, res, l, j, i);
        for (int k = 0; k < res; ++k) {
          const auto stored = t.at(l, k, j, i);
          for (int c = 0; c < 3; ++c) {
            INFO(to_string(sp) << " l " << l << " k " << k << " j " << j << " i " << i << " c" << c);
            CHECK(stored[c] == Approx(chain[k][c]).epsilon(1e-5).margin(1e-5));
          }
        }
      }
  }
}

TEST_CASE("sigmoid tables: the tail above 760 nm never exceeds the largest channel", "[sigmoid]") {
  // pbrt-v4 #82's colour, and a scan of dark saturated colours (the worst case: one or two
  // channels at or near 0, the largest small).
  std::vector<Eigen::Vector3d> colours{{1.0678071e-4, 0.0, 1.0491596e-5}};
  for (const double a : {1e-4, 1e-3, 0.01, 0.05})
    for (const double b : {0.0, 0.1, 0.5})
      for (const double c : {0.0, 0.05})
        for (int l = 0; l < 3; ++l) {
          Eigen::Vector3d v;
          v[l] = a;
          v[(l + 1) % 3] = b * a;
          v[(l + 2) % 3] = c * a;
          colours.push_back(v);
        }
  bool unbounded_somewhere = false;
  for (const RgbSpace sp : kSpaces)
    for (const Eigen::Vector3d& rgb : colours) {
      const SigmoidModel::Fit f = SigmoidTable::builtin(sp).upsample(rgb);
      const SigmoidPolynomial& s = f.spectrum;
      for (double nm = 760.5; nm <= 830; nm += 0.5) {
        INFO(to_string(sp) << " rgb " << rgb.transpose() << " at " << nm << " nm");
        REQUIRE(s(nm) <= rgb.maxCoeff());
        // Without the rule the sigmoid itself goes far above the colour there.
        const double t = (nm - 360.0) / 470.0;
        if (sigmoid((s.c.x() * t + s.c.y()) * t + s.c.z()) > 10 * rgb.maxCoeff() + 0.01) unbounded_somewhere = true;
      }
    }
  CHECK(unbounded_somewhere);
}

TEST_CASE("sigmoid tables: the binary form is checked when read", "[sigmoid]") {
  const SigmoidTable& t = SigmoidTable::builtin(RgbSpace::LinRec709);
  const std::string bytes = t.serialize();
  const SigmoidTable back = SigmoidTable::parse(bytes, "t.sigmoid");
  CHECK(back.resolution() == t.resolution());
  CHECK(back.at(1, 30, 20, 10) == t.at(1, 30, 20, 10));
  CHECK_THROWS_WITH(SigmoidTable::parse("not a table", "t.sigmoid"),
                    Catch::Contains("t.sigmoid") && Catch::Contains("header"));
  CHECK_THROWS_WITH(SigmoidTable::parse(bytes.substr(0, bytes.size() - 4), "t.sigmoid"), Catch::Contains("size"));
  std::string nan = bytes;
  const float q = std::nanf("");
  std::memcpy(nan.data() + nan.size() - 4, &q, 4);
  CHECK_THROWS_WITH(SigmoidTable::parse(nan, "t.sigmoid"), Catch::Contains("coefficients"));
  std::string space = bytes;
  space[24] = 'x';
  CHECK_THROWS_WITH(SigmoidTable::parse(space, "t.sigmoid"), Catch::Contains("space"));
}

TEST_CASE("sigmoid: the batch evaluation equals the pointwise one, tail rule and ends included", "[color][sigmoid]") {
  // accumulate() is operator() inlined over many wavelengths (the texture's lookups).
  std::vector<double> nm;
  for (double l = 300; l <= 900; l += 7.3) nm.push_back(l);
  for (const Eigen::Vector3d& c :
       {Eigen::Vector3d(-20, 18, -3), Eigen::Vector3d(50, -40, 5), Eigen::Vector3d(0, 0, 1e200)}) {
    SigmoidPolynomial s;
    s.c = c;
    s.tail_cap = 0.3;
    std::vector<double> out(nm.size(), 1.0), w(nm.size());
    for (std::size_t j = 0; j < nm.size(); ++j) w[j] = 0.5 + 0.01 * static_cast<double>(j);
    s.accumulate(nm.data(), nm.size(), 2.0, out.data(), w.data());
    for (std::size_t j = 0; j < nm.size(); ++j) CHECK(out[j] == Approx(1.0 + 2.0 * w[j] * s(nm[j])).epsilon(1e-14));
  }
  const SigmoidPolynomial g = SigmoidPolynomial::constant(0.4);
  std::vector<double> out(nm.size(), 0.0);
  g.accumulate(nm.data(), nm.size(), 1.0, out.data());
  for (const double v : out) CHECK(v == 0.4);
}
