#include "spectrad/geometry/shape.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::geometry {

namespace {
using constants::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

Hit make_hit(const Ray& ray, double t, const Vec3& ng) {
  Hit h;
  h.t = t;
  h.p = ray.o + t * ray.d;
  h.ng = h.ns = ng;
  h.front = ray.d.dot(ng) < 0.0;
  return h;
}

// The watertight ray-triangle test (Woop, Benthin & Wald 2013, JCGT 2(1), Sec. 3): the
// vertices in a frame where the ray runs along +z from the origin (a permutation and a
// shear), the 2D edge functions U, V, W there, long double when one of them is exactly 0.
// Returns t and the barycentrics (b0, b1, b2) of a, b, c.
struct TriHit {
  double t, b0, b1, b2;
};
std::optional<TriHit> watertight(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3& d = ray.d;
  int kz = 0;
  if (std::abs(d[1]) > std::abs(d[kz])) kz = 1;
  if (std::abs(d[2]) > std::abs(d[kz])) kz = 2;
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0.0) std::swap(kx, ky);  // keeps the winding
  if (d[kz] == 0.0) return std::nullopt;
  const double Sx = d[kx] / d[kz], Sy = d[ky] / d[kz], Sz = 1.0 / d[kz];
  const Vec3 A = a - ray.o, B = b - ray.o, C = c - ray.o;
  const double Ax = A[kx] - Sx * A[kz], Ay = A[ky] - Sy * A[kz];
  const double Bx = B[kx] - Sx * B[kz], By = B[ky] - Sy * B[kz];
  const double Cx = C[kx] - Sx * C[kz], Cy = C[ky] - Sy * C[kz];
  double U = Cx * By - Cy * Bx, V = Ax * Cy - Ay * Cx, W = Bx * Ay - By * Ax;
  if (U == 0.0 || V == 0.0 || W == 0.0) {
    using L = long double;
    U = static_cast<double>(static_cast<L>(Cx) * By - static_cast<L>(Cy) * Bx);
    V = static_cast<double>(static_cast<L>(Ax) * Cy - static_cast<L>(Ay) * Cx);
    W = static_cast<double>(static_cast<L>(Bx) * Ay - static_cast<L>(By) * Ax);
  }
  if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0)) return std::nullopt;
  const double det = U + V + W;
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  const double T = U * (Sz * A[kz]) + V * (Sz * B[kz]) + W * (Sz * C[kz]);
  const double t = T / det;
  if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
  return TriHit{t, U / det, V / det, W / det};
}

// Ray-plane parameter for the plane through p with normal n (not necessarily unit).
std::optional<double> plane_t(const Ray& ray, const Vec3& p, const Vec3& n) {
  const double den = n.dot(ray.d);
  if (den == 0.0) return std::nullopt;
  const double t = n.dot(p - ray.o) / den;
  if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
  return t;
}
}  // namespace

Shape make_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  Shape s;
  s.kind = ShapeKind::Triangle;
  s.p = a;
  s.u = b - a;
  s.v = c - a;
  s.has_vertices = true;
  s.pb = b;
  s.pc = c;
  return s;
}

const char* to_string(ShapeKind k) {
  switch (k) {
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Quad: return "quad";
    case ShapeKind::Disk: return "disk";
    case ShapeKind::Plane: return "plane";
    case ShapeKind::Triangle: return "triangle";
  }
  return "?";
}

double Shape::area() const {
  switch (kind) {
    case ShapeKind::Sphere: return 4.0 * kPi * r * r;
    case ShapeKind::Quad: return u.cross(v).norm();
    case ShapeKind::Disk: return kPi * r * r;
    case ShapeKind::Plane: return kInf;
    case ShapeKind::Triangle: return 0.5 * u.cross(v).norm();
  }
  return 0.0;
}

