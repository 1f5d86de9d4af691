// The Embree backend of the accelerator (geometry/bvh.h BvhBackend, geometry/detail/embree_bvh.h)
// against spectrad's own BVH: the same closest hits to the bit (shape, t, point, barycentrics),
// the same occlusion answers, the tie rule whatever the traversal order, and the choice Auto
// makes. Both backends run geometry::intersect on every primitive they reach, so any difference
// is a primitive the float traversal failed to reach (its boxes are padded for that) or a tie
// resolved by visiting order.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "spectrad/geometry/bvh.h"
#include "spectrad/geometry/shape.h"

using namespace spectrad::geometry;

namespace {

Shape sphere(const Vec3& c, double r) {
  Shape s;
  s.kind = ShapeKind::Sphere, s.p = c, s.r = r;
  return s;
}
Shape quad(const Vec3& p, const Vec3& u, const Vec3& v) {
  Shape s;
  s.kind = ShapeKind::Quad, s.p = p, s.u = u, s.v = v, s.n = u.cross(v).normalized();
  return s;
}
Shape disk(const Vec3& c, const Vec3& n, double r) {
  Shape s;
  s.kind = ShapeKind::Disk, s.p = c, s.n = n.normalized(), s.r = r;
  return s;
}
Shape plane(const Vec3& p, const Vec3& n) {
  Shape s;
  s.kind = ShapeKind::Plane, s.p = p, s.n = n.normalized();
  return s;
}

/// A jittered sphere of triangles (shared vertices), spheres, quads and disks scattered through
/// it, and a floor plane: every kind of shape, at scales from 1e-3 to 10.
std::vector<Shape> mixed_scene() {
  std::vector<Shape> s;
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int rings = 60, segs = 120;
  std::vector<Vec3> v;
  for (int i = 0; i <= rings; ++i)
    for (int k = 0; k < segs; ++k) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * k / segs, r = 3.0 + 0.05 * u(g);
      v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  auto at = [&](int i, int k) { return v[static_cast<std::size_t>(i * segs + k % segs)]; };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segs; ++k) {
      const Vec3 a = at(i, k), b = at(i + 1, k), c = at(i + 1, k + 1), d = at(i, k + 1);
      if ((b - a).cross(c - a).norm() > 0) s.push_back(make_triangle(a, b, c));
      if ((c - a).cross(d - a).norm() > 0) s.push_back(make_triangle(a, c, d));
    }
  for (int k = 0; k < 40; ++k) {
    const Vec3 c(2 * u(g), 2 * u(g), 2 * u(g));
    s.push_back(sphere(c, 0.3 * std::abs(u(g)) + 1e-3));
    s.push_back(quad(c, 0.5 * Vec3(u(g), u(g), u(g)), 0.5 * Vec3(u(g), u(g), u(g))));
    s.push_back(disk(c + Vec3(0.1, 0, 0), Vec3(u(g), u(g), u(g) + 1.5), 0.2 * std::abs(u(g)) + 1e-3));
  }
  s.push_back(plane(Vec3(0, 0, -2.5), Vec3(0, 0, 1)));
  return s;
}

std::vector<Ray> random_rays(int n) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    Ray r;
    r.o = (i % 2 == 0) ? Vec3(2 * u(g), 2 * u(g), 2 * u(g)) : Vec3(10 * u(g), 10 * u(g), 10 + u(g));
    r.d = Vec3(u(g), u(g), u(g) - (i % 2 == 0 ? 0.0 : 1.0)).normalized();
    if (i % 5 == 0) r.t_max = 1.0 + 4.0 * std::abs(u(g));  // a shadow ray's segment
    if (i % 7 == 0) r.t_min = 1e-4;
    rays.push_back(r);
  }
  return rays;
}

}  // namespace

