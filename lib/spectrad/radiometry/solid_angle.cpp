#include "spectrad/radiometry/solid_angle.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"

namespace spectrad {
namespace {
using constants::kPi;

// Signed solid angle of the triangle (sign of the triple product).
double signed_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

// An orthonormal pair spanning the plane normal to n.
void basis(const Vec3& n, Vec3& u, Vec3& w) {
  u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  w = n.cross(u);
}
}  // namespace

double solid_angle_cone(double alpha) {
  if (!(alpha >= 0.0 && alpha <= kPi))
    throw InputError({"solid-angle", 0, "cone-half-angle"}, "half-angle must be in [0, 180] degrees");
  // 2 pi (1 - cos a) = 4 pi sin^2(a/2), without cancellation for small a.
  const double s = std::sin(0.5 * alpha);
  return 4.0 * kPi * s * s;
}

double solid_angle_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (a.norm() == 0.0 || b.norm() == 0.0 || c.norm() == 0.0)
    throw InputError({"solid-angle", 0, "triangle"}, "a vertex coincides with the point");
  return std::abs(signed_triangle(a, b, c));
}

double solid_angle_polygon(std::span<const Vec3> v, const Vec3& p) {
  if (v.size() < 3) throw InputError({"solid-angle", 0, "polygon"}, "a polygon needs at least 3 vertices");
  double s = 0.0;
  const Vec3 a = v[0] - p;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) s += signed_triangle(a, v[i] - p, v[i + 1] - p);
  return std::abs(s);
}

double solid_angle_rectangle(const Vec3& corner, const Vec3& e1, const Vec3& e2, const Vec3& point) {
  if (e1.cross(e2).norm() == 0.0) throw InputError({"solid-angle", 0, "rectangle"}, "edges are parallel or zero");
  const Vec3 v[4] = {corner, corner + e1, corner + e1 + e2, corner + e2};
  return solid_angle_polygon(v, point);
}

double solid_angle_disk(const Vec3& center, const Vec3& normal_in, double r, const Vec3& p) {
  if (!(r > 0.0) || !std::isfinite(r)) throw InputError({"solid-angle", 0, "radius"}, "disk radius must be > 0");
  if (normal_in.norm() == 0.0) throw InputError({"solid-angle", 0, "normal"}, "disk normal is zero");
  const Vec3 n = normal_in.normalized();
  const double h = std::abs((p - center).dot(n));
  const Vec3 foot = p - (p - center).dot(n) * n;
  const double rho = (foot - center).norm();
  if (h == 0.0) {
    if (rho < r) throw InputError({"solid-angle", 0, "point"}, "the point lies on the disk");
    return 0.0;
  }
  if (rho < 1e-12 * r) return 4.0 * kPi * std::pow(std::sin(0.5 * std::atan2(r, h)), 2);
  Vec3 u, w;
  basis(n, u, w);
  auto integrand = [&](double psi) {
    const Vec3 q = center + r * (std::cos(psi) * u + std::sin(psi) * w);
    const Vec3 dq = r * (-std::sin(psi) * u + std::cos(psi) * w);
    const Vec3 s = q - foot;
    const double s2 = s.squaredNorm();
    const double dphi = s.cross(dq).dot(n) / s2;
    return (1.0 - h / std::sqrt(h * h + s2)) * dphi;
  };
  double prev = 0.0;
  for (int m = 64; m <= (1 << 22); m *= 2) {
    double sum = 0.0;
    for (int i = 0; i < m; ++i) sum += integrand(2.0 * kPi * i / m);
    const double est = std::abs(sum * 2.0 * kPi / m);
    if (m > 64 && std::abs(est - prev) <= 1e-14 * est) return est;
    prev = est;
  }
  return prev;
}

double solid_angle_sphere(const Vec3& center, double R, const Vec3& p) {
  if (!(R > 0.0)) throw InputError({"solid-angle", 0, "radius"}, "sphere radius must be > 0");
  const double d = (center - p).norm();
  if (d <= R) throw InputError({"solid-angle", 0, "point"}, "the point is inside the sphere");
  const double s = R / d;
  // 2 pi (1 - sqrt(1 - s^2)) = 2 pi s^2 / (1 + sqrt(1 - s^2)), without cancellation.
  return 2.0 * kPi * s * s / (1.0 + std::sqrt(1.0 - s * s));
}

NumericEstimate solid_angle_numeric(const std::function<bool(const Vec3&)>& hit, int n, const Vec3& axis,
                                    double half_angle) {
  if (n < 4 || n > 20000) throw InputError({"solid-angle", 0, "n"}, "grid size must be in [4, 20000]");
  if (!(half_angle > 0.0 && half_angle <= kPi) || !axis.allFinite() || !(axis.norm() > 0.0))
    throw InputError({"solid-angle", 0, "cone"}, "the sampling cone needs a non-zero axis and a half-angle in (0, pi]");
  // The cone's frame: z' along the axis.
  const Vec3 w = axis.normalized();
  // (The world's x, y for the +z axis: the whole-sphere default samples as it always has.)
  const Vec3 t = w == Vec3::UnitZ() ? Vec3::UnitX()
                                    : (std::abs(w.x()) > 0.9 ? Vec3::UnitY() : Vec3::UnitX()).cross(w).normalized();
  const Vec3 b = w.cross(t);
  const double z_min = half_angle == kPi ? -1.0 : std::cos(half_angle);
  const double cone = 2.0 * kPi * (1.0 - z_min);  // its solid angle
  // 8 independent jittered (stratified) replicas: each is unbiased; their spread gives the
  // error of the mean. Fixed seed: results are reproducible.
  constexpr int kReplicas = 8;
  numeric::Rng rng(0x5eed5eedULL);
  NumericEstimate e;
  double v[kReplicas];
  for (int r = 0; r < kReplicas; ++r) {
    long hits = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double z = z_min + (i + rng.uniform()) * (1.0 - z_min) / n, ph = (j + rng.uniform()) * kPi / n;
        const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
        hits += hit(s * std::cos(ph) * t + s * std::sin(ph) * b + z * w) ? 1 : 0;
        ++e.evaluations;
      }
    v[r] = cone * static_cast<double>(hits) / (2.0 * n * n);
  }
  double mean = 0.0, var = 0.0;
  for (double x : v) mean += x / kReplicas;
  for (double x : v) var += (x - mean) * (x - mean) / (kReplicas - 1);  // two-pass
  e.value = mean;
  e.error = 2.365 * std::sqrt(var / kReplicas);  // Student t, 7 d.o.f., 95 %
  return e;
}

}  // namespace spectrad
