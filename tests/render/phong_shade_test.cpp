#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/light/delta.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad::shade;
using spectrad::light::LightPtr;

namespace {
// The lecture's lights: RGB intensity, at infinity (towards `v`) or at a position with the
// attenuation 1 / (a + b r + c r^2) (default none).
LightPtr dir(const Vec3& v, const RGB3& c) {
  return std::make_shared<spectrad::light::DirectionalLight>(
      v, spectrad::light::Emission::rgb_only(Eigen::Vector3d(c[0], c[1], c[2])));
}
LightPtr pos(const Vec3& v, const RGB3& c, double a = 1.0, double b = 0.0, double cc = 0.0) {
  return std::make_shared<spectrad::light::PointLight>(
      v, spectrad::light::Emission::rgb_only(Eigen::Vector3d(c[0], c[1], c[2])), std::nullopt,
      spectrad::light::Attenuation{a, b, cc});
}
// A spectral light at infinity with Y (integral of c y-bar) = 1.
LightPtr dir_spectral(const Vec3& v, const spectrad::Spectrum& s) {
  const double Y =
      spectrad::emissive_xyz(s, spectrad::observer(spectrad::ObserverId::Cie1931_2)).Y / spectrad::constants::kKm;
  return std::make_shared<spectrad::light::DirectionalLight>(v, spectrad::light::Emission(s.scaled(1.0 / Y)));
}

Material mat() {
  Material m;
  m.ambient = {0.1, 0.1, 0.1};
  m.diffuse = {0.5, 0.4, 0.3};
  m.specular = {0.2, 0.2, 0.2};
  m.shininess = 10;
  return m;
}
}  // namespace

TEST_CASE("per-vertex Phong against a hand-computed table", "[shade]") {
  // Light from +z with intensity 1, camera at infinity along +z.
  const double s = std::sqrt(0.5);
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 1}},   // facing light and eye: ka + kd + ks
                                 {{1, 0, 0}, {0, s, s}},   // 45 degrees: ka + kd cos45, mirror direction +y (e.r = 0)
                                 {{2, 0, 0}, {0, 0, -1}},  // back-facing: ambient only
                                 {{3, 0, 0}, {1, 0, 0}},   // grazing (n.l = 0): ambient only
                                 {{4, 0, 0}, {0, 0, 2}}};  // not unit: renormalised, as vertex 0
  const auto r = shade(v, {true, {0, 0, 1}}, {dir({0, 0, 1}, {1, 1, 1})}, mat());
  const double expect[5][3] = {{0.8, 0.7, 0.6},
                               {0.1 + 0.5 * s, 0.1 + 0.4 * s, 0.1 + 0.3 * s},
                               {0.1, 0.1, 0.1},
                               {0.1, 0.1, 0.1},
                               {0.8, 0.7, 0.6}};
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k) CHECK(r.colour[i][k] == Approx(expect[i][k]).epsilon(1e-14));
  CHECK(r.renormalised == 1);
}

TEST_CASE("positional lights: attenuation 1 / (a + b r + c r^2); several lights add; clamping", "[shade]") {
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 1}}};
  const LightPtr p = pos({0, 0, 2}, {2, 2, 2}, 1.0, 0.0, 0.25);  // r = 2: att = 1 / (1 + 1) = 0.5
  auto r = shade(v, {true, {0, 0, 1}}, {p}, mat());
  CHECK(r.colour[0][0] == Approx(0.1 + 0.5 * 2 * (0.5 + 0.2)).epsilon(1e-14));
  // A specular highlight seen off the mirror direction: e at 30 degrees from r = +z.
  const LightPtr d = dir({0, 0, 1}, {1, 1, 1});
  r = shade(v, {true, {std::sin(0.5236), 0, std::cos(0.5236)}}, {d}, mat());
  CHECK(r.colour[0][1] == Approx(0.1 + 0.4 + 0.2 * std::pow(std::cos(0.5236), 10)).epsilon(1e-12));
  // Two lights: the sum; with clamping the result stays in [0, 1].
  r = shade(v, {true, {0, 0, 1}}, {d, d}, mat());
  CHECK(r.colour[0][0] == 1.0);
  // Unclamped: 0.1 + 2 (k_d + k_s) = 1.5, 1.3, 1.1: all three channels exceed 1.
  CHECK(r.clamped == 3);
  r = shade(v, {true, {0, 0, 1}}, {d, d}, mat(), {1, 1, 1}, false);
  CHECK(r.colour[0][0] == Approx(0.1 + 2 * 0.7).epsilon(1e-14));
  // Camera at a position: e = normalize(camera - p).
  r = shade(v, {false, {0, 0, 5}}, {d}, mat());
  CHECK(r.colour[0][2] == Approx(0.6).epsilon(1e-14));
}

