#include "spectrad/render/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"

namespace spectrad::raster {

double edge_function(const Vec2& u, const Vec2& v, const Vec2& p) {
  const bool swap = v.x() < u.x() || (v.x() == u.x() && v.y() < u.y());
  const Vec2& s = swap ? v : u;
  const Vec2& t = swap ? u : v;
  const double e = (t.x() - s.x()) * (p.y() - s.y()) - (t.y() - s.y()) * (p.x() - s.x());
  return swap ? -e : e;
}

namespace {

// covers() for a triangle whose edge_function(a, b, c) is `area`, |area| > 1e-12: the
// rasteriser computes it once per triangle, not per sample.
bool covers_oriented(const Vec2& a, const Vec2& b, const Vec2& c, double area, const Vec2& p,
                     std::array<double, 3>& l) {
  const double s = area > 0.0 ? 1.0 : -1.0;
  // Edge i is the one opposite vertex i: b -> c, c -> a, a -> b.
  const Vec2* from[3] = {&b, &c, &a};
  const Vec2* to[3] = {&c, &a, &b};
  double e[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = edge_function(*from[i], *to[i], p);
    const double w = s * e[i];
    if (w < 0.0) return false;
    if (w == 0.0) {  // on the edge: the top-left rule decides
      const Vec2 d = s * (*to[i] - *from[i]);
      if (!(d.y() > 0.0 || (d.y() == 0.0 && d.x() > 0.0))) return false;
    }
  }
  const double sum = e[0] + e[1] + e[2];
  l = {e[0] / sum, e[1] / sum, e[2] / sum};
  return true;
}

}  // namespace

bool covers(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p, std::array<double, 3>& l) {
  const double area = edge_function(a, b, c);
  return std::abs(area) > 1e-12 && covers_oriented(a, b, c, area, p, l);  // edge-on: nothing
}

Image rasterise(const std::vector<Vec3>& pos, const std::vector<std::array<std::uint32_t, 3>>& tris, const Camera& cam,
                const Shader& shade) {
  if (pos.empty() || tris.empty()) throw InputError({"picture", 0, "faces"}, "a picture needs a mesh with faces");
  if (cam.width < 1 || cam.height < 1 || cam.width > 16384 || cam.height > 16384)
    throw InputError({"picture", 0, "size"}, "width and height must be in 1..16384");
  if (cam.samples < 1 || cam.samples > 8) throw InputError({"picture", 0, "samples"}, "must be in 1..8");
  for (const auto& t : tris)
    for (auto v : t)
      if (v >= pos.size()) throw InputError({"picture", 0, "faces"}, "a face refers to a missing vertex");
  // The camera's frame: forward f (into the picture), right, up.
  Vec3 lo = pos[0], hi = pos[0];
  for (const Vec3& p : pos) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const Vec3 f = cam.orthographic ? Vec3(-cam.vector.normalized()) : Vec3((centre - cam.vector).normalized());
  if (!f.allFinite()) throw InputError({"picture", 0, "view"}, "the camera is at the mesh's centre");
  const Vec3 hint = std::abs(f.y()) > 0.99 ? Vec3::UnitZ() : Vec3::UnitY();
  const Vec3 right = f.cross(hint).normalized(), up = right.cross(f);
  // Screen coordinates (x, y) and depth z (orthographic: distance along f; perspective: z > 0).
  std::vector<Eigen::Vector3d> s(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (cam.orthographic) {
      s[i] = {pos[i].dot(right), pos[i].dot(up), pos[i].dot(f)};
    } else {
      const Vec3 q = pos[i] - cam.vector;
      const double z = q.dot(f);
      if (!(z > 1e-9 * (hi - lo).norm()))
        throw InputError({"picture", 0, "view"}, "vertex " + std::to_string(i) + " is at or behind the camera");
      s[i] = {q.dot(right) / z, q.dot(up) / z, z};
    }
  }
  double x0 = s[0].x(), x1 = x0, y0 = s[0].y(), y1 = y0;
  for (const auto& v : s) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y());
    y1 = std::max(y1, v.y());
  }
  const int W = cam.width * cam.samples, H = cam.height * cam.samples;
  const double span_x = std::max(x1 - x0, 1e-300), span_y = std::max(y1 - y0, 1e-300);
  const double scale = std::min(W * (1.0 - 2.0 * cam.margin) / span_x, H * (1.0 - 2.0 * cam.margin) / span_y);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  std::vector<Eigen::Vector2d> px(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i)
    px[i] = {0.5 * W + scale * (s[i].x() - cx), 0.5 * H - scale * (s[i].y() - cy)};

  // Depth pass: per sample the nearest triangle and its barycentrics.
  const auto n = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  std::vector<double> depth(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> which(n, -1);
  std::vector<std::array<double, 3>> bary(n);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& T = tris[t];
    const Eigen::Vector2d a = px[T[0]], b = px[T[1]], c = px[T[2]];
    const double area = edge_function(a, b, c);
    if (!(std::abs(area) > 1e-12)) continue;  // edge-on
    const int ix0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int ix1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int iy0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int iy1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    const double z0 = s[T[0]].z(), z1 = s[T[1]].z(), z2 = s[T[2]].z();
    for (int y = iy0; y <= iy1; ++y)
      for (int x = ix0; x <= ix1; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        std::array<double, 3> lb;
        if (!covers_oriented(a, b, c, area, p, lb)) continue;
        const double l0 = lb[0], l1 = lb[1], l2 = lb[2];
        std::array<double, 3> w;
        double d;
        if (cam.orthographic) {
          w = {l0, l1, l2};
          d = l0 * z0 + l1 * z1 + l2 * z2;
        } else {  // 1/z is linear in screen space; attributes are b/z renormalised
          const double iz = l0 / z0 + l1 / z1 + l2 / z2;
          w = {l0 / z0 / iz, l1 / z1 / iz, l2 / z2 / iz};
          d = 1.0 / iz;
        }
        const std::size_t k = static_cast<std::size_t>(y) * W + x;
        if (d < depth[k]) {
          depth[k] = d;
          which[k] = static_cast<std::int64_t>(t);
          bary[k] = w;
        }
      }
  }
  // Shading pass, then the box filter down to pixels.
  Image img;
  img.width = cam.width;
  img.height = cam.height;
  img.pixels.assign(static_cast<std::size_t>(cam.width) * cam.height, {0.0, 0.0, 0.0});
  const double inv = 1.0 / (cam.samples * cam.samples);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * W + x;
      RGB3 c = cam.background;
      if (which[k] >= 0) {
        c = shade(static_cast<std::size_t>(which[k]), bary[k]);
        ++img.covered_samples;
      }
      RGB3& out = img.pixels[static_cast<std::size_t>(y / cam.samples) * cam.width + x / cam.samples];
      for (int j = 0; j < 3; ++j) out[j] += inv * c[j];
    }
  return img;
}

std::vector<std::uint8_t> encode_srgb8(const Image& image) {
  std::vector<std::uint8_t> out;
  out.reserve(image.pixels.size() * 3);
  for (const RGB3& p : image.pixels)
    for (double v : p)
      out.push_back(static_cast<std::uint8_t>(std::lround(srgb_encode(std::clamp(v, 0.0, 1.0)) * 255.0)));
  return out;
}

}  // namespace spectrad::raster
