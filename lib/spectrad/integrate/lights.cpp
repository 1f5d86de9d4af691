#include "spectrad/integrate/lights.h"

#include <algorithm>
#include <cmath>

#include "spectrad/brdf/brdf.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/radiometry/solid_angle.h"

namespace spectrad::integrators {
namespace {
constexpr double kPi = warp::kPi;
template <class... T>
struct overloaded : T... {
  using T::operator()...;
};
template <class... T>
overloaded(T...) -> overloaded<T...>;

// Ray from the origin along w against a disk; distance or -1.
double hit_disk(const DiskLight& d, const Vec3& w) {
  const Vec3 n = d.normal.normalized();
  const double den = w.dot(n);
  if (den >= 0.0) return -1.0;  // one-sided: emits along +normal, so rays must hit its front
  const double t = d.center.dot(n) / den;
  if (t <= 0.0) return -1.0;
  return (t * w - d.center).norm() <= d.radius ? t : -1.0;
}

// Ray against a planar polygon (front face: counter-clockwise); distance or -1.
double hit_polygon(const PolygonLight& p, const Vec3& w, Vec3* normal_out = nullptr, double* area_out = nullptr) {
  const auto& v = p.vertices;
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  const double area = 0.5 * n.norm();
  n.normalize();
  if (normal_out) *normal_out = n;
  if (area_out) *area_out = area;
  const double den = w.dot(n);
  if (den >= 0.0) return -1.0;
  const double t = v[0].dot(n) / den;
  if (t <= 0.0) return -1.0;
  const Vec3 q = t * w;
  // Inside test: q on the inner side of every edge (convex polygons).
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 e = v[(i + 1) % v.size()] - v[i];
    if (e.cross(q - v[i]).dot(n) < -1e-12) return -1.0;
  }
  return t;
}

void cone_of(const Light& l, Vec3& axis, double& cos_max) {
  if (auto c = std::get_if<ConeLight>(&l)) {
    axis = c->axis.normalized();
    cos_max = std::cos(c->half_angle_rad);
  } else if (auto s = std::get_if<SphereLight>(&l)) {
    const double d = s->center.norm();
    axis = s->center / d;
    const double sr = s->radius / d;
    cos_max = std::sqrt(std::max(0.0, 1.0 - sr * sr));
  }
}
}  // namespace

bool is_delta(const Light& l) {
  return std::holds_alternative<DirectionalLight>(l) || std::holds_alternative<PointLight>(l);
}

SampledSpectrum incident_radiance(const Light& light, const Vec3& w, const SampledWavelengths& lam) {
  return std::visit(
      overloaded{
          [&](const EnvironmentLight& e) -> SampledSpectrum {
            return w.z() > 0 ? e.radiance.at(lam) : SampledSpectrum::Zero(lam.size());
          },
          [&](const DirectionalLight&) -> SampledSpectrum { return SampledSpectrum::Zero(lam.size()); },
          [&](const PointLight&) -> SampledSpectrum { return SampledSpectrum::Zero(lam.size()); },
          [&](const ConeLight& c) -> SampledSpectrum {
            return w.dot(c.axis.normalized()) >= std::cos(c.half_angle_rad) ? c.radiance.at(lam)
                                                                            : SampledSpectrum::Zero(lam.size());
          },
          [&](const SphereLight& s) -> SampledSpectrum {
            const double b = -w.dot(s.center), disc = b * b - (s.center.squaredNorm() - s.radius * s.radius);
            return (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) ? s.radiance.at(lam) : SampledSpectrum::Zero(lam.size());
          },
          [&](const DiskLight& d) -> SampledSpectrum {
            return hit_disk(d, w) > 0 ? d.radiance.at(lam) : SampledSpectrum::Zero(lam.size());
          },
          [&](const PolygonLight& p) -> SampledSpectrum {
            return hit_polygon(p, w) > 0 ? p.radiance.at(lam) : SampledSpectrum::Zero(lam.size());
          },
      },
      light);
}

