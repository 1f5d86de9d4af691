// Sample-sharded renders (render/shard.h): the shards' ranges partition every unit, one shard
// pooled is the one-process render bit for bit, N shards are it to double rounding (every
// sampler, both spectral models, the RGB model, spectral bins, adaptive counts), a missing or
// doubled shard is caught, and the adaptive image through a pilot plan and shards stays
// unbiased against the closed form of a Lambertian plane under a point light.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"
#include "spectrad/render/shard.h"
#include "spectrad/scene/scene.h"
#include "support/plane_scene.h"

using namespace spectrad;
using namespace spectrad::render;
using spectrad::constants::kPi;
using spectrad::test::plane_luminance;

namespace {

// A Lambertian plane (albedo 0.6) under a point light of 10 cd with the CIE F11 spectrum, and
// a glossy sphere on it: paths of several bounces, a line spectrum.
const char* kScene = R"({
  "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 12, "height": 9},
  "materials": [{"name": "m", "type": "lambert", "albedo": 0.6},
                {"name": "g", "type": "blinn-phong", "kd": {"rgb": [0.6, 0.3, 0.2]}, "ks": 0.3, "exponent": 40}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"},
             {"type": "sphere", "center": [0, 0, 0.5], "radius": 0.5, "material": "g"}],
  "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"spectrum": "F11", "intensity_cd": 10}}]})";

RenderOptions options(ColorModel m, numeric::SamplerKind k, int spp) {
  RenderOptions o;
  o.model = m;
  o.sampler = k;
  o.spp = spp;
  o.seed = 7;
  o.threads = 2;
  o.bounces = 3;
  if (m != ColorModel::Rgb) o.spectral_bins = 5;
  return o;
}

// The N shards of `models` under `plan`, pooled in shard order and finished.
Pooled sharded(const scene::Scene& s, const std::vector<RenderOptions>& models, const SamplePlan& plan, int n) {
  std::vector<PartSums> acc;
  for (int k = 0; k < n; ++k) {
    std::vector<PartSums> p = render_shard(s, models, plan, Shard{k, n});
    if (acc.empty())
      acc = std::move(p);
    else
      for (std::size_t m = 0; m < acc.size(); ++m) pool_into(acc[m], p[m]);
  }
  return finish_pooled(s, acc, models, plan);
}

// |a - b| within `rel` of their size (and `abs` absolutely): double rounding, not noise.
bool close(double a, double b, double rel, double abs = 1e-300) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs;
}

// The images agree: counts exactly; XYZ to `rel`; the covariances (floats of a difference of
// doubles) to float rounding of their own size plus `rel` of the mean's square.
void check_images(const Image& a, const Image& b, double rel) {
  REQUIRE(a.xyz.size() == b.xyz.size());
  CHECK(a.spp_map == b.spp_map);
  CHECK(a.replicate_map == b.replicate_map);
  CHECK(a.counters.samples == b.counters.samples);
  CHECK(a.counters.rays == b.counters.rays);
  CHECK(a.counters.nan == b.counters.nan);
  int bad = 0;
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    const double scale = std::max({std::abs(b.xyz[i].X), std::abs(b.xyz[i].Y), std::abs(b.xyz[i].Z)});
    bad += !close(a.xyz[i].X, b.xyz[i].X, rel) || !close(a.xyz[i].Y, b.xyz[i].Y, rel) ||
           !close(a.xyz[i].Z, b.xyz[i].Z, rel);
    for (std::size_t k = 0; k < 6; ++k) bad += !close(a.xyz_cov[i][k], b.xyz_cov[i][k], 2e-7, rel * scale * scale);
    if (!a.rgb.empty())
      for (int c = 0; c < 3; ++c) bad += !close(a.rgb[i][c], b.rgb[i][c], rel);
  }
  REQUIRE(a.bins.size() == b.bins.size());
  for (std::size_t i = 0; i < a.bins.size(); ++i) bad += !close(a.bins[i], b.bins[i], 2e-7, 1e-30);
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("shard: K/N parses, anything else is refused naming the field", "[render][shard]") {
  CHECK(parse_shard("3/8", "render", "shard") == Shard{3, 8});
  CHECK(parse_shard("0/1", "render", "shard") == Shard{0, 1});
  for (const char* bad : {"8/8", "-1/4", "1/0", "1", "a/b", "1/4x", "/4", "1/", "1.5/4", "1/2000000"}) {
    INFO(bad);
    try {
      parse_shard(bad, "render", "shard");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.where().field == "shard");
    }
  }
  CHECK(to_string(Shard{2, 5}) == "2/5");
}

