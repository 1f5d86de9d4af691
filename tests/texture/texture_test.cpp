// Textures (texture/texture.h, geometry::surface_uv, the scene's texture forms). Truths used:
// the filter's definition (weights of a known point, exact texel centres), the documented UV
// conventions evaluated on hand-placed points, images written by OpenImageIO in each format and
// read back (orientation: row 0 at the top, v = 0 at the bottom), a textured quad under a
// directional light against L = rho E / pi with rho the texel's own value, and every refusal
// naming the file and the field.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include "spectrad/api/render_job.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/geometry/shape.h"
#include "spectrad/io/mesh.h"
#include "spectrad/light/light.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"
#include "spectrad/texture/image.h"
#include "spectrad/texture/texture.h"
#include "support/jobs.h"

using namespace spectrad;
using spectrad::test::InFreshFolder;
using texture::Vec2;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Writes `px` (w x h x c floats, row 0 at the top) with OpenImageIO in the file's format.
void write_image(const std::string& path, int w, int h, int c, const std::vector<float>& px,
                 OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT, std::vector<std::string> names = {}) {
  auto out = OIIO::ImageOutput::create(path);
  REQUIRE(out);
  OIIO::ImageSpec spec(w, h, c, type);
  if (!names.empty()) spec.channelnames = names;
  REQUIRE(out->open(path, spec));
  REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
}

const InputLocation kWhere{"scene.json", 0, "materials[0].albedo"};

// Render options of one colour model: `spp` jittered samples, `bounces`, `bands` wavelengths
// for the bands model.
render::RenderOptions model_options(render::ColorModel m, int spp, int bounces, int bands) {
  render::RenderOptions o;
  o.spp = spp;
  o.bounces = bounces;
  o.model = m;
  o.wavelengths = m == render::ColorModel::Bands ? bands : 4;
  return o;
}

// A scene rendered for checks by hand: one sample through each pixel's centre, direct light
// only, in the RGB model and in 470 bands (1 nm, 360-830).
std::pair<render::Image, render::Image> hand_check_renders(const scene::Scene& s) {
  render::RenderOptions o;
  o.spp = 1;
  o.bounces = 0;
  o.jitter = false;
  o.model = render::ColorModel::Rgb;
  render::Image rgb = render::render(s, o);
  o.model = render::ColorModel::Bands;
  o.wavelengths = 470;
  return {std::move(rgb), render::render(s, o)};
}

}  // namespace

TEST_CASE("textures: the filter's footprint and the wrap modes", "[texture]") {
  texture::Sampling s;
  s.filter = texture::Filter::Bilinear;
  // A texel centre is read alone: texel (1, 0) of a 4 x 2 image is at u = 1.5 / 4, v = 1 - 0.5 / 2.
  texture::Footprint f = texture::footprint({1.5 / 4, 0.75}, 4, 2, s);
  double wsum = 0;
  for (int k = 0; k < f.n; ++k) {
    wsum += f.weight[k];
    if (f.weight[k] > 0.999) CHECK(f.texel[k] == 1u);
  }
  CHECK(wsum == Approx(1.0).margin(1e-15));
  // A quarter of the way between the centres of texels (0, 1) and (1, 1) (row 1 is v in [0, 1/2]).
  f = texture::footprint({(0.5 + 0.25) / 4, 0.25}, 4, 2, s);
  std::vector<double> w(8, 0.0);
  for (int k = 0; k < f.n; ++k) w[f.texel[k]] += f.weight[k];
  CHECK(w[4] == Approx(0.75));
  CHECK(w[5] == Approx(0.25));
  // Nearest: the texel whose area holds the point.
  s.filter = texture::Filter::Nearest;
  f = texture::footprint({0.99 / 4, 0.51}, 4, 2, s);
  REQUIRE(f.n == 1);
  CHECK(f.texel[0] == 0u);
  // Wrap modes at u = 1.1 (beyond the right edge by 0.4 texel of a 4-texel row).
  auto first = [&](texture::Wrap m, double u) {
    s.wrap = m;
    const texture::Footprint g = texture::footprint({u, 0.75}, 4, 2, s);
    return g.n == 0 ? -1 : static_cast<int>(g.texel[0]);
  };
  CHECK(first(texture::Wrap::Repeat, 1.1) == 0);
  CHECK(first(texture::Wrap::Clamp, 1.1) == 3);
  CHECK(first(texture::Wrap::Mirror, 1.1) == 3);
  CHECK(first(texture::Wrap::Mirror, 1.3) == 2);
  CHECK(first(texture::Wrap::Black, 1.1) == -1);
  CHECK(first(texture::Wrap::Repeat, -0.1) == 3);
  // uv_scale and uv_offset map the coordinates first.
  s.wrap = texture::Wrap::Repeat;
  s.scale = {2, 1};
  s.offset = {0.25, 0};
  f = texture::footprint({0.0, 0.75}, 4, 2, s);  // u' = 0.25: texel 1
  CHECK(f.texel[0] == 1u);
  // Coordinates too far out for texel arithmetic stay defined: the edge under clamp, nothing
  // under black, one texel of the period otherwise.
  s.scale = {1, 1};
  s.offset = {0, 0};
  s.wrap = texture::Wrap::Clamp;
  f = texture::footprint({1e300, 0.75}, 4, 2, s);
  REQUIRE(f.n == 1);
  CHECK(f.texel[0] == 3u);
  f = texture::footprint({-1e300, 0.25}, 4, 2, s);
  REQUIRE(f.n == 1);
  CHECK(f.texel[0] == 4u);
  s.wrap = texture::Wrap::Black;
  CHECK(texture::footprint({1e300, 0.75}, 4, 2, s).n == 0);
  s.wrap = texture::Wrap::Repeat;
  CHECK(texture::footprint({1e300, 0.75}, 4, 2, s).n == 1);
  CHECK(texture::footprint({std::nan(""), 0.75}, 4, 2, s).n == 0);
  // v's own wrap mode (an environment map's poles): u repeats, v clamps.
  s.wrap = texture::Wrap::Repeat;
  s.wrap_v = texture::Wrap::Clamp;
  s.filter = texture::Filter::Nearest;
  f = texture::footprint({1.1, 1.3}, 4, 2, s);  // u' = 0.1: column 0; v above the top: row 0
  REQUIRE(f.n == 1);
  CHECK(f.texel[0] == 0u);
  f = texture::footprint({1.1, -0.3}, 4, 2, s);  // below the bottom: row 1 (it would repeat to row 0)
  REQUIRE(f.n == 1);
  CHECK(f.texel[0] == 4u);
}

namespace {
// An in-memory linear image of `c` channels from f(x, y, channel).
template <class F>
texture::Image make_image(int w, int h, int c, F f) {
  texture::Image im;
  im.path = "<test image>";
  im.width = w;
  im.height = h;
  im.channels = c;
  for (int k = 0; k < c; ++k) im.channel_names.push_back(c == 3 ? std::string(1, "RGB"[k]) : "Y");
  im.float_data = true;
  im.pixels.resize(static_cast<std::size_t>(w) * h * c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        im.pixels[(static_cast<std::size_t>(y) * w + x) * c + k] = static_cast<float>(f(x, y, k));
  return im;
}

// The mean of a w x h piecewise-constant texture (row 0 at the top) over the (u, v) rectangle
// [u0, u1] x [v0, v1], by the definition: each texel's value times its overlap with it.
double area_mean(const std::vector<double>& t, int w, int h, double u0, double u1, double v0, double v1) {
  double sum = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double ou = std::max(0.0, std::min(u1, (x + 1.0) / w) - std::max(u0, static_cast<double>(x) / w));
      const double ov =
          std::max(0.0, std::min(v1, 1.0 - static_cast<double>(y) / h) - std::max(v0, 1.0 - (y + 1.0) / h));
      sum += t[static_cast<std::size_t>(y) * w + x] * ou * ov;
    }
  return sum / ((u1 - u0) * (v1 - v0));
}
}  // namespace

