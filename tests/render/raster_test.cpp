#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"
#include "spectrad/io/mesh.h"
#include "spectrad/light/delta.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/raster.h"
#include "spectrad/render/shade_mesh.h"

using namespace spectrad;
using raster::Camera;
using raster::Vec3;

namespace {
// A unit square in the plane z = h: two triangles.
void square(std::vector<Vec3>& p, std::vector<std::array<std::uint32_t, 3>>& t, double h, double x0 = 0.0) {
  const auto b = static_cast<std::uint32_t>(p.size());
  p.insert(p.end(), {{x0, 0, h}, {x0 + 1, 0, h}, {x0 + 1, 1, h}, {x0, 1, h}});
  t.push_back({b, b + 1, b + 2});
  t.push_back({b, b + 2, b + 3});
}
}  // namespace

TEST_CASE("rasteriser: coverage, depth order, perspective-correct interpolation", "[render][raster]") {
  SECTION("a square seen face-on fills the framed area: (1 - 2 margin)^2 of the samples") {
    std::vector<Vec3> p;
    std::vector<std::array<std::uint32_t, 3>> t;
    square(p, t, 0.0);
    Camera cam;
    cam.width = cam.height = 200;
    cam.samples = 1;
    const auto img = raster::rasterise(p, t, cam, [](std::size_t, const std::array<double, 3>&) {
      return raster::RGB3{1, 1, 1};
    });
    CHECK(img.covered_samples == 180 * 180);
    CHECK(img.pixels[0][0] == 0.0);                // the margin is background
    CHECK(img.pixels[100 * 200 + 100][0] == 1.0);  // the centre is the square
  }
  SECTION("the nearer of two overlapping squares is seen (z-buffer), whatever the order drawn") {
    for (bool near_first : {true, false}) {
      std::vector<Vec3> p;
      std::vector<std::array<std::uint32_t, 3>> t;
      square(p, t, near_first ? 1.0 : 0.0);
      square(p, t, near_first ? 0.0 : 1.0);
      Camera cam;  // looking down -z from +z: larger z is nearer
      cam.width = cam.height = 64;
      const auto img = raster::rasterise(p, t, cam, [&](std::size_t tri, const std::array<double, 3>&) {
        const double z = p[t[tri][0]].z();
        return raster::RGB3{z, 1 - z, 0};
      });
      CHECK(img.pixels[32 * 64 + 32][0] == 1.0);
    }
  }
  SECTION("perspective: the interpolated position is where the pixel's ray meets the plane") {
    // A tilted plane through three vertices; the shader returns the interpolated x; at each
    // covered pixel it must equal the ray-plane intersection (computed here independently).
    std::vector<Vec3> p = {{-1, -1, 0}, {1, -1, -2}, {1, 1, -2}, {-1, 1, 0}};
    std::vector<std::array<std::uint32_t, 3>> t = {{0, 1, 2}, {0, 2, 3}};
    Camera cam;
    cam.orthographic = false;
    cam.vector = {0, 0, 3};  // looking at the bounding-box centre (0, 0, -1)
    cam.width = cam.height = 41;
    cam.samples = 1;
    cam.margin = 0.0;
    std::vector<double> got(41 * 41, std::nan(""));
    std::size_t k = 0;
    const auto img = raster::rasterise(p, t, cam, [&](std::size_t tri, const std::array<double, 3>& b) {
      Vec3 x = Vec3::Zero();
      for (int i = 0; i < 3; ++i) x += b[i] * p[t[tri][i]];
      ++k;
      return raster::RGB3{x.x(), x.y(), x.z()};
    });
    REQUIRE(k > 500);
    // The interpolated point must lie on the plane z = -1 - x, and, seen from (0, 0, 3) along
    // -z, project to its pixel's centre: along a row the projected x = X / (3 - Z) is affine in
    // the pixel index and the projected y constant (an affine, uncorrected interpolation of the
    // attributes would bend both: the plane is tilted in depth).
    int checked = 0;
    for (int y = 0; y < 41; ++y) {
      std::vector<std::pair<int, Vec3>> row;
      for (int x = 0; x < 41; ++x) {
        const auto& c = img.pixels[y * 41 + x];
        if (c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0) continue;
        CHECK(c[2] == Approx(-1.0 - c[0]).margin(1e-12));  // on the plane
        row.emplace_back(x, Vec3(c[0] / (3.0 - c[2]), c[1] / (3.0 - c[2]), 0.0));
      }
      if (row.size() < 3) continue;
      const double slope = (row[1].second.x() - row[0].second.x()) / (row[1].first - row[0].first);
      for (const auto& [x, q] : row) {
        CHECK(q.x() == Approx(row[0].second.x() + slope * (x - row[0].first)).margin(1e-12));
        CHECK(q.y() == Approx(row[0].second.y()).margin(1e-12));
        ++checked;
      }
    }
    CHECK(checked > 500);
  }
  SECTION("bad input") {
    Camera cam;
    CHECK_THROWS_WITH(raster::rasterise({}, {}, cam, nullptr), Catch::Contains("faces"));
    std::vector<Vec3> p;
    std::vector<std::array<std::uint32_t, 3>> t;
    square(p, t, 0.0);
    cam.orthographic = false;
    cam.vector = {0.5, 0.5, 0.0};  // in the square's plane: a vertex at the camera's side
    CHECK_THROWS_WITH(
        raster::rasterise(p, t, cam, [](std::size_t, const std::array<double, 3>&) { return raster::RGB3{}; }),
        Catch::Contains("behind the camera"));
  }
}

