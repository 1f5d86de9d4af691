#include "spectrad/render/preview.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "spectrad/color/adaptation.h"
#include "spectrad/color/color_space.h"

namespace spectrad::render {

namespace {

// A 5 x 7 pixel font for captions and legend labels (drawn for this project).
const std::map<char, const char*>& glyphs() {
  static const std::map<char, const char*> g = {
      {'0', ".###.#...##..###.#.###..##...#.###."}, {'1', "..#...##....#....#....#....#...###."},
      {'2', ".###.#...#....#...#...#...#...#####"}, {'3', "####.....#....#.###.....#....#####."},
      {'4', "...#...##..#.#.#..#.#####...#....#."}, {'5', "######....####.....#....##...#.###."},
      {'6', "..##..#...#....####.#...##...#.###."}, {'7', "#####....#...#...#...#....#....#..."},
      {'8', ".###.#...##...#.###.#...##...#.###."}, {'9', ".###.#...##...#.####....#...#..##.."},
      {'.', "..........................##...##.."}, {' ', "..................................."},
      {'>', ".#.....#.....#.....#...#...#...#..."}, {'-', "...............#####..............."},
      {'A', ".###.#...##...#######...##...##...#"}, {'B', "####.#...##...#####.#...##...#####."},
      {'C', ".###.#...##....#....#....#...#.###."}, {'D', "####.#...##...##...##...##...#####."},
      {'E', "######....#....####.#....#....#####"}, {'G', ".###.#...##....#.####...##...#.####"},
      {'L', "#....#....#....#....#....#....#####"}, {'M', "#...###.###.#.##...##...##...##...#"},
      {'O', ".###.#...##...##...##...##...#.###."}, {'P', "####.#...##...#####.#....#....#...."},
      {'R', "####.#...##...#####.#.#..#..#.#...#"}, {'S', ".####.....#.....###.....#....#####."},
      {'T', "#####..#....#....#....#....#....#.."}, {'X', "#...##...#.#.#...#...#.#.#...##...#"},
  };
  return g;
}

void put(Raster& r, int x, int y, std::array<std::uint8_t, 3> c) {
  if (x < 0 || y < 0 || x >= r.width || y >= r.height) return;
  std::memcpy(&r.rgb[(static_cast<std::size_t>(y) * r.width + x) * 3], c.data(), 3);
}

// Text at (x, y) (top left), each font pixel drawn as `scale` x `scale`.
void text(Raster& r, int x, int y, const std::string& s, std::array<std::uint8_t, 3> c, int scale = 1) {
  for (char ch : s) {
    const auto it = glyphs().find(ch);
    if (it != glyphs().end()) {
      const char* g = it->second;
      const int len = static_cast<int>(std::strlen(g));
      for (int i = 0; i < 35 && i < len; ++i)
        if (g[i] == '#')
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) put(r, x + (i % 5) * scale + dx, y + (i / 5) * scale + dy, c);
    }
    x += 6 * scale;
  }
}

std::uint8_t to8(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 10 ? "%.0f" : "%.1f", v);
  return buf;
}

}  // namespace

Raster display_image(const std::vector<XYZ>& xyz, int width, int height, const XYZ& white, const OcioPipeline& ocio) {
  const XYZ d65 = interchange_white();
  const XYZ w1{white.X / white.Y, 1.0, white.Z / white.Y};
  const Eigen::Matrix3d A = adaptation_matrix(AdaptationMethod::Bradford, w1, d65);
  std::vector<float> buf(xyz.size() * 3);
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const Eigen::Vector3d v = A * Eigen::Vector3d(xyz[i].X, xyz[i].Y, xyz[i].Z) / white.Y;
    for (int k = 0; k < 3; ++k) buf[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(v[k]);
  }
  ocio.convert(buf, ocio.xyz_space(), "srgb");
  Raster r{width, height, std::vector<std::uint8_t>(buf.size())};
  for (std::size_t i = 0; i < buf.size(); ++i)
    r.rgb[i] = to8(std::isfinite(buf[i]) ? static_cast<double>(buf[i]) : 0.0);
  return r;
}

Raster side_by_side(const Raster& a, const Raster& b, const char* ca, const char* cb) {
  const int gap = 6, top = 14;
  Raster r{a.width + gap + b.width, std::max(a.height, b.height) + top, {}};
  r.rgb.assign(static_cast<std::size_t>(r.width) * r.height * 3, 24);
  for (int y = 0; y < a.height; ++y)
    std::memcpy(&r.rgb[(static_cast<std::size_t>(y + top) * r.width) * 3],
                &a.rgb[static_cast<std::size_t>(y) * a.width * 3], static_cast<std::size_t>(a.width) * 3);
  for (int y = 0; y < b.height; ++y)
    std::memcpy(&r.rgb[(static_cast<std::size_t>(y + top) * r.width + a.width + gap) * 3],
                &b.rgb[static_cast<std::size_t>(y) * b.width * 3], static_cast<std::size_t>(b.width) * 3);
  text(r, 3, 3, ca, {230, 230, 230});
  text(r, a.width + gap + 3, 3, cb, {230, 230, 230});
  return r;
}

std::array<std::uint8_t, 3> ramp_colour(double t) {
  // Control points of the ramp (sRGB), equally spaced in t.
  static const double c[5][3] = {
      {0.05, 0.03, 0.30}, {0.10, 0.40, 0.60}, {0.20, 0.70, 0.45}, {0.95, 0.85, 0.15}, {0.85, 0.10, 0.10}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  return {to8(c[i][0] + f * (c[i + 1][0] - c[i][0])), to8(c[i][1] + f * (c[i + 1][1] - c[i][1])),
          to8(c[i][2] + f * (c[i + 1][2] - c[i][2]))};
}

Raster delta_e_map(const std::vector<float>& de, int width, int height, double scale_max) {
  if (!(scale_max > 0.0)) {
    std::vector<float> v(de);
    double p99 = 0.0;
    if (!v.empty()) {
      const auto k = static_cast<std::size_t>(std::max(0.0, std::ceil(0.99 * static_cast<double>(v.size())) - 1.0));
      std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
      p99 = v[k];
    }
    scale_max = std::max(5.0, std::ceil(p99));
  }
  const int legend = 34;
  Raster r{width, height + legend, {}};
  r.rgb.assign(static_cast<std::size_t>(r.width) * r.height * 3, 24);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double v = de[static_cast<std::size_t>(y) * width + x];
      put(r, x, y, v > scale_max ? std::array<std::uint8_t, 3>{255, 255, 255} : ramp_colour(v / scale_max));
    }
  // The bar: 0 .. scale_max, then a white swatch for "above".
  const int x0 = 8, x1 = std::max(x0 + 20, width - 40), y0 = height + 4;
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y < y0 + 8; ++y) put(r, x, y, ramp_colour(static_cast<double>(x - x0) / (x1 - x0)));
  for (int x = x1 + 6; x < x1 + 14; ++x)
    for (int y = y0; y < y0 + 8; ++y) put(r, x, y, {255, 255, 255});
  for (int k = 0; k <= 4; ++k) {
    const int x = x0 + (x1 - x0) * k / 4;
    for (int y = y0 + 8; y < y0 + 11; ++y) put(r, x, y, {230, 230, 230});
    const std::string s = label(scale_max * k / 4);
    text(r, std::clamp(x - 3 * static_cast<int>(s.size()), 0, width - 6 * static_cast<int>(s.size())), y0 + 13, s,
         {230, 230, 230});
  }
  text(r, x1 + 2, y0 + 13, ">", {230, 230, 230});
  return r;
}

}  // namespace spectrad::render