TEST_CASE("textures: MIP levels are the area means of the image, for odd sizes too", "[texture][mip]") {
  const texture::Pyramid p(7, 5, true);
  REQUIRE(p.levels() == 3);  // 7 x 5, 3 x 2, 1 x 1
  CHECK(p.width(1) == 3);
  CHECK(p.height(1) == 2);
  CHECK(p.offset(1) == 35u);
  CHECK(p.offset(2) == 41u);
  CHECK(p.texels() == 42u);
  CHECK(texture::Pyramid(7, 5, false).levels() == 1);
  // Random texels (fixed seed); level k's texel (x, y) read by a trilinear lookup at its centre
  // with the width of 2^k level-0 texels (the geometric mean of the axes: 2^k / sqrt(7 x 5) in uv).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> t(35);
  for (double& v : t) v = uni(rng);
  std::vector<float> f(t.begin(), t.end());
  texture::Sampling s;
  s.filter = texture::Filter::Trilinear;
  s.wrap = texture::Wrap::Clamp;
  const texture::ScalarTexture tex(f, 7, 5, s, "random");
  int checked = 0;
  for (int k = 0; k < p.levels(); ++k) {
    const double width = std::exp2(k) / std::sqrt(35.0);
    CHECK(p.level(width, s) == Approx(k).margin(1e-12));
    for (int y = 0; y < p.height(k); ++y)
      for (int x = 0; x < p.width(k); ++x) {
        const double u0 = static_cast<double>(x) / p.width(k), u1 = (x + 1.0) / p.width(k);
        const double v1 = 1.0 - static_cast<double>(y) / p.height(k), v0 = 1.0 - (y + 1.0) / p.height(k);
        CHECK(tex.value({(u0 + u1) / 2, (v0 + v1) / 2}, width) ==
              Approx(area_mean(t, 7, 5, u0, u1, v0, v1)).margin(1e-6));
        ++checked;
      }
  }
  CHECK(checked == 42);
  // Width 0 (a point), or under a texel, is level 0 read bilinearly; a footprint wider than the
  // image reads the 1 x 1 level: the image's mean.
  texture::Sampling b = s;
  b.filter = texture::Filter::Bilinear;
  const texture::ScalarTexture bil(f, 7, 5, b, "random");
  for (const double u : {0.1, 0.37, 0.8})
    CHECK(tex.value({u, 0.3}, 0.0) == Approx(bil.value({u, 0.3}, 0.0)).margin(1e-15));
  CHECK(tex.value({0.3, 0.6}, 100.0) == Approx(area_mean(t, 7, 5, 0, 1, 0, 1)).margin(1e-6));
  // Halfway between two levels: the mean of the two levels' bilinear lookups.
  CHECK(p.level(std::exp2(0.5) / std::sqrt(35.0), s) == Approx(0.5));
}

TEST_CASE("textures: trilinear lookups converge to the box-filtered texture where bilinear ones alias",
          "[texture][mip]") {
  // A texel-sized checker of amplitude 0.4 over a smooth gradient: a box filter of a few texels
  // or more removes the checker; bilinear lookups at texel centres see all of it.
  const int n = 256;
  auto value = [&](int x, int y) {
    return 0.5 + 0.4 * ((x + y) % 2 == 0 ? 1 : -1) + 0.1 * std::sin(2 * kPi * (x + 0.5) / n);
  };
  std::vector<double> t(static_cast<std::size_t>(n) * n);
  std::vector<double> sat((n + 1) * static_cast<std::size_t>(n + 1), 0.0);  // summed-area table
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      t[static_cast<std::size_t>(y) * n + x] = value(x, y);
      sat[static_cast<std::size_t>(y + 1) * (n + 1) + x + 1] =
          value(x, y) + sat[static_cast<std::size_t>(y) * (n + 1) + x + 1] +
          sat[static_cast<std::size_t>(y + 1) * (n + 1) + x] - sat[static_cast<std::size_t>(y) * (n + 1) + x];
    }
  const std::vector<float> f(t.begin(), t.end());
  texture::Sampling s;
  s.filter = texture::Filter::Trilinear;
  s.wrap = texture::Wrap::Clamp;
  const texture::ScalarTexture tri(f, n, n, s, "checker");
  s.filter = texture::Filter::Bilinear;
  const texture::ScalarTexture bil(f, n, n, s, "checker");
  // The box filter of w x w texels (w integer) whose corner is texel (x0, y0), from the table.
  auto box = [&](int x0, int y0, int w) {
    auto S = [&](int x, int y) { return sat[static_cast<std::size_t>(y) * (n + 1) + x]; };
    return (S(x0 + w, y0 + w) - S(x0, y0 + w) - S(x0 + w, y0) + S(x0, y0)) / (static_cast<double>(w) * w);
  };
  std::mt19937 rng(11);
  for (const int w : {4, 16, 64}) {
    std::uniform_int_distribution<int> corner(0, n - w);
    double worst_tri = 0.0, worst_bil = 0.0;
    for (int k = 0; k < 200; ++k) {
      const int x0 = corner(rng), y0 = corner(rng);
      // The footprint's centre, at a texel centre when w is odd... here w is even: a texel corner,
      // so the bilinear lookup there is offset by half a texel to a centre.
      const Vec2 uv((x0 + w / 2.0) / n, 1.0 - (y0 + w / 2.0) / n);
      const Vec2 centre((x0 + w / 2 + 0.5) / n, 1.0 - (y0 + w / 2 + 0.5) / n);
      const double want = box(x0, y0, w);
      worst_tri = std::max(worst_tri, std::abs(tri.value(uv, static_cast<double>(w) / n) - want));
      worst_bil = std::max(worst_bil, std::abs(bil.value(centre, static_cast<double>(w) / n) - want));
    }
    INFO("footprint " << w << " texels: trilinear off the box filter by " << worst_tri << ", bilinear by "
                      << worst_bil);
    // The MIP levels from 1 up hold no checker at all; what is left is the gradient's
    // different smoothing (a box of w against tents of w to 2w): under 0.1 (1 - cos(pi w / n)).
    CHECK(worst_tri <= 0.1 * (1.0 - std::cos(kPi * w / n)) + 1e-5);
    CHECK(worst_bil > 0.35);
  }
}

