#pragma once
// Area lights (light/light.h): uniform radiance L [W m^-2 sr^-1 nm^-1] leaving one or more
// geometry shapes, from the side their normal points to (quad, disk, triangle: the front;
// sphere: outward) or from both sides. The scene's emitting shapes and meshes, and the
// hemispherical integrators' disk, sphere and polygon sources, are ShapeLights.
//
// Sampling: a shape chosen in proportion to its area (u[0] picks it and is reused, rescaled,
// for the point), then geometry::sample_direction (spheres: uniform in the subtended cone;
// others: uniform by area, p_omega = p_A r^2 / |cos theta_l|, Veach 1997 eq. 8.10), so the
// density of a direction w reaching shape k is (A_k / A) p_k(w) w.r.t. solid angle. From the
// back of a one-sided light a sample is valid with L = 0.
// Closed forms: a single disk, sphere, quad or triangle, or shapes that all lie in one plane
// (a planar polygon light), by radiometry/analytic_sources.h.
// A textured light (texture/texture.h's emission images) emits, at each point, its texture's
// value at the point's (u, v) (geometry::surface_uv_at; a point lookup) in both colour models,
// and 0 at emission-line slots; its emission() is the texture's mean (what wavelength sampling
// and the plan read), it has no closed form, and it is sampled by area as an untextured one.
#include <string>
#include <vector>

#include "spectrad/geometry/shape.h"
#include "spectrad/light/light.h"
#include "spectrad/texture/texture.h"

namespace spectrad::light {

class ShapeLight final : public Light {
 public:
  /// `first_index`: the caller's index of shapes[0] (SurfacePoint::shape uses the caller's
  /// numbering; shapes are consecutive). InputError for no shapes, unbounded ones (planes) or
  /// a total area of zero.
  ShapeLight(std::vector<geometry::Shape> shapes, Emission radiance, bool two_sided = false, int first_index = 0,
             std::string name = "area", texture::TexturePtr texture = nullptr);
  std::string name() const override { return name_; }
  unsigned flags() const override { return 0; }
  const Emission& emission() const override { return L_; }
  bool colour_uniform() const override { return !texture_; }
  double radiance_scale(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const override;
  LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const override;
  double pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const override;
  SampledSpectrum radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                           const SurfacePoint* hit = nullptr) const override;
  std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const override;

  double area() const { return area_; }
  bool two_sided() const { return two_sided_; }
  const std::vector<geometry::Shape>& shapes() const { return shapes_; }

 private:
  // The shape a ray from p along w meets first (local index, point, normal); false if none.
  bool find(const Vec3& p, const Vec3& w, const SurfacePoint* hit, std::size_t& k, SurfacePoint& q) const;
  // The emission at point q of shape k (the texture's there, or L_).
  SampledSpectrum emitted(std::size_t k, const Vec3& q, const SampledWavelengths& l) const;
  texture::TexturePtr texture_;
  std::vector<geometry::Shape> shapes_;
  std::vector<double> cdf_;  ///< cumulative areas, cdf_.back() == area_
  double area_ = 0.0;
  Emission L_;
  bool two_sided_;
  int first_;
  std::string name_;
};

/// A one-sided disk emitting along `normal`.
LightPtr make_disk_light(const Vec3& centre, const Vec3& normal, double radius, Emission radiance);
/// A sphere emitting outwards.
LightPtr make_sphere_light(const Vec3& centre, double radius, Emission radiance);
/// A one-sided convex planar polygon emitting from its front (vertices counter-clockwise seen
/// from the front), as a fan of triangles.
LightPtr make_polygon_light(const std::vector<Vec3>& vertices, Emission radiance);

}  // namespace spectrad::light