TEST_CASE("shade meshes: faces, usemtl materials, computed normals, PLY with faces and its encoding",
          "[render][shade]") {
  {
    std::ofstream f("mesh_test.obj");
    f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
         "usemtl red\nf 1 2 3 4\nusemtl gold\nf 2 5 6 3\n";
  }
  const shade::ShadeMesh m = shade::read_shade_mesh("mesh_test.obj");
  // Two quads (4 triangles); corners 2 and 3 belong to both materials: duplicated at the end.
  CHECK(m.triangles.size() == 4);
  CHECK(m.vertices.size() == 8);
  CHECK(m.computed_normals == 8);
  for (const auto& v : m.vertices) CHECK((v.n.normalized() - Vec3::UnitZ()).norm() < 1e-15);
  CHECK(m.vertex_material[0] == "red");
  CHECK(m.vertex_material[4] == "gold");
  CHECK(m.vertex_material[6] == "gold");  // the second copy of v 2
  CHECK((m.vertices[6].p - m.vertices[1].p).norm() == 0.0);
  // PLY out with faces, read back by the independent mesh reader; sRGB 8-bit of 0.5 is
  // round(255 (1.055 0.5^(1/2.4) - 0.055)) = 188 (IEC 61966-2-1).
  std::vector<shade::RGB3> c(m.vertices.size(), {0.5, 0.0, 1.0});
  shade::write_shaded_mesh("mesh_out.ply", m, c, shade::Encoding::Srgb8);
  const io::Mesh back = io::read_ply("mesh_out.ply", true);
  CHECK(back.triangles.size() == 4);
  CHECK(back.positions.size() == 8);
  auto slurp = [](const char* path) {
    std::ifstream in(path);
    std::stringstream buf;
    buf << in.rdbuf();
    return buf.str();
  };
  const std::string all = slurp("mesh_out.ply");
  CHECK(all.find("comment colour encoding: sRGB-encoded 8-bit") != std::string::npos);
  CHECK(all.find(" 188 0 255\n") != std::string::npos);
  CHECK(std::lround(255.0 * (1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055)) == 188);
  shade::write_shaded_mesh("mesh_out.ply", m, c, shade::Encoding::Linear8);
  const std::string all2 = slurp("mesh_out.ply");
  CHECK(all2.find(" 128 0 255\n") != std::string::npos);
  std::remove("mesh_test.obj");
  std::remove("mesh_out.ply");
}