TEST_CASE("textures: a far texel checker renders its mean with trilinear filtering, aliases with bilinear",
          "[texture][mip][render]") {
  InFreshFolder here("spectrad-texture-mip");
  // 512 x 512 texels alternating 0.1 and 0.9 (linear grey) on a 2 x 2 m quad seen from 10 m:
  // each pixel covers about 28 texels, so the trilinear lookup reads level 4 or coarser (the
  // checker averaged away) and every pixel is the mean rho = 0.5; one jittered bilinear
  // sample per pixel lands on one texel (0.1 or 0.9).
  const int n = 512;
  std::vector<float> px(static_cast<std::size_t>(n) * n * 3);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) px[(static_cast<std::size_t>(y) * n + x) * 3 + c] = (x + y) % 2 == 0 ? 0.9f : 0.1f;
  write_image("checker.exr", n, n, 3, px);
  auto scene_with = [](const char* filter) {
    return std::string(R"({
      "camera": {"eye": [0, 0, 10], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20, "width": 32, "height": 32},
      "materials": [{"name": "m", "type": "lambert", "albedo": {"texture": "checker.exr", "filter": ")") +
           filter + R"("}}],
      "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "m"}],
      "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": {"constant": 1.0}}]})";
  };
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const double Y_mean = 0.5 * constants::kKm * integrate(obs.y, 360, 830) / kPi;  // rho E_Y / pi, rho = 0.5
  for (const auto model : {render::ColorModel::Rgb, render::ColorModel::Bands}) {
    const render::RenderOptions o = model_options(model, 1, 0, 470);
    const render::Image tri = render::render(scene::parse_scene(scene_with("trilinear"), "t.json", "."), o);
    const render::Image bil = render::render(scene::parse_scene(scene_with("bilinear"), "b.json", "."), o);
    double worst = 0.0, var = 0.0;
    int count = 0;
    for (int y = 10; y < 22; ++y)  // pixels well inside the quad (it spans about 18 of 32)
      for (int x = 10; x < 22; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * 32 + x;
        worst = std::max(worst, std::abs(tri.xyz[i].Y / Y_mean - 1.0));
        var += std::pow(bil.xyz[i].Y / Y_mean - 1.0, 2);
        ++count;
      }
    INFO(render::color_model_names().name_of(model)
         << ": trilinear worst " << worst << ", bilinear rms " << std::sqrt(var / count));
    CHECK(worst < 1e-4);
    // Bilinear: a sample at a uniform place between four texel centres reads
    // Y / Y_mean - 1 = 0.8 (1 - 2 f_x)(1 - 2 f_y), of rms 0.8 / 3 = 0.27.
    CHECK(std::sqrt(var / count) > 0.15);
  }
}

TEST_CASE("textures: a trilinear image's coarsest level is the mean in both colour models", "[texture][mip]") {
  // RGB image: the RGB model reads the mean linear RGB; the spectral model the fit of that mean,
  // which round-trips to it. Spectral image: the mean spectrum, wavelength by wavelength.
  const texture::Image im = make_image(2, 2, 3, [](int x, int y, int c) { return 0.1 + 0.2 * x + 0.3 * y + 0.1 * c; });
  texture::RgbImageOptions o;
  o.space = "lin_rec709";
  o.sampling.filter = texture::Filter::Trilinear;
  const auto t = texture::make_rgb_image(im, o, RgbSpace::LinRec709, kWhere);
  const Eigen::Vector3d mean(0.35, 0.45, 0.55);
  CHECK(t->rgb({0.3, 0.3}, 10.0).isApprox(mean, 1e-6));
  const Spectrum fit = t->spectral({0.3, 0.3}, 10.0).spectrum();
  CHECK(rgb_model_reflectance(fit, RgbSpace::LinRec709).isApprox(mean, 1e-4));
  CHECK(t->description().find("MIP-mapped in 2 levels") != std::string::npos);
  const std::vector<std::string> names{"T.400nm", "T.600nm"};
  texture::Image sp = make_image(2, 2, 2, [](int x, int y, int c) { return 0.1 * (1 + x + 2 * y) + 0.05 * c; });
  sp.channel_names = names;
  const auto st =
      texture::make_spectral_image(sp, o.sampling, RgbSpace::LinRec709, texture::SpectralRgb::Spectra, kWhere);
  const Spectrum m = st->spectral({0.9, 0.1}, 10.0).spectrum();
  CHECK(m(400) == Approx(0.25).epsilon(1e-6));  // (0.1 + 0.2 + 0.3 + 0.4) / 4
  CHECK(m(600) == Approx(0.30).epsilon(1e-6));
}

TEST_CASE("textures: UV conventions of every shape", "[texture][geometry]") {
  auto hit_at = [](const geometry::Shape& s, const Vec3& from, const Vec3& to) {
    const geometry::Ray r{from, (to - from).normalized()};
    const auto h = geometry::intersect(s, r);
    REQUIRE(h);
    return geometry::surface_uv(s, *h);
  };
  // Quad: corner p = (0, 0), p + u = (1, 0), p + v = (0, 1).
  geometry::Shape q;
  q.kind = geometry::ShapeKind::Quad;
  q.p = Vec3(-1, -1, 0);
  q.u = Vec3(2, 0, 0);
  q.v = Vec3(0, 3, 0);
  CHECK(hit_at(q, {-0.999, -0.999, 1}, {-0.999, -0.999, 0}).isApprox(Vec2(0.0005, 0.001 / 3), 1e-9));
  CHECK(hit_at(q, {0.5, 0.5, 1}, {0.5, 0.5, 0}).isApprox(Vec2(0.75, 0.5), 1e-12));
  CHECK(hit_at(q, {0.999, 1.999, 1}, {0.999, 1.999, 0}).isApprox(Vec2(0.9995, 2.999 / 3), 1e-9));
  // Sphere: v = 1 at the top (+z), 0.5 on the equator, u = phi / 2 pi from +x towards +y.
  geometry::Shape sp;
  sp.kind = geometry::ShapeKind::Sphere;
  sp.p = Vec3(1, 2, 3);
  sp.r = 0.5;
  Vec2 uv = hit_at(sp, {1, 2, 10}, {1, 2, 3});
  CHECK(uv.y() == Approx(1.0).margin(1e-12));
  uv = hit_at(sp, {1, 10, 3}, {1, 2, 3});  // phi = 90 degrees
  CHECK(uv.x() == Approx(0.25).margin(1e-12));
  CHECK(uv.y() == Approx(0.5).margin(1e-12));
  uv = hit_at(sp, {1, -10, 3}, {1, 2, 3});  // phi = 270 degrees
  CHECK(uv.x() == Approx(0.75).margin(1e-12));
  uv = hit_at(sp, {1, 2, -10}, {1, 2, 3});
  CHECK(uv.y() == Approx(0.0).margin(1e-12));
  // Disk with normal +z: the frame's first tangent is +x; v = 1 at the centre, 0 at the rim.
  geometry::Shape d;
  d.kind = geometry::ShapeKind::Disk;
  d.p = Vec3::Zero();
  d.n = Vec3::UnitZ();
  d.r = 2.0;
  uv = hit_at(d, {0, 1, 1}, {0, 1, 0});
  CHECK(uv.x() == Approx(0.25).margin(1e-12));
  CHECK(uv.y() == Approx(0.5).margin(1e-12));
  uv = hit_at(d, {1e-9, 0, 1}, {1e-9, 0, 0});
  CHECK(uv.y() == Approx(1.0).margin(1e-8));
  // Triangle: its vertices' coordinates, interpolated; without them the barycentrics.
  geometry::Shape t = geometry::make_triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  uv = hit_at(t, {0.25, 0.5, 1}, {0.25, 0.5, 0});
  CHECK(uv.isApprox(Vec2(0.25, 0.5), 1e-12));
  t.has_uv = true;
  t.uv0 = Vec2(0.5, 0.5);
  t.uv1 = Vec2(1.0, 0.5);
  t.uv2 = Vec2(0.5, 1.0);
  uv = hit_at(t, {0.25, 0.5, 1}, {0.25, 0.5, 0});
  CHECK(uv.isApprox(Vec2(0.625, 0.75), 1e-12));
}