TEST_CASE("shard: the N ranges of a unit partition its samples, in order", "[render][shard]") {
  for (int size = 1; size <= 70; ++size)
    for (int n = 1; n <= 12; ++n) {
      int next = 0;
      for (int k = 0; k < n; ++k) {
        const auto [lo, hi] = shard_range(size, Shard{k, n});
        CHECK(lo == next);
        CHECK(hi >= lo);
        CHECK(hi - lo <= size / n + 1);  // balanced
        next = hi;
      }
      CHECK(next == size);
    }
  const auto [lo, hi] = shard_range(1 << 20, Shard{(1 << 20) - 1, 1 << 20});  // no overflow
  CHECK(hi - lo == 1);
}

TEST_CASE("shard: one shard pooled is the one-process render bit for bit; N shards equal it to double rounding",
          "[render][shard]") {
  const scene::Scene s = scene::parse_scene(kScene, "shard-scene.json");
  using K = numeric::SamplerKind;
  for (const K kind : {K::Sobol, K::ZSobol, K::Independent})
    for (const ColorModel m : {ColorModel::Spectral, ColorModel::Bands, ColorModel::Rgb}) {
      INFO("sampler " << to_string(kind) << ", model " << to_string(m));
      const RenderOptions o = options(m, kind, 40);  // 5 replicates of 8
      const Image one = render::render(s, o);
      SamplePlan plan;
      plan.spp = o.spp;
      {
        const Pooled p = sharded(s, {o}, plan, 1);
        REQUIRE(p.images.size() == 1);
        const Image& a = p.images[0];
        CHECK(a.spp_map == one.spp_map);
        bool same = a.bins == one.bins;
        for (std::size_t i = 0; i < a.xyz.size(); ++i)
          same = same && a.xyz[i].X == one.xyz[i].X && a.xyz[i].Y == one.xyz[i].Y && a.xyz[i].Z == one.xyz[i].Z &&
                 a.xyz_cov[i] == one.xyz_cov[i];
        CHECK(same);
      }
      // 3 shards: uneven ranges; 11: more shards than some units have samples (8 each).
      for (const int n : {3, 11}) {
        INFO(n << " shards");
        const Pooled p = sharded(s, {o}, plan, n);
        check_images(p.images[0], one, 1e-13);
      }
    }
}

TEST_CASE("shard: a pair's shards pooled equal render_pair, the cross-covariance included", "[render][shard]") {
  const scene::Scene s = scene::parse_scene(kScene, "shard-scene.json");
  const RenderOptions so = options(ColorModel::Spectral, numeric::SamplerKind::Sobol, 32);
  const RenderOptions ro = options(ColorModel::Rgb, numeric::SamplerKind::Sobol, 32);
  const PairResult one = render_pair(s, so, ro);
  SamplePlan plan;
  plan.spp = 32;
  const Pooled p1 = sharded(s, {so, ro}, plan, 1);
  CHECK(p1.cross == one.cross);  // bit for bit
  const Pooled p = sharded(s, {so, ro}, plan, 4);
  check_images(p.images[0], one.spectral, 1e-13);
  check_images(p.images[1], one.rgb, 1e-13);
  int bad = 0;
  for (std::size_t i = 0; i < one.cross.size(); ++i) {
    const double scale = std::abs(one.spectral.xyz[i].Y) * std::abs(one.rgb.xyz[i].Y) + 1e-300;
    for (std::size_t k = 0; k < 9; ++k) bad += !close(p.cross[i][k], one.cross[i][k], 2e-7, 1e-13 * scale);
  }
  CHECK(bad == 0);
}