LightSample sample_light(const Light& light, const Vec2& u) {
  LightSample s;
  if (std::holds_alternative<ConeLight>(light) || std::holds_alternative<SphereLight>(light)) {
    Vec3 axis;
    double cmax = 1.0;
    cone_of(light, axis, cmax);
    const double c = 1.0 - u[0] * (1.0 - cmax);
    const Vec3 l = warp::spherical(c, 2.0 * kPi * u[1]);
    Vec3 t, b;
    warp::orthonormal_basis(axis, t, b);
    s.w = (l.x() * t + l.y() * b + l.z() * axis).normalized();
    s.pdf = 1.0 / (2.0 * kPi * (1.0 - cmax));
    s.valid = true;
    return s;
  }
  if (auto d = std::get_if<DiskLight>(&light)) {
    const Vec2 p = warp::concentric_disk(u);
    const Vec3 n = d->normal.normalized();
    Vec3 t, b;
    warp::orthonormal_basis(n, t, b);
    const Vec3 q = d->center + d->radius * (p[0] * t + p[1] * b);
    const double r2 = q.squaredNorm();
    s.w = q / std::sqrt(r2);
    const double cl = -s.w.dot(n);
    if (cl <= 0.0) return s;
    s.pdf = r2 / (kPi * d->radius * d->radius * cl);
    s.valid = true;
    return s;
  }
  if (auto p = std::get_if<PolygonLight>(&light)) {
    // Uniform by area over a fan triangulation (convex polygons).
    const auto& v = p->vertices;
    std::vector<double> areas;
    double total = 0.0;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      areas.push_back(0.5 * (v[i] - v[0]).cross(v[i + 1] - v[0]).norm());
      total += areas.back();
    }
    double x = u[0] * total;
    std::size_t k = 0;
    while (k + 1 < areas.size() && x > areas[k]) x -= areas[k++];
    const double u0 = std::clamp(x / areas[k], 0.0, 1.0), su = std::sqrt(u0);
    // Uniform in the triangle (v0, v_{k+1}, v_{k+2}) (Osada et al. 2002).
    const Vec3 q = (1.0 - su) * v[0] + su * (1.0 - u[1]) * v[k + 1] + su * u[1] * v[k + 2];
    const double r2 = q.squaredNorm();
    s.w = q / std::sqrt(r2);
    Vec3 n;
    double area;
    hit_polygon(*p, s.w, &n, &area);
    const double cl = -s.w.dot(n);
    if (cl <= 0.0) return s;
    s.pdf = r2 / (total * cl);
    s.valid = true;
    return s;
  }
  return s;
}

double light_pdf(const Light& light, const Vec3& w) {
  if (std::holds_alternative<ConeLight>(light) || std::holds_alternative<SphereLight>(light)) {
    Vec3 axis;
    double cmax = 1.0;
    cone_of(light, axis, cmax);
    return w.dot(axis) >= cmax ? 1.0 / (2.0 * kPi * (1.0 - cmax)) : 0.0;
  }
  if (auto d = std::get_if<DiskLight>(&light)) {
    const double t = hit_disk(*d, w);
    if (t <= 0.0) return 0.0;
    const double cl = -w.dot(d->normal.normalized());
    return t * t / (kPi * d->radius * d->radius * cl);
  }
  if (auto p = std::get_if<PolygonLight>(&light)) {
    Vec3 n;
    double area;
    const double t = hit_polygon(*p, w, &n, &area);
    if (t <= 0.0) return 0.0;
    return t * t / (area * (-w.dot(n)));
  }
  return 0.0;
}

double light_solid_angle(const Light& light) {
  if (std::holds_alternative<ConeLight>(light) || std::holds_alternative<SphereLight>(light)) {
    Vec3 axis;
    double cmax = 1.0;
    cone_of(light, axis, cmax);
    return 2.0 * kPi * (1.0 - cmax);
  }
  if (auto d = std::get_if<DiskLight>(&light)) return solid_angle_disk(d->center, d->normal, d->radius, Vec3::Zero());
  if (auto p = std::get_if<PolygonLight>(&light)) return solid_angle_polygon(p->vertices, Vec3::Zero());
  if (std::holds_alternative<EnvironmentLight>(light)) return 2.0 * kPi;
  return 0.0;
}

}  // namespace spectrad::integrators