TEST_CASE("metal and plastic highlights: the specular term takes the surface colour or the light's",
          "[render][shade]") {
  // One vertex at the mirror configuration: n = z, light and eye both along z: e . r = 1.
  const std::vector<shade::Vertex> v = {{{0, 0, 0}, {0, 0, 1}}};
  shade::Viewer eye;
  std::vector<light::LightPtr> lights = {std::make_shared<light::DirectionalLight>(
      Vec3(0, 0, 1), light::Emission::rgb_only(Eigen::Vector3d(1.0, 0.9, 0.8)))};
  shade::Material plastic{{0, 0, 0}, {0.4, 0.1, 0.1}, {0.5, 0.5, 0.5}, 10.0, shade::Highlight::Light};
  shade::Material metal = plastic;
  metal.highlight = shade::Highlight::Surface;
  const std::vector<shade::Material> mats = {plastic, metal};
  const std::vector<int> of0 = {0}, of1 = {1};
  const auto p = shade::shade(v, eye, lights, mats, of0, {1, 1, 1}, false, "test");
  const auto m = shade::shade(v, eye, lights, mats, of1, {1, 1, 1}, false, "test");
  const double E[3] = {1.0, 0.9, 0.8};
  for (int k = 0; k < 3; ++k) {
    CHECK(p.colour[0][k] == Approx(E[k] * (plastic.diffuse[k] + 0.5)).epsilon(1e-15));
    // The metal's colour is its diffuse colour scaled to a largest channel of 1: (1, 0.25, 0.25).
    const double C = plastic.diffuse[k] / 0.4;
    CHECK(m.colour[0][k] == Approx(E[k] * (plastic.diffuse[k] + 0.5 * C)).epsilon(1e-15));
  }
  shade::Material black = metal;
  black.diffuse = {0, 0, 0};
  CHECK_THROWS_WITH(black.specular_term(), Catch::Contains("colour"));
  black.colour = shade::RGB3{1.0, 0.8, 0.3};
  CHECK(black.specular_term()[2] == Approx(0.15));
}

TEST_CASE("a hand-computed shaded triangle: its pixels under Gouraud and Phong interpolation", "[render][raster]") {
  // The triangle (0,0,0), (1,0,0), (0,1,0) seen along -z, its normals tilted at the two far
  // corners; one white light along +z, k_d = 0.5 grey: the vertex colours are 0.5 n_z, i.e.
  // 0.5, 0.5 / sqrt 2, 0.5 / sqrt 2 (the lecture's equation by hand).
  const double s = 1.0 / std::sqrt(2.0);
  const std::vector<shade::Vertex> v = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {s, 0, s}}, {{0, 1, 0}, {0, s, s}}};
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 1, 2}};
  shade::Viewer eye;
  const std::vector<light::LightPtr> lights = {
      std::make_shared<light::DirectionalLight>(Vec3(0, 0, 1), light::Emission::rgb_only(Eigen::Vector3d(1, 1, 1)))};
  shade::Material m;
  m.diffuse = {0.5, 0.5, 0.5};
  const auto r = shade::shade(v, eye, lights, m, {1, 1, 1}, true, "triangle");
  CHECK(r.colour[0][0] == Approx(0.5).epsilon(1e-15));
  CHECK(r.colour[1][0] == Approx(0.5 * s).epsilon(1e-15));
  Camera cam;
  cam.width = cam.height = 100;
  cam.samples = 1;
  std::vector<Vec3> p;
  for (const auto& x : v) p.push_back(x.p);
  const auto gouraud = raster::rasterise(p, t, cam, [&](std::size_t, const std::array<double, 3>& b) {
    raster::RGB3 c{};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) c[j] += b[k] * r.colour[k][j];
    return c;
  });
  const auto phong = raster::rasterise(p, t, cam, [&](std::size_t, const std::array<double, 3>& b) {
    Vec3 n = Vec3::Zero(), q = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      n += b[k] * v[k].n;
      q += b[k] * v[k].p;
    }
    return shade::phong(q, n.normalized(), Vec3::UnitZ(), lights, m, {1, 1, 1});
  });
  // The framing: the bounding box [0, 1]^2 fills 90 of 100 pixels, centred: pixel (i, j) has
  // its centre at x = 0.5 + (i + 0.5 - 50) / 90, y = 0.5 - (j + 0.5 - 50) / 90.
  int checked = 0;
  for (int j = 0; j < 100; j += 7)
    for (int i = 0; i < 100; i += 7) {
      const double x = 0.5 + (i + 0.5 - 50.0) / 90.0, y = 0.5 - (j + 0.5 - 50.0) / 90.0;
      const double b0 = 1.0 - x - y;
      const auto& g = gouraud.pixels[j * 100 + i];
      const auto& ph = phong.pixels[j * 100 + i];
      if (std::min({x, y, b0}) > -1e-9 && std::min({x, y, b0}) < 1e-9) continue;  // on an edge
      if (x < 0.0 || y < 0.0 || b0 < 0.0) {
        CHECK(g[0] == 0.0);  // outside: the background
        continue;
      }
      CHECK(g[0] == Approx(0.5 * (b0 + (x + y) * s)).epsilon(1e-12));
      const Vec3 n(x * s, y * s, b0 + (x + y) * s);  // the interpolated normal, unnormalised
      CHECK(ph[0] == Approx(0.5 * n.z() / n.norm()).epsilon(1e-12));
      ++checked;
    }
  CHECK(checked > 50);
}

