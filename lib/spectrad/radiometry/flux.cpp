#include "spectrad/radiometry/flux.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/cubature.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/config_factors.h"

namespace spectrad::flux {
namespace {

using constants::kPi;
constexpr double kRounding = 1e-13;  // relative: what the closed forms are good to in double

void finite(const Vec3& v, const char* what, const char* field) {
  if (!v.allFinite()) throw InputError({what, 0, field}, "must be finite");
}

Vec3 unit(const Vec3& v, const char* what, const char* field) {
  finite(v, what, field);
  const double l = v.norm();
  if (!(l > 0.0)) throw InputError({what, 0, field}, "must be a non-zero vector");
  return v / l;
}

void basis(const Vec3& n, Vec3& t1, Vec3& t2) {
  t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  t2 = n.cross(t1);
}

// Newell's normal of a polygon (unnormalised: twice the vector area).
Vec3 newell(std::span<const Vec3> v) {
  Vec3 a = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) a += v[i].cross(v[(i + 1) % v.size()]);
  return a;
}

double size_of(std::span<const Vec3> v) {
  double s = 0.0;
  for (const Vec3& p : v) s = std::max(s, (p - v[0]).norm());
  return s;
}

void validate_polygon(std::span<const Vec3> v, const char* what) {
  if (v.size() < 3) throw InputError({what, 0, "vertices"}, "a polygon needs at least 3 vertices");
  for (const Vec3& p : v) finite(p, what, "vertices");
  const Vec3 a = newell(v);
  const double s = size_of(v);
  if (!(a.norm() > 1e-12 * s * s)) throw InputError({what, 0, "vertices"}, "the polygon has no area (collinear)");
  const Vec3 n = a.normalized();
  for (const Vec3& p : v)
    if (std::abs(n.dot(p - v[0])) > 1e-9 * s) throw InputError({what, 0, "vertices"}, "the polygon is not planar");
}

// A piece of a surface parametrised over the unit square: x(u, v) and |dx/du x dx/dv| (signed
// for the fan triangles of a polygon, so a non-convex polygon's excess cancels).
struct Patch {
  enum class Type { Disk, Parallelogram, Triangle } type;
  Vec3 o, e1, e2;  // disk: centre, tangents scaled by the radius; else origin and edges
  double sign = 1.0;
  double jac0 = 0.0;  // constant part of the Jacobian

  Vec3 at(double u, double v, double& jac) const {
    switch (type) {
      case Type::Disk: {
        const double phi = 2.0 * kPi * v;
        jac = jac0 * u;
        return o + u * (std::cos(phi) * e1 + std::sin(phi) * e2);
      }
      case Type::Parallelogram: jac = jac0; return o + u * e1 + v * e2;
      case Type::Triangle:
      default: jac = sign * jac0 * u; return o + u * e1 + u * v * e2;
    }
  }
  double area() const { return type == Type::Disk ? 0.5 * jac0 : type == Type::Triangle ? 0.5 * jac0 : jac0; }
};

Patch disk_patch(const Vec3& c, const Vec3& n, double r) {
  Vec3 t1, t2;
  basis(n, t1, t2);
  return {Patch::Type::Disk, c, r * t1, r * t2, 1.0, 2.0 * kPi * r * r};
}

std::vector<Patch> polygon_patches(std::span<const Vec3> v, const Vec3& n) {
  std::vector<Patch> p;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const Vec3 b = v[i] - v[0], c = v[i + 1] - v[0];
    const Vec3 x = b.cross(c);
    if (x.norm() == 0.0) continue;
    // x = a + u (b - a) + u v (c - b): Jacobian u |(b - a) x (c - b)| = u |b x c| here.
    p.push_back({Patch::Type::Triangle, v[0], b, c - b, n.dot(x) >= 0.0 ? 1.0 : -1.0, x.norm()});
  }
  return p;
}

std::array<Vec3, 4> rectangle_corners(const Detector& d) {
  const Vec3 n = d.normal.normalized();
  const Vec3 t1 = (d.edge - d.edge.dot(n) * n).normalized(), t2 = n.cross(t1);
  const Vec3 a = 0.5 * d.width * t1, b = 0.5 * d.height * t2;
  return {d.centre - a - b, d.centre + a - b, d.centre + a + b, d.centre - a + b};
}