TEST_CASE("textures: uv_area_density is the area a unit of texture space covers", "[texture][geometry]") {
  // Against finite differences of surface_uv: three hits a small step apart on the surface
  // span a triangle of area A on it and A_uv in (u, v); the density is their ratio.
  auto density_fd = [](const geometry::Shape& s, const Vec3& p, const Vec3& n) {
    Vec3 t, b;
    warp::orthonormal_basis(n, t, b);
    const double h = 1e-5;
    auto hit = [&](const Vec3& q) {
      const auto hh = geometry::intersect(s, geometry::Ray{q + n, -n});
      REQUIRE(hh);
      return std::make_pair(hh->p, geometry::surface_uv(s, *hh));
    };
    const auto [p0, uv0] = hit(p);
    const auto [p1, uv1] = hit(p + h * t);
    const auto [p2, uv2] = hit(p + h * b);
    const Vec2 e1 = uv1 - uv0, e2 = uv2 - uv0;
    const auto hh = geometry::intersect(s, geometry::Ray{p + n, -n});
    return std::make_pair((p1 - p0).cross(p2 - p0).norm() / std::abs(e1.x() * e2.y() - e1.y() * e2.x()),
                          geometry::uv_area_density(s, *hh));
  };
  geometry::Shape sp;
  sp.kind = geometry::ShapeKind::Sphere;
  sp.p = Vec3(1, 2, 3);
  sp.r = 0.5;
  for (const Vec3& n : {Vec3(1, 0, 0), Vec3(0.3, -0.5, 0.8).normalized(), Vec3(-0.2, 0.1, -0.9).normalized()}) {
    const auto [fd, closed] = density_fd(sp, sp.p + sp.r * n, n);
    CHECK(closed == Approx(fd).epsilon(1e-3));
  }
  geometry::Shape q;
  q.kind = geometry::ShapeKind::Quad;
  q.p = Vec3(-1, -1, 0);
  q.u = Vec3(2, 0.5, 0);
  q.v = Vec3(0.3, 3, 0);
  const auto [fq, cq] = density_fd(q, Vec3(0.2, 0.4, 0), Vec3::UnitZ());
  CHECK(cq == Approx(fq).epsilon(1e-4));
  geometry::Shape d;
  d.kind = geometry::ShapeKind::Disk;
  d.n = Vec3(0.2, 0.3, 1).normalized();
  d.r = 2.0;
  const Vec3 dt = d.n.cross(Vec3::UnitX()).normalized();
  const auto [fdk, cdk] = density_fd(d, 0.7 * dt, d.n);
  CHECK(cdk == Approx(fdk).epsilon(1e-3));
  geometry::Shape t = geometry::make_triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 0));
  t.has_uv = true;
  t.uv0 = Vec2(0.5, 0.5);
  t.uv1 = Vec2(1.0, 0.6);
  t.uv2 = Vec2(0.4, 1.0);
  const auto [ft, ct] = density_fd(t, Vec3(0.2, 0.5, 0), Vec3::UnitZ());
  CHECK(ct == Approx(ft).epsilon(1e-4));
  t.has_uv = false;
  const auto [fb, cb] = density_fd(t, Vec3(0.2, 0.5, 0), Vec3::UnitZ());
  CHECK(cb == Approx(fb).epsilon(1e-4));
  geometry::Shape pl;
  pl.kind = geometry::ShapeKind::Plane;
  pl.n = Vec3(0, 0.6, 0.8);
  const auto [fp, cp] = density_fd(pl, Vec3(3, 0, 0), pl.n);
  CHECK(cp == Approx(fp).epsilon(1e-4));
}

TEST_CASE("textures: the UV grid's corners land where the docs say, in every file format", "[texture][io]") {
  InFreshFolder here("spectrad-texture-formats");
  const texture::Image grid = texture::uv_grid_image(64, 4);
  // Cell (i, j) from u = 0 and v = 0 has red (i + 1/2) / 4 and green (j + 1/2) / 4: the corner
  // cells at the four corners of texture space.
  struct Corner {
    Vec2 uv;
    double r, g;
  };
  const Corner corners[] = {{{0.05, 0.05}, 0.125, 0.125},
                            {{0.95, 0.05}, 0.875, 0.125},
                            {{0.05, 0.95}, 0.125, 0.875},
                            {{0.95, 0.95}, 0.875, 0.875}};
  texture::RgbImageOptions o;
  o.space = "lin_rec709";
  o.sampling.filter = texture::Filter::Nearest;
  for (const char* file : {"grid.exr", "grid.tif", "grid.hdr", "grid.png", "grid.jpg"}) {
    const std::string f = file;
    const bool eight_bit = f.ends_with(".png") || f.ends_with(".jpg");
    write_image(f, grid.width, grid.height, 3, grid.pixels, eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    const texture::Image im = texture::read_image(f, kWhere);
    CHECK(im.width == 64);
    CHECK(im.float_data == !eight_bit);
    const auto tex = texture::make_rgb_image(im, o, RgbSpace::LinRec709, kWhere);
    // Quantisation: 8 bits (1/255), JPEG's lossy blocks, HDR's shared exponent.
    const double tol = f.ends_with(".jpg") ? 0.03 : eight_bit ? 0.003 : f.ends_with(".hdr") ? 0.01 : 1e-6;
    for (const Corner& c : corners) {
      INFO(f << " at (" << c.uv.transpose() << ")");
      const Eigen::Vector3d rgb = tex->rgb(c.uv, 0.0);
      CHECK(rgb.x() == Approx(c.r).margin(tol));
      CHECK(rgb.y() == Approx(c.g).margin(tol));
    }
  }
}

TEST_CASE("textures: RGB texels are upsampled exactly, greys flat, and clamped with a count", "[texture]") {
  InFreshFolder here("spectrad-texture-rgb");
  // 3 x 1: a saturated red, a grey, a colour above 1 in G.
  write_image("t.exr", 3, 1, 3, {0.7f, 0.1f, 0.05f, 0.4f, 0.4f, 0.4f, 0.2f, 1.5f, 0.3f});
  texture::RgbImageOptions o;
  o.sampling.filter = texture::Filter::Nearest;
  texture::UpsampleStats st;
  const auto tex = texture::make_rgb_image(texture::read_image("t.exr", kWhere), o, RgbSpace::LinRec709, kWhere, &st);
  CHECK(st.texels == 3);
  CHECK(st.distinct == 3);
  CHECK(st.clamped == 1);
  CHECK(tex->description().find("1 texels clamped") != std::string::npos);
  const Vec2 at[3] = {{1.0 / 6, 0.5}, {0.5, 0.5}, {5.0 / 6, 0.5}};
  const Eigen::Vector3d want[3] = {{0.7, 0.1, 0.05}, {0.4, 0.4, 0.4}, {0.2, 1.0, 0.3}};
  for (int k = 0; k < 3; ++k) {
    CHECK(tex->rgb(at[k], 0.0).isApprox(want[k], 1e-6));
    // The spectral texel's RGB model is the texel (through the library's exact integration).
    const Spectrum s = tex->spectral(at[k], 0.0).spectrum();
    const Eigen::Vector3d back = rgb_model_reflectance(s, RgbSpace::LinRec709);
    INFO("texel " << k << " back " << back.transpose());
    CHECK((back - want[k]).cwiseAbs().maxCoeff() < (k == 2 ? 2e-3 : 1e-6));
  }
  for (double nm = 360; nm <= 830; nm += 10)
    CHECK(tex->spectral(at[1], 0.0).spectrum()(nm) == Approx(0.4).epsilon(1e-7));
  // The policy "error" refuses instead, naming the file and the texel.
  o.out_of_range = texture::OutOfRange::Error;
  CHECK_THROWS_WITH(texture::make_rgb_image(texture::read_image("t.exr", kWhere), o, RgbSpace::LinRec709, kWhere),
                    Catch::Contains("t.exr") && Catch::Contains("texel (2, 0)") && Catch::Contains("G = 1.5"));
}

TEST_CASE("textures: a spectral OpenEXR texture, both RGB readings", "[texture]") {
  InFreshFolder here("spectrad-texture-spectral");
  // Fichet et al. 2021's names, with ',' as the decimal mark; 2 x 1 texels.
  const std::vector<std::string> names{
      "R", "G", "B", "T.400,000000nm", "T.500,000000nm", "T.600,000000nm", "T.700,000000nm"};
  write_image("s.exr", 2, 1, 7, {0.1f, 0.2f, 0.3f, 0.2f, 0.4f, 0.6f, 0.8f, 0.9f, 0.8f, 0.7f, 0.5f, 0.4f, 0.3f, 0.2f},
              OIIO::TypeDesc::FLOAT, names);
  const texture::Image im = texture::read_image("s.exr", kWhere);
  REQUIRE(texture::spectral_channels(im).size() == 4);
  texture::Sampling s;
  s.filter = texture::Filter::Nearest;
  const auto t = texture::make_spectral_image(im, s, RgbSpace::LinRec709, texture::SpectralRgb::Spectra, kWhere);
  const Spectrum left = t->spectral({0.25, 0.5}, 0.0).spectrum();
  CHECK(left(450) == Approx(0.3));  // linear between the samples
  CHECK(left(380) == Approx(0.2));  // held beyond the first
  CHECK(left(820) == Approx(0.8));  // and the last
  // The RGB model of the spectra: the library's reflectance of the same piecewise-linear curve.
  const Spectrum ref(WavelengthGrid::irregular({400, 500, 600, 700}), {0.5, 0.4, 0.3, 0.2}, Extrapolation::Clamp);
  CHECK(t->rgb({0.75, 0.5}, 0.0).isApprox(rgb_model_reflectance(ref, RgbSpace::LinRec709), 1e-6));
  const auto st = texture::make_spectral_image(im, s, RgbSpace::LinRec709, texture::SpectralRgb::Stored, kWhere);
  CHECK(st->rgb({0.25, 0.5}, 0.0).isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-7));
  CHECK(texture::spectral_channel_nm("T.550nm", "T") == Approx(550.0));
  CHECK(!texture::spectral_channel_nm("S0.550nm", "T"));
  CHECK(!texture::spectral_channel_nm("T.abcnm", "T"));
}

