#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include <Eigen/Geometry>

#include "spectrad/error.h"
#include "spectrad/geometry/bvh.h"
#include "spectrad/geometry/shape.h"
#include "spectrad/io/mesh.h"
#include "spectrad/radiometry/solid_angle.h"

using namespace spectrad;
using namespace spectrad::geometry;

namespace {
constexpr double kPi = 3.14159265358979323846;

Shape sphere(Vec3 c, double r) {
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.p = c;
  s.r = r;
  return s;
}
Shape quad(Vec3 p, Vec3 u, Vec3 v) {
  Shape s;
  s.kind = ShapeKind::Quad;
  s.p = p;
  s.u = u;
  s.v = v;
  return s;
}
}  // namespace

TEST_CASE("geometry: ray-shape intersections against hand-computed hits", "[geometry]") {
  // Sphere of radius 1 at (0, 0, 5), ray along +z from the origin: hits at t = 4, normal -z.
  const auto h = intersect(sphere({0, 0, 5}, 1.0), Ray{Vec3::Zero(), Vec3::UnitZ()});
  REQUIRE(h);
  CHECK(h->t == Approx(4.0).epsilon(1e-14));
  CHECK(h->ng.z() == Approx(-1.0).epsilon(1e-14));
  CHECK(h->front);
  // From inside: the far side, back face.
  const auto in = intersect(sphere({0, 0, 0}, 2.0), Ray{Vec3::Zero(), Vec3::UnitX()});
  REQUIRE(in);
  CHECK(in->t == Approx(2.0).epsilon(1e-14));
  CHECK_FALSE(in->front);
  // A tiny far sphere keeps precision (the discriminant form of Ray Tracing Gems ch. 7).
  const auto far = intersect(sphere({0, 0, 1e6}, 1e-3), Ray{Vec3::Zero(), Vec3::UnitZ()});
  REQUIRE(far);
  CHECK(far->t == Approx(1e6 - 1e-3).epsilon(1e-12));
  // Miss by 1e-9 outside the radius.
  CHECK_FALSE(intersect(sphere({0, 1.0 + 1e-9, 5}, 1.0), Ray{Vec3::Zero(), Vec3::UnitZ()}));

  // Quad in z = 2 spanning [0,1] x [0,2]: inside and just outside.
  const Shape q = quad({0, 0, 2}, {1, 0, 0}, {0, 2, 0});
  const auto hq = intersect(q, Ray{Vec3(0.5, 1.9, 0), Vec3::UnitZ()});
  REQUIRE(hq);
  CHECK(hq->t == Approx(2.0).epsilon(1e-14));
  CHECK(hq->ng.z() == Approx(1.0));
  CHECK_FALSE(hq->front);  // the ray arrives from below, the normal u x v is +z
  CHECK_FALSE(intersect(q, Ray{Vec3(0.5, 2.01, 0), Vec3::UnitZ()}));
  CHECK(q.area() == Approx(2.0));

  // Disk and triangle.
  Shape d;
  d.kind = ShapeKind::Disk;
  d.p = {0, 0, 1};
  d.n = Vec3::UnitZ();
  d.r = 0.5;
  CHECK(intersect(d, Ray{Vec3(0.49, 0, 0), Vec3::UnitZ()}));
  CHECK_FALSE(intersect(d, Ray{Vec3(0.36, 0.36, 0), Vec3::UnitZ()}));  // radius 0.509
  Shape t;
  t.kind = ShapeKind::Triangle;
  t.p = {0, 0, 3};
  t.u = {1, 0, 0};
  t.v = {0, 1, 0};
  CHECK(intersect(t, Ray{Vec3(0.2, 0.2, 0), Vec3::UnitZ()}));
  CHECK_FALSE(intersect(t, Ray{Vec3(0.6, 0.6, 0), Vec3::UnitZ()}));
  CHECK(t.area() == Approx(0.5));
  // t range respected.
  CHECK_FALSE(intersect(t, Ray{Vec3(0.2, 0.2, 0), Vec3::UnitZ(), 0.0, 2.9}));
}