std::vector<Patch> detector_patches(const Detector& d) {
  switch (d.kind) {
    case Detector::Kind::Disk: return {disk_patch(d.centre, d.normal.normalized(), d.radius)};
    case Detector::Kind::Rectangle: {
      const auto c = rectangle_corners(d);
      const Vec3 e1 = c[1] - c[0], e2 = c[3] - c[0];
      return {{Patch::Type::Parallelogram, c[0], e1, e2, 1.0, e1.cross(e2).norm()}};
    }
    case Detector::Kind::Polygon:
    default: return polygon_patches(d.vertices, d.normal.normalized());
  }
}

Vec3 polygon_normal(std::span<const Vec3> v) { return newell(v).normalized(); }

// A point of the detector's plane.
Vec3 detector_origin(const Detector& d) { return d.kind == Detector::Kind::Polygon ? d.vertices[0] : d.centre; }

// The detector's corners when it is a rectangle (a Rectangle, or a 4-gon with right angles).
std::optional<std::array<Vec3, 4>> as_rectangle(std::span<const Vec3> v, double tol) {
  if (v.size() != 4) return std::nullopt;
  const double s = size_of(v);
  const Vec3 e1 = v[1] - v[0], e2 = v[3] - v[0];
  if ((v[2] - (v[1] + e2)).norm() > tol * s || std::abs(e1.normalized().dot(e2.normalized())) > tol)
    return std::nullopt;
  return std::array<Vec3, 4>{v[0], v[1], v[2], v[3]};
}

std::optional<std::array<Vec3, 4>> detector_rectangle(const Detector& d, double tol) {
  if (d.kind == Detector::Kind::Rectangle) return rectangle_corners(d);
  if (d.kind == Detector::Kind::Polygon) return as_rectangle(d.vertices, tol);
  return std::nullopt;
}

// The irradiance per unit emission at x (normal n) from the source, in closed form.
double unit_irradiance(const Source& s, const Vec3& x, const Vec3& n) {
  switch (s.kind) {
    case Source::Kind::Point: {
      const Vec3 d = s.position - x;
      const double r2 = d.squaredNorm(), c = n.dot(d);
      return r2 > 0.0 && c > 0.0 ? c / (r2 * std::sqrt(r2)) : 0.0;
    }
    case Source::Kind::Directional: return std::max(0.0, n.dot(s.to_source.normalized()));
    case Source::Kind::Disk:
      if (s.normal.dot(x - s.position) <= 0.0) return 0.0;
      return irradiance_disk(1.0, s.position, s.normal, s.radius, x, n);
    case Source::Kind::Sphere:
      if ((x - s.position).norm() <= s.radius)
        throw InputError({"flux", 0, "detector"}, "the detector passes through the sphere source");
      return irradiance_sphere(1.0, s.position, s.radius, x, n);
    case Source::Kind::Polygon:
    default:
      if (polygon_normal(s.vertices).dot(x - s.vertices[0]) <= 0.0) return 0.0;
      return irradiance_polygon(1.0, s.vertices, x, n);
  }
}

Result closed(double value, std::string formula) {
  Result r;
  r.value = value;
  r.error = kRounding * std::abs(value);
  r.method = "closed-form";
  r.formula = std::move(formula);
  return r;
}

double detector_solid_angle(const Detector& d, const Vec3& p) {
  switch (d.kind) {
    case Detector::Kind::Disk: return solid_angle_disk(d.centre, d.normal, d.radius, p);
    case Detector::Kind::Rectangle: {
      const auto c = rectangle_corners(d);
      return solid_angle_rectangle(c[0], c[1] - c[0], c[3] - c[0], p);
    }
    case Detector::Kind::Polygon:
    default: return solid_angle_polygon(d.vertices, p);
  }
}

// Integrates f over a list of patches, each with its share of the tolerance.
template <class F>
numeric::CubatureResult over_patches(const std::vector<Patch>& patches, int m, std::span<const double> weights,
                                     double tolerance, long budget, const F& f, int split = 2) {
  double total_area = 0.0;
  for (const Patch& p : patches) total_area += p.area();
  numeric::CubatureResult sum;
  sum.value.assign(m, 0.0);
  sum.error.assign(m, 0.0);
  sum.converged = true;
  for (const Patch& p : patches) {
    numeric::CubatureOptions o;
    o.tolerance = tolerance * p.area() / total_area;
    o.max_evaluations = std::max<long>(budget / static_cast<long>(patches.size()), 0);
    o.initial_split = split;
    const auto r =
        numeric::adaptive_cubature([&](double u, double v, std::span<double> out) { f(p, u, v, out); }, m, weights, o);
    for (int k = 0; k < m; ++k) {
      sum.value[k] += r.value[k];
      sum.error[k] += r.error[k];
    }
    sum.evaluations += r.evaluations;
    sum.converged = sum.converged && r.converged;
  }
  return sum;
}

}  // namespace