TEST_CASE("textures: a textured quad's pixels are rho E / pi of their texels", "[texture][render]") {
  InFreshFolder here("spectrad-texture-quad");
  // 2 x 2 texels, linear Rec. 709: a quad of 2 x 2 m seen from straight above; a directional
  // light straight down with irradiance E = 1 W m^-2 nm^-1 (constant).
  const std::vector<float> px{0.8f, 0.2f, 0.1f, 0.1f, 0.6f, 0.2f, 0.3f, 0.3f, 0.3f, 0.05f, 0.1f, 0.7f};
  write_image("tex.exr", 2, 2, 3, px);
  const char* json = R"({
    "camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20, "width": 16, "height": 16},
    "materials": [{"name": "m", "type": "lambert",
                   "albedo": {"texture": "tex.exr", "filter": "nearest"}}],
    "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "m"}],
    "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": {"constant": 1.0}}]
  })";
  const scene::Scene s = scene::parse_scene(json, "quad.json", ".");
  REQUIRE(s.materials[0].textured());
  const auto [rgb, bands] = hand_check_renders(s);
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const SigmoidTable& table = SigmoidTable::builtin(RgbSpace::LinRec709);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(RgbSpace::LinRec709);
  // The RGB model's emission: the linear RGB of the light's absolute XYZ, K_m times the CMFs'
  // integrals (exact for the piecewise-linear table).
  const Eigen::Vector3d E = constants::kKm * Eigen::Vector3d(integrate(obs.x, 360, 830), integrate(obs.y, 360, 830),
                                                             integrate(obs.z, 360, 830));
  const Eigen::Vector3d e = N.inverse() * E;
  int checked = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
      const Vec3 p = r.o - r.o.z() / r.d.z() * r.d;
      if (std::abs(p.x()) > 0.99 || std::abs(p.y()) > 0.99 || std::abs(p.x()) < 0.01 || std::abs(p.y()) < 0.01)
        continue;  // off the quad or on a texel boundary
      // Texel column from x, row from y (row 0 at the top of the image = +y on this quad).
      const int col = p.x() < 0 ? 0 : 1, row = p.y() > 0 ? 0 : 1;
      const float* t = &px[static_cast<std::size_t>((row * 2 + col) * 3)];
      const Eigen::Vector3d rho(t[0], t[1], t[2]);
      const std::size_t i = static_cast<std::size_t>(y) * 16 + x;
      // The RGB model: rho (x) e / pi exactly, as XYZ through the native matrix.
      const Eigen::Vector3d want_rgb = N * rho.cwiseProduct(e) / kPi;
      CHECK(rgb.xyz[i].Y == Approx(want_rgb.y()).epsilon(1e-9));
      // The spectral (bands) model: K_m E / pi integral R(lambda) y-bar, R the texel's fit.
      const SigmoidPolynomial R = table.upsample(rho).spectrum;
      const double Y =
          constants::kKm / kPi *
          integrate(Spectrum::analytic([&](double nm) { return R(nm) * obs.y(nm); }, 360, 830, Extrapolation::Zero),
                    360, 830);
      CHECK(bands.xyz[i].Y == Approx(Y).epsilon(1e-4));
      ++checked;
    }
  CHECK(checked > 100);
}

TEST_CASE("textures: an emission texture shows its texels' RGB in both models, and lights as the constant one",
          "[texture][emission][render]") {
  InFreshFolder here("spectrad-texture-emission");
  // 2 x 1 texels of linear Rec. 709 emission, above 1 and saturated, on a quad facing the camera.
  const std::vector<float> px{2.0f, 0.5f, 0.1f, 0.2f, 0.3f, 1.5f};
  write_image("glow.exr", 2, 1, 3, px);
  const char* json = R"({
    "camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20, "width": 16, "height": 16},
    "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
                "emission": {"texture": "glow.exr", "filter": "nearest"}}]
  })";
  const scene::Scene s = scene::parse_scene(json, "glow.json", ".");
  REQUIRE(s.area_lights.size() == 1);
  REQUIRE(s.area_lights[0].texture);
  const auto [rgb, bands] = hand_check_renders(s);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(RgbSpace::LinRec709);
  int checked = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
      const Vec3 p = r.o - r.o.z() / r.d.z() * r.d;
      if (std::abs(p.x()) > 0.99 || std::abs(p.y()) > 0.99 || std::abs(p.x()) < 0.01) continue;
      const float* t = &px[p.x() < 0 ? 0 : 3];
      // The emission's defined RGB-model value is the texel: XYZ = N c in the RGB model exactly,
      // and the spectral radiance (max c / Y_w) R W integrates to it within the fit's round trip.
      const Eigen::Vector3d want = N * Eigen::Vector3d(t[0], t[1], t[2]);
      const std::size_t i = static_cast<std::size_t>(y) * 16 + x;
      CHECK(rgb.xyz[i].X == Approx(want.x()).epsilon(1e-9));
      CHECK(rgb.xyz[i].Y == Approx(want.y()).epsilon(1e-9));
      CHECK(rgb.xyz[i].Z == Approx(want.z()).epsilon(1e-9));
      CHECK(bands.xyz[i].X == Approx(want.x()).epsilon(2e-3));
      CHECK(bands.xyz[i].Y == Approx(want.y()).epsilon(2e-3));
      CHECK(bands.xyz[i].Z == Approx(want.z()).epsilon(2e-3));
      ++checked;
    }
  CHECK(checked > 100);

  // A uniform emission texture lights a floor as the constant emission of its colour does.
  write_image("flat.exr", 2, 2, 3, {0.9f, 0.6f, 0.3f, 0.9f, 0.6f, 0.3f, 0.9f, 0.6f, 0.3f, 0.9f, 0.6f, 0.3f});
  auto lit = [](const std::string& emission) {
    return R"({"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "up": [0, 0, 1], "width": 24, "height": 24},
      "materials": [{"name": "floor", "type": "lambert", "albedo": 0.5}],
      "shapes": [{"type": "quad", "corner": [-2, -2, 0], "edge_u": [4, 0, 0], "edge_v": [0, 4, 0], "material": "floor"},
                 {"type": "disk", "center": [0, 0, 1.5], "normal": [0, 0, -1], "radius": 0.5, "emission": )" +
           emission + "}]}";
  };
  const scene::Scene tex = scene::parse_scene(lit(R"({"texture": "flat.exr"})"), "t.json", ".");
  const scene::Scene con = scene::parse_scene(lit(R"({"rgb": [0.9, 0.6, 0.3]})"), "c.json", ".");
  for (const auto model : {render::ColorModel::Rgb, render::ColorModel::Bands}) {
    const render::RenderOptions q = model_options(model, 4, 1, 40);
    const render::Image a = render::render(tex, q), b = render::render(con, q);
    double worst = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) {
      worst = std::max(worst, std::abs(a.xyz[i].Y - b.xyz[i].Y));
      peak = std::max(peak, b.xyz[i].Y);
    }
    INFO(render::color_model_names().name_of(model) << ": largest |Y difference| " << worst << " of peak " << peak);
    REQUIRE(peak > 0.0);
    // The same samples. The RGB model: the texture's value is the texel c, the constant's the
    // RGB of its upsampled spectrum (c within the per-colour fit's round trip, 1e-5 here);
    // bands: within the two fits' difference (the per-colour fit and the table's polished one).
    CHECK(worst <= 1e-4 * peak);
  }
}