TEST_CASE("geometry: light sampling densities integrate to the closed-form solid angle", "[geometry]") {
  // E[1 / pdf] over the sampled directions is the solid angle the shape subtends; the
  // closed forms come from radiometry/solid_angle (independent code).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Vec3 ref(0.1, -0.2, 0.0);
  struct Case {
    Shape s;
    double omega;
  };
  Shape disk;
  disk.kind = ShapeKind::Disk;
  disk.p = {0.3, 0.2, 1.5};
  disk.n = Vec3(0.2, 0.1, -1.0).normalized();
  disk.r = 0.7;
  const Shape sph = sphere({0.5, 0.0, 2.0}, 0.6);
  const Shape qd = quad({-0.5, -0.4, 1.2}, {1.0, 0.1, 0.0}, {0.0, 0.8, 0.3});
  const std::vector<Case> cases = {
      {sph, solid_angle_sphere(sph.p, sph.r, ref)},
      {qd, solid_angle_rectangle(qd.p, qd.u, qd.v, ref)},
      {disk, solid_angle_disk(disk.p, disk.n, disk.r, ref)},
  };
  for (const auto& c : cases) {
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const DirectionSample d = sample_direction(c.s, ref, {U(rng), U(rng)});
      REQUIRE(d.pdf > 0.0);
      // The reported density agrees with pdf_direction for the same point.
      if (i < 100) CHECK(pdf_direction(c.s, ref, d.p, d.n) == Approx(d.pdf).epsilon(1e-9));
      const double x = 1.0 / d.pdf;
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    INFO(to_string(c.s.kind) << " omega " << c.omega << " estimate " << mean << " +- " << se);
    CHECK(std::abs(mean - c.omega) <=
          4.0 * se + 1e-9 * c.omega);  // the sphere's cone sampling has zero variance (summation rounding)
  }
}

TEST_CASE("geometry: the BVH finds the same closest hits as brute force", "[geometry]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Shape> shapes;
  for (int i = 0; i < 500; ++i) {
    Shape t;
    t.kind = ShapeKind::Triangle;
    t.p = Vec3(U(rng), U(rng), U(rng)) * 3.0;
    t.u = Vec3(U(rng), U(rng), U(rng)) * 0.3;
    t.v = Vec3(U(rng), U(rng), U(rng)) * 0.3;
    shapes.push_back(t);
  }
  shapes.push_back(sphere({0, 0, 0}, 0.4));
  Shape plane;
  plane.kind = ShapeKind::Plane;
  plane.p = {0, 0, -2.5};
  plane.n = Vec3::UnitZ();
  shapes.push_back(plane);
  const Accelerator acc(&shapes);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    Ray r{Vec3(U(rng), U(rng), U(rng)) * 4.0, Vec3(U(rng), U(rng), U(rng)).normalized()};
    std::optional<Hit> best;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      if (auto h = intersect(shapes[i], r); h && (!best || h->t < best->t)) {
        best = h;
        best->shape = static_cast<int>(i);
      }
    const auto h = acc.intersect(r);
    REQUIRE(h.has_value() == best.has_value());
    if (h) {
      ++hits;
      CHECK(h->shape == best->shape);
      CHECK(h->t == best->t);
      CHECK(acc.occluded(Ray{r.o, r.d, 0.0, h->t * 1.0001}));
      CHECK_FALSE(acc.occluded(Ray{r.o, r.d, 0.0, h->t * 0.9999}));
    }
  }
  CHECK(hits > 500);
}

