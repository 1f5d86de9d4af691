#include <catch2/catch.hpp>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/io/exr.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/plan.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"

using namespace spectrad;
using namespace spectrad::render;
using scene::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;

// K_m times the CMF integrals over [lo, hi] (spectrum/integrate, independent of the renderer).
Eigen::Vector3d cmf_integrals(double lo = 360.0, double hi = 830.0) {
  const Observer& o = observer(ObserverId::Cie1931_2);
  return constants::kKm * Eigen::Vector3d(integrate(o.x, lo, hi), integrate(o.y, lo, hi), integrate(o.z, lo, hi));
}

// A Lambertian plane z = 0 of albedo 0.6 under a point light of constant spectral
// intensity 0.02 W sr^-1 nm^-1 at (0.3, -0.2, 1.5).
const char* kPlane = R"({
  "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "fov_deg": 50, "width": 16, "height": 12},
  "materials": [{"name": "matte", "type": "lambert", "albedo": 0.6}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "matte"}],
  "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"constant": 0.02}}]
})";

// The closed form L = rho / pi * I cos(theta) / r^2 at the plane point a pixel centre sees.
std::optional<double> plane_radiance(const scene::Scene& s, int x, int y) {
  const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
  if (!(r.d.z() < 0.0)) return std::nullopt;
  const Vec3 p = r.o - r.o.z() / r.d.z() * r.d;
  const Vec3 to = Vec3(0.3, -0.2, 1.5) - p;
  const double r2 = to.squaredNorm();
  return 0.6 / kPi * 0.02 * (to.z() / std::sqrt(r2)) / r2;
}

RenderOptions exact_options(ColorModel m) {
  RenderOptions o;
  o.model = m;
  o.spp = 1;
  o.bounces = 0;
  o.jitter = false;
  o.wavelengths = m == ColorModel::Bands ? 470 : 4;
  return o;
}

// int cmf(lambda) f(lambda) d lambda over 360-830 nm (CIE 1931 2 deg, no K_m) by a 0.05 nm
// trapezoid sum: independent of the renderer's product rule; every table's knots lie on its
// grid, so its error is the curvature term, about 1e-6 relative.
template <class F>
Eigen::Vector3d trapezoid_cmf(F&& f) {
  const Observer& o = observer(ObserverId::Cie1931_2);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 9400; ++k) {
    const double nm = 360.0 + 0.05 * k, w = (k == 0 || k == 9400 ? 0.5 : 1.0) * 0.05;
    const XYZ c = o.at(nm);
    sum += w * f(nm) * Eigen::Vector3d(c.X, c.Y, c.Z);
  }
  return sum;
}

struct MeanSe {
  double mean, se;
};
MeanSe mean_se(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double x : v) {
    s += x;
    s2 += x * x;
  }
  const double n = static_cast<double>(v.size()), m = s / n;
  return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / (n - 1))};
}

// Two renders of one scene compared pixel by pixel in Y: the mean difference with its
// standard error, and each render's mean Y.
struct PairedY {
  MeanSe diff;
  double mean_a = 0.0, mean_b = 0.0;
};
PairedY paired_y(const Image& a, const Image& b) {
  std::vector<double> d;
  PairedY p;
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    d.push_back(a.xyz[i].Y - b.xyz[i].Y);
    p.mean_a += a.xyz[i].Y / static_cast<double>(a.xyz.size());
    p.mean_b += b.xyz[i].Y / static_cast<double>(a.xyz.size());
  }
  p.diff = mean_se(d);
  return p;
}

}  // namespace

TEST_CASE("render: Lambertian plane under a point light gives rho/pi I cos/r^2", "[render]") {
  const scene::Scene s = scene::parse_scene(kPlane, "plane.json");
  const Eigen::Vector3d K = cmf_integrals();
  const Image bands = render::render(s, exact_options(ColorModel::Bands));
  const Image rgb = render::render(s, exact_options(ColorModel::Rgb));
  int checked = 0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const auto L = plane_radiance(s, x, y);
      const std::size_t i = static_cast<std::size_t>(y) * s.camera.width + x;
      if (!L) {
        CHECK(bands.xyz[i].Y == 0.0);
        continue;
      }
      ++checked;
      // Bands: 1 nm bands, each band's CMF integral by a 0.05 nm rule: 1e-6 relative.
      CHECK(bands.xyz[i].X == Approx(*L * K[0]).epsilon(1e-6));
      CHECK(bands.xyz[i].Y == Approx(*L * K[1]).epsilon(1e-6));
      CHECK(bands.xyz[i].Z == Approx(*L * K[2]).epsilon(1e-6));
      // The RGB model of a constant albedo and a constant light is exact; its light colour
      // is an exact integral of the CMF table (tristimulus.h's Gauss panels here, the
      // trapezoid of integrate() in the test: both exact for piecewise-linear data, they
      // agree to rounding).
      CHECK(rgb.xyz[i].Y == Approx(*L * K[1]).epsilon(1e-9));
      CHECK(rgb.xyz[i].Z == Approx(*L * K[2]).epsilon(1e-9));
    }
  CHECK(checked > 100);
  // The probe's spectral radiance is the closed form at every wavelength.
  const auto L = plane_radiance(s, 5, 9);
  REQUIRE(L);
  for (double v : probe_spectrum(s, 5, 9, {380.0, 555.0, 700.0}, exact_options(ColorModel::Spectral)))
    CHECK(v == Approx(*L).epsilon(1e-12));
  CHECK(bands.counters.nan + bands.counters.inf + bands.counters.zero_pdf == 0);
}

TEST_CASE("render: hero-wavelength XYZ is unbiased (t-test against the closed form)", "[render][statistics]") {
  // Constant radiance per pixel, so every deviation is wavelength-sampling noise; both
  // densities. 4 sigma on the mean of the per-pixel ratios (fixed seed).
  const scene::Scene s = scene::parse_scene(kPlane, "plane.json");
  const Eigen::Vector3d K = cmf_integrals();
  for (const auto density : {WavelengthDensity::Visible, WavelengthDensity::Scene}) {
    RenderOptions o = exact_options(ColorModel::Spectral);
    o.density = density;
    o.direct_colour = DirectColour::Sampled;  // the hero estimator itself (the exact rule: next test case)
    o.spp = 4;
    o.seed = 11;
    const Image im = render::render(s, o);
    std::vector<double> rx, ry, rz;
    for (int y = 0; y < s.camera.height; ++y)
      for (int x = 0; x < s.camera.width; ++x)
        if (const auto L = plane_radiance(s, x, y)) {
          const XYZ& c = im.xyz[static_cast<std::size_t>(y) * s.camera.width + x];
          rx.push_back(c.X / (*L * K[0]));
          ry.push_back(c.Y / (*L * K[1]));
          rz.push_back(c.Z / (*L * K[2]));
        }
    for (const auto& r : {rx, ry, rz}) {
      const MeanSe m = mean_se(r);
      INFO(to_string(density) << ": mean ratio " << m.mean << " +- " << m.se);
      CHECK(std::abs(m.mean - 1.0) < 4.0 * m.se);
      CHECK(m.se < 0.05);
    }
  }
}

