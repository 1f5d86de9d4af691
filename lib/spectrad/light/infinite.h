#pragma once
// Lights at infinity (light/light.h): a ray that leaves the scene sees them.
//
//   EnvironmentLight  uniform radiance L from every direction; sampled uniformly over the
//                     sphere (pdf 1 / (4 pi) [1/sr]); a surface with nothing above it
//                     receives E = pi L.
//   EnvMapLight       radiance from a latitude-longitude emission texture (texture/texture.h):
//                     the direction w (towards the light), theta from +z and phi = atan2(y, x),
//                     reads (u, v) = (phi / 2 pi, 1 - theta / pi), the sphere's texture
//                     coordinates (geometry::surface_uv): the image's top row at the zenith,
//                     u growing counter-clockwise seen from above (a uv_offset of [d, 0] turns
//                     the sky by -360 d degrees about +z). Sampled by a piecewise-constant
//                     density over the image's texel cells proportional to (the largest weight
//                     in the cell's 3 x 3 neighbourhood + 1e-3 of the mean weight) sin(theta)
//                     (pbrt-v4's ImageInfiniteLight, Pharr et al. 4th ed. sec. 12.5, in
//                     latitude-longitude; the floor keeps the density > 0 wherever a filtered
//                     lookup can be), uniform within a cell in (u, v): p(w) = p(u, v) /
//                     (2 pi^2 sin theta) [1/sr]. Weights are the cells' luminance (the caller's).
//                     No closed-form irradiance.
//   ConeLight         uniform radiance L from the directions within `half_angle` of `axis`
//                     (towards the light): a distant disc such as the sun or a sky patch;
//                     sampled uniformly in the cone (pdf 1 / (2 pi (1 - cos half_angle))). Its
//                     irradiance is that of a sphere of the same angular radius
//                     (radiometry/analytic_sources.h irradiance_sphere).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectrad/light/light.h"
#include "spectrad/texture/texture.h"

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
  bool irradiance_everywhere() const override { return true; }

 private:
  Emission L_;
  std::string name_;
};

/// How an environment map's image covers the sphere: latitude-longitude (row 0 the zenith, u the
/// azimuth; every renderer's classic), or Clarberg 2008's equal-area octahedral square (pbrt-v4's
/// environment images: the centre the zenith +z, the corners the nadir, every texel the same solid
/// angle 4 pi / texels).
enum class EnvMapping { LatLong, EqualAreaOctahedral };

/// Clarberg 2008's equal-area map of the square [0, 1]^2 (row 0 = t 0 at the top, as pbrt-v4's
/// images) onto the unit sphere and back (pbrt-v4 EqualAreaSquareToSphere / EqualAreaSphereToSquare).
Vec3 equal_area_square_to_sphere(const Vec2& st);
Vec2 equal_area_sphere_to_square(const Vec3& w);

class EnvMapLight final : public Light {
 public:
  /// `weights`: one per texel cell of the map's width x height (row 0 at the top), >= 0 with a
  /// positive sum; `mean` the map's mean emission (emission()). `frame`: an orthogonal matrix
  /// taking a world direction to the map's coordinates, in which the map's zenith is +z and u grows
  /// from +x towards +y (a rotation, or with a reflection a map whose u runs the other way, as
  /// Mitsuba 3's); none: the world's. InputError otherwise.
  EnvMapLight(texture::TexturePtr map, const std::vector<double>& weights, Emission mean,
              std::string name = "environment", std::optional<Eigen::Matrix3d> frame = std::nullopt,
              EnvMapping mapping = EnvMapping::LatLong);
  std::string name() const override { return name_; }
  unsigned flags() const override { return kInfinite; }
  const Emission& emission() const override { return mean_; }
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const override;
  SampledSpectrum radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                           const SurfacePoint* hit = nullptr) const override;

 private:
  texture::TexturePtr map_;
  int w_, h_;
  std::vector<double> row_cdf_;   ///< h_ + 1 entries, 0 to 1
  std::vector<double> cell_cdf_;  ///< per row, w_ + 1 entries, 0 to 1
  std::vector<double> p_uv_;      ///< the density over (u, v) in each cell (mean 1)
  Emission mean_;
  std::string name_;
  std::optional<Eigen::Matrix3d> frame_;
  EnvMapping mapping_ = EnvMapping::LatLong;
  Vec3 to_map(const Vec3& w) const { return frame_ ? Vec3(*frame_ * w) : w; }
  /// The texture's (u, v) (v = 0 at the image's bottom) of a direction in the map's frame.
  Vec2 uv_of(const Vec3& m) const;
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
  bool irradiance_everywhere() const override { return true; }

 private:
  Vec3 axis_;
  double half_angle_, cos_max_;
  Emission L_;
  std::string name_;
};

}  // namespace spectrad::light