namespace {

// A UV sphere of `nu` x `nv` vertices (poles repeated, as the homework's mesh): shared vertices,
// so any crack between its triangles would show the background inside the silhouette.
void uv_sphere(int nu, int nv, std::vector<Vec3>& p, std::vector<std::array<std::uint32_t, 3>>& t) {
  const double pi = std::acos(-1.0);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = pi * j / (nv - 1), ph = 2 * pi * i / nu;
      p.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const auto a = static_cast<std::uint32_t>(j * nu + i), b = static_cast<std::uint32_t>(j * nu + (i + 1) % nu);
      const auto c = a + static_cast<std::uint32_t>(nu), d = b + static_cast<std::uint32_t>(nu);
      t.push_back({a, c, b});
      t.push_back({b, c, d});
    }
}

}  // namespace

TEST_CASE("rasteriser: watertight on shared edges (the top-left rule): no background inside a closed mesh",
          "[render][raster]") {
  const raster::Shader red = [](std::size_t, const std::array<double, 3>&) { return raster::RGB3{1.0, 0.0, 0.0}; };
  // (These two pass under the previous rule too, at these views and sizes: its misses need a
  // sample within rounding of an edge. The next test, with samples placed on shared edges, is
  // the one that tells the rules apart; these keep the pictures' end-to-end property.)
  SECTION("a UV sphere, many views and sizes: every row of the convex silhouette is one run of covered pixels") {
    std::vector<Vec3> p;
    std::vector<std::array<std::uint32_t, 3>> t;
    uv_sphere(24, 13, p, t);
    long cracks = 0, rows = 0;
    for (const Vec3 view : {Vec3(0, 0, 1), Vec3(1, 0.4, 0.3), Vec3(-0.3, 1, 0.2), Vec3(0.7, -0.2, -1)})
      for (const int size : {97, 240, 320}) {
        Camera cam;
        cam.vector = view;
        cam.width = size;
        cam.height = size * 3 / 4;
        cam.samples = 1;
        cam.background = {0.0, 1.0, 0.0};
        const auto img = raster::rasterise(p, t, cam, red);
        for (int y = 0; y < img.height; ++y) {
          int first = -1, last = -1;
          for (int x = 0; x < img.width; ++x)
            if (img.pixels[static_cast<std::size_t>(y) * img.width + x][0] > 0.5) {
              if (first < 0) first = x;
              last = x;
            }
          if (first < 0) continue;
          ++rows;
          for (int x = first; x <= last; ++x)
            cracks += img.pixels[static_cast<std::size_t>(y) * img.width + x][1] > 0.5;
        }
      }
    CHECK(rows > 1000);
    CHECK(cracks == 0);
  }
  SECTION("a plane of jittered triangles covers its rectangle exactly: every inner sample once") {
    // An n x n grid over the unit square, interior vertices jittered (fixed), seen head on: the
    // union of its triangles is the square, so every sample strictly inside the square's
    // covered box is covered.
    const int n = 12;
    std::vector<Vec3> p;
    std::vector<std::array<std::uint32_t, 3>> t;
    std::uint64_t state = 12345;
    const auto jitter = [&] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 0.6 / n;
    };
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool inner = i > 0 && i < n && j > 0 && j < n;
        p.emplace_back(double(i) / n + (inner ? jitter() : 0.0), double(j) / n + (inner ? jitter() : 0.0), 0.0);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
        t.push_back({a, a + 1, a + n + 2});
        t.push_back({a, a + n + 2, a + n + 1});
      }
    Camera cam;
    cam.width = cam.height = 301;
    cam.samples = 1;
    cam.background = {0.0, 1.0, 0.0};
    const auto img = raster::rasterise(p, t, cam, red);
    int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (img.pixels[static_cast<std::size_t>(y) * img.width + x][0] > 0.5) {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
    REQUIRE(x1 - x0 > 250);
    long holes = 0;
    for (int y = y0 + 1; y < y1; ++y)
      for (int x = x0 + 1; x < x1; ++x) holes += img.pixels[static_cast<std::size_t>(y) * img.width + x][1] > 0.5;
    CHECK(holes == 0);
  }
}