TEST_CASE("shard: the adaptive main stage through a pilot plan and shards equals render_pair's", "[render][shard]") {
  const scene::Scene s = scene::parse_scene(kScene, "shard-scene.json");
  RenderOptions so = options(ColorModel::Spectral, numeric::SamplerKind::Sobol, 1);
  RenderOptions ro = options(ColorModel::Rgb, numeric::SamplerKind::Sobol, 1);
  so.spectral_bins = 0;
  AdaptiveOptions a;
  a.target_noise = 1.5;
  a.max_spp = 512;
  const PairResult one = render_pair(s, so, ro, a);
  const AdaptivePlan ap = adaptive_plan(s, so, ro, a);
  CHECK(ap.pixels_at_max == one.pixels_at_max);
  SamplePlan plan;
  plan.need = ap.need;
  plan.pilot_spp = a.pilot_spp;
  CHECK(one.spectral.spp_map == ap.need);  // the same pilot, so the same counts
  const Pooled p = sharded(s, {so, ro}, plan, 5);
  // The one-process render's counters include its pilot's samples.
  Image spectral = p.images[0];
  spectral.counters += ap.spectral;
  Image rgb = p.images[1];
  rgb.counters += ap.rgb;
  check_images(spectral, one.spectral, 1e-13);
  check_images(rgb, one.rgb, 1e-13);
}

TEST_CASE("shard: a missing or repeated shard is caught when the units are closed", "[render][shard][errors]") {
  const scene::Scene s = scene::parse_scene(kScene, "shard-scene.json");
  const RenderOptions o = options(ColorModel::Spectral, numeric::SamplerKind::Sobol, 16);
  SamplePlan plan;
  plan.spp = 16;
  std::vector<PartSums> a = render_shard(s, {o}, plan, Shard{0, 2});
  const std::vector<PartSums> b = render_shard(s, {o}, plan, Shard{1, 2});
  try {
    finish_pooled(s, a, {o}, plan);  // shard 1 of 2 missing
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().field == "taken");
    CHECK(std::string(e.what()).find("pixel (0, 0)") != std::string::npos);
  }
  pool_into(a[0], b[0]);
  pool_into(a[0], b[0]);  // shard 1 twice
  CHECK_THROWS_AS(finish_pooled(s, a, {o}, plan), InputError);
}

TEST_CASE("shard: an adaptive render through a pilot plan, 4 shards and a merge is unbiased (plane under a light)",
          "[render][shard][adaptive][statistics]") {
  const scene::Scene s = scene::parse_scene(test::kF11Plane, "plane.json");
  RenderOptions so = options(ColorModel::Spectral, numeric::SamplerKind::Sobol, 1);
  RenderOptions ro = options(ColorModel::Rgb, numeric::SamplerKind::Sobol, 1);
  so.spectral_bins = 0;
  so.jitter = ro.jitter = false;
  so.bounces = ro.bounces = 0;
  so.density = WavelengthDensity::Visible;
  so.direct_colour = DirectColour::Sampled;  // the direct light's colour at the hero wavelengths: noise
  AdaptiveOptions a;
  a.target_noise = 2.0;
  const AdaptivePlan ap = adaptive_plan(s, so, ro, a);
  SamplePlan plan;
  plan.need = ap.need;
  plan.pilot_spp = a.pilot_spp;
  const Pooled p = sharded(s, {so, ro}, plan, 4);
  const Image& im = p.images[0];
  double sum = 0, var = 0;
  int m = 0, smallest = 1 << 30, largest = 0;
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 24; ++x) {
      const auto Y = plane_luminance(s, x, y);
      if (!Y) continue;
      const std::size_t i = static_cast<std::size_t>(y) * 24 + x;
      CHECK(p.images[1].xyz[i].Y == Approx(*Y).epsilon(1e-9));  // the RGB model of a flat albedo is exact
      sum += im.xyz[i].Y / *Y;
      var += pixel_covariance(im, i)(1, 1) / (*Y * *Y);
      smallest = std::min(smallest, im.spp_map[i]);
      largest = std::max(largest, im.spp_map[i]);
      ++m;
    }
  REQUIRE(m > 300);
  const double mean = sum / m, se = std::sqrt(var) / m;
  INFO("mean Y / exact " << mean << " +- " << se << "; spp " << smallest << ".." << largest);
  CHECK(se < 2e-3);  // the test has power
  CHECK(std::abs(mean - 1.0) < 4.0 * se);
  CHECK(largest > smallest);
}
