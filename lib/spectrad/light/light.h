#pragma once
// The one light interface. Every light of spectrad is a light::Light: the scene's point,
// spot, directional, environment and area lights (the renderer's next-event estimation and
// MIS), the sources of the hemispherical integrators (integrate/reflected.h), and the
// lights of the lecture's per-vertex Phong job (render/phong_shade.h).
//
// Conventions. World space, lengths in metres. `p` is the receiving point, and every
// direction a light takes or returns points away from the receiver, towards the light
// (docs/conventions.md: directions point away from the surface). Emission is per nm of
// wavelength, in the light's own radiometric quantity:
//   point, spot                 intensity I [W sr^-1 nm^-1]
//   directional                 irradiance E on a surface facing it [W m^-2 nm^-1]
//   environment, cone, area     radiance L [W m^-2 sr^-1 nm^-1]
// and is evaluated at a SampledWavelengths set: wavelengths (the continuum, and at a line
// slot the emission lines there) or the RGB model's channels (the emission's RGB value).
//
// sample(p, u, l) draws a direction wi towards the light from a point u of the unit square:
//   non-delta lights  pdf = density of wi w.r.t. solid angle at p [1/sr], L = the radiance
//                     arriving along wi (0 from the back of a one-sided emitter);
//   delta lights      delta = true, pdf = 1 (the direction is certain), L = the irradiance
//                     the light gives a surface facing wi: I s(wi) g(r) for a point light (s
//                     the spot falloff, g the attenuation, 1 / r^2 physically), E for a
//                     directional one.
// Either way the reflected radiance estimate is f(wi, wo) cos(theta_i) L / pdf (Veach 1997,
// eq. 9.7; for delta lights the integral collapses to that one term).
// pdf(p, w) and radiance(p, w) give the density and the radiance of a non-delta light for a
// direction w from p (0 if w misses it); a caller that has intersected the light's surface
// already (the path tracer) passes the hit so the light need not intersect again.
// irradiance(p, n) is the closed form of the unoccluded irradiance on a surface at p with
// unit normal n, where one exists (radiometry/analytic_sources.h).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::light {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

/// A light's emission in both colour models: a spectral continuum (per nm), optional emission
/// lines (wavelength [nm], value integrated over the line, the unit without per-nm), and the
/// RGB-model value (K_m times the linear working-space RGB of its XYZ, so an RGB render's Y is
/// photometric). A light built from a spectrum alone has no RGB value (an RGB set throws
/// std::logic_error); one built from RGB alone has no spectrum.
class Emission {
 public:
  Emission() = default;
  Emission(Spectrum continuum);  // NOLINT(google-explicit-constructor): a spectrum is an emission
  Emission(Spectrum continuum, std::vector<std::pair<double, double>> lines, std::optional<Eigen::Vector3d> rgb);
  /// RGB only (the lecture's Phong lights).
  static Emission rgb_only(const Eigen::Vector3d& rgb);
  /// This emission with an analytic continuum (a blackbody: an exp per wavelength) looked up
  /// in a table on [lo_nm, hi_nm] within 1e-6 relative (spectrum/analytic.h lookup_table),
  /// the analytic function outside it; unchanged when no table applies. For the renderer,
  /// which evaluates each camera sample's wavelengths anew. The table is built at the first
  /// evaluation at wavelengths (once, thread-safe; a few ms), so loading a scene costs nothing.
  Emission with_lookup_table(double lo_nm, double hi_nm) const;
  /// This emission with its continuum 0 below `nm` (lines kept): a fluorescent scene's
  /// excitation reaches wavelengths where a lamp's table has no data, and there its emission is
  /// taken as none rather than its end value carried outwards (scene/scene.h finalize()).
  Emission with_floor(double nm) const;
  double floor_nm() const { return floor_nm_; }