TEST_CASE("render: the first vertex's direct colour is integrated exactly (spectral plane, two lights)", "[render]") {
  // TCS05 under a D65 directional light and an F11 point light, direct light only, one ray
  // per pixel centre: with DirectColour::Exact every sample is the closed form
  // K_m / pi int cmf rho (E cos + I cos / r^2) d lambda, whatever its 4 hero wavelengths.
  const char* json = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "fov_deg": 50, "width": 16, "height": 12},
    "materials": [{"name": "tcs", "type": "lambert", "albedo": "TCS05"}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "tcs"}],
    "lights": [{"type": "directional", "direction": [0.2, 0.3, -1], "irradiance": {"spectrum": "D65", "illuminance_lx": 1000}},
               {"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"spectrum": "F11", "intensity_cd": 40}}]})";
  const scene::Scene s = scene::parse_scene(json, "tcs05.json");
  REQUIRE(s.emitters().size() == 2);
  // int cmf rho E d lambda per light, of the scene's own spectra (trapezoid_cmf).
  const Spectrum rho = resolve_spectrum("TCS05");
  std::array<Eigen::Vector3d, 2> K;
  for (std::size_t i = 0; i < 2; ++i)
    K[i] = trapezoid_cmf([&](double nm) { return rho(nm) * s.emitters()[i]->emission().continuum()(nm); });
  const Vec3 to_sun = Vec3(-0.2, -0.3, 1).normalized(), lamp(0.3, -0.2, 1.5);
  RenderOptions opt = exact_options(ColorModel::Spectral);
  opt.spp = 4;
  opt.seed = 5;
  const Image im = render::render(s, opt);
  opt.direct_colour = DirectColour::Sampled;
  const Image sampled = render::render(s, opt);
  int checked = 0;
  double worst = 0.0, sampled_worst = 0.0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
      if (!(r.d.z() < 0.0)) continue;
      const Vec3 p = r.o - r.o.z() / r.d.z() * r.d, to = lamp - p;
      const Eigen::Vector3d want =
          constants::kKm / kPi * (K[0] * to_sun.z() + K[1] * (to.z() / to.norm()) / to.squaredNorm());
      const std::size_t i = static_cast<std::size_t>(y) * s.camera.width + x;
      const Eigen::Vector3d got(im.xyz[i].X, im.xyz[i].Y, im.xyz[i].Z);
      const Eigen::Vector3d hero(sampled.xyz[i].X, sampled.xyz[i].Y, sampled.xyz[i].Z);
      worst = std::max(worst, ((got - want).array() / want.array()).abs().maxCoeff());
      sampled_worst = std::max(sampled_worst, ((hero - want).array() / want.array()).abs().maxCoeff());
      // No wavelength noise left: the replicates agree to rounding (relative noise < 1e-6).
      CHECK(im.xyz_cov[i][3] <= 1e-12 * want[1] * want[1]);
      ++checked;
    }
  INFO("largest relative error: exact " << worst << ", sampled " << sampled_worst);
  CHECK(checked > 100);
  CHECK(worst < 1e-5);          // the trapezoid sum's own error is about 1e-6
  CHECK(sampled_worst > 1e-3);  // the hero wavelengths' estimate of the same pixels is not exact
}

TEST_CASE("render: an area light of one colour seen directly is its radiance's exact XYZ", "[render]") {
  // A one-sided F11 quad facing the camera, another turned away: the pixels that see the front
  // are K_m int cmf L d lambda (a 0.05 nm trapezoid sum of the scene's own emission), those
  // that see the back 0, whatever the hero wavelengths.
  const char* json = R"({
    "camera": {"eye": [0, -3, 0], "look_at": [0, 0, 0], "fov_deg": 50, "width": 16, "height": 12},
    "shapes": [{"type": "quad", "corner": [-1.2, 0, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1],
                "emission": {"spectrum": "F11", "luminance_cd_m2": 500}},
               {"type": "quad", "corner": [0.2, 0, -0.5], "edge_u": [0, 0, 1], "edge_v": [1, 0, 0],
                "emission": {"spectrum": "F11", "luminance_cd_m2": 500}}]})";
  const scene::Scene s = scene::parse_scene(json, "lamp.json");
  const Spectrum& L = s.area_emitter(0).emission().continuum();
  const Eigen::Vector3d want = constants::kKm * trapezoid_cmf([&](double nm) { return L(nm); });
  RenderOptions opt = exact_options(ColorModel::Spectral);
  opt.spp = 4;
  const Image im = render::render(s, opt);
  opt.direct_colour = DirectColour::Sampled;
  const Image sampled = render::render(s, opt);
  int front = 0, back = 0;
  double sampled_worst = 0.0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const auto hit = s.accel().intersect(s.camera.ray(x + 0.5, y + 0.5));
      if (!hit) continue;
      const std::size_t i = static_cast<std::size_t>(y) * s.camera.width + x;
      const Eigen::Vector3d got(im.xyz[i].X, im.xyz[i].Y, im.xyz[i].Z);
      if (hit->front) {
        CHECK((got - want).cwiseAbs().maxCoeff() < 1e-5 * want.maxCoeff());
        sampled_worst = std::max(sampled_worst, std::abs(sampled.xyz[i].Z - want[2]) / want[2]);
        ++front;
      } else {
        CHECK(got.cwiseAbs().maxCoeff() == 0.0);
        ++back;
      }
    }
  INFO(front << " pixels see the front, " << back << " the back; the hero estimate's worst Z error " << sampled_worst);
  CHECK(front > 10);
  CHECK(back > 10);
  CHECK(sampled_worst > 1e-3);
}

TEST_CASE("render: the exact direct colour (first and second vertex) agrees with the hero estimator and is less noisy",
          "[render][statistics]") {
  // Two coloured Lambertian walls and a floor under an F11 point lamp and a D65 sun, one
  // bounce, each camera ray through its pixel's centre: the first vertex's next-event terms
  // are then exact and the second vertex's keep only the bounce's direction as noise. The
  // image means of both rules over independent seeds differ by less than 4 standard errors
  // (the replicates' covariance), per channel; the bounce's light is a third of the image's,
  // so a wrong pair factor would show.
  const char* json = R"({
    "camera": {"eye": [0, -2.5, 1.2], "look_at": [0, 0.5, 0.5], "fov_deg": 55, "width": 24, "height": 18},
    "materials": [{"name": "floor", "type": "lambert", "albedo": "TCS09"},
                  {"name": "wall", "type": "lambert", "albedo": "TCS05"},
                  {"name": "side", "type": "lambert", "albedo": 0.7}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "floor"},
               {"type": "quad", "corner": [-2, 1, 0], "edge_u": [4, 0, 0], "edge_v": [0, 0, 2], "material": "wall"},
               {"type": "quad", "corner": [-1, -1, 0], "edge_u": [0, 2, 0], "edge_v": [0, 0, 2], "material": "side"}],
    "lights": [{"type": "directional", "direction": [0.3, 1, -0.6], "irradiance": {"spectrum": "D65", "illuminance_lx": 300}},
               {"type": "point", "position": [0.2, 0.3, 1.6], "intensity": {"spectrum": "F11", "intensity_cd": 200}}]})";
  const scene::Scene s = scene::parse_scene(json, "walls.json");
  RenderOptions o;
  o.model = ColorModel::Spectral;
  o.wavelengths = 4;
  o.bounces = 1;
  o.spp = 64;
  o.jitter = false;
  // Eight independent seeds per rule: the image means' spread is each rule's standard error,
  // and each pixel's variance over the seeds its noise (not the replicates' own estimate).
  constexpr int kSeeds = 8;
  std::array<std::vector<Eigen::Vector3d>, 2> means;
  std::array<Eigen::Vector3d, 2> pixel_var{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int rule = 0; rule < 2; ++rule) {
    o.direct_colour = rule == 0 ? DirectColour::Exact : DirectColour::Sampled;
    std::vector<Image> ims;
    for (int k = 0; k < kSeeds; ++k) {
      o.seed = static_cast<std::uint64_t>(100 * rule + k + 1);
      ims.push_back(render::render(s, o));
    }
    const std::size_t np = ims[0].xyz.size();
    for (const Image& im : ims) {
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (const XYZ& c : im.xyz) m += Eigen::Vector3d(c.X, c.Y, c.Z) / static_cast<double>(np);
      means[rule].push_back(m);
    }
    for (std::size_t i = 0; i < np; ++i) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
      for (const Image& im : ims) {
        const Eigen::Vector3d v(im.xyz[i].X, im.xyz[i].Y, im.xyz[i].Z);
        sum += v;
        sq += v.cwiseProduct(v);
      }
      pixel_var[rule] += (sq - sum.cwiseProduct(sum) / kSeeds) / (kSeeds - 1.0) / static_cast<double>(np);
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::array<MeanSe, 2> m;
    for (int rule = 0; rule < 2; ++rule) {
      std::vector<double> v;
      for (const Eigen::Vector3d& x : means[rule]) v.push_back(x[c]);
      m[rule] = mean_se(v);
    }
    const double se = std::hypot(m[0].se, m[1].se);
    INFO("channel " << c << ": exact " << m[0].mean << ", sampled " << m[1].mean << " +- " << se
                    << "; pixel variance exact " << pixel_var[0][c] << ", sampled " << pixel_var[1][c]);
    CHECK(se < 3e-3 * m[1].mean);  // the test has power: a 1 % bias is over 3 standard errors
    CHECK(std::abs(m[0].mean - m[1].mean) < 4.0 * se);
    // The exact colour removes the direct light's wavelength noise; the bounce's direction
    // stays the larger part here (measured: 0.73, 0.88, 0.86 of the sampled rule's variance).
    CHECK(pixel_var[0][c] < 0.95 * pixel_var[1][c]);
  }
}

