#pragma once
// Delta lights (light/light.h): a single direction reaches each receiver.
//
//   PointLight        intensity I [W sr^-1 nm^-1] at a position; optionally a spot cone:
//                     full intensity within cos_inner of its axis, pbrt-v4's smoothstep
//                     falloff to 0 at cos_outer; irradiance on a surface facing it
//                     E = I s(w) g(r) with the attenuation g(r) = 1 / (a + b r + c r^2)
//                     (the lecture's model; a = b = 0, c = 1 is the inverse-square law and
//                     the default).
//   DirectionalLight  collimated light from direction `to_light` (pointing from the scene
//                     towards the light), irradiance E [W m^-2 nm^-1] on a surface facing it.
#include <optional>
#include <string>

#include "spectrad/light/light.h"

namespace spectrad::light {

/// 1 / (a + b r + c r^2); a, b, c >= 0 and not all 0 (InputError otherwise).
struct Attenuation {
  double a = 0.0, b = 0.0, c = 1.0;
  double at(double r) const { return 1.0 / (a + r * (b + c * r)); }
  bool is_inverse_square() const { return a == 0.0 && b == 0.0 && c == 1.0; }
};

/// A spot's cone around `axis` (unit, the direction the spot points: light travels along it).
struct SpotCone {
  Vec3 axis = -Vec3::UnitZ();
  double cos_inner = 1.0, cos_outer = 0.0;
  /// Falloff for the unit direction `w` leaving the light (pbrt-v4 SpotLight::I).
  double factor(const Vec3& w) const;
};

class PointLight final : public Light {
 public:
  PointLight(Vec3 position, Emission intensity, std::optional<SpotCone> spot = std::nullopt,
             Attenuation attenuation = {}, std::string name = "point");
  std::string name() const override { return name_; }
  unsigned flags() const override { return kDelta; }
  const Emission& emission() const override { return I_; }
  bool colour_uniform() const override { return true; }
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3&, const Vec3&, const SurfacePoint*) const override { return 0.0; }
  SampledSpectrum radiance(const Vec3&, const Vec3&, const SampledWavelengths& l, const SurfacePoint*) const override {
    return SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  }
  std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const override;
  const Vec3& position() const { return position_; }
  const std::optional<SpotCone>& spot() const { return spot_; }
  const Attenuation& attenuation() const { return attenuation_; }

 private:
  Vec3 position_;
  Emission I_;
  std::optional<SpotCone> spot_;
  Attenuation attenuation_;
  std::string name_;
};

class DirectionalLight final : public Light {
 public:
  DirectionalLight(const Vec3& to_light, Emission irradiance, std::string name = "directional");
  std::string name() const override { return name_; }
  unsigned flags() const override { return kDelta; }
  const Emission& emission() const override { return E_; }
  bool colour_uniform() const override { return true; }
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3&, const Vec3&, const SurfacePoint*) const override { return 0.0; }
  SampledSpectrum radiance(const Vec3&, const Vec3&, const SampledWavelengths& l, const SurfacePoint*) const override {
    return SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  }
  std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const override;
  const Vec3& to_light() const { return to_light_; }

 private:
  Vec3 to_light_;
  Emission E_;
  std::string name_;
};

}  // namespace spectrad::light
