#pragma once
// Lights at infinity (light/light.h): a ray that leaves the scene sees them.
//
//   EnvironmentLight  uniform radiance L from every direction; sampled uniformly over the
//                     sphere (pdf 1 / (4 pi) [1/sr]); a surface with nothing above it
//                     receives E = pi L.
//   ConeLight         uniform radiance L from the directions within `half_angle` of `axis`
//                     (towards the light): a distant disc such as the sun or a sky patch;
//                     sampled uniformly in the cone (pdf 1 / (2 pi (1 - cos half_angle))). Its
//                     irradiance is that of a sphere of the same angular radius
//                     (radiometry/analytic_sources.h irradiance_sphere).
#include <string>

#include "spectrad/light/light.h"

namespace spectrad::light {

class EnvironmentLight final : public Light {
 public:
  explicit EnvironmentLight(Emission radiance, std::string name = "environment");
  std::string name() const override { return name_; }
  unsigned flags() const override { return kInfinite; }
  const Emission& emission() const override { return L_; }
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const override;
  SampledSpectrum radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                           const SurfacePoint* hit = nullptr) const override;
  std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const override;

 private:
  Emission L_;
  std::string name_;
};

class ConeLight final : public Light {
 public:
  ConeLight(const Vec3& axis, double half_angle_rad, Emission radiance, std::string name = "cone");
  std::string name() const override { return name_; }
  unsigned flags() const override { return kInfinite; }
  const Emission& emission() const override { return L_; }
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const override;
  SampledSpectrum radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                           const SurfacePoint* hit = nullptr) const override;
  std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const override;

 private:
  Vec3 axis_;
  double half_angle_, cos_max_;
  Emission L_;
  std::string name_;
};

}  // namespace spectrad::light