void validate(const Source& s) {
  const char* what = "source";
  finite(s.position, what, "position");
  switch (s.kind) {
    case Source::Kind::Directional: (void)unit(s.to_source, what, "direction"); break;
    case Source::Kind::Disk: (void)unit(s.normal, what, "normal"); [[fallthrough]];
    case Source::Kind::Sphere:
      if (!(s.radius > 0.0) || !std::isfinite(s.radius)) throw InputError({what, 0, "radius"}, "must be > 0");
      break;
    case Source::Kind::Polygon: validate_polygon(s.vertices, what); break;
    case Source::Kind::Point: break;
  }
}

void validate(const Detector& d) {
  const char* what = "detector";
  (void)unit(d.normal, what, "normal");
  switch (d.kind) {
    case Detector::Kind::Disk:
      finite(d.centre, what, "position");
      if (!(d.radius > 0.0) || !std::isfinite(d.radius)) throw InputError({what, 0, "radius"}, "must be > 0");
      break;
    case Detector::Kind::Rectangle: {
      finite(d.centre, what, "position");
      if (!(d.width > 0.0 && d.height > 0.0) || !std::isfinite(d.width) || !std::isfinite(d.height))
        throw InputError({what, 0, "size"}, "width and height must be > 0");
      const Vec3 e = unit(d.edge, what, "edge"), n = d.normal.normalized();
      if ((e - e.dot(n) * n).norm() < 1e-9) throw InputError({what, 0, "edge"}, "is parallel to the normal");
      break;
    }
    case Detector::Kind::Polygon: {
      validate_polygon(d.vertices, what);
      const Vec3 p = polygon_normal(d.vertices), n = d.normal.normalized();
      if (p.cross(n).norm() > 1e-9)
        throw InputError({what, 0, "normal"}, "a polygon detector's normal must be normal to its plane");
      break;
    }
  }
}

const char* emission_quantity(Source::Kind k) {
  return k == Source::Kind::Point ? "intensity" : k == Source::Kind::Directional ? "irradiance" : "radiance";
}
const char* emission_unit(Source::Kind k) {
  return k == Source::Kind::Point ? "W/sr" : k == Source::Kind::Directional ? "W/m^2" : "W/(m^2 sr)";
}
const char* geometric_unit(Source::Kind k) {
  return k == Source::Kind::Point ? "sr" : k == Source::Kind::Directional ? "m^2" : "m^2 sr";
}

double detector_area(const Detector& d) {
  switch (d.kind) {
    case Detector::Kind::Disk: return kPi * d.radius * d.radius;
    case Detector::Kind::Rectangle: return d.width * d.height;
    case Detector::Kind::Polygon:
    default: return 0.5 * newell(d.vertices).norm();
  }
}

double source_total(const Source& s) {
  switch (s.kind) {
    case Source::Kind::Point: return 4.0 * kPi;
    case Source::Kind::Directional: return std::numeric_limits<double>::quiet_NaN();
    case Source::Kind::Disk: return kPi * kPi * s.radius * s.radius;
    case Source::Kind::Sphere: return kPi * 4.0 * kPi * s.radius * s.radius;
    case Source::Kind::Polygon:
    default: return kPi * 0.5 * newell(s.vertices).norm();
  }
}