std::optional<Hit> intersect(const Shape& s, const Ray& ray) {
  switch (s.kind) {
    case ShapeKind::Sphere: {
      // Hearn & Baker's form with the discriminant computed as r^2 - |f - (f.d) d|^2
      // (Haines et al., Ray Tracing Gems ch. 7), which keeps precision for small spheres
      // far away.
      const Vec3 f = ray.o - s.p;
      const double b = -f.dot(ray.d);
      const Vec3 l = f + b * ray.d;
      const double disc = s.r * s.r - l.squaredNorm();
      if (disc < 0.0) return std::nullopt;
      const double q = std::sqrt(disc);
      // t = b -+ q, computed without cancellation (c = |f|^2 - r^2 = t0 t1).
      const double c = f.squaredNorm() - s.r * s.r;
      const double tq = b >= 0.0 ? b + q : b - q;
      double t0 = tq != 0.0 ? c / tq : 0.0, t1 = tq;
      if (t0 > t1) std::swap(t0, t1);
      double t = t0;
      if (!(t > ray.t_min && t < ray.t_max)) {
        t = t1;
        if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
      }
      const Vec3 p = ray.o + t * ray.d;
      Hit h = make_hit(ray, t, (p - s.p).normalized());
      h.p = s.p + s.r * h.ng;  // re-project onto the surface
      return h;
    }
    case ShapeKind::Plane: {
      const auto t = plane_t(ray, s.p, s.n);
      if (!t) return std::nullopt;
      return make_hit(ray, *t, s.n);
    }
    case ShapeKind::Disk: {
      const auto t = plane_t(ray, s.p, s.n);
      if (!t) return std::nullopt;
      const Vec3 q = ray.o + *t * ray.d;
      if ((q - s.p).squaredNorm() > s.r * s.r) return std::nullopt;
      return make_hit(ray, *t, s.n);
    }
    case ShapeKind::Quad: {
      // Two triangles over the diagonal p -> p + u + v, from the same four corner points.
      const Vec3 b = s.p + s.u, c = s.p + s.u + s.v, d = s.p + s.v;
      auto h = watertight(ray, s.p, b, c);
      if (!h) h = watertight(ray, s.p, c, d);
      if (!h) return std::nullopt;
      return make_hit(ray, h->t, s.u.cross(s.v).normalized());  // surface_uv finds (a, b) from p
    }
    case ShapeKind::Triangle: {
      const Vec3 b = s.has_vertices ? s.pb : Vec3(s.p + s.u), c = s.has_vertices ? s.pc : Vec3(s.p + s.v);
      const auto w = watertight(ray, s.p, b, c);
      if (!w) return std::nullopt;
      Hit h = make_hit(ray, w->t, s.u.cross(s.v).normalized());
      h.b1 = w->b1;
      h.b2 = w->b2;
      if (s.has_vertex_normals) {
        const Vec3 ns = w->b0 * s.n0 + w->b1 * s.n1 + w->b2 * s.n2;
        const double len = ns.norm();
        if (len > 0.0 && std::isfinite(len)) h.ns = ns / len;
      }
      return h;
    }
  }
  return std::nullopt;
}

