#include "spectrad/api/solid_angle_job.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "spectrad/api/detail/report_util.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/solid_angle.h"

namespace spectrad::api {
namespace {

using constants::kPi;
constexpr const char* kJob = "radiometry solid-angle";

// Ray from the origin along w against the triangle (a, a+e1, a+e2) or the parallelogram
// (a, a+e1, a+e1+e2, a+e2) (Moller & Trumbore 1997).
bool hit_parallelogram(const Vec3& w, const Vec3& a, const Vec3& e1, const Vec3& e2, bool triangle) {
  const Vec3 p = w.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0) return false;
  const double u = (-a).dot(p) / det;
  const Vec3 q = (-a).cross(e1);
  const double v = w.dot(q) / det, t = e2.dot(q) / det;
  if (t <= 0.0 || u < 0.0 || v < 0.0) return false;
  return triangle ? u + v <= 1.0 : (u <= 1.0 && v <= 1.0);
}

Vec3 at(const std::vector<double>& v, std::size_t i) { return {v[i], v[i + 1], v[i + 2]}; }

ParamSpec shape_param(const char* name, std::size_t count, const char* help) {
  ParamSpec p = param(name, Kind::Numbers, "m", help);
  p.count = count;
  return p;
}

const std::vector<ParamSpec>& solid_angle_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec cone = param("cone_half_angle_deg", Kind::Number, "deg", "half-angle of a cone about +z");
    cone.range = {0.0, 180.0, true, false};
    ParamSpec point = param("point", Kind::Numbers, "m", "the viewpoint x,y,z");
    point.count = 3;
    point.default_value = std::vector<double>{0.0, 0.0, 0.0};
    ParamSpec check = param("check", Kind::Flag, "",
                            "also estimate it numerically: stratified directions in a cone about the shape, 8 "
                            "replicas, a 95 % interval");
    ParamSpec grid = param("grid", Kind::Number, "1", "the check's n: an n x 2n grid of cells per replica");
    grid.range = Range::closed(4.0, 2000.0);  // 2000: 6.4e7 directions, ~1 s
    grid.default_value = 400.0;
    return std::vector<ParamSpec>{
        cone,
        shape_param("triangle", 9, "x1,y1,z1,x2,y2,z2,x3,y3,z3: a triangle's vertices"),
        shape_param("rectangle", 9, "corner x,y,z, edge1 x,y,z, edge2 x,y,z: a parallelogram"),
        shape_param("disk", 7, "centre x,y,z, normal x,y,z, radius: a disk"),
        shape_param("sphere", 4, "centre x,y,z, radius: a sphere"),
        point,
        check,
        grid};
  }();
  return p;
}

const ParamSpec& spec_of(std::string_view name) { return find_param(solid_angle_params(), name); }

double positive_radius(const std::vector<double>& v, const char* field) {
  const double r = v.back();
  if (!(r > 0.0)) throw InputError({kJob, 0, field}, "the radius (the last number) must be > 0");
  return r;
}

}  // namespace