std::optional<Result> closed_form(const Source& s, const Detector& d, double tol) {
  validate(s);
  validate(d);
  const Vec3 nd = d.normal.normalized(), od = detector_origin(d);
  const double A = detector_area(d);
  switch (s.kind) {
    case Source::Kind::Directional:
      return closed(A * std::max(0.0, nd.dot(s.to_source.normalized())),
                    "G = A max(0, n . l): a collimated beam on a plane (Lambert's cosine law)");
    case Source::Kind::Point: {
      const double h = nd.dot(s.position - od);
      if (h <= 0.0) return closed(0.0, "the point is behind the detector's plane (or in it): no flux");
      return closed(detector_solid_angle(d, s.position),
                    "G = Omega, the detector's solid angle from the point (d Phi = I d omega; "
                    "radiometry/solid_angle.h)");
    }
    case Source::Kind::Sphere: {
      const double h = nd.dot(s.position - od);
      if (h <= -s.radius) return closed(0.0, "the sphere is wholly behind the detector's plane: no flux");
      if (h < s.radius) return std::nullopt;
      return closed(kPi * s.radius * s.radius * detector_solid_angle(d, s.position),
                    "G = pi R^2 Omega(centre): a Lambertian sphere wholly above every receiver's horizon acts "
                    "as an isotropic point of intensity pi R^2 L (sphere to disk: Rohsenow, Handbook of Heat "
                    "Transfer, 3rd ed., p. 7.84)");
    }
    case Source::Kind::Disk: {
      if (d.kind != Detector::Kind::Disk) return std::nullopt;
      const Vec3 ns = s.normal.normalized(), a = d.centre - s.position;
      const double h = ns.dot(a);
      const double scale = std::max({s.radius, d.radius, a.norm()});
      if (h <= 0.0 || (a - h * ns).norm() > tol * scale || (nd + ns).norm() > tol) return std::nullopt;
      return closed(kPi * kPi * s.radius * s.radius * config_factors::coaxial_disks(s.radius, d.radius, h),
                    "G = pi A_s F, F of coaxial parallel disks (Howell, A Catalog of Radiation Heat Transfer "
                    "Configuration Factors, C-41)");
    }
    case Source::Kind::Polygon:
    default: {
      const auto S = as_rectangle(s.vertices, tol);
      const auto D = detector_rectangle(d, tol);
      if (!S || !D) return std::nullopt;
      const Vec3 ns = polygon_normal(s.vertices);
      const double a = ((*S)[1] - (*S)[0]).norm(), b = ((*S)[3] - (*S)[0]).norm();
      const double scale = std::max(size_of(s.vertices), size_of(*D));
      // C-11: the detector's corners are the source's moved by h along its normal, facing back.
      const double h = ns.dot((*D)[0] - (*S)[0]);
      if (h > 0.0 && (nd + ns).norm() <= tol) {
        bool all = true;
        for (const Vec3& c : *D) {
          bool found = false;
          for (const Vec3& q : *S) found = found || (c - (q + h * ns)).norm() <= tol * scale;
          all = all && found;
        }
        if (all)
          return closed(kPi * a * b * config_factors::opposed_rectangles(a, b, h),
                        "G = pi A_s F, F of directly opposed identical rectangles (Howell C-11)");
      }
      // C-14: two corners shared, the planes at right angles, each in front of the other.
      if (std::abs(nd.dot(ns)) > tol) return std::nullopt;
      std::vector<int> shared_s, shared_d;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (((*S)[i] - (*D)[j]).norm() <= tol * scale) {
            shared_s.push_back(i);
            shared_d.push_back(j);
          }
      if (shared_s.size() != 2) return std::nullopt;
      const int i0 = shared_s[0], i1 = shared_s[1];
      if ((i1 - i0 + 4) % 4 != 1 && (i1 - i0 + 4) % 4 != 3) return std::nullopt;  // not an edge
      const Vec3 p0 = (*S)[i0];
      const double l = ((*S)[i1] - p0).norm();
      Vec3 sc = Vec3::Zero(), dc = Vec3::Zero();
      for (int i = 0; i < 4; ++i) {
        sc += 0.25 * (*S)[i];
        dc += 0.25 * (*D)[i];
      }
      const Vec3 edge = ((*S)[i1] - p0) / l;
      const Vec3 to_s = (sc - p0) - (sc - p0).dot(edge) * edge, to_d = (dc - p0) - (dc - p0).dot(edge) * edge;
      if (!(ns.dot(to_d) > 0.0 && nd.dot(to_s) > 0.0)) return std::nullopt;
      const double w = 2.0 * to_s.norm(), hh = 2.0 * to_d.norm();
      return closed(kPi * l * w * config_factors::perpendicular_rectangles(l, w, hh),
                    "G = pi A_s F, F of perpendicular rectangles with a common edge (Howell C-14)");
    }
  }
}

