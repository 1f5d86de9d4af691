#include "spectrad/light/shape_light.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"
#include "spectrad/radiometry/analytic_sources.h"

namespace spectrad::light {
namespace {

using geometry::Shape;
using geometry::ShapeKind;

// The vertices of a planar polygonal shape (quad, triangle), counter-clockwise about its normal.
std::vector<Vec3> polygon_of(const Shape& s) {
  if (s.kind == ShapeKind::Quad) return {s.p, s.p + s.u, s.p + s.u + s.v, s.p + s.v};
  return {s.p, s.p + s.u, s.p + s.v};
}

Vec3 plane_normal(const Shape& s) { return s.kind == ShapeKind::Disk ? s.n.normalized() : s.u.cross(s.v).normalized(); }

}  // namespace

ShapeLight::ShapeLight(std::vector<Shape> shapes, Emission radiance, bool two_sided, int first_index, std::string name,
                       texture::TexturePtr texture)
    : texture_(std::move(texture)),
      shapes_(std::move(shapes)),
      L_(std::move(radiance)),
      two_sided_(two_sided),
      first_(first_index),
      name_(std::move(name)) {
  if (shapes_.empty()) throw InputError({"area light", 0, "shapes"}, "needs at least one shape");
  for (const Shape& s : shapes_) {
    if (!s.bounded()) throw InputError({"area light", 0, "shapes"}, "an unbounded plane cannot emit");
    area_ += s.area();
    cdf_.push_back(area_);
  }
  if (!(area_ > 0.0) || !std::isfinite(area_)) throw InputError({"area light", 0, "shapes"}, "zero or infinite area");
}

SampledSpectrum ShapeLight::emitted(std::size_t k, const Vec3& q, const SampledWavelengths& l) const {
  if (!texture_) return L_.at(l);
  return texture::emission_at(*texture_, geometry::surface_uv_at(shapes_[k], q), l);
}

LightSample ShapeLight::sample(const Vec3& p, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  // The shape by area; u[0] rescaled within the chosen shape's share is uniform again.
  const double x = u[0] * area_;
  const auto k = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
      std::upper_bound(cdf_.begin(), cdf_.end(), x) - cdf_.begin(), static_cast<std::ptrdiff_t>(shapes_.size()) - 1));
  const double lo = k > 0 ? cdf_[k - 1] : 0.0, ak = cdf_[k] - lo;
  const Vec2 v(std::clamp((x - lo) / ak, 0.0, std::nextafter(1.0, 0.0)), u[1]);
  const geometry::DirectionSample ds = geometry::sample_direction(shapes_[k], p, v);
  if (!(ds.pdf > 0.0)) return s;
  s.wi = ds.wi;
  s.dist = ds.dist;
  s.n = ds.n;
  s.shape = first_ + static_cast<int>(k);
  s.pdf = ak / area_ * ds.pdf;
  const bool front = ds.n.dot(ds.wi) < 0.0;
  s.scale = front || two_sided_ ? 1.0 : 0.0;
  s.L = s.scale > 0.0 ? emitted(k, ds.p, l) : SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  s.valid = true;
  return s;
}

bool ShapeLight::find(const Vec3& p, const Vec3& w, const SurfacePoint* hit, std::size_t& k, SurfacePoint& q) const {
  if (hit && hit->shape >= 0) {
    const int local = hit->shape - first_;
    if (local < 0 || local >= static_cast<int>(shapes_.size())) return false;
    k = static_cast<std::size_t>(local);
    q = *hit;
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const auto h = geometry::intersect(shapes_[i], geometry::Ray{p, w, 0.0, best});
    if (!h) continue;
    best = h->t;
    k = i;
    q = {h->p, h->ng, first_ + static_cast<int>(i)};
    found = true;
  }
  return found;
}

