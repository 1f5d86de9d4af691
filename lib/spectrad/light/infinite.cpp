#include "spectrad/light/infinite.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/radiometry/analytic_sources.h"

namespace spectrad::light {
namespace {
using constants::kPi;
}  // namespace

EnvironmentLight::EnvironmentLight(Emission radiance, std::string name)
    : L_(std::move(radiance)), name_(std::move(name)) {}

LightSample EnvironmentLight::sample(const Vec3&, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  s.wi = warp::spherical(1.0 - 2.0 * u[0], 2.0 * kPi * u[1]);
  s.pdf = 1.0 / (4.0 * kPi);
  s.L = L_.at(l);
  s.valid = true;
  return s;
}

double EnvironmentLight::pdf(const Vec3&, const Vec3&, const SurfacePoint*) const { return 1.0 / (4.0 * kPi); }

SampledSpectrum EnvironmentLight::radiance(const Vec3&, const Vec3&, const SampledWavelengths& l,
                                           const SurfacePoint*) const {
  return L_.at(l);
}

std::optional<SampledSpectrum> EnvironmentLight::irradiance(const Vec3&, const Vec3&,
                                                            const SampledWavelengths& l) const {
  return L_.at(l) * kPi;  // the cosine-weighted hemisphere: pi sr
}

namespace {
// The map's (u, v) of a direction: the sphere's texture coordinates (geometry::surface_uv).
Vec2 direction_uv(const Vec3& w) {
  double u = std::atan2(w.y(), w.x()) / (2.0 * kPi);
  if (u < 0.0) u += 1.0;
  if (u >= 1.0) u = 0.0;
  return {u, 1.0 - std::acos(std::clamp(w.z(), -1.0, 1.0)) / kPi};
}

}  // namespace

// Clarberg 2008, "Fast equal-area mapping of the (hemi)sphere using SIMD" (the octahedral
// variant pbrt-v4 uses for its environment images): the square's diamond |u'| + |v'| <= 1 (u' =
// 2s - 1, v' = 2t - 1) is the upper hemisphere, r = 1 - |1 - |u'| - |v'|| the radius in the
// square, z = +-(1 - r^2), the azimuth linear along the diamond's edges.
Vec3 equal_area_square_to_sphere(const Vec2& st) {
  const double u = 2.0 * st.x() - 1.0, v = 2.0 * st.y() - 1.0, up = std::abs(u), vp = std::abs(v);
  const double signed_distance = 1.0 - (up + vp), d = std::abs(signed_distance), r = 1.0 - d;
  const double phi = (r == 0.0 ? 1.0 : (vp - up) / r + 1.0) * kPi / 4.0;
  const double z = std::copysign(1.0 - r * r, signed_distance);
  const double c = std::copysign(std::cos(phi), u), s = std::copysign(std::sin(phi), v);
  const double k = r * std::sqrt(std::max(0.0, 2.0 - r * r));
  return {c * k, s * k, z};
}

Vec2 equal_area_sphere_to_square(const Vec3& w) {
  const double x = std::abs(w.x()), y = std::abs(w.y()), z = std::abs(w.z());
  const double r = std::sqrt(std::max(0.0, 1.0 - z));
  const double a = std::max(x, y), b = a == 0.0 ? 0.0 : std::min(x, y) / a;
  double phi = std::atan(b) * 2.0 / kPi;
  if (x < y) phi = 1.0 - phi;
  double v = phi * r, u = r - v;
  if (w.z() < 0.0) {
    std::swap(u, v);
    u = 1.0 - u;
    v = 1.0 - v;
  }
  u = std::copysign(u, w.x());
  v = std::copysign(v, w.y());
  return {std::clamp(0.5 * (u + 1.0), 0.0, 1.0), std::clamp(0.5 * (v + 1.0), 0.0, 1.0)};
}

namespace {
// The entry k with cdf[k] <= x < cdf[k + 1] (cdf increasing from 0 to 1, n + 1 entries) and
// x's place inside it in [0, 1).
std::pair<int, double> invert(const double* cdf, int n, double x) {
  const auto k =
      static_cast<int>(std::clamp<std::ptrdiff_t>(std::upper_bound(cdf, cdf + n + 1, x) - cdf - 1, 0, n - 1));
  const double width = cdf[k + 1] - cdf[k];
  return {k, width > 0.0 ? std::clamp((x - cdf[k]) / width, 0.0, std::nextafter(1.0, 0.0)) : 0.5};
}
}  // namespace

EnvMapLight::EnvMapLight(texture::TexturePtr map, const std::vector<double>& weights, Emission mean, std::string name,
                         std::optional<Eigen::Matrix3d> frame, EnvMapping mapping)
    : map_(std::move(map)),
      mean_(std::move(mean)),
      name_(std::move(name)),
      frame_(std::move(frame)),
      mapping_(mapping) {
  const InputLocation where{"environment map", 0, "radiance"};
  if (!map_) throw InputError(where, "needs an image");
  if (frame_ && !((frame_->transpose() * *frame_ - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9))
    throw InputError({"environment map", 0, "frame"}, "must be an orthogonal matrix");
  std::tie(w_, h_) = map_->size();
  const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  if (w_ < 1 || h_ < 1 || weights.size() != n) throw InputError(where, "needs one weight per texel of an image");
  double mean_w = 0.0;
  for (const double x : weights) {
    if (!(x >= 0.0) || !std::isfinite(x)) throw InputError(where, "weights must be finite and >= 0");
    mean_w += x;
  }
  mean_w /= static_cast<double>(n);
  if (!(mean_w > 0.0)) throw InputError(where, "the map emits nothing");
  // Each cell's weight: the largest of its 3 x 3 neighbourhood (u wraps, v clamps) plus a floor,
  // times the solid angle a cell covers (latitude-longitude: sin(theta) at the row's centre;
  // equal-area: the same for all).
  const bool equal_area = mapping_ == EnvMapping::EqualAreaOctahedral;
  std::vector<double> f(n);
  for (int y = 0; y < h_; ++y) {
    const double s = equal_area ? 1.0 : std::sin(kPi * (y + 0.5) / h_);
    for (int x = 0; x < w_; ++x) {
      double m = 0.0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int yy = std::clamp(y + dy, 0, h_ - 1), xx = ((x + dx) % w_ + w_) % w_;
          m = std::max(
              m, weights[static_cast<std::size_t>(yy) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(xx)]);
        }
      f[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)] =
          (m + 1e-3 * mean_w) * s;
    }
  }
  row_cdf_.assign(static_cast<std::size_t>(h_) + 1, 0.0);
  cell_cdf_.assign(static_cast<std::size_t>(h_) * static_cast<std::size_t>(w_ + 1), 0.0);
  double total = 0.0;
  for (int y = 0; y < h_; ++y) {
    double* c = &cell_cdf_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_ + 1)];
    for (int x = 0; x < w_; ++x)
      c[x + 1] = c[x] + f[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)];
    const double row = c[w_];
    for (int x = 1; x <= w_; ++x) c[x] /= row;
    c[w_] = 1.0;
    total += row;
    row_cdf_[static_cast<std::size_t>(y) + 1] = total;
  }
  for (double& r : row_cdf_) r /= total;
  row_cdf_.back() = 1.0;
  p_uv_.resize(n);
  for (std::size_t i = 0; i < n; ++i) p_uv_[i] = f[i] * static_cast<double>(n) / total;
}

