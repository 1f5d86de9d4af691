#pragma once
// Solid angles [sr] subtended at a point.
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "spectrad/numeric/constants.h"

namespace spectrad {

using Vec3 = Eigen::Vector3d;

/// Cone of half-angle alpha [rad]: 2 pi (1 - cos alpha) (0 <= alpha <= pi).
double solid_angle_cone(double half_angle_rad);

/// Spherical triangle with vertices in directions a, b, c from the point (any lengths):
/// tan(Omega / 2) = |a . (b x c)| / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)
/// (A. Van Oosterom and J. Strackee, IEEE Trans. Biomed. Eng. BME-30(2), 125-126, 1983).
double solid_angle_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Planar polygon with vertices `v` in world space, seen from `point` (fan of Van Oosterom
/// triangles with signs, so any simple polygon, convex or not, is handled).
double solid_angle_polygon(std::span<const Vec3> vertices, const Vec3& point);

/// Rectangle corner + s e1 + t e2 (s, t in [0, 1]) seen from `point`.
double solid_angle_rectangle(const Vec3& corner, const Vec3& e1, const Vec3& e2, const Vec3& point);

/// Disk (center, unit normal, radius) seen from `point`. On the axis: 2 pi (1 - d / sqrt(d^2 + r^2)).
/// Off the axis: the boundary form Omega = contour-integral (1 - h / sqrt(h^2 + s^2)) d phi over
/// the rim, phi the rim point's polar angle about the foot of the point on the disk's plane,
/// h the height, s the in-plane distance (exact; evaluated by the trapezoid rule in the rim
/// parameter, which converges exponentially for this smooth periodic integrand, doubled until
/// it changes by < 1e-14 relative). 0 for a point in the disk's plane outside the disk.
double solid_angle_disk(const Vec3& center, const Vec3& normal, double radius, const Vec3& point);

/// Sphere of radius R at distance d > R: 2 pi (1 - sqrt(1 - (R/d)^2)).
double solid_angle_sphere(const Vec3& center, double radius, const Vec3& point);

/// A numerical check: the measure of the directions for which `hit(direction)` is true,
/// by stratified sampling of an n x 2n grid of equal-area cells in (cos theta, phi) over the
/// cone of directions within `half_angle` of `axis` (default: the whole sphere), one jittered
/// direction per cell, in 8 independent replicas with a fixed seed. Each replica is the cone's
/// solid angle 2 pi (1 - cos half_angle) times its fraction of hits (directions outside the cone
/// must not hit: give a cone that contains the shape). value = the replicas' mean; error = the
/// 95 % half-width from their spread (Student t, 7 degrees of freedom). A cone that fits the
/// shape spends the samples where the shape is: a 1 cm disk at 1 m is resolved to ~1e-3 of its
/// 7.85e-5 sr, where the whole sphere's samples mostly miss it.
struct NumericEstimate {
  double value = 0.0;
  double error = 0.0;
  long evaluations = 0;
};
NumericEstimate solid_angle_numeric(const std::function<bool(const Vec3&)>& hit, int n = 400,
                                    const Vec3& axis = Vec3::UnitZ(), double half_angle = constants::kPi);

}  // namespace spectrad
