#include "spectrad/optics/optics.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"

namespace spectrad {
namespace {
void check_ior(double eta_i, double eta_t) {
  if (!(eta_i > 0.0) || !(eta_t > 0.0) || !std::isfinite(eta_i) || !std::isfinite(eta_t))
    throw InputError({"optics", 0, "ior"}, "refractive indices must be finite and > 0");
}
}  // namespace

Vec3 reflect(const Vec3& v, const Vec3& n) { return 2.0 * n.dot(v) * n - v; }

Refraction refract(const Vec3& wi, const Vec3& n, double eta_i, double eta_t) {
  check_ior(eta_i, eta_t);
  const double eta = eta_i / eta_t;
  const double cos_i = std::min(1.0, std::max(0.0, n.dot(wi)));  // rounding can push it past 1 or below 0
  // cos^2(theta_t) = 1 - eta^2 (1 - cos_i^2), without cancellation for nearby indices (as
  // in fresnel_dielectric): ((eta_i cos_i)^2 - (eta_i - eta_t)(eta_i + eta_t)) / eta_t^2.
  const double cos2_t = ((eta_i * cos_i) * (eta_i * cos_i) - (eta_i - eta_t) * (eta_i + eta_t)) / (eta_t * eta_t);
  Refraction r;
  if (cos2_t <= 0.0 && eta_i != eta_t) {
    r.total_internal_reflection = true;
    return r;
  }
  r.cos_t = std::sqrt(std::clamp(cos2_t, 0.0, 1.0));
  // wt = -eta (tangential part of wi) - cos_t n: with the tangential part taken from the
  // unclamped n . wi, wt . n = -cos_t <= 0 even for an input a rounding below the surface.
  const Vec3 tangential = wi - n.dot(wi) * n;
  r.direction = (-eta * tangential - r.cos_t * n).normalized();
  return r;
}

SnellAngle snell(double theta_i, double eta_i, double eta_t) {
  check_ior(eta_i, eta_t);
  const double s = eta_i / eta_t * std::sin(theta_i);
  if (std::abs(s) >= 1.0) return {true, 0.0};
  return {false, std::asin(s)};
}

std::optional<double> critical_angle(double eta_i, double eta_t) {
  check_ior(eta_i, eta_t);
  if (eta_t >= eta_i) return std::nullopt;
  return std::asin(eta_t / eta_i);
}

double brewster_angle(double eta_i, double eta_t) {
  check_ior(eta_i, eta_t);
  return std::atan2(eta_t, eta_i);
}

}  // namespace spectrad