LightSample EnvMapLight::sample(const Vec3&, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  const auto [y, dv] = invert(row_cdf_.data(), h_, u[1]);
  const auto [x, du] = invert(&cell_cdf_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_ + 1)], w_, u[0]);
  Vec3 m;  // in the map's frame
  if (mapping_ == EnvMapping::EqualAreaOctahedral) {
    m = equal_area_square_to_sphere(Vec2((x + du) / w_, (y + dv) / h_));
  } else {
    const double theta = kPi * (y + dv) / h_, phi = 2.0 * kPi * (x + du) / w_;
    const double st = std::sin(theta);
    if (!(st > 0.0)) return s;
    m = Vec3(st * std::cos(phi), st * std::sin(phi), std::cos(theta));
  }
  s.wi = frame_ ? Vec3(frame_->transpose() * m) : m;  // an orthogonal frame keeps solid angles
  // The density of the cell pdf() finds for wi: the same one up to rounding at a cell's edge,
  // where it keeps sample() and pdf() consistent for MIS.
  s.pdf = pdf(Vec3::Zero(), s.wi);
  if (!(s.pdf > 0.0)) return s;
  s.L = texture::emission_at(*map_, uv_of(to_map(s.wi)), l);
  s.valid = true;
  return s;
}

Vec2 EnvMapLight::uv_of(const Vec3& m) const {
  if (mapping_ == EnvMapping::LatLong) return direction_uv(m);
  const Vec2 st = equal_area_sphere_to_square(m);
  return {st.x(), 1.0 - st.y()};  // t runs down the image; the texture's v up
}