TEST_CASE("Embree backend: the own BVH's hits to the bit and the same occlusion answers", "[geometry][embree]") {
  if (!embree_available()) {
    WARN("this build has no Embree: only the own BVH is tested");
    const std::vector<Shape> s = mixed_scene();
    CHECK(Accelerator(&s, {true, true, BvhBackend::Embree}).backend() == BvhBackend::Own);
    return;
  }
  const std::vector<Shape> shapes = mixed_scene();
  REQUIRE(shapes.size() > 10000);
  const Accelerator own(&shapes, {true, true, BvhBackend::Own});
  const Accelerator emb(&shapes, {true, true, BvhBackend::Embree});
  CHECK(own.backend() == BvhBackend::Own);
  CHECK(emb.backend() == BvhBackend::Embree);
  long long hits = 0, differ = 0, occl_differ = 0, ignore_differ = 0;
  for (const Ray& r : random_rays(40000)) {
    const auto a = own.intersect(r), b = emb.intersect(r);
    if (a.has_value() != b.has_value()) {
      ++differ;
      continue;
    }
    if (a) {
      ++hits;
      if (a->shape != b->shape || a->t != b->t || a->p != b->p || a->b1 != b->b1 || a->b2 != b->b2 || a->ng != b->ng)
        ++differ;
      // A shadow ray that may not be blocked by the shape it aims at.
      occl_differ += own.occluded(r, a->shape) != emb.occluded(r, a->shape);
      ignore_differ += own.occluded(r, -1) != emb.occluded(r, -1);
    }
    occl_differ += own.occluded(r) != emb.occluded(r);
  }
  INFO(hits << " hits");
  CHECK(hits > 20000);
  CHECK(differ == 0);
  CHECK(occl_differ == 0);
  CHECK(ignore_differ == 0);
  // Rays from a camera 10^5 scene sizes away (a float origin there is 6e-3 off: Embree's ray
  // starts where the double ray enters the scene), and along the axes (zero direction components).
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long long far_hits = 0, far_differ = 0;
  for (int i = 0; i < 4000; ++i) {
    Ray r;
    const Vec3 target(2.5 * u(g), 2.5 * u(g), 2.5 * u(g));
    r.o = i % 2 == 0 ? Vec3(3e5, -2e5, 1e5) : Vec3(target.x(), target.y(), 3e5);
    r.d = (target - r.o).normalized();
    if (i % 2 == 1) r.d = Vec3(0, 0, -1);
    const auto a = own.intersect(r), b = emb.intersect(r);
    far_hits += a.has_value();
    far_differ += a.has_value() != b.has_value() || (a && (a->shape != b->shape || a->t != b->t));
  }
  CHECK(far_hits > 3000);
  CHECK(far_differ == 0);
  // The work counter on the Embree backend: rays and primitive tests.
  TraversalStats st;
  (void)emb.intersect(random_rays(1).front(), st);
  CHECK(st.rays == 1);
  CHECK(st.primitive_tests > 0);
}

TEST_CASE("Closest-hit ties go to the lower shape index on both backends", "[geometry][embree]") {
  // Two coincident quads (a duplicated surface) and many small spheres to make the hierarchy
  // deep: whichever order a traversal visits them in, the lower index is the hit.
  std::vector<Shape> shapes;
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) shapes.push_back(sphere(Vec3(5 * u(g), 5 * u(g), 3 + u(g)), 0.05));
  const Shape q = quad(Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  shapes.insert(shapes.begin() + 57, q);
  shapes.insert(shapes.begin() + 143, q);
  for (const BvhBackend be : {BvhBackend::Own, BvhBackend::Embree}) {
    const Accelerator acc(&shapes, {true, true, be});
    for (const Vec3& o : {Vec3(0.1, 0.2, 5), Vec3(-0.3, 0.4, -5), Vec3(0.9, -0.9, 2)}) {
      Ray r;
      r.o = o;
      r.d = (Vec3(0.05, -0.02, 0) - o).normalized();
      const auto h = acc.intersect(r);
      REQUIRE(h);
      CHECK(h->shape == 57);
    }
  }
}

TEST_CASE("Auto takes Embree from kEmbreeMinShapes bounded shapes, the own BVH below", "[geometry][embree]") {
  std::vector<Shape> few, many;
  for (std::size_t k = 0; k < kEmbreeMinShapes - 1; ++k) few.push_back(sphere(Vec3(static_cast<double>(k), 0, 0), 0.2));
  many = few;
  many.push_back(sphere(Vec3(-1, 0, 0), 0.2));
  few.push_back(plane(Vec3(0, 0, -1), Vec3(0, 0, 1)));  // unbounded: not counted
  CHECK(Accelerator(&few).backend() == BvhBackend::Own);
  CHECK(Accelerator(&many).backend() == (embree_available() ? BvhBackend::Embree : BvhBackend::Own));
  CHECK(Accelerator(&many, {true, true, BvhBackend::Own}).backend() == BvhBackend::Own);
}