TEST_CASE("rasteriser: of two triangles sharing an edge, exactly one owns each sample on or near it",
          "[render][raster]") {
  // Samples on the shared edge (a + t (b - a) in floating point: within rounding of it), exactly
  // on it where the arithmetic allows (axis-aligned and 45-degree edges through sample centres),
  // and 1e-13 px either side: a watertight, non-overlapping rule gives every one exactly one
  // owner. Both orientations, every vertex order.
  std::uint64_t state = 2718281828;
  const auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (static_cast<double>(state >> 11) / 9007199254740992.0);
  };
  using raster::Vec2;
  long samples = 0, wrong = 0;
  const auto count = [&](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, const Vec2& p) {
    std::array<double, 3> l{};
    // triangle 1 = (a, b, c), triangle 2 = (b, a, d) on the other side, in varied vertex orders
    const int owners = int(raster::covers(a, b, c, p, l)) + int(raster::covers(d, b, a, p, l));
    ++samples;
    wrong += owners != 1;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    Vec2 a(uniform(0, 64), uniform(0, 64)), b(uniform(0, 64), uniform(0, 64));
    if (trial % 4 == 1) b = Vec2(a.x(), std::floor(a.y()) + 17.5);  // vertical edge, through sample centres
    if (trial % 4 == 2) b = Vec2(std::floor(a.x()) + 13.0, a.y());  // horizontal
    if (trial % 4 == 3) {                                           // 45 degrees through centres
      a = Vec2(std::floor(a.x()) + 0.5, std::floor(a.y()) + 0.5);
      b = a + Vec2(11.0, 11.0);
    }
    const Vec2 m = 0.5 * (a + b), n(-(b - a).y(), (b - a).x());
    const Vec2 c = m + uniform(0.1, 2.0) * n, d = m - uniform(0.1, 2.0) * n;  // opposite sides
    for (int k = 0; k < 20; ++k) {
      const double t = uniform(0.02, 0.98);
      const Vec2 p = a + t * (b - a);
      count(a, b, c, d, p);
      const Vec2 e = n.normalized() * 1e-13;
      count(a, b, c, d, p + e);
      count(a, b, c, d, p - e);
    }
    if (trial % 4 != 0)  // the sample centres the edge passes through exactly
      for (double y = std::ceil(std::min(a.y(), b.y())) + 0.5; y < std::max(a.y(), b.y()) - 0.5; y += 1.0)
        for (double x = std::ceil(std::min(a.x(), b.x())) - 0.5; x <= std::max(a.x(), b.x()) + 0.5; x += 1.0)
          if (raster::edge_function(a, b, Vec2(x, y)) == 0.0) count(a, b, c, d, Vec2(x, y));
  }
  INFO(samples << " samples");
  CHECK(samples > 100000);
  CHECK(wrong == 0);
  // The edge function is antisymmetric bit for bit: the reason the rule can be exact.
  for (int k = 0; k < 1000; ++k) {
    const Vec2 u(uniform(-5, 5), uniform(-5, 5)), v(uniform(-5, 5), uniform(-5, 5)), p(uniform(-5, 5), uniform(-5, 5));
    REQUIRE(raster::edge_function(u, v, p) == -raster::edge_function(v, u, p));
  }
}