double EnvMapLight::pdf(const Vec3&, const Vec3& world, const SurfacePoint*) const {
  const Vec3 w = to_map(world);
  if (mapping_ == EnvMapping::EqualAreaOctahedral) {
    // Equal area: each cell covers 4 pi / texels sr, so the density is p_uv / (4 pi).
    const Vec2 st = equal_area_sphere_to_square(w);
    const int x = std::min(w_ - 1, static_cast<int>(st.x() * w_)), y = std::min(h_ - 1, static_cast<int>(st.y() * h_));
    return p_uv_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)] /
           (4.0 * kPi);
  }
  const double z = std::clamp(w.z(), -1.0, 1.0), st = std::sqrt(std::max(0.0, 1.0 - z * z));
  if (!(st > 0.0)) return 0.0;
  const Vec2 uv = direction_uv(w);
  const int x = std::min(w_ - 1, static_cast<int>(uv.x() * w_));
  const int y = std::min(h_ - 1, static_cast<int>(std::acos(z) / kPi * h_));
  return p_uv_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)] /
         (2.0 * kPi * kPi * st);
}

SampledSpectrum EnvMapLight::radiance(const Vec3&, const Vec3& w, const SampledWavelengths& l,
                                      const SurfacePoint*) const {
  return texture::emission_at(*map_, uv_of(to_map(w)), l);
}

ConeLight::ConeLight(const Vec3& axis, double half_angle, Emission radiance, std::string name)
    : axis_(axis),
      half_angle_(half_angle),
      cos_max_(std::cos(half_angle)),
      L_(std::move(radiance)),
      name_(std::move(name)) {
  if (!(axis.norm() > 0.0) || !axis.allFinite()) throw InputError({"cone light", 0, "axis"}, "must be non-zero");
  if (!(half_angle > 0.0 && half_angle <= kPi))
    throw InputError({"cone light", 0, "half_angle"}, "must be in (0, pi] rad");
  axis_.normalize();
}

LightSample ConeLight::sample(const Vec3&, const Vec2& u, const SampledWavelengths& l) const {
  LightSample s;
  const double c = 1.0 - u[0] * (1.0 - cos_max_);
  const Vec3 w = warp::spherical(c, 2.0 * kPi * u[1]);
  Vec3 t, b;
  warp::orthonormal_basis(axis_, t, b);
  s.wi = (w.x() * t + w.y() * b + w.z() * axis_).normalized();
  s.pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max_));
  s.L = L_.at(l);
  s.valid = true;
  return s;
}

double ConeLight::pdf(const Vec3&, const Vec3& w, const SurfacePoint*) const {
  return w.dot(axis_) >= cos_max_ ? 1.0 / (2.0 * kPi * (1.0 - cos_max_)) : 0.0;
}

SampledSpectrum ConeLight::radiance(const Vec3&, const Vec3& w, const SampledWavelengths& l,
                                    const SurfacePoint*) const {
  if (w.dot(axis_) >= cos_max_) return L_.at(l);
  return SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
}

std::optional<SampledSpectrum> ConeLight::irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& l) const {
  if (half_angle_ >= 0.5 * kPi) return std::nullopt;  // wider than a hemisphere: no sphere subtends it
  // A sphere of radius sin(a) at unit distance subtends exactly this cone of directions.
  return L_.at(l) * irradiance_sphere(1.0, p + axis_, std::sin(half_angle_), p, n);
}

}  // namespace spectrad::light
