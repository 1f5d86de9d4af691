#include "spectrad/brdf/lobed.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"

namespace spectrad::brdf {

void check_exponent(double n) {
  if (!(n >= 0.0) || !std::isfinite(n))
    throw InputError({"brdf", 0, "exponent"}, "the exponent must be finite and >= 0");
}

Vec3 sample_lobe(const Vec3& a, double n, const Vec2& u, double& pdf) {
  const double c = std::pow(std::max(u[0], 1e-300), 1.0 / (n + 1.0));
  const Vec3 l = warp::spherical(c, 2.0 * warp::kPi * u[1]);
  Vec3 t, b;
  warp::orthonormal_basis(a, t, b);
  pdf = (n + 1.0) / (2.0 * warp::kPi) * std::pow(c, n);
  return (l.x() * t + l.y() * b + l.z() * a).normalized();
}

double lobe_pdf(const Vec3& a, double n, const Vec3& w) {
  const double c = a.dot(w);
  return c > 0.0 ? (n + 1.0) / (2.0 * warp::kPi) * std::pow(c, n) : 0.0;
}

}  // namespace spectrad::brdf
