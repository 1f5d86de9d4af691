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
      {'F', "######....#....####.#....#....#...."}, {'H', "#...##...##...#######...##...##...#"},
      {'I', ".###...#....#....#....#....#...###."}, {'J', "..###...#....#....#....#.#..#..##.."},
      {'K', "#...##..#.#.#..##...#.#..#..#.#...#"}, {'N', "#...###..##.#.##..###...##...##...#"},
      {'Q', ".###.#...##...##...##.#.##..#..##.#"}, {'U', "#...##...##...##...##...##...#.###."},
      {'V', "#...##...##...##...##...#.#.#...#.."}, {'W', "#...##...##...##.#.##.#.##.#.#.#.#."},
      {'Y', "#...##...#.#.#...#....#....#....#.."}, {'Z', "#####....#...#...#...#...#....#####"},
      {':', "......##...##.........##...##......"}, {'/', "....#....#...#...#...#...#....#...."},
      {'(', "...#...#...#....#....#.....#.....#."}, {')', ".#.....#.....#....#....#...#...#..."},
      {'%', "##...##..#...#...#...#...#..##...##"}, {'=', "..........#####.....#####.........."},
      {',', ".....................##...##...#..."}, {'+', ".......#....#..#####..#....#......."},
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

// A tick label: the shortest of %g's forms (0, 2.5, 10, 0.25).
std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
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
  // viridis (S. van der Walt & N. Smith 2015, matplotlib's perceptually uniform default
  // colour map, CC0): its 256-entry sRGB table sampled at entries 0, 8, ..., 248 and 255,
  // interpolated linearly (entry k at t = k / 255).
  static const double c[33][3] = {
      {0.267004, 0.004874, 0.329415}, {0.277018, 0.050344, 0.375715}, {0.282327, 0.094955, 0.417331},
      {0.282884, 0.135920, 0.453427}, {0.278826, 0.175490, 0.483397}, {0.270595, 0.214069, 0.507052},
      {0.258965, 0.251537, 0.524736}, {0.244972, 0.287675, 0.537260}, {0.229739, 0.322361, 0.545706},
      {0.214298, 0.355619, 0.551184}, {0.199430, 0.387607, 0.554642}, {0.185556, 0.418570, 0.556753},
      {0.172719, 0.448791, 0.557885}, {0.160665, 0.478540, 0.558115}, {0.149039, 0.508051, 0.557250},
      {0.137770, 0.537492, 0.554906}, {0.127568, 0.566949, 0.550556}, {0.120565, 0.596422, 0.543611},
      {0.120638, 0.625828, 0.533488}, {0.132268, 0.655014, 0.519661}, {0.157851, 0.683765, 0.501686},
      {0.196571, 0.711827, 0.479221}, {0.246070, 0.738910, 0.452024}, {0.304148, 0.764704, 0.419943},
      {0.369214, 0.788888, 0.382914}, {0.440137, 0.811138, 0.340967}, {0.515992, 0.831158, 0.294279},
      {0.595839, 0.848717, 0.243329}, {0.678489, 0.863742, 0.189503}, {0.762373, 0.876424, 0.137064},
      {0.845561, 0.887322, 0.099702}, {0.926106, 0.897330, 0.104071}, {0.993248, 0.906157, 0.143936}};
  const double e = std::clamp(t, 0.0, 1.0) * 255.0;  // the entry position
  const int i = std::min(31, static_cast<int>(e / 8.0));
  const double e0 = 8.0 * i, e1 = i == 31 ? 255.0 : 8.0 * (i + 1);
  const double f = (e - e0) / (e1 - e0);
  return {to8(c[i][0] + f * (c[i + 1][0] - c[i][0])), to8(c[i][1] + f * (c[i + 1][1] - c[i][1])),
          to8(c[i][2] + f * (c[i + 1][2] - c[i][2]))};
}

Raster delta_e_map(const std::vector<float>& de, int width, int height, const DeltaEMapStyle& st) {
  const double scale_max = st.scale_max > 0.0 ? st.scale_max : kDefaultDeltaEScale;
  // Readable at any size: small images are enlarged by an integer factor (nearest
  // neighbour) to at least 480 pixels across, and the text is drawn at twice the font size
  // from 480 pixels on.
  const int k = std::max(1, (480 + width - 1) / width);
  const int W = width * k, H = height * k;
  const int fs = W >= 480 ? 2 : 1, line = 9 * fs;
  const int top = 2 * line + 8, legend = 3 * line + 12;
  Raster r{W, top + H + legend, {}};
  r.rgb.assign(static_cast<std::size_t>(r.width) * r.height * 3, 24);
  const std::array<std::uint8_t, 3> fg{230, 230, 230}, masked{70, 70, 70};
  text(r, 6, 4, st.title, fg, fs);
  text(r, 6, 4 + line, st.subtitle, {170, 170, 170}, fs);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y / k) * width + static_cast<std::size_t>(x / k);
      const double v = de[i];
      std::array<std::uint8_t, 3> c = v > scale_max ? std::array<std::uint8_t, 3>{255, 255, 255}
                                                    : ramp_colour(std::isfinite(v) ? v / scale_max : 0.0);
      if (st.mask && i < st.mask->size() && !(*st.mask)[i]) c = masked;
      put(r, x, top + y, c);
    }
  // The bar: 0 .. scale_max, then a white swatch for "above".
  const int bar = 4 * fs, y0 = top + H + 6;
  const int x0 = 6 * fs, x1 = W - 6 * fs * 4 - 16;
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y < y0 + bar; ++y) put(r, x, y, ramp_colour(static_cast<double>(x - x0) / (x1 - x0)));
  for (int x = x1 + 8; x < x1 + 8 + bar; ++x)
    for (int y = y0; y < y0 + bar; ++y) put(r, x, y, {255, 255, 255});
  text(r, x1 + 8 + bar + 3, y0 + bar + 3, ">", fg, fs);
  // Ticks at a round step (1, 2 or 5 times a power of ten) giving at most 6 intervals.
  double step = std::pow(10.0, std::floor(std::log10(scale_max / 6.0)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (scale_max / (step * m) <= 6.0) {
      step *= m;
      break;
    }
  for (int t = 0; t * step <= scale_max * (1 + 1e-9); ++t) {
    const int x = x0 + static_cast<int>(std::lround((x1 - x0) * t * step / scale_max));
    for (int y = y0 + bar; y < y0 + bar + 2 * fs; ++y) put(r, x, y, fg);
    const std::string s = label(t * step);
    const int tw = 6 * fs * static_cast<int>(s.size());
    text(r, std::clamp(x - tw / 2, 0, W - tw), y0 + bar + 3 * fs, s, fg, fs);
  }
  if (st.mask) {
    for (int x = x0; x < x0 + bar; ++x)
      for (int y = y0 + bar + 3 * fs + line; y < y0 + 2 * bar + 3 * fs + line; ++y) put(r, x, y, masked);
    text(r, x0 + bar + 4, y0 + bar + 3 * fs + line, "NOT SIGNIFICANT", fg, fs);
  }
  return r;
}

}  // namespace spectrad::render