TEST_CASE("render: closed emitting Lambertian sphere (furnace) gives Le sum rho^k", "[render][statistics]") {
  // Inside a sphere of albedo rho emitting Le on both sides, radiance is Le / (1 - rho)
  // for unlimited bounces and Le (1 + rho + ... + rho^(B+1)) with B indirect bounces
  // (direct lighting is one reflection). Statistical check over pixels, 4 sigma.
  const char* json = R"({
    "camera": {"eye": [0, 0, 0], "look_at": [0, 1, 0], "fov_deg": 60, "width": 12, "height": 12},
    "materials": [{"name": "grey", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey",
                "emission": {"constant": 0.1}, "two_sided": true}]})";
  const scene::Scene s = scene::parse_scene(json, "furnace.json");
  const Eigen::Vector3d K = cmf_integrals();
  struct Case {
    ColorModel model;
    int bounces;
    double expected;
  };
  for (const auto sampler :
       {numeric::SamplerKind::Sobol, numeric::SamplerKind::ZSobol, numeric::SamplerKind::Independent})
    for (const Case c :
         {Case{ColorModel::Rgb, 2, 0.1 * (1 + 0.5 + 0.25 + 0.125)}, Case{ColorModel::Bands, 2, 0.1 * 1.875},
          Case{ColorModel::Rgb, 200, 0.1 / 0.5}, Case{ColorModel::Bands, 200, 0.1 / 0.5}}) {
      RenderOptions o;
      o.sampler = sampler;
      o.model = c.model;
      o.bounces = c.bounces;
      o.spp = 16;
      o.wavelengths = 8;
      o.seed = 5;
      const Image im = render::render(s, o);
      std::vector<double> r;
      for (const XYZ& x : im.xyz) r.push_back(x.Y / (c.expected * K[1]));
      const MeanSe m = mean_se(r);
      INFO(to_string(sampler) << " " << to_string(c.model) << " bounces " << c.bounces << ": " << m.mean << " +- "
                              << m.se);
      CHECK(std::abs(m.mean - 1.0) < 4.0 * m.se + 2e-6);
      CHECK(m.se < 0.01);
      CHECK(im.counters.nan + im.counters.inf + im.counters.zero_pdf == 0);
    }
}

TEST_CASE("render: a flat reflectance under D65 gives Delta E ~ 0 between the models", "[render]") {
  const char* json = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 12, "height": 9},
    "color": {"reference_white": "D65"},
    "materials": [{"name": "grey", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "grey"}],
    "lights": [{"type": "directional", "direction": [0.2, 0.3, -1], "irradiance": {"spectrum": "D65", "illuminance_lx": 1000}}]})";
  const scene::Scene s = scene::parse_scene(json, "d65.json");
  const Image a = render::render(s, exact_options(ColorModel::Bands));
  const Image b = render::render(s, exact_options(ColorModel::Rgb));
  const Comparison c = compare(s, a, b, object_ids(s));
  // Both integrate the same piecewise-linear D65: exactly (RGB model) and by 1 nm bands
  // (the bands model: radiance at the band centre, a 2nd-order error of ~1e-5 relative).
  INFO("max Delta E " << c.stats.max);
  CHECK(c.stats.max < 2e-3);
  REQUIRE(!c.per_material.empty());
  CHECK(c.per_material[0].material == "grey");
  // Hero sampling agrees with the deterministic bands within its noise (t-test on the
  // per-pixel ratios, 4 sigma).
  RenderOptions h = exact_options(ColorModel::Spectral);
  h.spp = 16;
  h.direct_colour = DirectColour::Sampled;
  const Image hs = render::render(s, h);
  std::vector<double> rx, rz;
  for (std::size_t i = 0; i < hs.xyz.size(); ++i)
    if (a.xyz[i].Y > 0.0) {
      rx.push_back(hs.xyz[i].X / a.xyz[i].X);
      rz.push_back(hs.xyz[i].Z / a.xyz[i].Z);
    }
  for (const auto& r : {rx, rz}) {
    const MeanSe m = mean_se(r);
    INFO("hero / bands " << m.mean << " +- " << m.se);
    CHECK(std::abs(m.mean - 1.0) < 4.0 * m.se);
  }
}

TEST_CASE("render: a coloured glossy surface lit only indirectly by D65 agrees between the models", "[render][rgb]") {
  // A glossy quad facing down over a white floor; the D65 light travels straight down, so the
  // quad's underside, which the camera sees, receives light only from the floor. Its light
  // therefore arrives through BRDF sampling alone (next-event estimation finds no light
  // there), which is where an RGB model with a wrong lobe choice went dark (issue 13).
  // Under D65 the RGB model of an RGB-given reflectance is exact up to the upsampling's round
  // trip, so the two models' mean colours must agree within noise.
  const char* json = R"({
    "camera": {"eye": [0, -2.0, 0.4], "look_at": [0, 0, 1.1], "fov_deg": 60, "width": 32, "height": 24},
    "color": {"reference_white": "D65"},
    "materials": [{"name": "floor", "type": "lambert", "albedo": 0.8},
                  {"name": "glossy", "type": "phong-normalized", "kd": {"rgb": [0.8, 0.2, 0.0]}, "ks": 0.2,
                   "exponent": 30}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "floor"},
               {"name": "glossy", "type": "quad", "corner": [-1, -1, 1.2], "edge_u": [0, 2, 0], "edge_v": [2, 0, 0],
                "material": "glossy"}],
    "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": {"spectrum": "D65", "illuminance_lx": 1000}}]
  })";
  const scene::Scene s = scene::parse_scene(json, "indirect.json");
  RenderOptions o;
  o.spp = 64;
  o.bounces = 2;
  o.wavelengths = 8;
  o.model = ColorModel::Spectral;
  const Image sp = render::render(s, o);
  o.model = ColorModel::Rgb;
  const Image rgb = render::render(s, o);
  const Comparison c = compare(s, sp, rgb, object_ids(s));
  bool found = false;
  for (const auto& row : c.per_material)
    if (row.material == "glossy") {
      found = true;
      INFO("glossy: Delta E of the mean colours " << row.delta_e2000_of_mean << " over " << row.stats.pixels << " px");
      CHECK(row.stats.pixels > 100);
      CHECK(row.delta_e2000_of_mean < 1.0);
    }
  CHECK(found);
}

