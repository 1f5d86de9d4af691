#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "spectrad/color/color_space.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/error.h"

using namespace spectrad;

TEST_CASE("Rec.709 matrix matches IEC 61966-2-1 (4 decimals)", "[color][rgb][validation]") {
  const Eigen::Matrix3d M = rgb_to_xyz_matrix(RgbSpace::LinRec709);
  Eigen::Matrix3d ref;  // IEC 61966-2-1:1999 eq. (F.7)
  ref << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  CHECK((M - ref).cwiseAbs().maxCoeff() < 5e-5);
}

TEST_CASE("luminance rows match the published luma coefficients", "[color][rgb][validation]") {
  // ITU-R BT.2020-2 Table 4: Y = 0.2627 R + 0.6780 G + 0.0593 B.
  const Eigen::Matrix3d M = rgb_to_xyz_matrix(RgbSpace::LinRec2020);
  CHECK(M(1, 0) == Approx(0.2627).epsilon(0).margin(5e-5));
  CHECK(M(1, 1) == Approx(0.6780).epsilon(0).margin(5e-5));
  CHECK(M(1, 2) == Approx(0.0593).epsilon(0).margin(5e-5));
}

TEST_CASE("ACEScg native matrix matches Academy S-2014-004", "[color][rgb][validation]") {
  // S-2014-004 Sec. 4.1.3, AP1 -> XYZ (ACES white), published to 10 decimals.
  Eigen::Matrix3d ref;
  ref << 0.6624541811, 0.1340042065, 0.1561876870, 0.2722287168, 0.6740817658, 0.0536895174, -0.0055746495,
      0.0040607335, 1.0103391003;
  CHECK((rgb_to_native_xyz_matrix(RgbSpace::AcesCg) - ref).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("white maps to (1,1,1) and matrices invert", "[color][rgb]") {
  for (auto s : {RgbSpace::LinRec709, RgbSpace::AcesCg, RgbSpace::LinRec2020, RgbSpace::LinP3D65}) {
    const RGB w = xyz_to_rgb(interchange_white(), s);
    CHECK(w.r == Approx(1.0).epsilon(1e-12));
    CHECK(w.g == Approx(1.0).epsilon(1e-12));
    CHECK(w.b == Approx(1.0).epsilon(1e-12));
    CHECK((rgb_to_xyz_matrix(s) * xyz_to_rgb_matrix(s) - Eigen::Matrix3d::Identity()).norm() < 1e-13);
  }
}

TEST_CASE("sRGB transfer function: IEC 61966-2-1 points and continuity", "[color][rgb]") {
  CHECK(srgb_encode(0.0) == 0.0);
  CHECK(srgb_encode(1.0) == Approx(1.0).epsilon(1e-15));
  CHECK(srgb_encode(0.0031308) == Approx(0.0404498).epsilon(1e-5));
  CHECK(srgb_encode(0.18) == Approx(1.055 * std::pow(0.18, 1 / 2.4) - 0.055));
  CHECK(srgb_encode(-0.01) == Approx(-0.1292));
  for (double v : {0.001, 0.01, 0.2, 0.9}) CHECK(srgb_decode(srgb_encode(v)) == Approx(v).epsilon(1e-12));
  CHECK(std::isnan(srgb_encode(std::nan(""))));
}

TEST_CASE("OCIO built-in config agrees with the double-precision path (float32)", "[color][ocio]") {
  const OcioPipeline p = OcioPipeline::builtin();
  const XYZ samples[] = {{0.2, 0.3, 0.4}, {0.95, 1.0, 1.09}, {0.05, 0.02, 0.3}, {0.6, 0.4, 0.05}};
  for (const XYZ& c : samples)
    for (auto s : {RgbSpace::LinRec709, RgbSpace::AcesCg, RgbSpace::LinRec2020, RgbSpace::LinP3D65}) {
      const RGB d = xyz_to_rgb(c, s);
      const auto o = p.from_xyz(c, to_string(s));
      // float32 processing: about 1e-4 relative of the largest channel.
      const double scale = std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)});
      CHECK(std::abs(o[0] - d.r) < 2e-4 * scale);
      CHECK(std::abs(o[1] - d.g) < 2e-4 * scale);
      CHECK(std::abs(o[2] - d.b) < 2e-4 * scale);
    }
  const RGB lin = xyz_to_rgb(XYZ{0.2, 0.3, 0.4}, RgbSpace::LinRec709);
  const auto e = p.from_xyz(XYZ{0.2, 0.3, 0.4}, "srgb");
  CHECK(e[1] == Approx(srgb_encode(lin.g)).epsilon(2e-4));
}

TEST_CASE("OCIO config serialises, reloads from a file and converts the same", "[color][ocio]") {
  const OcioPipeline p = OcioPipeline::builtin();
  const std::string path = "spectrad_test_config.ocio";
  {
    std::ofstream f(path);
    f << p.serialize();
  }
  const OcioPipeline q = OcioPipeline::from_file(path);
  CHECK(q.has_color_space("acescg"));
  CHECK(q.xyz_space() == "CIE-XYZ-D65");
  const auto a = p.from_xyz(XYZ{0.3, 0.2, 0.1}, "acescg"), b = q.from_xyz(XYZ{0.3, 0.2, 0.1}, "acescg");
  CHECK(a[0] == Approx(b[0]).epsilon(1e-6));
  CHECK(a[2] == Approx(b[2]).epsilon(1e-6));
  std::remove(path.c_str());
  CHECK_THROWS_AS(OcioPipeline::from_file("/nonexistent/config.ocio"), InputError);
  CHECK_THROWS_AS(p.from_xyz(XYZ{1, 1, 1}, "no_such_space"), InputError);
}

TEST_CASE("RGB space names parse; bad names are input errors", "[color][rgb][bad-input]") {
  CHECK(parse_rgb_space("acescg") == RgbSpace::AcesCg);
  CHECK_THROWS_AS(parse_rgb_space("srgb"), InputError);
}