TEST_CASE("mesh: OBJ and PLY (ascii, binary) read to the same triangles; bad files named", "[io][mesh]") {
  {
    std::ofstream f("spectrad_mesh_test.obj");
    f << "# a unit square as a quad face, with normals\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 "
         "4//1\n";
  }
  const io::Mesh m = io::read_mesh("spectrad_mesh_test.obj");
  REQUIRE(m.triangles.size() == 2);
  REQUIRE(m.normals.size() == m.positions.size());
  CHECK(m.positions[m.triangles[1][2]].isApprox(Eigen::Vector3d(0, 1, 0)));
  {
    std::ofstream f("spectrad_mesh_test.ply");
    f << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  }
  const io::Mesh p = io::read_mesh("spectrad_mesh_test.ply");
  REQUIRE(p.triangles.size() == 2);
  CHECK(p.normals.empty());
  // A binary triangle (0, 0, 0), (s, 0, 0), (0, s, 0) in doubles, after `before` in the header.
  auto write_binary_triangle = [](const std::string& before, double sc) {
    std::ofstream f("spectrad_mesh_test_bin.ply", std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\n"
      << before
      << "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
         "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
    const double v[9] = {0, 0, 0, sc, 0, 0, 0, sc, 0};
    f.write(reinterpret_cast<const char*>(v), sizeof v);
    const unsigned char n = 3;
    const std::uint32_t idx[3] = {0, 1, 2};
    f.write(reinterpret_cast<const char*>(&n), 1);
    f.write(reinterpret_cast<const char*>(idx), sizeof idx);
  };
  write_binary_triangle("", 2.0);
  const io::Mesh b = io::read_mesh("spectrad_mesh_test_bin.ply");
  REQUIRE(b.triangles.size() == 1);
  CHECK(b.positions[1].x() == 2.0);
  // An element without properties occupies no bytes: 1e9 of them before the vertices are
  // skipped, not iterated (a fuzzer's input that took minutes before).
  write_binary_triangle("element note 1000000000\n", 3.0);
  const io::Mesh e = io::read_mesh("spectrad_mesh_test_bin.ply");
  REQUIRE(e.triangles.size() == 1);
  CHECK(e.positions[1].x() == 3.0);
  {
    std::ofstream f("spectrad_mesh_bad.obj");
    f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n";
  }
  try {
    io::read_mesh("spectrad_mesh_bad.obj");
    FAIL("expected an InputError");
  } catch (const InputError& err) {
    CHECK(err.where().line == 4);
    CHECK(std::string(err.what()).find("out of range") != std::string::npos);
  }
  {
    std::ofstream f("spectrad_mesh_bad.ply");
    f << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 "
         "0 0\n";
  }
  CHECK_THROWS_AS(io::read_mesh("spectrad_mesh_bad.ply"), InputError);
  for (const char* f : {"spectrad_mesh_test.obj", "spectrad_mesh_test.ply", "spectrad_mesh_test_bin.ply",
                        "spectrad_mesh_bad.obj", "spectrad_mesh_bad.ply"})
    std::remove(f);
}

namespace {
// A closed, jittered UV sphere (rings x segments quads as triangle pairs, poles as fans)
// with its vertex list, rotated and shifted so no coordinate is a round number.
struct ClosedMesh {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
};
ClosedMesh closed_sphere(int rings, int segs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> J(-0.02, 0.02);
  ClosedMesh m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Vec3 shift(0.137, -0.291, 0.613);
  auto add = [&](Vec3 p) {
    m.v.push_back(R * p + shift);
    return static_cast<int>(m.v.size()) - 1;
  };
  const int top = add(Vec3(0, 0, 1)), bottom = add(Vec3(0, 0, -1));
  std::vector<std::vector<int>> ring(static_cast<std::size_t>(rings - 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs, r = 1.0 + J(rng);
      ring[static_cast<std::size_t>(i - 1)].push_back(
          add(r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th))));
    }
  for (int j = 0; j < segs; ++j) {
    const int k = (j + 1) % segs;
    m.f.push_back({top, ring[0][static_cast<std::size_t>(j)], ring[0][static_cast<std::size_t>(k)]});
    m.f.push_back({bottom, ring.back()[static_cast<std::size_t>(k)], ring.back()[static_cast<std::size_t>(j)]});
    for (int i = 0; i + 1 < rings - 1; ++i) {
      const auto& a = ring[static_cast<std::size_t>(i)];
      const auto& b = ring[static_cast<std::size_t>(i + 1)];
      m.f.push_back({a[static_cast<std::size_t>(j)], b[static_cast<std::size_t>(j)], b[static_cast<std::size_t>(k)]});
      m.f.push_back({a[static_cast<std::size_t>(j)], b[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k)]});
    }
  }
  return m;
}
}  // namespace

