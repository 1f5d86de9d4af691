#pragma once
// Incident light at a surface point, in the local shading frame (normal +z, the point at
// the origin). Radiances are spectral [W m^-2 sr^-1 nm^-1], intensities [W sr^-1 nm^-1],
// irradiances [W m^-2 nm^-1], all as Spectrum.
//
//   Environment  uniform radiance from every direction of the upper hemisphere
//   Directional  collimated, irradiance E (on a surface facing it) from direction `to_light`
//   Point        intensity I at position p: delta, E = I cos / r^2
//   Cone         uniform radiance inside a cone (axis, half-angle): a region of the sphere
//   Sphere       uniform radiance from a sphere (centre, radius): the cone it subtends
//   Disk         uniform radiance from a one-sided disk (centre, normal, radius)
//   Polygon      uniform radiance from a planar polygon (one-sided, counter-clockwise
//                seen from its front)
// Area lights can be sampled by solid angle (cone, sphere: uniform in the cone; disk,
// polygon: uniform by area, converted: pdf_omega = r^2 / (A |cos theta_l|)).
#include <optional>
#include <variant>
#include <vector>

#include "spectrad/brdf/brdf.h"

namespace spectrad::integrators {

using brdf::Vec2;
using brdf::Vec3;

struct EnvironmentLight {
  Param radiance;
};
struct DirectionalLight {
  Vec3 to_light;
  Param irradiance;
};
struct PointLight {
  Vec3 position;
  Param intensity;
};
struct ConeLight {
  Vec3 axis;
  double half_angle_rad;
  Param radiance;
};
struct SphereLight {
  Vec3 center;
  double radius;
  Param radiance;
};
struct DiskLight {
  Vec3 center, normal;
  double radius;
  Param radiance;
};
struct PolygonLight {
  std::vector<Vec3> vertices;
  Param radiance;
};

using Light =
    std::variant<EnvironmentLight, DirectionalLight, PointLight, ConeLight, SphereLight, DiskLight, PolygonLight>;

bool is_delta(const Light& l);

/// Radiance arriving from direction w (0 outside the light), for non-delta lights.
SampledSpectrum incident_radiance(const Light& light, const Vec3& w, const SampledWavelengths& l);

struct LightSample {
  bool valid = false;
  Vec3 w = Vec3::UnitZ();
  double pdf = 0.0;  ///< w.r.t. solid angle
};
/// Samples a direction towards an area light (std::nullopt for lights that cannot be sampled).
LightSample sample_light(const Light& light, const Vec2& u);
double light_pdf(const Light& light, const Vec3& w);

/// The solid angle the light subtends (for cone-like lights; 0 for delta lights).
double light_solid_angle(const Light& light);

}  // namespace spectrad::integrators