TEST_CASE("textures: a spectral emission image (S0 channels) and emission texture errors", "[texture][emission]") {
  InFreshFolder here("spectrad-texture-emission-spectral");
  write_image("s0.exr", 1, 1, 2, {1.0f, 2.0f}, OIIO::TypeDesc::FLOAT, {"S0.400nm", "S0.700nm"});
  const char* json = R"({
    "camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20, "width": 8, "height": 8},
    "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
                "emission": {"texture": "s0.exr", "scale": 3}}]
  })";
  const scene::Scene s = scene::parse_scene(json, "s0.json", ".");
  // 3 x (linear from 1 at 400 nm to 2 at 700 nm, held beyond) W m^-2 sr^-1 nm^-1.
  const Spectrum L(WavelengthGrid::irregular({400, 700}), {3.0, 6.0}, Extrapolation::Clamp);
  const XYZ want = emissive_xyz(L, observer(ObserverId::Cie1931_2), {TristimulusMethod::Exact});
  render::RenderOptions o;
  o.spp = 1;
  o.bounces = 0;
  o.jitter = false;
  for (const auto model : {render::ColorModel::Rgb, render::ColorModel::Bands}) {
    o.model = model;
    o.wavelengths = model == render::ColorModel::Bands ? 470 : 4;
    const render::Image im = render::render(s, o);
    CHECK(im.xyz[4 * 8 + 4].Y == Approx(want.Y).epsilon(model == render::ColorModel::Rgb ? 1e-9 : 1e-3));
  }
  // Errors name the scene, the field and the file.
  write_image("refl.exr", 1, 1, 2, {0.5f, 0.5f}, OIIO::TypeDesc::FLOAT, {"T.400nm", "T.700nm"});
  write_image("neg.exr", 1, 1, 3, {0.5f, -0.5f, 0.5f});
  auto with = [](const std::string& e) {
    return R"({"camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0]},
               "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
               "emission": )" +
           e + "}]}";
  };
  CHECK_THROWS_WITH(scene::parse_scene(with(R"({"texture": "refl.exr"})"), "e.json", "."),
                    Catch::Contains("shapes[0].emission") && Catch::Contains("refl.exr") && Catch::Contains("S0"));
  CHECK_THROWS_WITH(scene::parse_scene(with(R"({"uv_grid": 8})"), "e.json", "."),
                    Catch::Contains("shapes[0].emission") && Catch::Contains("image file"));
  CHECK_THROWS_WITH(scene::parse_scene(with(R"({"texture": "neg.exr", "out_of_range": "error"})"), "e.json", "."),
                    Catch::Contains("neg.exr") && Catch::Contains("texel (0, 0)") && Catch::Contains("G ="));
  CHECK_THROWS_WITH(scene::parse_scene(with(R"({"texture": "missing.exr"})"), "e.json", "."),
                    Catch::Contains("shapes[0].emission.texture") && Catch::Contains("missing.exr"));
  CHECK_THROWS_WITH(scene::parse_scene(with(R"({"texture": "neg.exr", "scale": -1})"), "e.json", "."),
                    Catch::Contains("shapes[0].emission.scale"));
}

TEST_CASE("textures: an environment map is sampled by its luminance with a consistent density",
          "[texture][emission][environment]") {
  InFreshFolder here("spectrad-texture-envmap");
  // 8 x 4 texels, nearest: a bright cell near the zenith, a dim gradient elsewhere, one black row.
  const int W = 8, H = 4;
  std::vector<float> px(static_cast<std::size_t>(W) * H * 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c)
        px[(static_cast<std::size_t>(y) * W + x) * 3 + c] =
            y == 3 ? 0.0f : (x == 2 && y == 0 ? 20.0f : 0.1f * static_cast<float>((1 + x) * (1 + c)));
  write_image("sky.exr", W, H, 3, px);
  const char* json = R"({
    "camera": {"eye": [0, -1, 1], "look_at": [0, 0, 0], "up": [0, 0, 1], "width": 16, "height": 16},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "quad", "corner": [-50, -50, 0], "edge_u": [100, 0, 0], "edge_v": [0, 100, 0], "material": "m"}],
    "lights": [{"type": "environment", "radiance": {"texture": "sky.exr", "filter": "nearest"}}]
  })";
  const scene::Scene s = scene::parse_scene(json, "sky.json", ".");
  REQUIRE(s.lights.size() == 1);
  REQUIRE(s.lights[0].map);
  const auto& env = *s.emitters().front();
  // Exact integrals of the piecewise-constant map (cell (x, y): theta in [pi y / H, pi (y+1) / H],
  // phi in [2 pi x / W, 2 pi (x+1) / W]): the radiance over the sphere, and the irradiance of an
  // upward surface, E = sum L (2 pi / W) (sin^2 theta_1 - sin^2 theta_0) / 2 over the upper rows.
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), E_up = Eigen::Vector3d::Zero();
  for (int y = 0; y < H; ++y) {
    const double t0 = kPi * y / H, t1 = kPi * (y + 1) / H;
    for (int x = 0; x < W; ++x) {
      const float* c = &px[(static_cast<std::size_t>(y) * W + x) * 3];
      const Eigen::Vector3d L(c[0], c[1], c[2]);
      total += L * (2 * kPi / W) * (std::cos(t0) - std::cos(t1));
      if (t1 <= kPi / 2 + 1e-12)
        E_up += L * (2 * kPi / W) * (std::pow(std::sin(t1), 2) - std::pow(std::sin(t0), 2)) / 2;
    }
  }
  // The density integrates to 1 over the sphere (a midpoint rule finer than the cells).
  double norm = 0.0;
  const int nt = 400, np = 800;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double t = kPi * (i + 0.5) / nt, ph = 2 * kPi * (j + 0.5) / np;
      norm += env.pdf(Vec3::Zero(), Vec3(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t))) *
              std::sin(t) * (kPi / nt) * (2 * kPi / np);
    }
  CHECK(norm == Approx(1.0).epsilon(1e-4));
  // sample() and pdf() agree, and the estimator sum L / pdf is unbiased for the integral.
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int n = 200000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  int mismatched = 0;
  for (int i = 0; i < n; ++i) {
    const light::LightSample ls = env.sample(Vec3::Zero(), {uni(rng), uni(rng)}, rgb);
    REQUIRE(ls.valid);
    if (std::abs(env.pdf(Vec3::Zero(), ls.wi) / ls.pdf - 1.0) > 1e-9) ++mismatched;
    const Eigen::Vector3d f(ls.L[0] / ls.pdf, ls.L[1] / ls.pdf, ls.L[2] / ls.pdf);
    sum += f;
    sq += f.cwiseProduct(f);
  }
  CHECK(mismatched == 0);
  for (int c = 0; c < 3; ++c) {
    const double mean = sum[c] / n, se = std::sqrt((sq[c] / n - mean * mean) / n);
    INFO("channel " << c << ": " << mean << " +- " << se << " against " << total[c]);
    CHECK(std::abs(mean - total[c]) < 4 * se + 1e-12);
    CHECK(se < 0.01 * total[c]);  // importance sampling by the luminance: a low variance
  }
  // Rendered: a Lambert plane facing up, seen from above; L = rho E / pi, E over the upper
  // hemisphere (the black bottom row and the plane hide the rest). The RGB model's Y.
  render::RenderOptions o = model_options(render::ColorModel::Rgb, 64, 0, 4);
  const render::Image im = render::render(s, o);
  double m = 0.0, m2 = 0.0;
  for (const XYZ& p : im.xyz) {
    m += p.Y;
    m2 += p.Y * p.Y;
  }
  const double k = static_cast<double>(im.xyz.size());
  m /= k;
  const double se = std::sqrt((m2 / k - m * m) / k);
  const double want = (rgb_to_native_xyz_matrix(RgbSpace::LinRec709).row(1) * E_up)(0) * 0.5 / kPi;
  INFO("rendered Y " << m << " +- " << se << " against rho E / pi = " << want);
  CHECK(std::abs(m - want) < 4 * se + 1e-3 * want);
}