Result irradiance_quadrature(const Source& s, const Detector& d, double rel_tolerance, long max_evaluations) {
  validate(s);
  validate(d);
  const Vec3 n = d.normal.normalized();
  const auto patches = detector_patches(d);
  // The tolerance relative to G: a first pass at a loose tolerance gives its scale.
  const double one = 1.0;
  auto f = [&](const Patch& p, double u, double v, std::span<double> out) {
    double jac = 0.0;
    const Vec3 x = p.at(u, v, jac);
    out[0] = jac == 0.0 ? 0.0 : unit_irradiance(s, x, n) * jac;
  };
  const auto first = over_patches(patches, 1, {&one, 1}, std::numeric_limits<double>::infinity(), max_evaluations, f);
  const double tol = std::max(rel_tolerance * std::abs(first.value[0]), 1e-300);
  const auto r = over_patches(patches, 1, {&one, 1}, tol, max_evaluations - first.evaluations, f);
  Result out;
  out.value = r.value[0];
  // Plus what the closed-form irradiance itself is good to: a disk's contour integral to
  // 1e-14 and its horizon-clipped 8192-gon to 1e-12 (analytic_sources.h), the others to rounding.
  out.error = r.error[0] + (s.kind == Source::Kind::Disk ? 1e-12 : kRounding) * std::abs(r.value[0]);
  out.evaluations = r.evaluations + first.evaluations;
  out.converged = r.converged;
  out.method = "irradiance-quadrature";
  out.formula =
      "G = integral over the detector of E(x) / L dA: adaptive (5, 11) Gauss-Kronrod cubature of the closed-form "
      "irradiance (radiometry/analytic_sources.h)";
  return out;
}