  /// At every slot of `l` (header comment).
  SampledSpectrum at(const SampledWavelengths& l) const;
  const Spectrum& continuum() const { return continuum_; }
  const std::vector<std::pair<double, double>>& lines() const { return lines_; }
  bool has_spectrum() const { return has_spectrum_; }
  bool has_rgb() const { return rgb_.has_value(); }
  /// The RGB-model value (std::logic_error without one).
  const Eigen::Vector3d& rgb() const;

 private:
  Spectrum continuum_;
  struct Lookup;                    ///< a table of the continuum, built once (with_lookup_table)
  std::shared_ptr<Lookup> lookup_;  ///< shared by copies: the same content
  std::vector<std::pair<double, double>> lines_;
  std::optional<Eigen::Vector3d> rgb_;
  bool has_spectrum_ = false;
  double floor_nm_ = 0.0;
  std::uint64_t uid_ = fresh_identity();  ///< the content's memo key (spectrum/sampled.h)
};

/// Where a ray from the receiver met a light's surface (for lights that have one).
struct SurfacePoint {
  Vec3 p = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();  ///< the surface's geometric normal there (not flipped towards the ray)
  int shape = -1;          ///< the caller's index of the shape hit (ShapeLight: its scene index)
};

struct LightSample {
  bool valid = false;  ///< false: no direction (e.g. the receiver lies on the light)
  bool delta = false;
  Vec3 wi = Vec3::UnitZ();
  double dist = std::numeric_limits<double>::infinity();  ///< to the sampled point; inf at infinity
  double pdf = 0.0;                                       ///< [1/sr]; 1 for delta lights
  SampledSpectrum L;                                      ///< radiance, or irradiance for delta lights
  /// L = emission().at(l) x scale: the spot falloff times the attenuation for a point light,
  /// 0 from the back of a one-sided emitter, 1 otherwise (the geometry, without the colour).
  double scale = 1.0;
  Vec3 n = Vec3::Zero();  ///< the light's normal at the point (area lights)
  int shape = -1;         ///< area lights: the caller's index of the primitive sampled (SurfacePoint::shape)
};

class Light {
 public:
  enum Flag : unsigned {
    kDelta = 1u << 0,     ///< a single direction from each point (point, spot, directional)
    kInfinite = 1u << 1,  ///< at infinity: rays that escape the scene see it (environment, cone)
  };
  virtual ~Light() = default;
  virtual std::string name() const = 0;
  virtual unsigned flags() const = 0;
  bool is_delta() const { return (flags() & kDelta) != 0; }
  bool is_infinite() const { return (flags() & kInfinite) != 0; }
  virtual const Emission& emission() const = 0;

  virtual LightSample sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const = 0;
  /// Density w.r.t. solid angle at p of sample() returning w (0 for delta lights).
  virtual double pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const = 0;
  /// Radiance arriving at p from direction w (0 if w misses the light; 0 for delta lights).
  virtual SampledSpectrum radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                                   const SurfacePoint* hit = nullptr) const = 0;
  /// Closed-form unoccluded irradiance at p on a surface of unit normal n, where one exists.
  virtual std::optional<SampledSpectrum> irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const;
  /// irradiance() has a value at every point and normal (the render plan's closed forms rely on it).
  virtual bool irradiance_everywhere() const { return false; }
  /// sample(p, u, l).L is emission().at(l) times sample's `scale` for every p and u (no texture
  /// varies the colour over the light): the renderer may then integrate the light's colour over
  /// wavelength exactly (render/detail/path.h).
  virtual bool colour_uniform() const { return false; }
  /// For a colour_uniform light with a surface: radiance(p, w, l, hit) is emission().at(l) times
  /// this (1 where w reaches the emitting side, 0 otherwise). std::logic_error for other lights.
  virtual double radiance_scale(const Vec3& p, const Vec3& w, const SurfacePoint* hit = nullptr) const;
};

using LightPtr = std::shared_ptr<const Light>;

}  // namespace spectrad::light