TEST_CASE("textures: the ColorChecker scene reports each patch's Delta E of the mean colours, as the exact means give",
          "[texture][chart][render]") {
  // scenes/examples/colorchecker.json: the measured chart as a spectral texture and its 8-bit
  // sRGB version, under a directional A at normal incidence, direct light only: every patch's
  // radiance is R E / pi. Truth per patch: the spectral side's mean XYZ by integrating
  // K_m R(lambda) E(lambda) cmf / pi (R the shipped spectrum for the spectral chart, the
  // texture's own fitted reflectance for the sRGB one), the RGB model's N (rho (x) e) / pi (rho
  // the texel's RGB, e the light's); the CIEDE2000 of the two against the render's white must
  // lie within the render's own 3.5 standard errors of its per-cell value (the RGB side has no
  // noise here, the spectral side the hero wavelengths').
  api::RenderRequest q;
  q.scene = std::string(SPECTRAD_TEST_DATA) + "/../../../scenes/examples/colorchecker.json";
  q.settings.spp = 16;
  const api::RenderResult r = api::render_scene(q);
  const scene::Scene& s = r.scene;
  REQUIRE(r.comparison);
  REQUIRE(r.cells);
  const XYZ white = r.comparison->white;
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum& E = s.lights[0].emission.spectral;
  const Eigen::Vector3d e = s.lights[0].emission.rgb;
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(s.space);
  auto spectral_xyz = [&](const std::function<double(double)>& R) {
    auto channel = [&](auto cmf) {
      return constants::kKm / kPi *
             integrate(
                 Spectrum::analytic([&](double nm) { return R(nm) * E(nm) * cmf(nm); }, 360, 830, Extrapolation::Zero),
                 360, 830);
    };
    return XYZ{channel([&](double nm) { return obs.x(nm); }), channel([&](double nm) { return obs.y(nm); }),
               channel([&](double nm) { return obs.z(nm); })};
  };
  const auto& patches = colorchecker_spectra();
  const auto& srgb8 = *s.materials[1].colour_textures.at(0).texture;
  int checked = 0;
  for (const auto& row : r.report["per_cell"]) {
    const std::string cell = row["cell"];
    const bool spectral = cell.rfind("spectral: ", 0) == 0;
    const std::string patch = cell.substr(cell.find(": ") + 2);
    const auto it = std::find_if(patches.begin(), patches.end(), [&](const Spectrum& p) { return p.name() == patch; });
    REQUIRE(it != patches.end());
    const auto k = static_cast<int>(it - patches.begin());
    const Vec2 uv((k % 6 + 0.5) / 6.0, 1.0 - (k / 6 + 0.5) / 4.0);  // the patch's texel centre
    XYZ a;
    Eigen::Vector3d rho;
    if (spectral) {
      a = spectral_xyz([&](double nm) { return (*it)(nm); });
      rho = rgb_model_reflectance(*it, s.space);
    } else {
      const Spectrum fit = srgb8.spectral(uv, 0.0).spectrum();
      a = spectral_xyz([&](double nm) { return fit(nm); });
      rho = srgb8.rgb(uv, 0.0);
    }
    const Eigen::Vector3d b = N * rho.cwiseProduct(e) / kPi;
    const double want = delta_e_2000(to_Lab(a, white), to_Lab(XYZ{b[0], b[1], b[2]}, white));
    const double got = row["delta_e2000_of_mean"].get<double>(), se = row["delta_e2000_of_mean_se"].get<double>();
    INFO(cell << ": rendered " << got << " +- " << se << ", exact means " << want);
    CHECK(std::abs(got - want) <= 3.5 * se);
    CHECK(row["pixels"].get<long long>() > 300);
    ++checked;
  }
  CHECK(checked == 48);
}

TEST_CASE("textures: bad files and values are refused, naming the file and the field", "[texture][errors]") {
  InFreshFolder here("spectrad-texture-errors");
  auto scene_with = [](const std::string& albedo) {
    return R"({"camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 8, "height": 8},
      "materials": [{"name": "m", "type": "lambert", "albedo": )" +
           albedo + R"(}],
      "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "m"}],
      "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1}]})";
  };
  auto refusal = [&](const std::string& albedo) -> std::string {
    try {
      (void)scene::parse_scene(scene_with(albedo), "s.json", ".");
    } catch (const InputError& e) {
      CHECK(e.where().source == "s.json");
      return e.where().field + ": " + e.reason();
    }
    return "accepted";
  };
  // A missing file.
  CHECK_THAT(refusal(R"({"texture": "none.png"})"), Catch::Contains("materials[0].albedo.texture") &&
                                                        Catch::Contains("none.png") && Catch::Contains("no such file"));
  // Not an image.
  std::ofstream("notes.png") << "these are not pixels\n";
  CHECK_THAT(refusal(R"({"texture": "notes.png"})"),
             Catch::Contains("notes.png") && Catch::Contains("cannot be read as an image"));
  // Two channels (grey and alpha): not an RGB texture.
  write_image("ya.exr", 2, 2, 2, std::vector<float>(8, 0.5f));
  CHECK_THAT(refusal(R"({"texture": "ya.exr"})"),
             Catch::Contains("materials[0].albedo") && Catch::Contains("ya.exr") && Catch::Contains("2 channels"));
  // A NaN texel: named by position and channel.
  std::vector<float> px(12, 0.5f);
  px[3 * 3 + 1] = std::nanf("");
  write_image("nan.exr", 2, 2, 3, px);
  CHECK_THAT(refusal(R"({"texture": "nan.exr"})"), Catch::Contains("nan.exr") && Catch::Contains("texel (1, 1)") &&
                                                       Catch::Contains("not finite") && Catch::Contains(".G"));
  // Unknown keys, wrap modes, colour spaces; a reflectance above 1 refused on request.
  write_image("ok.exr", 2, 2, 3, std::vector<float>(12, 0.5f));
  CHECK_THAT(refusal(R"({"texture": "ok.exr", "wrapp": "clamp"})"), Catch::Contains("wrapp"));
  CHECK_THAT(refusal(R"({"texture": "ok.exr", "uv_scale": [1e7, 1]})"), Catch::Contains("uv_scale"));
  CHECK_THAT(refusal(R"({"texture": "ok.exr", "wrap": "tile"})"), Catch::Contains("wrap") && Catch::Contains("repeat"));
  CHECK_THAT(refusal(R"({"texture": "ok.exr", "space": "rec709"})"),
             Catch::Contains("albedo.space") && Catch::Contains("lin_rec709"));
  write_image("hot.exr", 1, 1, 3, {0.5f, 1.2f, 0.5f});
  CHECK_THAT(refusal(R"({"texture": "hot.exr", "out_of_range": "error"})"),
             Catch::Contains("hot.exr") && Catch::Contains("texel (0, 0)"));
  CHECK(refusal(R"({"texture": "hot.exr"})") == "accepted");  // clamped and counted by default
  CHECK_THAT(refusal(R"({"checkerboard": [0.2]})"), Catch::Contains("checkerboard"));
  CHECK(refusal(R"({"checkerboard": [0.2, {"rgb": [0.8, 0.1, 0.1]}], "checks": [4, 2]})") == "accepted");
  CHECK(refusal(R"({"uv_grid": 8})") == "accepted");
  CHECK_THAT(refusal(R"({"uv_grid": 0})"), Catch::Contains("uv_grid"));
}

