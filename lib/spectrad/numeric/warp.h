#pragma once
// Warps from the unit square to directions, with their densities. Directions live in the
// local shading frame (normal = +z); every pdf is with respect to solid angle [1/sr].
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "spectrad/numeric/constants.h"

namespace spectrad::warp {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

using constants::kPi;  // the one pi (numeric/constants.h)

/// Uniform on the upper hemisphere: pdf = 1 / (2 pi).
Vec3 uniform_hemisphere(const Vec2& u);
inline double uniform_hemisphere_pdf(const Vec3& w) { return w.z() >= 0.0 ? 1.0 / (2.0 * kPi) : 0.0; }

/// Cosine-weighted (Malley's method through Shirley-Chiu's concentric disk):
/// pdf = cos(theta) / pi. u -> 1 maps to the rim, where the pdf is 0: callers must treat
/// pdf == 0 as "no sample" (pbrt issue #313), and this warp clamps z >= 1e-12 to keep the
/// weight f cos / pdf finite.
Vec3 cosine_hemisphere(const Vec2& u);
inline double cosine_hemisphere_pdf(const Vec3& w) { return w.z() > 0.0 ? w.z() / kPi : 0.0; }

/// Concentric square -> disk map (Shirley & Chiu 1997).
Vec2 concentric_disk(const Vec2& u);

/// A direction with cos(theta) = z and azimuth phi.
inline Vec3 spherical(double cos_theta, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

/// An orthonormal frame around `n` (Duff et al. 2017, "Building an orthonormal basis,
/// revisited"): returns (t, b) with t x b = n.
void orthonormal_basis(const Vec3& n, Vec3& t, Vec3& b);

}  // namespace spectrad::warp
