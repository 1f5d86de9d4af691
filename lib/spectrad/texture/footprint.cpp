// Texture lookups (texture/texture.h): the filter's footprint under the wrap modes, and the MIP
// pyramid's levels (box filters of exact area means) and its trilinear footprint.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "spectrad/texture/texture.h"

namespace spectrad::texture {

// ---- lookups --------------------------------------------------------------------------------

namespace {
// A texel index along one axis of n texels, or -1 for Wrap::Black outside.
long wrap_index(long i, long n, Wrap w) {
  if (i >= 0 && i < n) return i;  // inside: every mode keeps it (and no division is needed)
  switch (w) {
    case Wrap::Repeat: return ((i % n) + n) % n;
    case Wrap::Clamp: return std::clamp(i, 0L, n - 1);
    case Wrap::Mirror: {
      const long m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case Wrap::Black: return i < 0 || i >= n ? -1 : i;
  }
  return -1;
}
}  // namespace

namespace {
constexpr double kFar = 1125899906842624.0;  // 2^50 texels: no fractional part is left beyond

// A lookup at a coordinate too far out for texel arithmetic: the nearest texel along each axis
// that is in reach; beyond, the edge texel (clamp), nothing (black), or texel 0 of the period
// (repeat, mirror: the position inside it is lost anyway).
Footprint footprint_far(double x, double y, int width, int height, const Sampling& s) {
  auto axis = [&](double c, int n, Wrap w) -> long {
    if (std::abs(c) <= kFar) return wrap_index(static_cast<long>(std::floor(c + 0.5)), n, w);
    if (w == Wrap::Black) return -1;
    if (w == Wrap::Clamp) return c < 0 ? 0 : n - 1;
    return 0;
  };
  Footprint f;
  const long a = axis(x, width, s.wrap), b = axis(y, height, s.wrap_v.value_or(s.wrap));
  if (a < 0 || b < 0) return f;
  f.texel[0] = static_cast<std::uint32_t>(b * width + a);
  f.weight[0] = 1.0;
  f.n = 1;
  return f;
}
}  // namespace

Footprint footprint(const Vec2& uv_in, int width, int height, const Sampling& s) {
  const Vec2 uv = s.scale.cwiseProduct(uv_in) + s.offset;
  // Continuous texel coordinates with the centres at integers; image rows run down, v up.
  const double x = uv.x() * width - 0.5, y = (1.0 - uv.y()) * height - 0.5;
  Footprint f;
  auto add = [&](long xi, long yi, double w) {
    const long a = wrap_index(xi, width, s.wrap), b = wrap_index(yi, height, s.wrap_v.value_or(s.wrap));
    if (a < 0 || b < 0 || w == 0.0) return;
    f.texel[static_cast<std::size_t>(f.n)] = static_cast<std::uint32_t>(b * width + a);
    f.weight[static_cast<std::size_t>(f.n)] = w;
    ++f.n;
  };
  if (!std::isfinite(x) || !std::isfinite(y)) return f;
  // Beyond 2^50 texels a coordinate has no fractional part left, and the integer conversions
  // below would overflow (the scene limits uv_scale and uv_offset to 1e6; any caller stays defined).
  if (std::abs(x) > kFar || std::abs(y) > kFar) return footprint_far(x, y, width, height, s);
  if (s.filter == Filter::Nearest) {
    add(static_cast<long>(std::floor(x + 0.5)), static_cast<long>(std::floor(y + 0.5)), 1.0);
    return f;
  }
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const auto xi = static_cast<long>(x0), yi = static_cast<long>(y0);
  add(xi, yi, (1 - fx) * (1 - fy));
  add(xi + 1, yi, fx * (1 - fy));
  add(xi, yi + 1, (1 - fx) * fy);
  add(xi + 1, yi + 1, fx * fy);
  return f;
}

// ---- the MIP pyramid -------------------------------------------------------------------------

Pyramid::Pyramid(int width, int height, bool mip) {
  level_.push_back({width, height, 0});
  while (mip && (level_.back().w > 1 || level_.back().h > 1)) {
    const Level b = level_.back();
    level_.push_back({std::max(1, b.w / 2), std::max(1, b.h / 2), b.offset + static_cast<std::size_t>(b.w) * b.h});
  }
}

std::size_t Pyramid::texels() const {
  return level_.back().offset + static_cast<std::size_t>(level_.back().w) * level_.back().h;
}

namespace {
// A box filter from n texels down to m along one axis: output j covers the source interval
// [j n / m, (j + 1) n / m), each source texel weighted by its overlap with it over n / m.
struct Tap {
  int i;
  double w;
};
std::vector<std::vector<Tap>> box_taps(int n, int m) {
  std::vector<std::vector<Tap>> out(static_cast<std::size_t>(m));
  const double r = static_cast<double>(n) / m;
  for (int j = 0; j < m; ++j) {
    const double a = j * r, b = (j + 1) * r;
    for (auto i = static_cast<int>(std::floor(a)); i < n && i < b; ++i) {
      const double o = std::min<double>(b, i + 1) - std::max<double>(a, i);
      if (o > 0.0) out[static_cast<std::size_t>(j)].push_back({i, o / r});
    }
  }
  return out;
}
}  // namespace

void Pyramid::fill(std::vector<float>& data, int channels) const {
  const auto c = static_cast<std::size_t>(channels);
  data.resize(texels() * c);
  for (std::size_t k = 1; k < level_.size(); ++k) {
    const Level& s = level_[k - 1];
    const Level& d = level_[k];
    const auto tx = box_taps(s.w, d.w), ty = box_taps(s.h, d.h);
    // Separable: along rows into `row` (d.w x s.h), then along columns, in double.
    std::vector<double> row(static_cast<std::size_t>(d.w) * s.h * c, 0.0);
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < d.w; ++x)
        for (const Tap& t : tx[static_cast<std::size_t>(x)])
          for (std::size_t ch = 0; ch < c; ++ch)
            row[(static_cast<std::size_t>(y) * d.w + x) * c + ch] +=
                t.w * static_cast<double>(data[(s.offset + static_cast<std::size_t>(y) * s.w + t.i) * c + ch]);
    for (int y = 0; y < d.h; ++y)
      for (int x = 0; x < d.w; ++x)
        for (std::size_t ch = 0; ch < c; ++ch) {
          double v = 0.0;
          for (const Tap& t : ty[static_cast<std::size_t>(y)])
            v += t.w * row[(static_cast<std::size_t>(t.i) * d.w + x) * c + ch];
          data[(d.offset + static_cast<std::size_t>(y) * d.w + x) * c + ch] = static_cast<float>(v);
        }
  }
}

double Pyramid::level(double width, const Sampling& s) const {
  const double texels = width * std::sqrt(std::abs(s.scale.x() * s.scale.y()) * level_[0].w * level_[0].h);
  const double l = std::log2(texels);
  if (!(l > 0.0)) return 0.0;  // a point, a footprint under a texel, or no footprint (NaN)
  return std::min(l, static_cast<double>(levels() - 1));
}

Footprint Pyramid::footprint(const Vec2& uv, double width, const Sampling& s) const {
  if (s.filter != Filter::Trilinear || levels() == 1) return texture::footprint(uv, level_[0].w, level_[0].h, s);
  const double l = level(width, s);
  const auto k = static_cast<int>(std::floor(l));
  const double t = l - k;
  Footprint f;
  auto add = [&](int lv, double w) {
    const Level& L = level_[static_cast<std::size_t>(lv)];
    const Footprint g = texture::footprint(uv, L.w, L.h, s);
    for (int i = 0; i < g.n; ++i) {
      f.texel[static_cast<std::size_t>(f.n)] =
          static_cast<std::uint32_t>(L.offset + g.texel[static_cast<std::size_t>(i)]);
      f.weight[static_cast<std::size_t>(f.n)] = w * g.weight[static_cast<std::size_t>(i)];
      ++f.n;
    }
  };
  add(k, 1.0 - t);
  if (t > 0.0 && k + 1 < levels()) add(k + 1, t);
  return f;
}

}  // namespace spectrad::texture