TEST_CASE("render: where the two models agree (a grey box), the RGB model is not noisier than the spectral",
          "[render][rgb][statistics]") {
  // Issue 13's done-when: the RGB model carries no wavelength noise, so on a scene where the
  // two colour models compute the same colours (spectrally flat reflectances: the RGB model
  // is exact for them, docs/conventions.md) any extra variance of the RGB render would come
  // from a transport decision taken differently in the two models (Russian roulette on the
  // throughput, lobe or light selection). A Cornell-style box of grey Lambertian walls under
  // a chromatic area lamp (F11: lines; A: red-heavy), 16 independent seeds per model: the
  // per-pixel variance across seeds, relative to the pixel's mean squared, is compared pixel
  // by pixel (paired: both renders of a seed share per-pixel seeds) in X, Y and Z. The RGB
  // model's mean excess must be below 3 standard errors of the paired mean. (On coloured
  // walls the RGB render's variance in X is 3-8 % higher: the colour arithmetic itself, see
  // docs/performance.md, "RGB and spectral variance".)
  const auto box = [](const std::string& lamp) {
    return std::string(R"({
      "camera": {"eye": [0, -3.2, 1], "look_at": [0, 0, 1], "fov_deg": 42, "width": 40, "height": 40},
      "materials": [{"name": "white", "type": "lambert", "albedo": 0.75},
                    {"name": "grey", "type": "lambert", "albedo": 0.63},
                    {"name": "dark", "type": "lambert", "albedo": 0.3}],
      "shapes": [
        {"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "white"},
        {"type": "quad", "corner": [-1, -1, 2], "edge_u": [0, 2, 0], "edge_v": [2, 0, 0], "material": "white"},
        {"type": "quad", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "material": "white"},
        {"type": "quad", "corner": [-1, -1, 0], "edge_u": [0, 2, 0], "edge_v": [0, 0, 2], "material": "grey"},
        {"type": "quad", "corner": [1, -1, 0], "edge_u": [0, 0, 2], "edge_v": [0, 2, 0], "material": "dark"},
        {"type": "quad", "corner": [-0.25, -0.25, 1.999], "edge_u": [0, 0.5, 0], "edge_v": [0.5, 0, 0],
         "emission": {"spectrum": ")") +
           lamp + R"(", "flux_lm": 2000}}]})";
  };
  constexpr int kSeeds = 16;
  for (const std::string lamp : {"F11", "A"}) {
    const scene::Scene s = scene::parse_scene(box(lamp), "grey-box.json");
    std::vector<std::vector<Eigen::Vector3d>> sum(2), sum2(2);
    for (int m = 0; m < 2; ++m) {
      for (int k = 0; k < kSeeds; ++k) {
        RenderOptions o;
        o.model = m == 0 ? ColorModel::Rgb : ColorModel::Spectral;
        o.spp = 8;
        o.bounces = 5;
        o.wavelengths = 4;
        o.seed = 100 + static_cast<std::uint64_t>(k);
        const Image im = render::render(s, o);
        sum[m].resize(im.xyz.size(), Eigen::Vector3d::Zero());
        sum2[m].resize(im.xyz.size(), Eigen::Vector3d::Zero());
        for (std::size_t i = 0; i < im.xyz.size(); ++i) {
          const Eigen::Vector3d v(im.xyz[i].X, im.xyz[i].Y, im.xyz[i].Z);
          sum[m][i] += v;
          sum2[m][i] += v.cwiseProduct(v);
        }
      }
    }
    for (int c = 0; c < 3; ++c) {
      double d = 0.0, d2 = 0.0, vr = 0.0, vs = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < sum[0].size(); ++i) {
        const double mean = sum[1][i][c] / kSeeds;  // the spectral mean as the common scale
        if (!(mean > 0.0)) continue;
        double var[2];
        for (int m = 0; m < 2; ++m) {
          const double mu = sum[m][i][c] / kSeeds;
          var[m] = (sum2[m][i][c] / kSeeds - mu * mu) * kSeeds / (kSeeds - 1) / (mean * mean);
        }
        vr += var[0];
        vs += var[1];
        d += var[0] - var[1];
        d2 += (var[0] - var[1]) * (var[0] - var[1]);
        ++n;
      }
      REQUIRE(n > 1000);
      const double md = d / n, se = std::sqrt((d2 / n - md * md) / (n - 1));
      INFO(lamp << " "
                << "XYZ"[c] << ": relative variance rgb " << vr / n << ", spectral " << vs / n << ", paired excess "
                << md << " +- " << se << " over " << n << " px");
      CHECK(md < 3.0 * se);
    }
  }
}

TEST_CASE("render: an emitter seen directly is its radiance; threads and scheduling do not change pixels", "[render]") {
  const char* json = R"({
    "camera": {"eye": [0, 0, 0], "look_at": [0, 0, 1], "up": [0, 1, 0], "fov_deg": 30, "width": 20, "height": 20},
    "shapes": [{"type": "quad", "corner": [-5, -5, 3], "edge_u": [0, 10, 0], "edge_v": [10, 0, 0],
                "emission": {"blackbody_K": 4000, "scale": 1e-6}},
               {"type": "sphere", "center": [0, 0, 2], "radius": 0.3,
                "material": "m"}],
    "materials": [{"name": "m", "type": "conductor", "metal": "Cu", "alpha": 0.2}]})";
  const scene::Scene s = scene::parse_scene(json, "emitter.json");
  RenderOptions o = exact_options(ColorModel::Bands);
  const Image im = render::render(s, o);
  const XYZ want = emissive_xyz(s.area_lights[0].radiance.spectral, observer(ObserverId::Cie1931_2));
  // Corner pixel: sees the quad (its front faces -z, towards the camera).
  CHECK(im.xyz[0].Y == Approx(want.Y).epsilon(1e-4));
  RenderOptions p = o;
  p.jitter = true;
  p.spp = 3;
  p.bounces = 3;
  p.threads = 1;
  p.tile = 7;
  const Image one = render::render(s, p);
  p.threads = 2;
  p.tile = 5;
  const Image two = render::render(s, p);
  for (std::size_t i = 0; i < one.xyz.size(); ++i) REQUIRE(one.xyz[i].Y == two.xyz[i].Y);
  std::atomic<bool> stop{true};
  p.cancel = &stop;
  CHECK_THROWS_AS(render::render(s, p), Cancelled);
}