TEST_CASE("geometry: watertight - rays at every shared edge and vertex of a closed mesh hit it", "[geometry]") {
  // Woop, Benthin & Wald 2013: with the vertices shared exactly, a ray through an edge or a
  // vertex hits one of the faces around it. Rays from interior points aimed exactly at
  // every vertex, and at points along every edge (fractions 1/2, 1/3 and random), computed
  // from the same vertex values the triangles hold.
  const ClosedMesh m = closed_sphere(9, 17, 5);
  std::vector<Shape> shapes;
  for (const auto& t : m.f) shapes.push_back(make_triangle(m.v[t[0]], m.v[t[1]], m.v[t[2]]));
  const Accelerator bvh(&shapes, {true, true, BvhBackend::Own});
  // Embree's traversal over the same primitive tests (geometry/detail/embree_bvh.h), where built.
  const Accelerator embree(&shapes, {true, true, BvhBackend::Embree});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  long long rays = 0, missed_bvh = 0, missed_brute = 0, missed_embree = 0;
  auto shoot = [&](const Vec3& o, const Vec3& target) {
    Ray r;
    r.o = o;
    r.d = (target - o).normalized();
    ++rays;
    missed_bvh += !bvh.intersect(r);
    missed_embree += !embree.intersect(r);
    bool any = false;
    for (const auto& s : shapes) any = any || intersect(s, r).has_value();
    missed_brute += !any;
  };
  for (const Vec3& o : {Vec3(0.137, -0.291, 0.613), Vec3(0.4, -0.1, 0.5), Vec3(-0.2, -0.6, 0.9)}) {
    for (const Vec3& v : m.v) shoot(o, v);
    for (const auto& t : m.f)
      for (int e = 0; e < 3; ++e) {
        const Vec3 &a = m.v[t[e]], &b = m.v[t[(e + 1) % 3]];
        for (double f : {0.5, 1.0 / 3.0, U(rng)}) shoot(o, a + f * (b - a));
      }
  }
  INFO(rays << " rays: " << missed_brute << " missed (brute force), " << missed_bvh << " (BVH), " << missed_embree
            << " (" << (embree.backend() == BvhBackend::Embree ? "Embree" : "BVH: no Embree in this build") << ")");
  CHECK(rays > 7000);
  CHECK(missed_brute == 0);
  CHECK(missed_bvh == 0);
  CHECK(missed_embree == 0);
}

TEST_CASE("geometry: watertight - a closed box of quads has no gap at its edges and corners", "[geometry]") {
  // A box of six quads sharing their edges (corner + edge sums of the same values), with
  // coordinates that are not round numbers. Rays from inside at every corner and along
  // every edge (points at fractions), and rays that run exactly along an edge (origin on
  // it, direction along it: they graze two faces and must hit the far corner's third).
  const Vec3 lo(-0.71, -1.13, 0.07), hi(0.93, 0.87, 1.31);
  const Vec3 ex(hi.x() - lo.x(), 0, 0), ey(0, hi.y() - lo.y(), 0), ez(0, 0, hi.z() - lo.z());
  std::vector<Shape> shapes{quad(lo, ey, ex),      quad(lo + ez, ex, ey), quad(lo, ex, ez),
                            quad(lo + ey, ez, ex), quad(lo, ez, ey),      quad(lo + ex, ey, ez)};
  const Accelerator bvh(&shapes);
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(lo + (i & 1 ? ex : Vec3::Zero()) + (i & 2 ? ey : Vec3::Zero()) + (i & 4 ? ez : Vec3::Zero()));
  long long rays = 0, missed = 0;
  auto shoot = [&](const Vec3& o, const Vec3& d) {
    Ray r;
    r.o = o;
    r.d = d.normalized();
    ++rays;
    const bool hit = bvh.intersect(r).has_value();
    bool any = false;
    for (const auto& s : shapes) any = any || intersect(s, r).has_value();
    missed += !hit || !any;
  };
  const Vec3 o(0.11, -0.07, 0.69);
  for (const Vec3& c : corners) shoot(o, c - o);
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) {
      const int diff = i ^ j;
      if (diff != 1 && diff != 2 && diff != 4) continue;  // the 12 edges
      for (double f : {0.5, 0.25, 1.0 / 3.0, 0.9}) shoot(o, corners[i] + f * (corners[j] - corners[i]) - o);
      // Along the edge, from points on it.
      for (double f : {0.3, 0.5, 0.77, 0.123}) {
        const Vec3 start = corners[i] + f * (corners[j] - corners[i]);
        shoot(start, corners[j] - corners[i]);
        shoot(start, corners[i] - corners[j]);
      }
    }
  INFO(rays << " rays, " << missed << " missed");
  CHECK(rays == 8 + 12 * 12);
  CHECK(missed == 0);
}
