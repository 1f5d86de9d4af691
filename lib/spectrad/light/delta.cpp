#include "spectrad/light/delta.h"

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/radiometry/analytic_sources.h"

namespace spectrad::light {

double SpotCone::factor(const Vec3& w) const {
  const double c = w.dot(axis);
  if (c >= cos_inner) return 1.0;
  if (c <= cos_outer) return 0.0;
  // Smoothstep between the outer and inner cone (pbrt-v4 SpotLight::I).
  const double t = (c - cos_outer) / (cos_inner - cos_outer);
  return t * t * (3.0 - 2.0 * t);
}

PointLight::PointLight(Vec3 position, Emission intensity, std::optional<SpotCone> spot, Attenuation att,
                       std::string name)
    : position_(std::move(position)),
      I_(std::move(intensity)),
      spot_(std::move(spot)),
      attenuation_(att),
      name_(std::move(name)) {
  if (!position_.allFinite()) throw InputError({"point light", 0, "position"}, "must be finite");
  if (!(att.a >= 0.0 && att.b >= 0.0 && att.c >= 0.0) || !(att.a + att.b + att.c > 0.0) ||
      !std::isfinite(att.a + att.b + att.c))
    throw InputError({"point light", 0, "attenuation"}, "a, b, c must be finite, >= 0 and not all 0");
  if (spot_) {
    if (!(spot_->axis.norm() > 0.0) || !spot_->axis.allFinite())
      throw InputError({"spot light", 0, "direction"}, "must be a non-zero finite vector");
    spot_->axis.normalize();
    if (!(spot_->cos_outer <= spot_->cos_inner))
      throw InputError({"spot light", 0, "falloff"}, "the inner cone must lie inside the outer one");
  }
}

LightSample PointLight::sample(const Vec3& p, const Vec2&, const SampledWavelengths& l) const {
  LightSample s;
  const Vec3 d = position_ - p;
  const double r = d.norm();
  if (!(r > 0.0)) return s;  // the receiver is at the light
  s.wi = d / r;
  s.dist = r;
  s.delta = true;
  s.pdf = 1.0;
  s.scale = (spot_ ? spot_->factor(-s.wi) : 1.0) * attenuation_.at(r);
  s.L = I_.at(l) * s.scale;
  s.valid = true;
  return s;
}

std::optional<SampledSpectrum> PointLight::irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const {
  // radiometry's closed form E = I cos(theta) / r^2, rescaled for a non-physical attenuation.
  const Vec3 d = position_ - p;
  const double r = d.norm();
  if (!(r > 0.0)) return std::nullopt;
  const double spot = spot_ ? spot_->factor(-d / r) : 1.0;
  const double unit = irradiance_point(1.0, position_, p, n) * r * r * attenuation_.at(r);
  return I_.at(l) * (spot * unit);
}

DirectionalLight::DirectionalLight(const Vec3& to_light, Emission irradiance, std::string name)
    : to_light_(to_light), E_(std::move(irradiance)), name_(std::move(name)) {
  if (!(to_light.norm() > 0.0) || !to_light.allFinite())
    throw InputError({"directional light", 0, "direction"}, "must be a non-zero finite vector");
  to_light_.normalize();
}

LightSample DirectionalLight::sample(const Vec3&, const Vec2&, const SampledWavelengths& l) const {
  LightSample s;
  s.wi = to_light_;
  s.delta = true;
  s.pdf = 1.0;
  s.L = E_.at(l);
  s.valid = true;
  return s;
}

std::optional<SampledSpectrum> DirectionalLight::irradiance(const Vec3&, const Vec3& n,
                                                            const SampledWavelengths& l) const {
  return E_.at(l) * irradiance_directional(1.0, to_light_, n);
}

}  // namespace spectrad::light
