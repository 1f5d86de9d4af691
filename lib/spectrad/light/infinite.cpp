#include "spectrad/light/infinite.h"

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/radiometry/analytic_sources.h"

namespace spectrad::light {
namespace {
using constants::kPi;
}  // namespace

EnvironmentLight::EnvironmentLight(Emission radiance, std::string name)
    : L_(std::move(radiance)), name_(std::move(name)) {}

LightSample EnvironmentLight::sample(const Vec3&, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  s.wi = warp::spherical(1.0 - 2.0 * u[0], 2.0 * kPi * u[1]);
  s.pdf = 1.0 / (4.0 * kPi);
  s.L = L_.at(l);
  s.valid = true;
  return s;
}

double EnvironmentLight::pdf(const Vec3&, const Vec3&, const SurfacePoint*) const { return 1.0 / (4.0 * kPi); }

SampledSpectrum EnvironmentLight::radiance(const Vec3&, const Vec3&, const SampledWavelengths& l,
                                           const SurfacePoint*) const {
  return L_.at(l);
}

std::optional<SampledSpectrum> EnvironmentLight::irradiance(const Vec3&, const Vec3&,
                                                            const SampledWavelengths& l) const {
  return L_.at(l) * kPi;  // the cosine-weighted hemisphere: pi sr
}

ConeLight::ConeLight(const Vec3& axis, double half_angle, Emission radiance, std::string name)
    : axis_(axis),
      half_angle_(half_angle),
      cos_max_(std::cos(half_angle)),
      L_(std::move(radiance)),
      name_(std::move(name)) {
  if (!(axis.norm() > 0.0) || !axis.allFinite()) throw InputError({"cone light", 0, "axis"}, "must be non-zero");
  if (!(half_angle > 0.0 && half_angle <= kPi))
    throw InputError({"cone light", 0, "half_angle"}, "must be in (0, pi] rad");
  axis_.normalize();
}

LightSample ConeLight::sample(const Vec3&, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  const double c = 1.0 - u[0] * (1.0 - cos_max_);
  const Vec3 w = warp::spherical(c, 2.0 * kPi * u[1]);
  Vec3 t, b;
  warp::orthonormal_basis(axis_, t, b);
  s.wi = (w.x() * t + w.y() * b + w.z() * axis_).normalized();
  s.pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max_));
  s.L = L_.at(l);
  s.valid = true;
  return s;
}

double ConeLight::pdf(const Vec3&, const Vec3& w, const SurfacePoint*) const {
  return w.dot(axis_) >= cos_max_ ? 1.0 / (2.0 * kPi * (1.0 - cos_max_)) : 0.0;
}

SampledSpectrum ConeLight::radiance(const Vec3&, const Vec3& w, const SampledWavelengths& l,
                                    const SurfacePoint*) const {
  if (w.dot(axis_) >= cos_max_) return L_.at(l);
  return SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
}

std::optional<SampledSpectrum> ConeLight::irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const {
  if (half_angle_ >= 0.5 * kPi) return std::nullopt;  // wider than a hemisphere: no sphere subtends it
  // A sphere of radius sin(a) at unit distance subtends exactly this cone of directions.
  return L_.at(l) * irradiance_sphere(1.0, p + axis_, std::sin(half_angle_), p, n);
}

}  // namespace spectrad::light