WeightedResult double_quadrature(const Source& s, const Detector& d, const CosineWeight& w, int m,
                                 std::span<const double> error_weights, double tolerance, long max_evaluations) {
  validate(s);
  validate(d);
  if (m < 1 || static_cast<int>(error_weights.size()) != m)
    throw std::invalid_argument("double_quadrature: m weights and m error weights");
  const Vec3 nd = d.normal.normalized();
  const double A = detector_area(d);
  WeightedResult res;
  std::vector<double> wk(static_cast<std::size_t>(m));  // the weight's m values, one point at a time
  if (s.kind == Source::Kind::Directional) {
    const double c = nd.dot(s.to_source.normalized());
    res.value.assign(m, 0.0);
    res.error.assign(m, 0.0);
    if (c > 0.0) {
      w(c, wk);
      for (int k = 0; k < m; ++k) {
        res.value[k] = A * c * wk[k];
        res.error[k] = kRounding * std::abs(res.value[k]);
      }
    }
    res.evaluations = 1;
    return res;
  }
  // The source's own patches (disk, polygon), or the cone of directions to a sphere.
  std::vector<Patch> source_patches;
  Vec3 ns = Vec3::Zero();
  if (s.kind == Source::Kind::Disk) {
    ns = s.normal.normalized();
    source_patches = {disk_patch(s.position, ns, s.radius)};
  } else if (s.kind == Source::Kind::Polygon) {
    ns = polygon_normal(s.vertices);
    source_patches = polygon_patches(s.vertices, ns);
  }
  // The inner integral is a fixed product rule on split x split cells of the source (no
  // adaptivity): its value is then a smooth function of the outer point, which the adaptive
  // outer rule integrates quickly (an adaptive inner rule's jumps between refinements would be
  // noise the outer rule chases). The inner errors are integrated alongside; while their
  // total is above half the tolerance the split doubles (2, 4, 8, 16) and the outer runs again.
  long used = 0;
  int split = 2;
  std::vector<double> zero(2 * static_cast<std::size_t>(m), 0.0);
  std::copy(error_weights.begin(), error_weights.end(), zero.begin());
  const std::span<const double> outer_weights(zero);

  // The inner integral at x: m values and m error estimates into out.
  auto inner = [&](const Vec3& x, std::span<double> out) {
    std::fill(out.begin(), out.end(), 0.0);
    if (s.kind == Source::Kind::Point) {
      const Vec3 dv = s.position - x;
      const double r2 = dv.squaredNorm(), c = r2 > 0.0 ? nd.dot(dv) / std::sqrt(r2) : 0.0;
      ++used;
      if (!(c > 0.0)) return;
      w(c, wk);
      for (int k = 0; k < m; ++k) out[k] = c / r2 * wk[k];
      return;
    }
    numeric::CubatureResult r;
    if (s.kind == Source::Kind::Sphere) {
      const Vec3 a = s.position - x;
      const double dist = a.norm();
      if (dist <= s.radius) throw InputError({"flux", 0, "detector"}, "the detector passes through the sphere source");
      const Vec3 axis = a / dist;
      // The cone of half-angle alpha_max = asin(R / d) in polar coordinates about its axis:
      // alpha = u alpha_max, phi = 2 pi v, d omega = sin(alpha) alpha_max 2 pi du dv (smooth in u,
      // where cos(alpha) as the variable would put a square root into the direction).
      const double alpha_max = std::asin(std::min(1.0, s.radius / dist));
      Vec3 t1, t2;
      basis(axis, t1, t2);
      numeric::CubatureOptions o;
      o.tolerance = 0.0;
      o.max_evaluations = 0;
      o.initial_split = split;
      r = numeric::adaptive_cubature(
          [&](double u, double v, std::span<double> o2) {
            const double alpha = u * alpha_max, ca = std::cos(alpha), sa = std::sin(alpha), phi = 2.0 * kPi * v;
            const Vec3 dir = ca * axis + sa * (std::cos(phi) * t1 + std::sin(phi) * t2);
            const double c = nd.dot(dir);
            if (!(c > 0.0)) {
              std::fill(o2.begin(), o2.end(), 0.0);
              return;
            }
            w(c, wk);
            for (int k = 0; k < m; ++k) o2[k] = c * wk[k] * sa * alpha_max * 2.0 * kPi;
          },
          m, error_weights, o);
    } else {
      r = over_patches(
          source_patches, m, error_weights, 0.0, 0,
          [&](const Patch& p, double u, double v, std::span<double> o2) {
            double jac = 0.0;
            const Vec3 y = p.at(u, v, jac);
            const Vec3 dv = y - x;
            const double r2 = dv.squaredNorm();
            const double dist = std::sqrt(r2);
            const double cd = dist > 0.0 ? nd.dot(dv) / dist : 0.0;
            const double cs = dist > 0.0 ? -ns.dot(dv) / dist : 0.0;
            if (!(cd > 0.0 && cs > 0.0) || jac == 0.0) {
              std::fill(o2.begin(), o2.end(), 0.0);
              return;
            }
            w(cd, wk);
            const double g = cd * cs / r2 * jac;
            for (int k = 0; k < m; ++k) o2[k] = g * wk[k];
          },
          split);
    }
    used += r.evaluations;
    for (int k = 0; k < m; ++k) {
      out[k] = r.value[k];
      out[m + k] = r.error[k];
    }
  };

  std::vector<double> tmp(2 * static_cast<std::size_t>(m));
  const auto patches = detector_patches(d);
  const int max_split = s.kind == Source::Kind::Point ? 2 : 16;
  std::vector<double> previous;
  for (;; split *= 2) {
    // The outer budget in outer nodes, from what one inner integral costs.
    const long before = used;
    {
      double jac = 0.0;
      inner(patches.front().at(0.5, 0.5, jac), tmp);
    }
    const long per_node = std::max<long>(used - before, 1);
    const auto outer = over_patches(patches, 2 * m, outer_weights, 0.5 * tolerance,
                                    std::max<long>((max_evaluations - used) / per_node, 1),
                                    [&](const Patch& p, double u, double v, std::span<double> out) {
                                      double jac = 0.0;
                                      const Vec3 x = p.at(u, v, jac);
                                      if (jac == 0.0) {
                                        std::fill(out.begin(), out.end(), 0.0);
                                        return;
                                      }
                                      inner(x, tmp);
                                      for (int k = 0; k < 2 * m; ++k) out[k] = tmp[k] * (k < m ? jac : std::abs(jac));
                                    });
    // The inner rule's error: its own (QUADPACK) estimate integrated over the detector, or,
    // from the second split on, the change from the previous split (it bounds the coarser
    // rule's error, and so the finer's: the n-versus-2n estimate of the albedo rules).
    double inner_weighted = 0.0, change_weighted = 0.0;
    for (int k = 0; k < m; ++k) {
      inner_weighted += error_weights[k] * outer.value[m + k];
      if (!previous.empty()) change_weighted += error_weights[k] * std::abs(outer.value[k] - previous[k]);
    }
    const bool by_estimate = inner_weighted <= 0.5 * tolerance || s.kind == Source::Kind::Point;
    const bool by_change = !previous.empty() && change_weighted <= 0.5 * tolerance;
    res.value.assign(outer.value.begin(), outer.value.begin() + m);
    res.error.resize(m);
    for (int k = 0; k < m; ++k)
      res.error[k] = outer.error[k] +
                     (by_estimate || previous.empty() ? outer.value[m + k] : std::abs(outer.value[k] - previous[k]));
    res.converged = outer.converged && (by_estimate || by_change);
    if (by_estimate || by_change || split >= max_split || used >= max_evaluations / 2) break;
    previous = res.value;
  }
  res.evaluations = used;
  return res;
}