TEST_CASE("render: EXR layers and attributes read back", "[render][io][exr]") {
  const scene::Scene s = scene::parse_scene(kPlane, "plane.json");
  RenderOptions o = exact_options(ColorModel::Bands);
  o.spectral_bins = 47;
  const Image a = render::render(s, o);
  const Image b = render::render(s, exact_options(ColorModel::Rgb));
  const Comparison c = compare(s, a, b, object_ids(s));
  const OcioPipeline ocio = OcioPipeline::builtin();
  write_exr("spectrad_render_test.exr", make_exr(s, &a, &b, &c, ocio, {{"spectrad.observer", "cie1931-2"}}));
  const io::ExrImage e = io::read_exr("spectrad_render_test.exr");
  std::remove("spectrad_render_test.exr");
  CHECK(e.width == 16);
  for (const char* ch : {"spectral.R", "spectral.G", "spectral.B", "rgb.R", "rgb.G", "rgb.B", "XYZ.X", "XYZ.Y", "XYZ.Z",
                         "deltaE2000", "S0.365,000000nm", "S0.825,000000nm", "spp.spectral", "spp.rgb"})
    CHECK(e.channels.count(ch) == 1);
  CHECK(e.channels.at("spp.spectral")[5] == 1.0f);
  // One sample has no covariance: no noise or significance channel then.
  CHECK(e.channels.count("significance") == 0);
  CHECK(e.attributes.at("spectralLayoutVersion") == "1.0");
  CHECK(e.attributes.at("emissiveUnits") == "W.m^-2.sr^-1");
  CHECK(e.attributes.at("spectrad.observer") == "cie1931-2");
  CHECK(spectral_channel_name(555.5) == "S0.555,500000nm");
  // Every working space's EXR says which it is (the standard chromaticities attribute, so
  // viewers do not assume Rec. 709): primaries and white as published, ITU-R BT.709-6,
  // BT.2020-2, SMPTE EG 432-1 (P3-D65), Academy S-2014-004 (ACEScg AP1, ACES white).
  const std::pair<RgbSpace, std::array<float, 8>> published[] = {
      {RgbSpace::LinRec709, {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
      {RgbSpace::LinRec2020, {0.708f, 0.292f, 0.170f, 0.797f, 0.131f, 0.046f, 0.3127f, 0.3290f}},
      {RgbSpace::LinP3D65, {0.680f, 0.320f, 0.265f, 0.690f, 0.150f, 0.060f, 0.3127f, 0.3290f}},
      {RgbSpace::AcesCg, {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}}};
  for (const auto& [space, xy] : published) {
    scene::SceneOverrides ov;
    ov.space = space;
    const scene::Scene sp = scene::parse_scene(kPlane, "plane.json", ".", ov);
    write_exr("spectrad_render_test_space.exr", make_exr(sp, &a, &b, &c, ocio, {}));
    const io::ExrImage es = io::read_exr("spectrad_render_test_space.exr");
    std::remove("spectrad_render_test_space.exr");
    REQUIRE(es.chromaticities);
    for (int k = 0; k < 8; ++k) CHECK((*es.chromaticities)[k] == Approx(xy[k]).epsilon(0).margin(1e-5));
  }
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(RgbSpace::LinRec709).inverse();
  int checked = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const auto L = plane_radiance(s, x, y);
      if (!L) continue;
      ++checked;
      const std::size_t i = static_cast<std::size_t>(y) * 16 + x;
      CHECK(e.channels.at("XYZ.Y")[i] == static_cast<float>(a.xyz[i].Y));
      // The spectral bins hold the (constant) spectral radiance; float32 storage.
      CHECK(e.channels.at("S0.555,000000nm")[i] == Approx(*L).epsilon(1e-5));
      // spectral.R is the working-space red of XYZ through OCIO (float32, 1e-4).
      const Eigen::Vector3d rgb = Ninv * Eigen::Vector3d(a.xyz[i].X, a.xyz[i].Y, a.xyz[i].Z);
      CHECK(e.channels.at("spectral.R")[i] == Approx(rgb[0]).epsilon(2e-4));
      CHECK(e.channels.at("rgb.G")[i] == Approx(b.rgb[i][1]).epsilon(1e-6));
    }
  CHECK(checked > 100);
}

TEST_CASE("render: the visible-wavelength density is normalised and its sampling inverts its CDF", "[render]") {
  double total = 0.0;
  const int n = 47000;
  for (int i = 0; i < n; ++i) total += visible_wavelength_pdf(360.0 + (i + 0.5) * 470.0 / n) * 470.0 / n;
  CHECK(total == Approx(1.0).epsilon(1e-9));
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 0.999999}) {
    const double nm = sample_visible_wavelength(u);
    double cdf = 0.0;
    const int m = 20000;
    for (int i = 0; i < m; ++i) cdf += visible_wavelength_pdf(360.0 + (i + 0.5) * (nm - 360.0) / m) * (nm - 360.0) / m;
    CHECK(cdf == Approx(u).epsilon(0).margin(1e-8));
  }
}

TEST_CASE("render: spot light cone and smoothstep falloff; uniform environment on a plane", "[render]") {
  // Spot straight down from (0, 0, 2), cone 30 deg, falloff 10 deg: inside 20 deg the
  // plane receives I / r^2 cos, beyond 30 deg nothing, between the smoothstep.
  const char* json = R"({
    "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 80, "width": 41, "height": 41},
    "materials": [{"name": "m", "type": "lambert", "albedo": 1.0}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "spot", "position": [0, 0, 2], "look_at": [0, 0, 0], "cone_deg": 30, "falloff_deg": 10,
                "intensity": {"constant": 1.0}}]})";
  const scene::Scene s = scene::parse_scene(json, "spot.json");
  const Image im = render::render(s, exact_options(ColorModel::Bands));
  const Eigen::Vector3d K = cmf_integrals();
  int inside = 0, outside = 0, ramp = 0;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) {
      const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
      const Vec3 p = r.o - r.o.z() / r.d.z() * r.d;
      const Vec3 to = Vec3(0, 0, 2) - p;
      const double d = to.norm(), c = to.z() / d;
      const double ang = std::acos(c) * 180.0 / kPi;
      double f = 0.0;
      if (ang <= 20.0)
        f = 1.0, ++inside;
      else if (ang >= 30.0)
        ++outside;
      else {
        const double t =
            (c - std::cos(30.0 * kPi / 180.0)) / (std::cos(20.0 * kPi / 180.0) - std::cos(30.0 * kPi / 180.0));
        f = t * t * (3.0 - 2.0 * t);
        ++ramp;
      }
      const double L = 1.0 / kPi * f * c / (d * d);
      CHECK(im.xyz[static_cast<std::size_t>(y) * 41 + x].Y == Approx(L * K[1]).epsilon(1e-6).margin(1e-12));
    }
  CHECK(inside > 20);
  CHECK(outside > 20);
  CHECK(ramp > 20);

  // A Lambertian plane under a uniform environment of radiance Le (nothing occludes the
  // upper hemisphere): L = rho Le, by MIS of environment and BRDF samples.
  const char* env = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.7}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "environment", "radiance": {"constant": 0.05}}]})";
  const scene::Scene e = scene::parse_scene(env, "env.json");
  RenderOptions o;
  o.model = ColorModel::Rgb;
  o.spp = 16;
  o.bounces = 0;
  o.use_plan = false;  // sample the environment (the plan would use the closed form here)
  const Image ei = render::render(e, o);
  std::vector<double> r;
  for (std::size_t i = 0; i < ei.xyz.size(); ++i) {
    const geometry::Ray ray = e.camera.ray(0.5 + static_cast<double>(i % 16), 0.5 + static_cast<double>(i / 16));
    // Pixels that see the sky show Le itself; those that see the plane rho Le.
    r.push_back(ei.xyz[i].Y / ((ray.d.z() < 0.0 ? 0.7 : 1.0) * 0.05 * K[1]));
  }
  const MeanSe m = mean_se(r);
  INFO("environment: " << m.mean << " +- " << m.se);
  CHECK(std::abs(m.mean - 1.0) < 4.0 * m.se + 1e-6);
}