TEST_CASE("shade bad input: zero normals name the vertex; bad attenuation", "[shade][bad-input]") {
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 0}}};
  CHECK_THROWS_WITH(shade(v, {true, {0, 0, 1}}, {}, mat(), {1, 1, 1}, true, "v.csv"), Catch::Contains("vertex 1"));
  CHECK_THROWS_AS(pos({0, 0, 1}, {1, 1, 1}, 0, 0, 0), spectrad::InputError);
  CHECK_THROWS_WITH(shade({v[0]}, {true, {0, 0, 1}}, {pos({0, 0, 0}, {1, 1, 1})}, mat(), {1, 1, 1}, true, "v.csv"),
                    Catch::Contains("light is at vertex 0"));
}

TEST_CASE("vertices from CSV, ascii and binary PLY; output PLY round trip", "[shade]") {
  {
    std::ofstream f("shade_test.csv");
    f << "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n1,2,3,0,1,0\n";
  }
  {
    std::ofstream f("shade_test_ascii.ply");
    f << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\nend_header\n0 0 0 0 0 1\n1 2 3 0 1 0\n";
  }
  {
    std::ofstream f("shade_test_bin.ply", std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float "
         "z\n"
         "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
    const float data[12] = {0, 0, 0, 0, 0, 1, 1, 2, 3, 0, 1, 0};
    f.write(reinterpret_cast<const char*>(data), sizeof data);
  }
  {
    std::ofstream f("shade_test.obj");
    f << "# test\nv 0 0 0\nv 1 2 3\nv 5 5 5\nvn 0 1 0\nvn 0 0 1\nf 1//2 2//1 3//2\n";
  }
  for (const char* p : {"shade_test.csv", "shade_test_ascii.ply", "shade_test_bin.ply", "shade_test.obj"}) {
    const auto v = read_vertices(p);
    INFO(p);
    REQUIRE(v.size() >= 2);
    CHECK(v[1].p.y() == 2.0);
    CHECK(v[1].n.y() == 1.0);
  }
  const auto v = read_vertices("shade_test.csv");
  write_shaded("shade_out.ply", v, {{0.5, 1.0, 0.0}, {0.2, 0.4, 0.6}}, false);
  std::ifstream in("shade_out.ply");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string all = buf.str();
  CHECK(all.find("property uchar red") != std::string::npos);
  CHECK(all.find("0 0 0 128 255 0") != std::string::npos);
  {
    std::ofstream f("shade_bad.ply");
    f << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 "
         "0 0\n";
  }
  CHECK_THROWS_WITH(read_vertices("shade_bad.ply"), Catch::Contains("nx"));
  {
    std::ofstream f("shade_bad.obj");
    f << "v 0 0 0\nv 1 x 0\n";
  }
  CHECK_THROWS_WITH(read_vertices("shade_bad.obj"), Catch::Contains("shade_bad.obj:2") && Catch::Contains("v.y"));
  for (const char* p : {"shade_test.csv", "shade_test_ascii.ply", "shade_test_bin.ply", "shade_test.obj",
                        "shade_out.ply", "shade_bad.ply", "shade_bad.obj"})
    std::remove(p);
}

TEST_CASE("spectral shade: flat spectra under D65 reproduce the RGB job; coloured samples under F11 diverge",
          "[shade][spectral]") {
  using spectrad::constant_spectrum;
  using spectrad::resolve_spectrum;
  const double s = std::sqrt(0.5);
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, s, s}}, {{2, 0, 0}, {0, 0, -1}}};
  const Viewer eye{true, {0, 0, 1}};
  SpectralMaterial m{constant_spectrum(0.1), constant_spectrum(0.5), constant_spectrum(0.2), 10.0, Highlight::Light};
  const auto r = shade_spectral(v, eye, {dir_spectral({0, 0, 1}, resolve_spectrum("D65"))}, m, resolve_spectrum("D65"),
                                spectrad::RgbSpace::LinRec709);
  const Material rgb{{0.1, 0.1, 0.1}, {0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}, 10.0, Highlight::Light};
  const auto q = shade(v, eye, {dir({0, 0, 1}, {1, 1, 1})}, rgb, {1, 1, 1}, false);
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      // The D65 table's chromaticity (0.31271, 0.32901) is not exactly the working space's
      // white (0.3127, 0.3290): the D65 light's RGB is (1, 1, 1) to 1e-4, so 2e-4.
      CHECK(r.rgb_model[i][k] == Approx(q.colour[i][k]).epsilon(0).margin(2e-4));
      CHECK(r.rgb_spectral[i][k] == Approx(q.colour[i][k]).epsilon(0).margin(2e-4));
    }
    CHECK(r.delta_e2000[i] < 1e-9);
  }
  SpectralMaterial red{constant_spectrum(0.1), resolve_spectrum("TCS09"), constant_spectrum(0.2), 10.0,
                       Highlight::Light};
  const auto d = shade_spectral(v, eye, {dir_spectral({0, 0, 1}, resolve_spectrum("F11"))}, red,
                                resolve_spectrum("D65"), spectrad::RgbSpace::LinRec709);
  CHECK(d.delta_e2000[0] > 1.0);
  CHECK(d.delta_e2000[2] < 1e-9);  // unlit: ambient only, flat k_a under the D65 ambient
}
