#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/color/adaptation.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/error.h"

using namespace spectrad;

namespace {
XYZ white(double x, double y) { return to_XYZ(xyY{x, y, 1.0}); }
}  // namespace

TEST_CASE("adaptation maps the source white to the destination white", "[color][adaptation]") {
  const XYZ a = white(0.44758, 0.40745), d65 = white(0.31272, 0.32903);
  for (auto m : {AdaptationMethod::VonKries, AdaptationMethod::Bradford, AdaptationMethod::Cat02}) {
    const XYZ r = adapt(a, m, a, d65);
    CHECK(r.X == Approx(d65.X).epsilon(1e-12));
    CHECK(r.Y == Approx(d65.Y).epsilon(1e-12));
    CHECK(r.Z == Approx(d65.Z).epsilon(1e-12));
    const Eigen::Matrix3d I = adaptation_matrix(m, d65, d65);
    CHECK((I - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  }
}

TEST_CASE("Bradford D65 -> D50 matches Lindbloom's published matrix", "[color][adaptation][validation]") {
  // B. Lindbloom, "Chromatic Adaptation" (brucelindbloom.com), Bradford, D65 -> D50,
  // with whites X,Z = 0.95047, 1.08883 and 0.96422, 0.82521; 7 decimals published.
  const Eigen::Matrix3d M =
      adaptation_matrix(AdaptationMethod::Bradford, XYZ{0.95047, 1.0, 1.08883}, XYZ{0.96422, 1.0, 0.82521});
  Eigen::Matrix3d ref;
  ref << 1.0478112, 0.0228866, -0.0501270, 0.0295424, 0.9904844, -0.0170491, -0.0092345, 0.0150436, 0.7521316;
  CHECK((M - ref).cwiseAbs().maxCoeff() < 5e-8);
}

TEST_CASE("adaptation names parse, and bad names are input errors", "[color][adaptation][bad-input]") {
  CHECK(parse_adaptation("cat02") == AdaptationMethod::Cat02);
  CHECK(parse_adaptation("von-kries") == AdaptationMethod::VonKries);
  CHECK_THROWS_AS(parse_adaptation("cat16"), InputError);
}

TEST_CASE("adaptation of NaN stays NaN; von Kries and CAT02 use their published sensor matrices",
          "[color][adaptation]") {
  const XYZ d65{0.95047, 1.0, 1.08883}, d50{0.96422, 1.0, 0.82521};
  CHECK(std::isnan(adapt(XYZ{std::nan(""), 1, 1}, AdaptationMethod::Bradford, d65, d50).X));
  // CIE 159:2004 M_CAT02 row sums are 1, 1, 1 (so the equi-energy white is fixed);
  // the D65-normalised Hunt-Pointer-Estevez matrix maps D65 (x, y = 0.3127, 0.3290) to
  // (1, 1, 1). Both are published to 4-5 decimals: 1e-4.
  const Eigen::Matrix3d c = adaptation_sensor_matrix(AdaptationMethod::Cat02);
  for (int r = 0; r < 3; ++r) CHECK(c.row(r).sum() == Approx(1.0).epsilon(0).margin(1e-4));
  const Eigen::Vector3d h = adaptation_sensor_matrix(AdaptationMethod::VonKries) * as_vector(white(0.3127, 0.3290));
  for (int r = 0; r < 3; ++r) CHECK(h[r] == Approx(1.0).epsilon(0).margin(1e-4));
}