TEST_CASE("render: a mesh area light matches the same quad as a primitive", "[render][statistics]") {
  // The same emitter as two OBJ triangles and as one quad: equal images within noise.
  {
    std::ofstream f("spectrad_lamp.obj");
    f << "v -0.5 -0.5 2\nv 0.5 -0.5 2\nv 0.5 0.5 2\nv -0.5 0.5 2\nf 1 4 3 2\n";  // wound so the normal is -z
  }
  const std::string base = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}, LAMP]})";
  auto scene_with = [&](const std::string& lamp) {
    std::string j = base;
    j.replace(j.find("LAMP"), 4, lamp);
    return scene::parse_scene(j, "lamp.json", ".");
  };
  const scene::Scene a = scene_with(R"({"type": "mesh", "file": "spectrad_lamp.obj", "emission": {"constant": 1.0}})");
  const scene::Scene b = scene_with(
      R"({"type": "quad", "corner": [-0.5, -0.5, 2], "edge_u": [0, 1, 0], "edge_v": [1, 0, 0], "emission": {"constant": 1.0}})");
  std::remove("spectrad_lamp.obj");
  REQUIRE(a.area_lights.size() == 1);
  CHECK(a.area_lights[0].shapes.size() == 2);
  CHECK(a.area_lights[0].area == Approx(1.0));
  RenderOptions o;
  o.model = ColorModel::Rgb;
  o.spp = 32;
  o.bounces = 0;
  const Image ia = render::render(a, o), ib = render::render(b, o);
  const PairedY p = paired_y(ia, ib);
  INFO("mesh - quad: " << p.diff.mean << " +- " << p.diff.se << " (mean " << p.mean_b << ")");
  CHECK(p.mean_b > 0.0);
  CHECK(std::abs(p.diff.mean) < 4.0 * p.diff.se + 1e-9 * p.mean_b);
}

TEST_CASE("plan: each skip gives the full computation's answer and saves work", "[render][plan]") {
  // 1. One plane under a point light and a uniform environment: no shadow rays, and the
  //    environment on the Lambertian plane in closed form. Same image (the point light
  //    exactly, the environment within the sampled render's noise), fewer rays.
  const char* json = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"constant": 0.02}},
               {"type": "environment", "radiance": {"constant": 0.001}}]})";
  const scene::Scene s = scene::parse_scene(json, "plan.json");
  const Plan p = make_plan(s, 360.0, 830.0);
  CHECK_FALSE(p.shadow_rays);
  CHECK(p.lambert_environment_closed_form);
  RenderOptions o;
  o.model = ColorModel::Rgb;
  o.spp = 16;
  o.bounces = 0;
  const Image fast = render::render(s, o);
  o.use_plan = false;
  const Image full = render::render(s, o);
  std::vector<double> d;
  for (std::size_t i = 0; i < fast.xyz.size(); ++i) d.push_back(fast.xyz[i].Y - full.xyz[i].Y);
  const MeanSe m = mean_se(d);
  INFO("plan - full: " << m.mean << " +- " << m.se << "; rays " << fast.counters.rays << " vs " << full.counters.rays);
  CHECK(std::abs(m.mean) < 4.0 * m.se + 1e-12);
  CHECK(fast.counters.rays < full.counters.rays / 2);
  // The default scene needs its shadows and its whole range (F11 and D65 span it).
  const scene::Scene def = scene::default_scene();
  const Plan pd = make_plan(def, 360.0, 830.0);
  CHECK(pd.shadow_rays);
  CHECK(pd.lambda_min == 360.0);
  CHECK(pd.lambda_max == 830.0);

  // 2. A narrow-band emitter (Gaussian, 530 nm, sigma 8 nm): the range shrinks, the mean
  //    agrees with the full range (t-test), and the colour noise falls.
  const char* led = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": "TCS05"}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"spectrum": "led.csv", "scale": 1}}]})";
  {
    std::ofstream f("led.csv");
    f << "# spectrad-spectra 1\n# quantity: spectral intensity\n# unit: W sr^-1 nm^-1\n# source: test Gaussian, 530 "
         "nm, sigma 8 nm\nwavelength_nm,led\n";
    for (int nm = 300; nm <= 900; ++nm) f << nm << "," << std::exp(-0.5 * (nm - 530.0) * (nm - 530.0) / 64.0) << "\n";
  }
  const scene::Scene ls = scene::parse_scene(led, "led.json", ".");
  std::remove("led.csv");
  const Plan pl = make_plan(ls, 360.0, 830.0);
  INFO("pruned to " << pl.lambda_min << " - " << pl.lambda_max);
  CHECK(pl.lambda_min > 460.0);
  CHECK(pl.lambda_max < 600.0);
  RenderOptions h;
  h.model = ColorModel::Spectral;
  h.density = WavelengthDensity::Visible;   // the scene density would already find the line
  h.direct_colour = DirectColour::Sampled;  // the wavelengths' noise is what pruning lowers
  h.spp = 4;
  h.bounces = 0;
  const Image a = render::render(ls, h);
  h.use_plan = false;
  const Image b = render::render(ls, h);
  std::vector<double> ra, rb;
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    ra.push_back(a.xyz[i].X / a.xyz[i].Y);
    rb.push_back(b.xyz[i].X / b.xyz[i].Y);
  }
  const MeanSe ma = mean_se(ra), mb = mean_se(rb);
  INFO("x/y pruned " << ma.mean << " +- " << ma.se << ", full " << mb.mean << " +- " << mb.se);
  CHECK(std::abs(ma.mean - mb.mean) < 4.0 * std::hypot(ma.se, mb.se));
  CHECK(ma.se < mb.se);
}

TEST_CASE("plan: the wavelength count follows the target colour error and the spectra's smoothness", "[render][plan]") {
  auto scene_with = [](const std::string& emission) {
    std::string j = R"({"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 8, "height": 6},
      "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
      "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": EMISSION}]})";
    j.replace(j.find("EMISSION"), 8, emission);
    return scene::parse_scene(j, "t.json");
  };
  RenderOptions o;
  o.spp = 4;
  o.density = WavelengthDensity::Visible;
  const scene::Scene spiky = scene_with(R"({"spectrum": "F11", "illuminance_lx": 100})");
  const scene::Scene smooth = scene_with(R"({"blackbody_K": 4000, "illuminance_lx": 100})");
  const WavelengthChoice a = choose_wavelength_count(spiky, o, 0.5), b = choose_wavelength_count(smooth, o, 0.5);
  INFO("F11: " << a.wavelengths << " (" << a.predicted_delta_e << "), 4000 K: " << b.wavelengths << " ("
               << b.predicted_delta_e << ")");
  CHECK(a.predicted_delta_e <= 0.5);
  CHECK(b.predicted_delta_e <= 0.5);
  CHECK(a.wavelengths > b.wavelengths);
  // A tighter target never needs fewer wavelengths.
  CHECK(choose_wavelength_count(spiky, o, 0.1).wavelengths >= a.wavelengths);
  // The prediction holds in a render: mean Delta E of the plane (uniformly lit, so every
  // pixel is the pilot's situation with reflectance 0.5) against its exact colour.
  o.wavelengths = a.wavelengths;
  o.model = ColorModel::Spectral;
  o.bounces = 0;
  const Image im = render::render(spiky, o);
  const XYZ exact =
      emissive_xyz(spiky.lights[0].emission.spectral, observer(ObserverId::Cie1931_2), {TristimulusMethod::Exact});
  double sum = 0.0;
  // Normalise both to Y = 1 so the comparison is of chromaticity and relative lightness.
  double Ymean = 0.0;
  for (const XYZ& c : im.xyz) Ymean += c.Y / static_cast<double>(im.xyz.size());
  const XYZ w{exact.X / exact.Y, 1.0, exact.Z / exact.Y};
  for (const XYZ& c : im.xyz) sum += delta_e_2000(to_Lab(XYZ{c.X / Ymean, c.Y / Ymean, c.Z / Ymean}, w), to_Lab(w, w));
  const double mean = sum / static_cast<double>(im.xyz.size());
  INFO("rendered mean Delta E " << mean);
  CHECK(mean < 2.0 * 0.5);
}