const Vocabulary<Source::Kind>& source_kind_names() {
  using K = Source::Kind;
  static constexpr Entry<K> kTerms[] = {
      {K::Point, {"point", "an isotropic point of intensity I [W/sr] at position", ""}},
      {K::Directional, {"directional", "a collimated beam of irradiance E [W/m^2] from direction", ""}},
      {K::Disk, {"disk", "a Lambertian disk of radiance L [W/(m^2 sr)]: position, source_normal, radius", ""}},
      {K::Sphere, {"sphere", "a Lambertian sphere of radiance L: position, radius", ""}},
      {K::Polygon, {"polygon", "a Lambertian planar polygon of radiance L: vertices (right-hand-rule side)", ""}},
  };
  static constexpr Vocabulary<K> kVocabulary("flux-source", "a source", "closed-form sources of irradiance and flux",
                                             kTerms);
  return kVocabulary;
}

const Vocabulary<Detector::Kind>& detector_kind_names() {
  using K = Detector::Kind;
  static constexpr Entry<K> kTerms[] = {
      {K::Disk, {"disk", "a planar disk: centre, normal, radius", ""}},
      {K::Rectangle, {"rectangle", "a planar rectangle: centre, normal, width x height along edge", ""}},
      {K::Polygon, {"polygon", "a planar polygon: vertices (receives on its right-hand-rule side)", ""}},
  };
  static constexpr Vocabulary<K> kVocabulary("flux-detector", "a detector", "finite detectors of a flux", kTerms);
  return kVocabulary;
}

const Vocabulary<Method>& method_names() {
  static constexpr Entry<Method> kTerms[] = {
      {Method::Auto, {"auto", "the closed form where the geometry has one, else irradiance-quadrature", ""}},
      {Method::ClosedForm, {"closed-form", "Howell's configuration factors and solid angles (no error)", ""}},
      {Method::IrradianceQuadrature,
       {"irradiance-quadrature", "adaptive cubature over the detector of the exact irradiance", ""}},
      {Method::DoubleQuadrature,
       {"double-quadrature", "nested adaptive cubatures, area x solid angle (Gauss-Kronrod (5, 11))", ""}},
  };
  static constexpr Vocabulary<Method> kVocabulary("flux-method", "a flux method",
                                                  "how the geometric factor G of a flux is computed", kTerms);
  return kVocabulary;
}

std::optional<Result> geometric_factor(Method method, const Source& s, const Detector& d, double rel_tolerance,
                                       long max_evaluations) {
  switch (method) {
    case Method::Auto:
      if (auto g = closed_form(s, d)) return g;
      return irradiance_quadrature(s, d, rel_tolerance, max_evaluations);
    case Method::ClosedForm: return closed_form(s, d);
    case Method::IrradianceQuadrature: return irradiance_quadrature(s, d, rel_tolerance, max_evaluations);
    case Method::DoubleQuadrature: {
      // The absolute tolerance from a coarse value of G (1e-4 relative is enough to scale it).
      const Result scale = irradiance_quadrature(s, d, 1e-4, max_evaluations);
      const double one[] = {1.0};
      const WeightedResult w = double_quadrature(
          s, d, [](double, std::span<double> out) { out[0] = 1.0; }, 1, one,
          std::max(rel_tolerance * std::abs(scale.value), 1e-300), max_evaluations);
      Result r;
      r.value = w.value[0];
      r.error = w.error[0];
      r.evaluations = w.evaluations;
      r.converged = w.converged;
      r.method = w.method;
      r.formula =
          "G = integral over the detector of the integral over the source of cos cos / r^2: nested adaptive "
          "(5, 11) Gauss-Kronrod cubatures (area x solid angle)";
      return r;
    }
  }
  return std::nullopt;
}

}  // namespace spectrad::flux