Vec2 surface_uv(const Shape& s, const Hit& h) {
  auto turn = [](double x, double y) {  // atan2 as a fraction of a turn in [0, 1)
    double a = std::atan2(y, x) / (2.0 * kPi);
    if (a < 0.0) a += 1.0;
    return a >= 1.0 ? 0.0 : a;
  };
  switch (s.kind) {
    case ShapeKind::Sphere: {
      const Vec3 n = (h.p - s.p) / s.r;
      return {turn(n.x(), n.y()), 1.0 - std::acos(std::clamp(n.z(), -1.0, 1.0)) / kPi};
    }
    case ShapeKind::Quad: {
      // p - s.p = a u + b v: a and b from the dual basis of (u, v) in their plane.
      const Vec3 q = h.p - s.p;
      const double uu = s.u.dot(s.u), uv = s.u.dot(s.v), vv = s.v.dot(s.v), qu = q.dot(s.u), qv = q.dot(s.v);
      const double det = uu * vv - uv * uv;
      return {(qu * vv - qv * uv) / det, (qv * uu - qu * uv) / det};
    }
    case ShapeKind::Disk: {
      Vec3 t, b;
      warp::orthonormal_basis(s.n, t, b);
      const Vec3 q = h.p - s.p;
      return {turn(q.dot(t), q.dot(b)), std::clamp(1.0 - q.norm() / s.r, 0.0, 1.0)};
    }
    case ShapeKind::Plane: {
      Vec3 t, b;
      warp::orthonormal_basis(s.n, t, b);
      const Vec3 q = h.p - s.p;
      return {q.dot(t), q.dot(b)};
    }
    case ShapeKind::Triangle:
      if (s.has_uv) return (1.0 - h.b1 - h.b2) * s.uv0 + h.b1 * s.uv1 + h.b2 * s.uv2;
      return {h.b1, h.b2};
  }
  return Vec2::Zero();
}

Vec2 surface_uv_at(const Shape& s, const Vec3& p) {
  Hit h;
  h.p = p;
  if (s.kind == ShapeKind::Triangle) {  // p - a = b1 (b - a) + b2 (c - a), by the dual basis
    const Vec3 e1 = (s.has_vertices ? s.pb : Vec3(s.p + s.u)) - s.p,
               e2 = (s.has_vertices ? s.pc : Vec3(s.p + s.v)) - s.p;
    const Vec3 q = p - s.p;
    const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2), d = q.dot(e1), e = q.dot(e2);
    const double det = a * c - b * b;
    h.b1 = (c * d - b * e) / det;
    h.b2 = (a * e - b * d) / det;
  }
  return surface_uv(s, h);
}

double uv_area_density(const Shape& s, const Hit& h) {
  switch (s.kind) {
    case ShapeKind::Sphere: {  // |dp/du| = 2 pi r sin(theta), |dp/dv| = pi r, orthogonal
      const double z = std::clamp((h.p - s.p).dot(Vec3::UnitZ()) / s.r, -1.0, 1.0);
      return 2.0 * kPi * kPi * s.r * s.r * std::sqrt(1.0 - z * z);
    }
    case ShapeKind::Quad: return s.u.cross(s.v).norm();
    case ShapeKind::Disk: return 2.0 * kPi * (h.p - s.p).norm() * s.r;  // |dp/du| = 2 pi rho, |dp/dv| = r
    case ShapeKind::Plane: return 1.0;
    case ShapeKind::Triangle: {
      const Vec3 b = s.has_vertices ? s.pb : Vec3(s.p + s.u), c = s.has_vertices ? s.pc : Vec3(s.p + s.v);
      const double area = (b - s.p).cross(c - s.p).norm();
      if (!s.has_uv) return area;  // (b1, b2): dp/db1 = b - a, dp/db2 = c - a
      const Vec2 e1 = s.uv1 - s.uv0, e2 = s.uv2 - s.uv0;
      const double uv_area = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
      return uv_area > 0.0 ? area / uv_area : std::numeric_limits<double>::infinity();
    }
  }
  return 1.0;
}

AreaSample sample_area(const Shape& s, const Vec2& u) {
  AreaSample a;
  switch (s.kind) {
    case ShapeKind::Sphere: {
      const Vec3 w = warp::spherical(1.0 - 2.0 * u[0], 2.0 * kPi * u[1]);
      a.p = s.p + s.r * w;
      a.n = w;
      break;
    }
    case ShapeKind::Quad:
      a.p = s.p + u[0] * s.u + u[1] * s.v;
      a.n = s.u.cross(s.v).normalized();
      break;
    case ShapeKind::Disk: {
      const Vec2 d = warp::concentric_disk(u);
      Vec3 t, b;
      warp::orthonormal_basis(s.n, t, b);
      a.p = s.p + s.r * (d[0] * t + d[1] * b);
      a.n = s.n;
      break;
    }
    case ShapeKind::Triangle: {
      // Uniform barycentrics (Osada et al. 2002; pbrt's square-root map).
      const double su = std::sqrt(u[0]);
      const double b0 = 1.0 - su, b1 = u[1] * su;
      a.p = s.p + b0 * s.u + b1 * s.v;
      a.n = s.u.cross(s.v).normalized();
      break;
    }
    case ShapeKind::Plane: a.pdf_area = 0.0; return a;
  }
  a.pdf_area = 1.0 / s.area();
  return a;
}