double ShapeLight::pdf(const Vec3& p, const Vec3& w, const SurfacePoint* hit) const {
  std::size_t k = 0;
  SurfacePoint q;
  if (!find(p, w, hit, k, q)) return 0.0;
  return shapes_[k].area() / area_ * geometry::pdf_direction(shapes_[k], p, q.p, q.n);
}

SampledSpectrum ShapeLight::radiance(const Vec3& p, const Vec3& w, const SampledWavelengths& l,
                                     const SurfacePoint* hit) const {
  std::size_t k = 0;
  SurfacePoint q;
  const bool reached = find(p, w, hit, k, q) && (two_sided_ || w.dot(q.n) < 0.0);
  return reached ? emitted(k, q.p, l) : SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
}

double ShapeLight::radiance_scale(const Vec3& p, const Vec3& w, const SurfacePoint* hit) const {
  if (texture_) return Light::radiance_scale(p, w, hit);
  std::size_t k = 0;
  SurfacePoint q;
  return find(p, w, hit, k, q) && (two_sided_ || w.dot(q.n) < 0.0) ? 1.0 : 0.0;  // as radiance()
}

std::optional<SampledSpectrum> ShapeLight::irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const {
  if (texture_) return std::nullopt;  // the emission varies over the surface
  const Shape& s0 = shapes_.front();
  if (shapes_.size() == 1 && s0.kind == ShapeKind::Sphere) return L_.at(l) * irradiance_sphere(1.0, s0.p, s0.r, p, n);
  // Planar emitters: every shape in one plane, so none hides another.
  const Vec3 pn = plane_normal(s0);
  for (const Shape& s : shapes_) {
    if (s.kind == ShapeKind::Sphere) return std::nullopt;
    if (std::abs(std::abs(plane_normal(s).dot(pn)) - 1.0) > 1e-12 ||
        std::abs(pn.dot(s.p - s0.p)) > 1e-12 * (1.0 + s0.p.norm()))
      return std::nullopt;
  }
  double E = 0.0;
  for (const Shape& s : shapes_) {
    const Vec3 sn = plane_normal(s);
    const double side = sn.dot(p - s.p);  // > 0: p sees the front
    if (side == 0.0 || (!two_sided_ && side < 0.0)) continue;
    if (s.kind == ShapeKind::Disk) {
      // irradiance_disk expects the emitting normal to face the receiver.
      E += irradiance_disk(1.0, s.p, side > 0.0 ? sn : Vec3(-sn), s.r, p, n);
    } else {
      E += irradiance_polygon(1.0, polygon_of(s), p, n);
    }
  }
  return L_.at(l) * E;
}

LightPtr make_disk_light(const Vec3& centre, const Vec3& normal, double radius, Emission radiance) {
  if (!(normal.norm() > 0.0)) throw InputError({"disk light", 0, "normal"}, "must be non-zero");
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InputError({"disk light", 0, "radius"}, "must be > 0");
  Shape s;
  s.kind = ShapeKind::Disk;
  s.p = centre;
  s.n = normal.normalized();
  s.r = radius;
  return std::make_shared<ShapeLight>(std::vector<Shape>{s}, std::move(radiance), false, 0, "disk");
}

LightPtr make_sphere_light(const Vec3& centre, double radius, Emission radiance) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InputError({"sphere light", 0, "radius"}, "must be > 0");
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.p = centre;
  s.r = radius;
  return std::make_shared<ShapeLight>(std::vector<Shape>{s}, std::move(radiance), false, 0, "sphere");
}

LightPtr make_polygon_light(const std::vector<Vec3>& v, Emission radiance) {
  if (v.size() < 3) throw InputError({"polygon light", 0, "vertices"}, "a polygon needs at least 3 vertices");
  std::vector<Shape> fan;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const Shape t = geometry::make_triangle(v[0], v[i], v[i + 1]);
    if (t.u.cross(t.v).norm() > 0.0) fan.push_back(t);
  }
  return std::make_shared<ShapeLight>(std::move(fan), std::move(radiance), false, 0, "polygon");
}

}  // namespace spectrad::light