TEST_CASE("render: a laser line is integrated exactly at its wavelength", "[render][plan]") {
  // A point light emitting only a 532 nm line of 0.01 W/sr above a Lambertian plane:
  // XYZ = K_m cmf(532) rho/pi I cos/r^2 exactly, with no wavelength noise, in the spectral
  // and bands models; the RGB model gets the same XYZ (a flat reflectance).
  const char* json = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"lines": [[532.0, 0.02]]}}]})";
  const scene::Scene s = scene::parse_scene(json, "laser.json");
  REQUIRE(s.lights[0].emission.lines.size() == 1);
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Eigen::Vector3d K = constants::kKm * Eigen::Vector3d(obs.x(532.0), obs.y(532.0), obs.z(532.0));
  for (const ColorModel m : {ColorModel::Spectral, ColorModel::Bands, ColorModel::Rgb}) {
    RenderOptions o = exact_options(m);
    o.wavelengths = m == ColorModel::Bands ? 10 : 2;
    o.spp = 3;
    const Image im = render::render(s, o);
    int checked = 0;
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x)
        if (const auto L = plane_radiance(s, x, y)) {
          const XYZ& c = im.xyz[static_cast<std::size_t>(y) * 16 + x];
          INFO(to_string(m) << " pixel " << x << "," << y);
          CHECK(c.X == Approx(*L * K[0]).epsilon(1e-9));
          CHECK(c.Y == Approx(*L * K[1]).epsilon(1e-9));
          CHECK(c.Z == Approx(*L * K[2]).epsilon(1e-9));
          ++checked;
        }
    CHECK(checked > 100);
  }
  // flux_lm normalises the line: 1000 lm over 4 pi sr -> I_v = K_m V(532) I.
  std::string j2 = json;
  const std::string from = R"({"lines": [[532.0, 0.02]]})";
  j2.replace(j2.find(from), from.size(), R"({"lines": [[532.0, 1.0]], "flux_lm": 1000})");
  const scene::Scene t = scene::parse_scene(j2, "laser2.json");
  CHECK(constants::kKm * obs.y(532.0) * t.lights[0].emission.lines[0].second * 4.0 * kPi ==
        Approx(1000.0).epsilon(1e-12));
}

TEST_CASE("render: a line seen through dispersive glass matches a narrow continuum", "[render][statistics]") {
  // Pixels that see the plane through an N-BK7 sphere pass a dispersive vertex, where a
  // path with a line slot keeps one slot at random. The line (exact) and a 0.3 nm Gaussian
  // of the same power (sampled by the scene density) must give the same image within noise.
  const std::string base = R"({
    "camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0.4], "width": 24, "height": 18},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}, {"name": "g", "type": "dielectric", "eta": "N-BK7"}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"},
               {"type": "sphere", "center": [0, 0, 0.5], "radius": 0.45, "material": "g"}],
    "lights": [{"type": "point", "position": [1.0, -1.5, 2.5], "intensity": EMISSION}]})";
  auto with = [&](const std::string& e) {
    std::string j = base;
    j.replace(j.find("EMISSION"), 8, e);
    return scene::parse_scene(j, "glassline.json");
  };
  {
    std::ofstream f("gauss.csv");
    f << "# spectrad-spectra 1\n# quantity: spectral intensity\n# unit: W sr^-1 nm^-1\n"
         "# source: test Gaussian, 550 nm, sigma 0.3 nm, 1 W sr^-1 in total\nwavelength_nm,g\n";
    f.precision(17);
    const double sg = 0.3;
    for (int i = 0; i <= 12000; ++i) {
      const double nm = 300.0 + 0.05 * i;
      f << nm << "," << std::exp(-0.5 * (nm - 550.0) * (nm - 550.0) / (sg * sg)) / (sg * std::sqrt(2.0 * kPi)) << "\n";
    }
  }
  const scene::Scene a = with(R"({"lines": [[550.0, 1.0]]})");
  const scene::Scene b = with(R"({"spectrum": "gauss.csv", "scale": 1})");
  std::remove("gauss.csv");
  for (const auto rule : {Dispersion::Split, Dispersion::Terminate}) {
    RenderOptions o;
    o.model = ColorModel::Spectral;
    o.dispersion = rule;
    o.spp = 16;
    o.bounces = 3;
    o.wavelengths = 4;
    const Image ia = render::render(a, o);
    o.seed = 2;
    const Image ib = render::render(b, o);
    const PairedY p = paired_y(ia, ib);
    const MeanSe& m = p.diff;
    const double mean_a = p.mean_a;
    INFO(to_string(rule) << ": line - gaussian: " << m.mean << " +- " << m.se << " (mean " << mean_a << ")");
    CHECK(mean_a > 0.0);
    // + the Gaussian's width: sigma^2 cmf'' / (2 cmf) ~ 0.09 / (2 x 50^2) ~ 2e-5 relative.
    CHECK(std::abs(m.mean) < 4.0 * m.se + 1e-4 * mean_a);
  }
}