TEST_CASE("textures: a number texture maps its texels into the parameter's range", "[texture]") {
  InFreshFolder here("spectrad-texture-number");
  write_image("rough.exr", 2, 1, 1, {0.0f, 1.0f});
  auto scene_with = [](const std::string& alpha) {
    return R"({"camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 8, "height": 8},
      "materials": [{"name": "m", "type": "ward", "rho_d": 0.2, "rho_s": 0.1, "alpha": )" +
           alpha + R"(}],
      "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "m"}],
      "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1}]})";
  };
  // alpha must be > 0: texels of 0 are refused unless mapped by "range".
  CHECK_THROWS_WITH(scene::parse_scene(scene_with(R"({"texture": "rough.exr"})"), "s.json", "."),
                    Catch::Contains("materials[0].alpha") && Catch::Contains("rough.exr") && Catch::Contains("range"));
  const scene::Scene s = scene::parse_scene(
      scene_with(R"({"texture": "rough.exr", "range": [0.1, 0.5], "filter": "nearest"})"), "s.json", ".");
  REQUIRE(s.materials[0].number_textures.size() == 1);
  const auto& t = *s.materials[0].number_textures[0].texture;
  CHECK(t.value({0.25, 0.5}, 0.0) == Approx(0.1));
  CHECK(t.value({0.75, 0.5}, 0.0) == Approx(0.5));
}

TEST_CASE("textures: mesh texture coordinates from OBJ vt and PLY u, v", "[texture][io]") {
  InFreshFolder here("spectrad-texture-mesh");
  std::ofstream("t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.1 0.2\nvt 0.9 0.2\nvt 0.1 0.8\nf 1/1 2/2 3/3\n";
  const io::Mesh m = io::read_mesh("t.obj");
  REQUIRE(m.uvs.size() == 3);
  CHECK(m.uvs[1].isApprox(Vec2(0.9, 0.2)));
  std::ofstream("bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.1 0.2\nf 1/1 2/2 3/1\n";
  CHECK_THROWS_WITH(io::read_mesh("bad.obj"),
                    Catch::Contains("bad.obj") && Catch::Contains("2/2") && Catch::Contains("out of range"));
  try {
    (void)io::read_mesh("bad.obj");
  } catch (const InputError& e) {
    CHECK(e.where().line == 5);
    CHECK(e.where().field == "f");
  }
  std::ofstream("mixed.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.1 0.2\nf 1/1 2 3\n";
  CHECK_THROWS_WITH(io::read_mesh("mixed.obj"), Catch::Contains("texture coordinates"));
  std::ofstream("t.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty float s\nproperty float t\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0 0.1 0.2\n1 0 0 0.9 0.2\n"
                            "0 1 0 0.1 0.8\n3 0 1 2\n";
  const io::Mesh p = io::read_mesh("t.ply");
  REQUIRE(p.uvs.size() == 3);
  CHECK(p.uvs[2].isApprox(Vec2(0.1, 0.8)));
  std::ofstream("nan.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nproperty float u\nproperty float v\nelement face 1\n"
                              "property list uchar int vertex_indices\nend_header\n0 0 0 0.1 0.2\n1 0 0 nan 0.2\n"
                              "0 1 0 0.1 0.8\n3 0 1 2\n";
  CHECK_THROWS_WITH(io::read_mesh("nan.ply"), Catch::Contains("nan.ply") && Catch::Contains("vertex 1"));
}

TEST_CASE("textures: the ColorChecker, shipped and as a spectral chart image", "[texture][chart]") {
  // The shipped patches against Ohta 1997's table (values at 380, 550 and 780 nm).
  const std::vector<Spectrum>& cc = colorchecker_spectra();
  REQUIRE(cc.size() == 24);
  CHECK(cc[0].name() == "dark skin");
  CHECK(cc[23].name() == "black 2 (1.5 D)");
  CHECK(cc[0](380) == Approx(0.048));
  CHECK(cc[18](380) == Approx(0.153));  // white 9.5
  CHECK(cc[15](550) == Approx(0.63));   // yellow
  CHECK(cc[18](550) == Approx(0.886));
  CHECK(cc[0](780) == Approx(0.421));
  // A 600 x 400 spectral EXR of the chart, as Fichet et al.'s Macbeth.exr is laid out: 6 x 4
  // cells of 100 x 100 texels, each patch 80 x 80 on black; 10 nm from 380 to 780 nm.
  InFreshFolder here("spectrad-texture-chart");
  std::vector<std::string> names;
  for (int nm = 380; nm <= 780; nm += 10) names.push_back("T." + std::to_string(nm) + ",000000nm");
  const int nc = static_cast<int>(names.size());
  std::vector<float> px(static_cast<std::size_t>(600) * 400 * nc, 0.0f);
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 600; ++x) {
      const int cx = x / 100, cy = y / 100;
      if (x % 100 < 10 || x % 100 >= 90 || y % 100 < 10 || y % 100 >= 90) continue;  // the black border
      for (int k = 0; k < nc; ++k)
        px[(static_cast<std::size_t>(y) * 600 + x) * nc + k] = static_cast<float>(cc[cy * 6 + cx](380.0 + 10 * k));
    }
  write_image("chart.exr", 600, 400, nc, px, OIIO::TypeDesc::FLOAT, names);
  const auto patches = texture::chart_patch_spectra(texture::read_image("chart.exr", kWhere), kWhere);
  REQUIRE(patches.size() == 24);
  for (int i = 0; i < 24; ++i) {
    CHECK(patches[i].name() == cc[i].name());
    for (int nm = 380; nm <= 780; nm += 10) CHECK(patches[i](nm) == Approx(cc[i](nm)).epsilon(1e-6));
  }
  // Refusals: a chart image without spectral channels; a chart too small for its patches.
  write_image("rgb.exr", 12, 8, 3, std::vector<float>(12 * 8 * 3, 0.5f));
  CHECK_THROWS_WITH(texture::chart_patch_spectra(texture::read_image("rgb.exr", kWhere), kWhere),
                    Catch::Contains("rgb.exr") && Catch::Contains("T.<wavelength>nm"));
  write_image("tiny.exr", 6, 4, 2, std::vector<float>(6 * 4 * 2, 0.5f), OIIO::TypeDesc::FLOAT, {"T.400nm", "T.500nm"});
  CHECK_THROWS_WITH(texture::chart_patch_spectra(texture::read_image("tiny.exr", kWhere), kWhere),
                    Catch::Contains("too small"));
}