DirectionSample sample_direction(const Shape& s, const Vec3& ref, const Vec2& u) {
  DirectionSample d;
  if (s.kind == ShapeKind::Plane) return d;
  if (s.kind == ShapeKind::Sphere) {
    const Vec3 to_c = s.p - ref;
    const double dc2 = to_c.squaredNorm();
    if (dc2 > s.r * s.r * (1.0 + 1e-9)) {
      // Uniform in the cone subtended by the sphere (pbrt-v3 Sphere::Sample(ref)).
      const double dc = std::sqrt(dc2);
      const double sin2_max = s.r * s.r / dc2;
      const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin2_max));
      const double one_minus = sin2_max / (1.0 + cos_max);  // 1 - cos_max without cancellation
      const double cos_t = 1.0 - u[0] * one_minus;
      const Vec3 w_local = warp::spherical(cos_t, 2.0 * kPi * u[1]);
      Vec3 t, b;
      const Vec3 axis = to_c / dc;
      warp::orthonormal_basis(axis, t, b);
      d.wi = (w_local.x() * t + w_local.y() * b + w_local.z() * axis).normalized();
      // The point on the sphere along wi (closest root).
      Ray r{ref, d.wi, 0.0, kInf};
      const auto h = intersect(s, r);
      if (h) {
        d.p = h->p;
        d.n = h->ng;
        d.dist = h->t;
      } else {  // tangent ray lost to rounding: use the tangent point
        d.dist = std::sqrt(std::max(0.0, dc2 - s.r * s.r));
        d.p = ref + d.dist * d.wi;
        d.n = (d.p - s.p).normalized();
      }
      d.pdf = 1.0 / (2.0 * kPi * one_minus);
      return d;
    }
  }
  const AreaSample a = sample_area(s, u);
  const Vec3 to = a.p - ref;
  const double dist2 = to.squaredNorm();
  if (dist2 == 0.0) return d;
  d.dist = std::sqrt(dist2);
  d.wi = to / d.dist;
  d.p = a.p;
  d.n = a.n;
  const double cos_l = std::abs(a.n.dot(d.wi));
  if (cos_l == 0.0) return d;
  d.pdf = a.pdf_area * dist2 / cos_l;
  return d;
}

double pdf_direction(const Shape& s, const Vec3& ref, const Vec3& p, const Vec3& n) {
  if (s.kind == ShapeKind::Plane) return 0.0;
  if (s.kind == ShapeKind::Sphere) {
    const double dc2 = (s.p - ref).squaredNorm();
    if (dc2 > s.r * s.r * (1.0 + 1e-9)) {
      const double sin2_max = s.r * s.r / dc2;
      const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin2_max));
      return 1.0 / (2.0 * kPi * (sin2_max / (1.0 + cos_max)));
    }
  }
  const Vec3 to = p - ref;
  const double dist2 = to.squaredNorm();
  const double cos_l = std::abs(n.dot(to)) / std::sqrt(dist2);
  if (cos_l == 0.0 || dist2 == 0.0) return 0.0;
  return dist2 / (cos_l * s.area());
}

Vec3 offset_origin(const Vec3& p, const Vec3& n, double sign) {
  const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
  return p + sign * (1e-6 * scale) * n;
}

}  // namespace spectrad::geometry