TEST_CASE("render: at dispersive glass, a path per wavelength agrees with the hero alone and is less noisy",
          "[render][statistics]") {
  // An N-BK7 sphere on a Lambertian plane under a D65 point light and a grey area lamp (so
  // caustic paths plane -> glass -> lamp exist): Dispersion::Split, ::Terminate and the split
  // capped at fewer children than slots estimate the same image (paired over pixels, per XYZ
  // channel, 4 standard errors; at 512 spp and three other seed pairs the split-terminate
  // differences stayed within 1.6), and splitting lowers the colour noise through the sphere.
  const scene::Scene s = scene::parse_scene(R"({
    "camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0.4], "fov_deg": 30, "width": 24, "height": 18},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}, {"name": "g", "type": "dielectric", "eta": "N-BK7"}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"},
               {"type": "sphere", "center": [0, 0, 0.5], "radius": 0.45, "material": "g"},
               {"type": "quad", "corner": [-0.3, -0.3, 2.5], "edge_u": [0, 0.6, 0], "edge_v": [0.6, 0, 0],
                "emission": {"constant": 1, "flux_lm": 3000}}],
    "lights": [{"type": "point", "position": [1.0, -1.5, 2.5], "intensity": {"spectrum": "D65", "intensity_cd": 20}}]})",
                                            "glass.json");
  RenderOptions o;
  o.model = ColorModel::Spectral;
  o.spp = 64;
  o.bounces = 4;
  o.wavelengths = 8;
  o.dispersion = Dispersion::Split;
  const Image a = render::render(s, o);
  o.dispersion = Dispersion::Terminate;
  o.seed = 2;
  const Image b = render::render(s, o);
  // The split capped at 3 children for the 8 slots (groups of 2, 3 and 3 adjacent slots, one
  // drawn in each with weight the group's size).
  o.dispersion = Dispersion::Split;
  o.split_children = 3;
  o.seed = 3;
  const Image g = render::render(s, o);
  const std::vector<int> ids = object_ids(s);
  // Over the whole image, and over the sphere's pixels alone (where the split acts: without
  // the groups' weight the sphere is 2.7x too dark, and the whole image's caustic noise
  // would hide that at this sample count).
  for (const Image* other : {&b, &g})
    for (const bool sphere : {false, true})
      for (int c = 0; c < 3; ++c) {
        std::vector<double> d;
        for (std::size_t i = 0; i < a.xyz.size(); ++i) {
          if (sphere && ids[i] != 1) continue;
          const double xa = c == 0 ? a.xyz[i].X : c == 1 ? a.xyz[i].Y : a.xyz[i].Z;
          const double xb = c == 0 ? other->xyz[i].X : c == 1 ? other->xyz[i].Y : other->xyz[i].Z;
          d.push_back(xa - xb);
        }
        const MeanSe m = mean_se(d);
        INFO("XYZ"[c] << (sphere ? " (sphere)" : "") << ": split - "
                      << (other == &b ? "terminate " : "split in 3 groups ") << m.mean << " +- " << m.se);
        CHECK(std::abs(m.mean) < 4.0 * m.se);
        CHECK(m.se > 0.0);
      }
  CHECK(g.counters.rays < a.counters.rays);
  // Colour noise through the sphere: per pixel the variance of X - (X/Y) Y and of
  // Z - (Z/Y) Y (the part orthogonal to luminance, which the two rules share) over X^2 and
  // Z^2, from the replicate covariance; the median over the sphere's pixels (robust to the
  // caustics' rare large values).
  auto colour_noise = [&](const Image& im, int c) {
    std::vector<double> v;
    for (std::size_t i = 0; i < im.xyz.size(); ++i) {
      if (ids[i] != 1 || !(im.xyz[i].Y > 0.0)) continue;
      const auto& k = im.xyz_cov[i];
      const double val = c == 0 ? im.xyz[i].X : im.xyz[i].Z, r = val / im.xyz[i].Y;
      const double cvv = static_cast<double>(c == 0 ? k[0] : k[5]), cvy = static_cast<double>(c == 0 ? k[1] : k[4]);
      v.push_back((cvv - 2 * r * cvy + r * r * static_cast<double>(k[3])) / (val * val));
    }
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  REQUIRE(std::count(ids.begin(), ids.end(), 1) > 50);
  for (int c : {0, 2}) {
    const double na = colour_noise(a, c), nb = colour_noise(b, c);
    INFO((c == 0 ? "X" : "Z") << ": median colour variance through the sphere, split " << na << ", terminate " << nb);
    CHECK(na < 0.5 * nb);
  }
  CHECK(a.counters.nan + a.counters.inf + a.counters.zero_pdf == 0);
}

TEST_CASE("render: sampled wavelengths plus emission lines beyond a path's capacity are an input error", "[render]") {
  std::string lines;
  for (int k = 0; k < 40; ++k) lines += (k ? ", [" : "[") + std::to_string(400 + 5 * k) + ", 0.001]";
  const std::string json = R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 4, "height": 3},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
    "lights": [{"type": "point", "position": [0, 0, 1.5], "intensity": {"lines": [)" +
                           lines + "]}}]}";
  const scene::Scene s = scene::parse_scene(json, "many-lines.json");
  REQUIRE(s.lights[0].emission.lines.size() == 40);
  RenderOptions o = exact_options(ColorModel::Spectral);
  o.wavelengths = 1000;
  CHECK_THROWS_AS(render::render(s, o), InputError);
  o.wavelengths = 984;  // 984 + 40 = 1024: exactly the capacity
  CHECK_NOTHROW(render::render(s, o));
}

TEST_CASE("render: the outputs record the wavelength density actually used", "[render][output]") {
  // The EXR attribute once said "visible-wavelength density" whatever the density (the default
  // is scene): it is now made from the options themselves.
  render::RenderOptions o;
  o.wavelengths = 4;
  for (const render::WavelengthDensity d : {render::WavelengthDensity::Scene, render::WavelengthDensity::Visible}) {
    o.density = d;
    const std::string s = render::describe_wavelength_sampling(render::ColorModel::Spectral, o);
    CHECK(s.find(std::string("density ") + render::to_string(d)) != std::string::npos);
    CHECK(s.find("4 hero wavelengths") != std::string::npos);
    CHECK(s.find("[360, 830] nm") != std::string::npos);
  }
  CHECK(o.density == render::WavelengthDensity::Visible);
  CHECK(render::RenderOptions{}.density == render::WavelengthDensity::Scene);  // the default
  o.wavelengths = 16;
  CHECK(render::describe_wavelength_sampling(render::ColorModel::Bands, o) == "16 equal bands on [360, 830] nm");
}

TEST_CASE("renderer: a sphere light's irradiance on a plane, shadow rays near its silhouette included", "[render]") {
  // E = pi L (a / d)^2 cos(theta) where the sphere is whole above the horizon. Shadow rays to
  // points near the sphere's silhouette once grazed the sphere itself short of the sampled point
  // and lost 7e-4 of E (the sampled primitive is now not tested: geometry::Accelerator::occluded).
  const double a = 0.3;
  const scene::Vec3 c(0.2, 0.1, 1.2);
  const scene::Scene s = scene::parse_scene(R"({
    "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 12, "height": 12},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"},
               {"type": "sphere", "center": [0.2, 0.1, 1.2], "radius": 0.3,
                "emission": {"spectrum": "D65", "luminance_cd_m2": 1000}}]})",
                                            "sphere.json");
  render::RenderOptions o;
  o.model = render::ColorModel::Rgb;
  o.spp = 1024;
  o.jitter = false;
  o.threads = 2;
  o.bounces = 0;
  const render::Image im = render::render(s, o);
  std::vector<double> r;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) {
      const geometry::Ray ray = s.camera.ray(x + 0.5, y + 0.5);
      if (!(ray.d.z() < 0.0)) continue;
      const scene::Vec3 p = ray.o - ray.o.z() / ray.d.z() * ray.d, to = c - p, oc = ray.o - c;
      const double d = to.norm(), bq = oc.dot(ray.d), disc = bq * bq - (oc.squaredNorm() - a * a);
      if (disc >= 0.0 || !(to.z() / d > a / d)) continue;
      const double want = 0.5 * (a / d) * (a / d) * (to.z() / d) * s.area_lights[0].radiance.rgb[1];
      r.push_back(im.rgb[static_cast<std::size_t>(y * 12 + x)][1] / want);
    }
  double mean = 0.0, ss = 0.0;
  for (const double v : r) mean += v / static_cast<double>(r.size());
  for (const double v : r) ss += (v - mean) * (v - mean);
  const double se = std::sqrt(ss / static_cast<double>(r.size() - 1) / static_cast<double>(r.size()));
  INFO("ratio " << mean << " +- " << se << " over " << r.size());
  CHECK(r.size() > 50);
  CHECK(se < 1e-4);
  CHECK(std::abs(mean - 1.0) < 4.0 * se);
}
