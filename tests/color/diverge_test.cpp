#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "spectrad/color/color_space.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad;

namespace {
DivergeOptions options(std::vector<Spectrum> illum, std::vector<Spectrum> samples,
                       RgbSpace space = RgbSpace::LinRec709) {
  DivergeOptions o;
  o.illuminants = std::move(illum);
  o.samples = std::move(samples);
  o.space = space;
  return o;
}
}  // namespace

TEST_CASE("under the working space's reference white the RGB model is exact", "[diverge]") {
  // rho (x) e with e = the reference white's RGB reproduces N^-1 XYZ_true identically.
  const DivergeReport r = diverge(options({resolve_spectrum("D65")}, default_diverge_samples()));
  REQUIRE(r.rows.size() == 14);
  for (const auto& row : r.rows) CHECK(row.delta_e2000 == Approx(0.0).epsilon(0).margin(1e-9));
  const DivergeReport b = diverge(options({resolve_spectrum("D65")}, default_diverge_samples(), RgbSpace::LinRec2020));
  for (const auto& row : b.rows) CHECK(row.delta_e2000 == Approx(0.0).epsilon(0).margin(1e-9));
  // ACEScg's reference white is CIE daylight at 6000 K nominal (the ACES white).
  const Spectrum d60 = daylight_spectrum(6000.0 * constants::kC2Cie / constants::kC2Daylight1967, true);
  const DivergeReport a = diverge(options({d60}, default_diverge_samples(), RgbSpace::AcesCg));
  CHECK(a.reference_white == "D60");
  for (const auto& row : a.rows) CHECK(row.delta_e2000 == Approx(0.0).epsilon(0).margin(1e-9));
}

TEST_CASE("spectrally flat reflectances never diverge, under any light", "[diverge]") {
  const DivergeReport r =
      diverge(options({resolve_spectrum("A"), resolve_spectrum("F11"), blackbody_spectrum(1800)},
                      {constant_spectrum(1.0, {"white", "", "", ""}), constant_spectrum(0.3, {"grey", "", "", ""})}));
  for (const auto& row : r.rows) {
    CHECK(row.delta_e2000 == Approx(0.0).epsilon(0).margin(1e-9));
    CHECK(row.lab_spectral.a == Approx(0.0).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("coloured samples diverge under lights away from the reference white", "[diverge]") {
  const DivergeReport r = diverge(options(default_diverge_illuminants(), default_diverge_samples()));
  REQUIRE(r.by_illuminant.size() == 5);
  CHECK(r.by_illuminant[0].first == "D65");
  CHECK(r.by_illuminant[0].second.max < 1e-9);
  for (std::size_t i = 1; i < 5; ++i) CHECK(r.by_illuminant[i].second.mean > 0.5);
  // The line spectrum F11 and the warm A diverge more than the broadband daylight
  // simulator F7 (CIE 15: F7 is the D65 simulator).
  double f7 = 0, f11 = 0, a = 0;
  for (const auto& [n, s] : r.by_illuminant) {
    if (n == "F7") f7 = s.mean;
    if (n == "F11") f11 = s.mean;
    if (n == "A") a = s.mean;
  }
  CHECK(f11 > f7);
  CHECK(a > f7);
  CHECK(r.overall.max >= r.by_illuminant[1].second.max);
}

TEST_CASE("the RGB model follows its documented definition", "[diverge]") {
  // docs/conventions.md: rho = N^-1 XYZ(R under D65) / N^-1 XYZ(white under D65),
  // e = N^-1 XYZ(S) / Y(S), XYZ_rgb = N (rho (x) e); truth = XYZ(R under S) / 100.
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum A = resolve_spectrum("A"), D65 = resolve_spectrum("D65"), R = resolve_spectrum("TCS09");
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(RgbSpace::LinRec709), Ni = N.inverse();
  auto v = [](const XYZ& c) -> Eigen::Vector3d { return Eigen::Vector3d(c.X, c.Y, c.Z) / 100.0; };
  const Eigen::Vector3d rho = (Ni * v(reflectance_xyz(R, D65, obs))).cwiseQuotient(Ni * v(white_point(D65, obs)));
  const Eigen::Vector3d e = Ni * v(white_point(A, obs));
  const Eigen::Vector3d expect = N * rho.cwiseProduct(e);
  const DivergeReport r = diverge(options({A}, {R}));
  const auto& row = r.rows.at(0);
  CHECK(row.xyz_rgb.X == Approx(expect[0]).epsilon(1e-12));
  CHECK(row.xyz_rgb.Y == Approx(expect[1]).epsilon(1e-12));
  CHECK(row.xyz_rgb.Z == Approx(expect[2]).epsilon(1e-12));
  CHECK(row.xyz_spectral.Y == Approx(reflectance_xyz(R, A, obs).Y / 100.0).epsilon(1e-12));
  CHECK(row.delta_e2000 > 1.0);  // TCS09 (strong red) under A: the model is visibly off
}

TEST_CASE("a flat reflectance tabulated at 1 nm does not diverge under any default light", "[diverge]") {
  // The white of CIELAB, the sample and the light's RGB-model colour come from one set of
  // tristimulus weights, so the quadrature convention cannot pose as a model difference.
  std::vector<double> nm, v;
  for (int x = 360; x <= 830; ++x) {
    nm.push_back(x);
    v.push_back(0.37);
  }
  const Spectrum flat(WavelengthGrid::irregular(nm), v, Extrapolation::Clamp,
                      {"flat 1 nm", "reflectance", "1", "test"});
  const DivergeReport r = diverge(options(default_diverge_illuminants(), {flat}));
  REQUIRE(r.rows.size() == 5);
  for (const auto& row : r.rows) {
    INFO(row.illuminant << ": " << row.delta_e2000);
    CHECK(row.delta_e2000 < 1e-9);
  }
}