SolidAngleReport solid_angle(const SolidAngleRequest& q) {
  const int given = q.cone_half_angle_deg.has_value() + q.triangle.has_value() + q.rectangle.has_value() +
                    q.disk.has_value() + q.sphere.has_value();
  if (given != 1)
    throw InputError({kJob, 0, "cone_half_angle_deg"},
                     "give exactly one of `cone_half_angle_deg`, `triangle`, `rectangle`, `disk`, `sphere`");
  check_numbers(spec_of("point"), q.point, kJob);
  const Vec3 p = at(q.point, 0);
  SolidAngleReport r;
  r.point = p;
  std::function<bool(const Vec3&)> hit;
  // A sphere (centre, radius) that contains the shape: the check samples the cone it subtends.
  Vec3 centre = p + Vec3::UnitZ();
  double bound = 0.0;
  if (q.cone_half_angle_deg) {
    r.shape = "cone";
    const double a = check_number(spec_of("cone_half_angle_deg"), *q.cone_half_angle_deg, kJob) * constants::kDegree;
    r.solid_angle_sr = solid_angle_cone(a);
    hit = [a](const Vec3& w) { return w.z() >= std::cos(a); };
  } else if (q.triangle || q.rectangle) {
    const bool tri = q.triangle.has_value();
    r.shape = tri ? "triangle" : "rectangle";
    const auto& v = tri ? *q.triangle : *q.rectangle;
    check_numbers(spec_of(r.shape), v, kJob);
    const Vec3 a = at(v, 0), b = at(v, 3), c = at(v, 6);
    std::vector<Vec3> corners;
    if (tri) {
      r.solid_angle_sr = solid_angle_triangle(a - p, b - p, c - p);
      hit = [=](const Vec3& w) { return hit_parallelogram(w, a - p, b - a, c - a, true); };
      corners = {a, b, c};
    } else {  // corner a, edges b and c
      r.solid_angle_sr = solid_angle_rectangle(a, b, c, p);
      hit = [=](const Vec3& w) { return hit_parallelogram(w, a - p, b, c, false); };
      corners = {a, a + b, a + c, a + b + c};
    }
    centre = Vec3::Zero();
    for (const Vec3& k : corners) centre += k / static_cast<double>(corners.size());
    for (const Vec3& k : corners) bound = std::max(bound, (k - centre).norm());
  } else if (q.disk) {
    r.shape = "disk";
    check_numbers(spec_of("disk"), *q.disk, kJob);
    const Vec3 c = at(*q.disk, 0), n = at(*q.disk, 3);
    const double radius = positive_radius(*q.disk, "disk");
    if (!(n.cwiseAbs().maxCoeff() > 0.0)) throw InputError({kJob, 0, "disk"}, "the disk's normal must be non-zero");
    r.solid_angle_sr = solid_angle_disk(c, n, radius, p);
    const Vec3 nn = n.normalized();
    hit = [=](const Vec3& w) {
      const double den = w.dot(nn);
      if (den == 0.0) return false;
      const double t = (c - p).dot(nn) / den;
      return t > 0.0 && ((p + t * w) - c).norm() <= radius;
    };
    centre = c;
    bound = radius;
  } else {
    r.shape = "sphere";
    check_numbers(spec_of("sphere"), *q.sphere, kJob);
    const Vec3 c = at(*q.sphere, 0);
    const double radius = positive_radius(*q.sphere, "sphere");
    r.solid_angle_sr = solid_angle_sphere(c, radius, p);
    hit = [=](const Vec3& w) {
      const Vec3 oc = p - c;
      const double b = oc.dot(w), disc = b * b - (oc.squaredNorm() - radius * radius);
      return disc >= 0.0 && -b - std::sqrt(disc) > 0.0;
    };
    centre = c;
    bound = radius;
  }
  if (q.check) {
    r.grid = static_cast<int>(check_number(spec_of("grid"), q.grid, kJob));
    if (r.grid != q.grid) throw InputError({kJob, 0, "grid"}, "must be a whole number");
    // The cone about the bounding sphere, widened by a quarter so that the shape does not fill
    // it (the fraction of hits is then a real measurement, also for the cone itself); the whole
    // sphere when the point is inside the bounding sphere.
    Vec3 axis = (centre - p);
    double half = kPi;
    const double d = axis.norm();
    if (r.shape == "cone") {
      axis = Vec3::UnitZ();
      half = std::min(kPi, 1.25 * *q.cone_half_angle_deg * constants::kDegree);
    } else if (d > 1.0001 * bound) {
      half = std::min(kPi, 1.25 * std::asin(bound / d));
    } else {
      axis = Vec3::UnitZ();
    }
    const NumericEstimate e = solid_angle_numeric(hit, r.grid, axis, half);
    r.numeric_sr = e.value;
    r.numeric_error = e.error;
    r.numeric_evaluations = e.evaluations;
    r.sampled_half_angle_deg = half / constants::kDegree;
    r.sampled_axis = axis.normalized();
  }
  return r;
}

Report to_json(const SolidAngleReport& r) {
  Report j;
  j["shape"] = r.shape;
  j["point"] = vec_json(r.point);
  j["solid_angle_sr"] = r.solid_angle_sr;
  if (r.numeric_sr) {
    j["grid"] = r.grid;
    j["numeric_sr"] = *r.numeric_sr;
    j["numeric_error"] = *r.numeric_error;
    j["numeric_evaluations"] = r.numeric_evaluations;
    j["sampled_cone"] = {{"axis", vec_json(r.sampled_axis)}, {"half_angle_deg", r.sampled_half_angle_deg}};
  }
  return j;
}

Job make_radiometry_solid_angle_job() {
  using Numbers = std::vector<double>;
  return {kJob,
          "Solid angle [sr] of a cone, triangle, rectangle, disk or sphere seen from a point",
          solid_angle_params(),
          [](const Bound& b) {
            return to_json(solid_angle({b.number("cone_half_angle_deg"), b.numbers("triangle"), b.numbers("rectangle"),
                                        b.numbers("disk"), b.numbers("sphere"), *b.numbers("point"), b.flag("check"),
                                        *b.number("grid")}));
          },
          {{{"cone_half_angle_deg", 30.0}},
           {{"triangle", Numbers{1, 0, 0, 0, 1, 0, 0, 0, 1}}, {"check", true}, {"grid", 100.0}},
           {{"disk", Numbers{0, 0, 1, 0, 0, -1, 0.005}}, {"check", true}, {"grid", 64.0}},
           {{"rectangle", Numbers{-0.5, -0.25, 2, 1, 0, 0, 0, 0.5, 0}}, {"point", Numbers{0.3, 0.1, 0}}},
           {{"sphere", Numbers{0, 3, 4, 1}}, {"check", true}, {"grid", 50.0}}}};
}

}  // namespace spectrad::api
