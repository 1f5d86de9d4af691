#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/solid_angle.h"

using namespace spectrad;
using constants::kPi;

namespace {
// Independent check: the fraction of directions from `p` whose ray hits a disk, by a
// stratified product rule over the sphere (cos theta x phi cells, midpoint).
double numeric_disk(const Vec3& c, const Vec3& n, double r, const Vec3& p, int N) {
  double hits = 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < 2 * N; ++j) {
      const double z = -1.0 + (i + 0.5) * 2.0 / N, ph = (j + 0.5) * kPi / N, s = std::sqrt(1 - z * z);
      const Vec3 w(s * std::cos(ph), s * std::sin(ph), z);
      const double den = w.dot(n);
      if (den == 0.0) continue;
      const double t = (c - p).dot(n) / den;
      if (t > 0 && ((p + t * w) - c).norm() <= r) hits += 1.0;
    }
  return 4.0 * kPi * hits / (2.0 * N * N);
}
}  // namespace

TEST_CASE("cone: 2 pi (1 - cos alpha), hemisphere, sphere, tiny angles", "[radiometry][solid-angle]") {
  CHECK(solid_angle_cone(kPi / 2) == Approx(2 * kPi));
  CHECK(solid_angle_cone(kPi) == Approx(4 * kPi));
  CHECK(solid_angle_cone(0.3) == Approx(2 * kPi * (1 - std::cos(0.3))).epsilon(1e-14));
  CHECK(solid_angle_cone(1e-9) == Approx(kPi * 1e-18).epsilon(1e-9));  // pi alpha^2, no cancellation
  CHECK_THROWS_AS(solid_angle_cone(-0.1), InputError);
  CHECK_THROWS_AS(solid_angle_cone(4.0), InputError);
}

TEST_CASE("spherical triangle and polygons: octant, cube faces, non-convex", "[radiometry][solid-angle]") {
  CHECK(solid_angle_triangle(Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()) == Approx(kPi / 2).epsilon(1e-14));
  CHECK(solid_angle_triangle(2 * Vec3::UnitX(), 5 * Vec3::UnitY(), 0.1 * Vec3::UnitZ()) ==
        Approx(kPi / 2).epsilon(1e-14));
  // A face of a cube seen from its centre: 4 pi / 6.
  const Vec3 face[4] = {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}};
  CHECK(solid_angle_polygon(face, Vec3::Zero()) == Approx(4 * kPi / 6).epsilon(1e-13));
  CHECK(solid_angle_rectangle({1, -1, -1}, {0, 2, 0}, {0, 0, 2}, Vec3::Zero()) == Approx(4 * kPi / 6).epsilon(1e-13));
  // Non-convex L shape = three unit squares; each solid angle from the rectangle formula.
  const Vec3 p(0.3, 0.2, 1.0);
  const Vec3 L[6] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const double parts = solid_angle_rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, p) +
                       solid_angle_rectangle({1, 0, 0}, {1, 0, 0}, {0, 1, 0}, p) +
                       solid_angle_rectangle({0, 1, 0}, {1, 0, 0}, {0, 1, 0}, p);
  CHECK(solid_angle_polygon(L, p) == Approx(parts).epsilon(1e-12));
  CHECK_THROWS_AS(solid_angle_triangle(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ()), InputError);
}

