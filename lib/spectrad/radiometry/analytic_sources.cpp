#include "spectrad/radiometry/analytic_sources.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"

namespace spectrad {
namespace {
using constants::kPi;

Vec3 unit(const Vec3& v, const char* field) {
  const double l = v.norm();
  if (!(l > 0.0) || !std::isfinite(l))
    throw InputError({"irradiance", 0, field}, "direction must be non-zero and finite");
  return v / l;
}

void check_radiance(double L) {
  if (!std::isfinite(L) || L < 0.0) throw InputError({"irradiance", 0, "radiance"}, "radiance must be finite and >= 0");
}

// Lambert: (1/2) sum Theta_i (n . Gamma_i) over the edges of a polygon (vertices relative
// to the point), signed by the polygon's orientation.
double lambert_sum(std::span<const Vec3> v, const Vec3& n) {
  double s = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = v[i].normalized(), b = v[(i + 1) % v.size()].normalized();
    const Vec3 c = a.cross(b);
    const double sn = c.norm();
    if (sn == 0.0) continue;
    const double theta = std::atan2(sn, a.dot(b));
    s += theta * n.dot(c / sn);
  }
  return 0.5 * s;
}

void basis(const Vec3& n, Vec3& u, Vec3& w) {
  u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  w = n.cross(u);
}
}  // namespace

double irradiance_point(double I, const Vec3& s, const Vec3& p, const Vec3& n_in) {
  if (!std::isfinite(I) || I < 0.0)
    throw InputError({"irradiance", 0, "intensity"}, "intensity must be finite and >= 0");
  const Vec3 n = unit(n_in, "normal");
  const Vec3 d = s - p;
  const double r2 = d.squaredNorm();
  if (r2 == 0.0) throw InputError({"irradiance", 0, "source"}, "the point source coincides with the point");
  const double c = n.dot(d) / std::sqrt(r2);
  return c > 0.0 ? I * c / r2 : 0.0;
}

double irradiance_directional(double e, const Vec3& l, const Vec3& n) {
  if (!std::isfinite(e) || e < 0.0)
    throw InputError({"irradiance", 0, "irradiance"}, "irradiance must be finite and >= 0");
  return e * std::max(0.0, unit(n, "normal").dot(unit(l, "direction")));
}

std::vector<Vec3> clip_polygon_to_halfspace(std::span<const Vec3> v, const Vec3& p, const Vec3& n) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3& a = v[i];
    const Vec3& b = v[(i + 1) % v.size()];
    const double da = n.dot(a - p), db = n.dot(b - p);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

double irradiance_polygon(double L, std::span<const Vec3> vertices, const Vec3& p, const Vec3& n_in) {
  check_radiance(L);
  if (vertices.size() < 3) throw InputError({"irradiance", 0, "polygon"}, "a polygon needs at least 3 vertices");
  const Vec3 n = unit(n_in, "normal");
  std::vector<Vec3> c = clip_polygon_to_halfspace(vertices, p, n);
  if (c.size() < 3) return 0.0;
  for (auto& x : c) x -= p;
  return L * std::abs(lambert_sum(c, n));
}

double irradiance_disk(double L, const Vec3& center, const Vec3& dn_in, double r, const Vec3& p, const Vec3& n_in) {
  check_radiance(L);
  if (!(r > 0.0) || !std::isfinite(r)) throw InputError({"irradiance", 0, "radius"}, "disk radius must be > 0");
  const Vec3 n = unit(n_in, "normal"), dn = unit(dn_in, "disk-normal");
  // The disk emits from its front face only: the point must be in front of it.
  if (dn.dot(p - center) <= 0.0) return 0.0;
  Vec3 u, w;
  basis(dn, u, w);
  const double lowest = n.dot(center - p) - r * std::sqrt(std::max(0.0, 1.0 - n.dot(dn) * n.dot(dn)));
  if (lowest >= 0.0) {
    auto integrand = [&](double psi) {
      const Vec3 v = center + r * (std::cos(psi) * u + std::sin(psi) * w) - p;
      const Vec3 dv = r * (-std::sin(psi) * u + std::cos(psi) * w);
      return n.dot(v.cross(dv)) / v.squaredNorm();
    };
    double prev = 0.0;
    for (int m = 64; m <= (1 << 22); m *= 2) {
      double sum = 0.0;
      for (int i = 0; i < m; ++i) sum += integrand(2.0 * kPi * i / m);
      const double est = std::abs(0.5 * sum * 2.0 * kPi / m);
      if (m > 64 && std::abs(est - prev) <= 1e-14 * est) return L * est;
      prev = est;
    }
    return L * prev;
  }
  // Partly below the horizon: an equal-area regular polygon, clipped.
  const int N = 8192;
  const double a = 2.0 * kPi / N, rr = r * std::sqrt(a / std::sin(a));
  std::vector<Vec3> poly(N);
  for (int i = 0; i < N; ++i) poly[i] = center + rr * (std::cos(a * i) * u + std::sin(a * i) * w);
  return irradiance_polygon(L, poly, p, n);
}

double irradiance_sphere(double L, const Vec3& center, double R, const Vec3& p, const Vec3& n_in) {
  check_radiance(L);
  if (!(R > 0.0) || !std::isfinite(R)) throw InputError({"irradiance", 0, "radius"}, "sphere radius must be > 0");
  const Vec3 n = unit(n_in, "normal");
  const Vec3 d = center - p;
  const double dist = d.norm();
  if (dist <= R) throw InputError({"irradiance", 0, "point"}, "the point is inside or on the sphere");
  const double H = dist / R;
  const double ct = std::clamp(n.dot(d) / dist, -1.0, 1.0);
  const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
  const double x = std::sqrt(H * H - 1.0);
  double F;
  if (ct >= 1.0 / H) {
    F = ct / (H * H);
  } else if (ct <= -1.0 / H) {
    F = 0.0;
  } else {
    const double y = -x * ct / st;
    const double sy = std::sqrt(std::max(0.0, 1.0 - y * y));
    F = (ct * std::acos(std::clamp(y, -1.0, 1.0)) - x * st * sy) / (kPi * H * H) + std::atan(st * sy / x) / kPi;
  }
  return kPi * L * F;
}

double lambertian_exitance(double L) {
  check_radiance(L);
  return kPi * L;
}

}  // namespace spectrad
