#pragma once
// Geometry: the primitive shapes (sphere, quad, disk, plane, triangle), their ray
// intersection, and area and solid-angle sampling (for area lights, light/shape_light.h).
// The bounding volume hierarchy over many shapes is geometry/bvh.h.
//
// Conventions: world space is right-handed, lengths in metres. A ray is o + t d with d
// unit length and t in (t_min, t_max). A hit reports the geometric normal ng (for
// triangles and planes the face normal, for spheres outward) and the shading normal ns
// (interpolated vertex normals for meshes that have them, otherwise ng); neither is
// flipped towards the ray: `front` says whether the ray arrived on ng's side.
//
// Sampling densities are with respect to area [1/m^2] (sample_area) or solid angle seen
// from a reference point [1/sr] (pdf_solid_angle), converted by
//   p_omega = p_A r^2 / |cos(theta_light)|   (Veach 1997, eq. 8.10).
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace spectrad::geometry {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

struct Ray {
  Vec3 o, d;
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
};

enum class ShapeKind { Sphere, Quad, Disk, Plane, Triangle };
const char* to_string(ShapeKind k);

/// One primitive. Quad: corner p, edges u and v (normal u x v / |u x v|). Disk: centre p,
/// normal n, radius r. Sphere: centre p, radius r. Plane: a point p, normal n (infinite).
/// Triangle: vertices p, p + u, p + v, or exactly p, pb, pc when has_vertices (make_triangle:
/// a mesh's shared vertices stay bit-identical, which watertight intersection needs);
/// optional vertex normals n0..n2 (shading).
struct Shape {
  ShapeKind kind = ShapeKind::Sphere;
  Vec3 p = Vec3::Zero(), u = Vec3::Zero(), v = Vec3::Zero(), n = Vec3::UnitZ();
  double r = 0.0;
  bool has_vertex_normals = false;
  Vec3 n0 = Vec3::Zero(), n1 = Vec3::Zero(), n2 = Vec3::Zero();
  bool has_vertices = false;
  Vec3 pb = Vec3::Zero(), pc = Vec3::Zero();  ///< a triangle's second and third vertices (has_vertices)
  /// A triangle's texture coordinates at its three vertices (a mesh's OBJ `vt` or PLY u, v).
  bool has_uv = false;
  Vec2 uv0 = Vec2::Zero(), uv1 = Vec2::Zero(), uv2 = Vec2::Zero();
  int material = -1;  ///< index into Scene::materials
  int emitter = -1;   ///< the scene's area light it belongs to (Scene::area_lights), -1 if it does not emit
  int object = -1;    ///< index of the scene object (JSON shapes[i]) it came from

  double area() const;  ///< [m^2]; infinite for planes
  bool bounded() const { return kind != ShapeKind::Plane; }
};

struct Hit {
  double t = 0.0;
  Vec3 p = Vec3::Zero();
  Vec3 ng = Vec3::UnitZ(), ns = Vec3::UnitZ();
  bool front = true;  ///< dot(ray.d, ng) < 0
  int shape = -1;
  double b1 = 0.0, b2 = 0.0;  ///< a triangle's barycentric coordinates of its second and third vertex
};

/// The texture coordinates (u, v) of a hit on `s` (docs/textures.md, with a picture); texture
/// space has v = 0 at the image's bottom row, as OBJ and pbrt-v4 have it.
///   sphere    u = phi / 2 pi, phi = atan2(y, x) in [0, 2 pi) about the world z axis through
///             the centre; v = 1 - theta / pi, theta from +z (v = 1 at the top, 0 at the bottom)
///             (pbrt-v4's full sphere)
///   quad      the corner p is (0, 0), p + u is (1, 0), p + v is (0, 1)
///   disk      u = phi / 2 pi about n from the frame's first tangent (warp::orthonormal_basis;
///             +x for n = +z), v = 1 - rho / r (1 at the centre, 0 on the rim) (pbrt-v4's disk)
///   plane     metres along the frame's two tangents from p (a texture repeats every metre)
///   triangle  its vertices' coordinates interpolated, or without them the barycentric
///             coordinates (b1, b2) of its second and third vertex
Vec2 surface_uv(const Shape& s, const Hit& h);

/// surface_uv at a point p on `s` (a triangle's barycentric coordinates found from p).
Vec2 surface_uv_at(const Shape& s, const Vec3& p);

/// The area a unit square of texture space covers on `s` at the hit: |dp/du x dp/dv| [m^2]
/// (for surface_uv's parametrisations: sphere 2 pi^2 r^2 sin(theta), quad |u x v|, disk
/// 2 pi rho r, plane 1, a triangle its area over its (u, v) triangle's; +infinity where the
/// texture coordinates do not vary). A footprint of area A on the surface covers A / this in
/// (u, v): the ray cone's texture width (render/detail/path.h).
double uv_area_density(const Shape& s, const Hit& h);

/// A triangle with vertices a, b, c exactly (normal (b - a) x (c - a)).
Shape make_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// The intersection of `ray` with `s` in (t_min, t_max), or nothing. Triangles and quads
/// (as two triangles) by the watertight test of Woop, Benthin & Wald 2013 (JCGT 2(1)): the
/// edge functions are computed in a ray-aligned frame from the vertices themselves and
/// recomputed in long double when one is exactly zero, so that a ray through a shared edge
/// or vertex hits at least one of the faces that share it (edges and vertices count as
/// inside).
std::optional<Hit> intersect(const Shape& s, const Ray& ray);

struct AreaSample {
  Vec3 p, n;            ///< point and its (outward / front) normal
  double pdf_area = 0;  ///< [1/m^2]
};
/// A point uniformly distributed by area (quad, disk, triangle, sphere).
AreaSample sample_area(const Shape& s, const Vec2& u);

/// Direction sampling of a shape seen from `ref`: for spheres uniform in the subtended
/// cone (pdf 1 / (2 pi (1 - cos theta_max))), otherwise by area converted to solid angle.
struct DirectionSample {
  Vec3 wi;  ///< unit, from ref towards the point
  Vec3 p, n;
  double dist = 0;
  double pdf = 0;  ///< [1/sr]; 0 = no sample
};
DirectionSample sample_direction(const Shape& s, const Vec3& ref, const Vec2& u);
/// The density sample_direction would give to the point `hit` of `s` seen from `ref`.
double pdf_direction(const Shape& s, const Vec3& ref, const Vec3& p, const Vec3& n);

/// An offset origin for a ray leaving `p` on the side of `n` (sign +1) or against it (-1):
/// p + sign 1e-6 max(1, |p|_inf) n (a simplified form of
/// Wachter & Binder 2019's error-bound offset).
Vec3 offset_origin(const Vec3& p, const Vec3& n, double sign);

}  // namespace spectrad::geometry
