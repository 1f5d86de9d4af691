#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/analytic_sources.h"

using namespace spectrad;
using constants::kPi;

namespace {
// Independent check: E = integral over the receiver's hemisphere of L * hit(w) cos theta dw,
// product midpoint rule in (cos^2 theta, phi): with u = cos^2 theta, cos dw = du dphi / 2.
template <class Hit>
double numeric_irradiance(double L, const Vec3& p, const Vec3& n, Hit hit, int N) {
  const Vec3 t = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized(), b = n.cross(t);
  double s = 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < 2 * N; ++j) {
      const double u = (i + 0.5) / N, ph = (j + 0.5) * kPi / N;
      const double ct = std::sqrt(u), st = std::sqrt(1 - u);
      const Vec3 w = st * std::cos(ph) * t + st * std::sin(ph) * b + ct * n;
      if (hit(p, w)) s += 1.0;
    }
  return L * s * 0.5 * (1.0 / N) * (kPi / N);
}
}  // namespace

TEST_CASE("point and directional sources: inverse square and cosine law", "[radiometry][sources]") {
  const Vec3 n(0, 0, 1);
  CHECK(irradiance_point(10.0, {0, 0, 2}, Vec3::Zero(), n) == Approx(10.0 / 4.0));
  CHECK(irradiance_point(10.0, {2, 0, 2}, Vec3::Zero(), n) == Approx(10.0 * (2 / std::sqrt(8.0)) / 8.0));
  CHECK(irradiance_point(10.0, {0, 0, -2}, Vec3::Zero(), n) == 0.0);
  CHECK(irradiance_directional(100.0, {1, 0, 1}, n) == Approx(100.0 / std::sqrt(2.0)));
  CHECK(irradiance_directional(100.0, {1, 0, -1}, n) == 0.0);
  CHECK_THROWS_AS(irradiance_point(-1.0, {0, 0, 2}, Vec3::Zero(), n), InputError);
  CHECK_THROWS_AS(irradiance_point(1.0, Vec3::Zero(), Vec3::Zero(), n), InputError);
}

TEST_CASE("Lambertian disk: on axis pi L r^2 / (r^2 + d^2); tilted against quadrature; far field",
          "[radiometry][sources]") {
  const double L = 3.0, r = 0.5;
  const Vec3 dn(0, 0, -1), c(0, 0, 1);  // disk at height 1 facing down
  for (double d : {0.2, 1.0, 5.0})
    CHECK(irradiance_disk(L, {0, 0, d}, dn, r, Vec3::Zero(), {0, 0, 1}) ==
          Approx(kPi * L * r * r / (r * r + d * d)).epsilon(1e-13));
  auto hit = [&](const Vec3& p, const Vec3& w) {
    const double den = w.dot(dn);
    if (den >= 0) return false;
    const double tt = (c - p).dot(dn) / den;
    return tt > 0 && ((p + tt * w) - c).norm() <= r;
  };
  for (const Vec3& nn : {Vec3(0.3, 0.1, 1.0).normalized(), Vec3(1.0, 0.0, 0.3).normalized(), Vec3(1.0, 0.0, 0.0)}) {
    const Vec3 p(0.4, -0.2, 0.0);
    INFO("normal " << nn.transpose());
    // Discontinuous integrand: midpoint rule error O(1/N): 1e-2 at N = 800.
    CHECK(irradiance_disk(L, c, dn, r, p, nn) == Approx(numeric_irradiance(L, p, nn, hit, 800)).epsilon(1e-2));
  }
  // Far field: E d^2 -> pi L r^2 (an extended source obeys the inverse-square law at distance).
  const double d = 1e4;
  CHECK(irradiance_disk(L, {0, 0, d}, dn, r, Vec3::Zero(), {0, 0, 1}) * d * d == Approx(kPi * L * r * r).epsilon(1e-8));
  CHECK(irradiance_disk(L, {0, 0, 1}, {0, 0, 1}, r, Vec3::Zero(), {0, 0, 1}) == 0.0);  // seen from behind
}

TEST_CASE("Lambertian sphere: above the horizon pi L cos / H^2; partly below against quadrature",
          "[radiometry][sources]") {
  const double L = 2.0, R = 1.0;
  const Vec3 c(0, 0, 3);
  CHECK(irradiance_sphere(L, c, R, Vec3::Zero(), {0, 0, 1}) == Approx(kPi * L / 9.0).epsilon(1e-14));
  auto hit = [&](const Vec3& p, const Vec3& w) {
    const Vec3 oc = p - c;
    const double b = oc.dot(w), disc = b * b - (oc.squaredNorm() - R * R);
    return disc >= 0 && -b - std::sqrt(disc) > 0;
  };
  for (double tilt_deg : {30.0, 75.0, 85.0, 95.0, 105.0}) {
    const double t = tilt_deg * kPi / 180.0;
    const Vec3 nn(std::sin(t), 0.0, std::cos(t));
    INFO("tilt " << tilt_deg);
    CHECK(irradiance_sphere(L, c, R, Vec3::Zero(), nn) ==
          Approx(numeric_irradiance(L, Vec3::Zero(), nn, hit, 800)).epsilon(1e-2));
  }
  CHECK(irradiance_sphere(L, c, R, Vec3::Zero(), {0, 0, -1}) == 0.0);
  CHECK_THROWS_AS(irradiance_sphere(L, c, R, {0, 0, 2.5}, {0, 0, 1}), InputError);
}

TEST_CASE("Lambertian polygon: Lambert's formula, horizon clipping, M = pi L", "[radiometry][sources]") {
  const double L = 1.5;
  // A large square far above approaches a uniform sky: E -> pi L.
  const Vec3 big[4] = {{-1e4, -1e4, 1}, {1e4, -1e4, 1}, {1e4, 1e4, 1}, {-1e4, 1e4, 1}};
  CHECK(irradiance_polygon(L, big, Vec3::Zero(), {0, 0, 1}) == Approx(kPi * L).epsilon(1e-4));
  CHECK(lambertian_exitance(L) == Approx(kPi * L));
  // A vertical wall beside a tilted receiver, partly below its horizon, against quadrature.
  const Vec3 wall[4] = {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}};
  auto hit = [&](const Vec3& p, const Vec3& w) {
    if (w.x() <= 0) return false;
    const Vec3 q = p + (1.0 - p.x()) / w.x() * w;
    return std::abs(q.y()) <= 1 && std::abs(q.z()) <= 1;
  };
  for (const Vec3& nn : {Vec3(1, 0, 0), Vec3(0.3, 0, 1).normalized(), Vec3(0, 0, 1)}) {
    INFO("normal " << nn.transpose());
    CHECK(irradiance_polygon(L, wall, Vec3::Zero(), nn) ==
          Approx(numeric_irradiance(L, Vec3::Zero(), nn, hit, 800)).epsilon(1e-2));
  }
  // Facing the wall squarely: the closed form of a square seen on axis (unit distance,
  // half-side 1): E = 4 L (a / sqrt(1 + a^2)) atan(a / sqrt(1 + a^2)) with a = 1.
  const double a = 1.0, q = a / std::sqrt(1 + a * a);
  CHECK(irradiance_polygon(L, wall, Vec3::Zero(), {1, 0, 0}) == Approx(4 * L * q * std::atan(q)).epsilon(1e-13));
  CHECK(irradiance_polygon(L, wall, Vec3::Zero(), {-1, 0, 0}) == 0.0);
}
