// spectrad compare's library side: linear EXR layers to XYZ (chromaticities), and
// compare_images against published CIEDE2000 pairs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "spectrad/error.h"
#include "spectrad/io/exr.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "support/reference_data.h"

using namespace spectrad;
using namespace spectrad::render;

namespace {
// CIELAB -> XYZ, the inverse of CIE 15:2004 eq. 8.1-8.3 (written here, independent of
// the library's forward transform).
XYZ lab_to_xyz(double L, double a, double b, const XYZ& w) {
  const double d = 6.0 / 29.0;
  auto finv = [d](double t) { return t > d ? t * t * t : 3.0 * d * d * (t - 4.0 / 29.0); };
  const double fy = (L + 16.0) / 116.0, fx = fy + a / 500.0, fz = fy - b / 200.0;
  return XYZ{w.X * finv(fx), w.Y * finv(fy), w.Z * finv(fz)};
}
}  // namespace

TEST_CASE("compare: Sharma, Wu & Dalal 2005's CIEDE2000 pairs as two XYZ images", "[render][compare]") {
  // Each pair becomes one pixel of image A and B (XYZ layer, absolute units with a white
  // of Y = 250 cd/m^2), written to EXR and read back: float32 storage costs < 1e-4.
  const auto t = test::load_reference("ciede2000_sharma2005.csv");
  const int n = static_cast<int>(t.rows.size());
  const XYZ white{0.95047 * 250.0, 250.0, 1.08883 * 250.0};
  io::ExrImage ea, eb;
  ea.width = eb.width = n;
  ea.height = eb.height = 1;
  for (const char* c : {"XYZ.X", "XYZ.Y", "XYZ.Z"}) ea.channels[c] = eb.channels[c] = std::vector<float>(n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const XYZ a = lab_to_xyz(t.num(k, "L1"), t.num(k, "a1"), t.num(k, "b1"), white);
    const XYZ b = lab_to_xyz(t.num(k, "L2"), t.num(k, "a2"), t.num(k, "b2"), white);
    ea.channels["XYZ.X"][k] = static_cast<float>(a.X);
    ea.channels["XYZ.Y"][k] = static_cast<float>(a.Y);
    ea.channels["XYZ.Z"][k] = static_cast<float>(a.Z);
    eb.channels["XYZ.X"][k] = static_cast<float>(b.X);
    eb.channels["XYZ.Y"][k] = static_cast<float>(b.Y);
    eb.channels["XYZ.Z"][k] = static_cast<float>(b.Z);
  }
  io::write_exr("compare_test_a.exr", ea);
  io::write_exr("compare_test_b.exr", eb);
  const LinearImage A = linear_image(io::read_exr("compare_test_a.exr"), "", "compare_test_a.exr");
  const LinearImage B = linear_image(io::read_exr("compare_test_b.exr"), "XYZ", "compare_test_b.exr");
  std::remove("compare_test_a.exr");
  std::remove("compare_test_b.exr");
  CHECK(A.layer == "XYZ");
  CHECK_FALSE(A.rgb);
  Image ia, ib;
  ia.width = ib.width = n;
  ia.height = ib.height = 1;
  ia.xyz = A.xyz;
  ib.xyz = B.xyz;
  const Comparison c = compare_images(ia, ib, white, std::vector<int>(static_cast<std::size_t>(n), 0), {"all"});
  // Pairs whose hues lie within 0.1 degree of opposite sit on CIEDE2000's mean-hue
  // discontinuity (Sharma et al. 2005, Sec. 3; its pairs 8-15 probe it with b* steps of
  // 1e-4): float32 storage moves them across it, so they are left out here (the formula
  // itself is checked on them in color/delta_e_test.cpp).
  int checked = 0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double h1 = std::atan2(t.num(k, "b1"), t.num(k, "a1")) * 180.0 / M_PI,
                 h2 = std::atan2(t.num(k, "b2"), t.num(k, "a2")) * 180.0 / M_PI;
    const bool chromatic =
        std::hypot(t.num(k, "a1"), t.num(k, "b1")) > 0 && std::hypot(t.num(k, "a2"), t.num(k, "b2")) > 0;
    if (chromatic && std::abs(std::abs(h1 - h2) - 180.0) < 0.1) continue;
    INFO("pair " << i + 1);
    CHECK(c.delta_e2000[k] == Approx(t.num(k, "dE00")).epsilon(0).margin(2e-4));
    ++checked;
  }
  CHECK(checked >= 26);
  CHECK_FALSE(c.noise);  // no covariances: no noise, no significance
}

TEST_CASE("compare: RGB layers through the chromaticities attribute (ACEScg's published matrix)", "[render][compare]") {
  // AP1 primaries and the ACES white (SMPTE ST 2065-1 / Academy S-2014-004); the AP1 -> XYZ
  // matrix published in S-2014-004, Sec. 4.1.
  const double M[3][3] = {{0.6624541811, 0.1340042065, 0.1561876870},
                          {0.2722287168, 0.6740817658, 0.0536895174},
                          {-0.0055746495, 0.0040607335, 1.0103391003}};
  io::ExrImage e;
  e.width = 3;
  e.height = 1;
  e.channels["R"] = {1.0f, 0.0f, 0.25f};
  e.channels["G"] = {0.0f, 1.0f, 0.5f};
  e.channels["B"] = {0.0f, 0.0f, 2.0f};
  e.chromaticities = std::array<float, 8>{0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};
  io::write_exr("compare_test_rgb.exr", e);
  const io::ExrImage r = io::read_exr("compare_test_rgb.exr");
  std::remove("compare_test_rgb.exr");
  REQUIRE(r.chromaticities);
  const LinearImage im = linear_image(r, "", "compare_test_rgb.exr");
  CHECK(im.rgb);
  CHECK(im.white.x == Approx(0.32168).epsilon(1e-6));
  for (int p = 0; p < 3; ++p) {
    const double rgb[3] = {e.channels["R"][static_cast<std::size_t>(p)], e.channels["G"][static_cast<std::size_t>(p)],
                           e.channels["B"][static_cast<std::size_t>(p)]};
    const double X = M[0][0] * rgb[0] + M[0][1] * rgb[1] + M[0][2] * rgb[2];
    const double Y = M[1][0] * rgb[0] + M[1][1] * rgb[1] + M[1][2] * rgb[2];
    const double Z = M[2][0] * rgb[0] + M[2][1] * rgb[1] + M[2][2] * rgb[2];
    CHECK(im.xyz[static_cast<std::size_t>(p)].X == Approx(X).margin(2e-6));
    CHECK(im.xyz[static_cast<std::size_t>(p)].Y == Approx(Y).margin(2e-6));
    CHECK(im.xyz[static_cast<std::size_t>(p)].Z == Approx(Z).margin(2e-6));
  }
  // Without the attribute: OpenEXR's Rec. 709 / D65 convention (white (1,1,1) -> D65, Y = 1).
  e.chromaticities.reset();
  const LinearImage d = linear_image(e, "", "mem");
  CHECK(d.xyz[0].Y == Approx(0.2126).margin(1e-4));  // Rec. 709's red luminance coefficient
  // A layer that is not there names the layers that are.
  e.channels["beauty.R"] = e.channels["beauty.G"] = e.channels["beauty.B"] = {0.0f, 0.0f, 0.0f};
  try {
    linear_image(e, "diffuse", "f.exr");
    FAIL("no error");
  } catch (const InputError& err) {
    CHECK(std::string(err.what()).find("beauty") != std::string::npos);
  }
}