TEST_CASE("disk: on-axis closed form; off-axis against polygons and sphere quadrature", "[radiometry][solid-angle]") {
  const Vec3 c(0, 0, 0), n(0, 0, 1);
  for (double d : {0.1, 1.0, 10.0})
    CHECK(solid_angle_disk(c, n, 1.0, {0, 0, d}) == Approx(2 * kPi * (1 - d / std::sqrt(d * d + 1))).epsilon(1e-13));
  for (const Vec3& p : {Vec3(0.5, 0.2, 0.7), Vec3(3.0, 1.0, 0.5), Vec3(1.0, 0.0, 0.2), Vec3(-0.2, 0.9, 2.0)}) {
    // Equal-area 4096-gon: Van Oosterom triangles, error O(N^-4) ~ 1e-12.
    const int N = 4096;
    const double a = 2 * kPi / N, rr = std::sqrt(a / std::sin(a));
    std::vector<Vec3> poly;
    for (int i = 0; i < N; ++i) poly.emplace_back(rr * std::cos(a * i), rr * std::sin(a * i), 0.0);
    const double exact = solid_angle_disk(c, n, 1.0, p);
    INFO("p = " << p.transpose());
    CHECK(exact == Approx(solid_angle_polygon(poly, p)).epsilon(1e-8));
    // Sphere quadrature of the indicator (a discontinuous integrand: O(1/N) error).
    CHECK(exact == Approx(numeric_disk(c, n, 1.0, p, 600)).epsilon(1e-2));
  }
  CHECK(solid_angle_disk(c, n, 1.0, {2.0, 0.0, 0.0}) == 0.0);
  CHECK_THROWS_AS(solid_angle_disk(c, n, -1.0, {0, 0, 1}), InputError);
  CHECK_THROWS_AS(solid_angle_disk(c, n, 1.0, {0.5, 0, 0}), InputError);
}

TEST_CASE("sphere: 2 pi (1 - sqrt(1 - (R/d)^2)); far away pi R^2 / d^2", "[radiometry][solid-angle]") {
  CHECK(solid_angle_sphere(Vec3::Zero(), 1.0, {0, 0, 2}) == Approx(2 * kPi * (1 - std::sqrt(0.75))).epsilon(1e-14));
  CHECK(solid_angle_sphere(Vec3::Zero(), 1.0, {0, 0, 1e6}) == Approx(kPi * 1e-12).epsilon(1e-11));
  CHECK_THROWS_AS(solid_angle_sphere(Vec3::Zero(), 1.0, {0, 0, 0.5}), InputError);
}

TEST_CASE("the numerical check covers the closed forms within its own error estimate", "[radiometry][solid-angle]") {
  const double a = 0.4;
  const NumericEstimate e = solid_angle_numeric([&](const Vec3& w) { return w.z() >= std::cos(a); }, 200);
  // The 95 % interval covers the truth (fixed seed: deterministic), and is informative.
  CHECK(std::abs(e.value - solid_angle_cone(a)) <= e.error);
  CHECK(e.error < 2e-3 * solid_angle_cone(a));
  CHECK(e.evaluations == 8L * 200 * 400);
  const NumericEstimate h = solid_angle_numeric([](const Vec3& w) { return w.z() > 0; }, 64);
  CHECK(h.value == Approx(2 * kPi).epsilon(1e-12));  // a hemisphere is a union of whole cells
  CHECK(h.error < 1e-12);
}

TEST_CASE("a closed surface subtends 4 pi from inside and 0 from outside", "[radiometry][solid-angle]") {
  // The six faces of the unit cube, seen from an interior and an exterior point.
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  struct Face {
    Vec3 c, e1, e2;
  };
  const Face faces[6] = {{o, y, x}, {z, x, y}, {o, x, z}, {y, z, x}, {o, z, y}, {x, y, z}};
  for (const Vec3& p : {Vec3(0.5, 0.5, 0.5), Vec3(0.1, 0.8, 0.3)}) {
    double s = 0.0;
    for (const Face& f : faces) s += solid_angle_rectangle(f.c, f.e1, f.e2, p);
    CHECK(s == Approx(4 * kPi).epsilon(1e-13));
  }
  // Outside: the visible faces' solid angles equal the hidden ones' (signed sum 0), so the
  // unsigned sum is twice the cube's apparent solid angle; check the symmetry of a pair.
  const Vec3 q(3.0, 0.5, 0.5);
  CHECK(solid_angle_rectangle(x, y, z, q) ==
        Approx(solid_angle_rectangle(o, z, y, q) + solid_angle_rectangle(o, y, x, q) +
               solid_angle_rectangle(z, x, y, q) + solid_angle_rectangle(o, x, z, q) +
               solid_angle_rectangle(y, z, x, q))
            .epsilon(1e-12));
}
