// Both models rendered together (render/adaptive.h): the fixed-count pair equals the
// separate renders, the adaptive images are unbiased against a closed form, the
// significance test keeps its false-positive rate where the models agree and finds a
// patch where they do not, and --target-noise meets its target.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "spectrad/numeric/constants.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/preview.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "support/plane_scene.h"

using namespace spectrad;
using namespace spectrad::render;
using spectrad::constants::kPi;
using spectrad::test::plane_luminance;

namespace {

std::pair<RenderOptions, RenderOptions> pair_options(int spp, std::uint64_t seed = 1) {
  RenderOptions so, ro;
  so.model = ColorModel::Spectral;
  ro.model = ColorModel::Rgb;
  so.spp = ro.spp = spp;
  so.seed = ro.seed = seed;
  so.threads = ro.threads = 2;
  return {so, ro};
}

// A grey box (floor, back wall, two side walls) with a ceiling lamp and a coloured patch
// on the back wall: `patch` is the patch's reflectance, `lamp` the lamp's spectrum.
scene::Scene box(const std::string& patch, const std::string& lamp) {
  const std::string j = R"({
    "camera": {"eye": [0, -2.2, 1], "look_at": [0, 0, 1], "fov_deg": 50, "width": 40, "height": 30},
    "materials": [{"name": "grey", "type": "lambert", "albedo": 0.5},
                  {"name": "patch", "type": "lambert", "albedo": )" +
                        patch + R"(}],
    "shapes": [
      {"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "grey"},
      {"type": "quad", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "material": "grey"},
      {"type": "quad", "corner": [-1, -1, 0], "edge_u": [0, 2, 0], "edge_v": [0, 0, 2], "material": "grey"},
      {"type": "quad", "corner": [1, -1, 0], "edge_u": [0, 0, 2], "edge_v": [0, 2, 0], "material": "grey"},
      {"name": "patch", "type": "quad", "corner": [-0.4, 0.99, 0.6], "edge_u": [0.8, 0, 0], "edge_v": [0, 0, 0.8],
       "material": "patch"},
      {"name": "lamp", "type": "quad", "corner": [-0.3, -0.3, 1.99], "edge_u": [0, 0.6, 0], "edge_v": [0.6, 0, 0],
       "emission": {"spectrum": ")" +
                        lamp + R"(", "flux_lm": 2000}}]})";
  return scene::parse_scene(j, "box.json");
}

const MaterialRow& row(const Comparison& c, const std::string& name) {
  for (const auto& r : c.per_material)
    if (r.material == name) return r;
  FAIL("no row " << name);
  return c.per_material.front();
}

}  // namespace

TEST_CASE("pair: a fixed count gives each model's own render, sample for sample", "[render][adaptive]") {
  const scene::Scene s = box("\"TCS12\"", "F11");
  auto [so, ro] = pair_options(4);
  so.bounces = ro.bounces = 2;
  const PairResult p = render_pair(s, so, ro);
  const Image a = render::render(s, so), b = render::render(s, ro);
  REQUIRE(p.spectral.xyz.size() == a.xyz.size());
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    CHECK(p.spectral.xyz[i].X == a.xyz[i].X);
    CHECK(p.spectral.xyz[i].Z == a.xyz[i].Z);
    CHECK(p.rgb.xyz[i].Y == b.xyz[i].Y);
    CHECK(p.spectral.spp_map[i] == 4);
  }
  CHECK_THROWS_AS(render_pair(s, ro, so), InputError);  // the models swapped
}

TEST_CASE("adaptive: unbiased against rho/pi I cos/r^2 on a plane under an F11 point light", "[render][adaptive]") {
  // Jitter off: every camera ray goes through the pixel centre, so each pixel's exact
  // luminance is the closed form; the spectral side keeps its wavelength noise (the
  // visible density on a line spectrum), whose size the adaptive counts follow.
  const scene::Scene s = scene::parse_scene(test::kF11Plane, "f11plane.json");
  auto [so, ro] = pair_options(1);
  so.jitter = ro.jitter = false;
  so.bounces = ro.bounces = 0;
  so.wavelengths = 4;
  so.density = WavelengthDensity::Visible;
  so.direct_colour = DirectColour::Sampled;  // the direct light's colour at the hero wavelengths: noise
  AdaptiveOptions a;
  a.target_noise = 2.0;
  a.max_spp = 4096;
  const PairResult p = render_pair(s, so, ro, a);
  double sum = 0, var = 0;
  int m = 0, smallest = 1 << 30, largest = 0;
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 24; ++x) {
      const auto Y = plane_luminance(s, x, y);
      if (!Y) continue;
      const std::size_t i = static_cast<std::size_t>(y) * 24 + x;
      // The RGB model of a flat albedo is exact: no noise and the closed form.
      CHECK(p.rgb.xyz[i].Y == Approx(*Y).epsilon(1e-9));
      sum += p.spectral.xyz[i].Y / *Y;
      var += pixel_covariance(p.spectral, i)(1, 1) / (*Y * *Y);
      smallest = std::min(smallest, p.spectral.spp_map[i]);
      largest = std::max(largest, p.spectral.spp_map[i]);
      ++m;
    }
  REQUIRE(m > 300);
  const double mean = sum / m, se = std::sqrt(var) / m;
  INFO("mean Y / exact " << mean << " +- " << se << "; spp " << smallest << ".." << largest);
  CHECK(se < 2e-3);  // the test has power
  CHECK(std::abs(mean - 1.0) < 4.0 * se);
  CHECK(largest > smallest);  // the counts follow the noise (dark pixels need more in L*)
  CHECK(p.pixels_at_time_limit == 0);
}

TEST_CASE("significance: no false alarms beyond the rate where the models agree, the patch where they do not",
          "[render][adaptive][statistics]") {
  // Flat spectra under D65: the RGB model is exact in expectation, only the noise differs
  // (64 pairs: 8 replicates of 8), over 48 seeds. Measured over 100 seeds: 1.6 px per run
  // at alpha = 1e-3 (about 1.2 pixels have noise), and some pixel past the 5 % FDR in 11 %
  // of runs with either sampler (BH under the complete null promises at most 5 %): the
  // Hotelling test of 8 replicate means is slightly anti-conservative in the far tail
  // (docs/performance.md). Over these 48 seeds: 90 px at alpha (1.56x the nominal 57.6) with
  // the direct light's colour exact and 90 with it sampled; 7 and 4 runs past the FDR.
  {
    const scene::Scene s = box("0.3", "D65");
    double at_alpha = 0, zs = 0, zz = 0, m = 0;
    int runs_flagged = 0;
    constexpr int kSeeds = 48;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      auto [so, ro] = pair_options(64, seed);
      so.bounces = ro.bounces = 2;
      const PairResult p = render_pair(s, so, ro);
      const Comparison c = compare(s, p.spectral, p.rgb, object_ids(s), &p.cross);
      REQUIRE(c.significance);
      at_alpha += c.significance->frac_at_alpha * static_cast<double>(c.delta_e2000.size());
      runs_flagged += c.significance->significant > 0 ? 1 : 0;
      // The z-scores of the pixels with noise (those that see the lamp directly are exact
      // in both models: z = -8 there, no evidence either way).
      for (std::size_t i = 0; i < c.significance_map.size(); ++i) {
        if (!(static_cast<double>(c.noise_map[i]) > 1e-3)) continue;
        const double z = c.significance_map[i];
        zs += z;
        zz += z * z;
        ++m;
      }
      INFO("seed " << seed << ": patch dE " << row(c, "patch").delta_e2000_of_mean << " z " << row(c, "patch").z);
      CHECK(std::abs(row(c, "patch").z) < 3.9);  // two-sided 1e-4 per run
    }
    const double zm = zs / m, zsd = std::sqrt(zz / m - zm * zm);
    INFO("flat/D65 over " << kSeeds << " seeds: " << at_alpha << " px at alpha, " << runs_flagged
                          << " runs with a pixel past the FDR; z mean " << zm << " sd " << zsd);
    // At alpha = 1e-3 over 48 x 1200 pixels 57.6 false positives are nominal: at most twice
    // that (the far tail's excess above; at the measured 1.56x, 115 or more has p = 0.005).
    CHECK(at_alpha < 2.0 * 1e-3 * 1200 * kSeeds);
    // Runs with any pixel past the FDR: at the measured 11-15 %, 13 or more of 48 has p < 0.01;
    // a broken test (every run flagged, or a quarter) fails.
    CHECK(runs_flagged < 13);
    // Not vacuous: under "no difference" the z-scores spread like a standard normal's.
    CHECK(std::abs(zm) < 0.5);
    CHECK(zsd > 0.5);
    CHECK(zsd < 1.5);
  }
  // TCS12 (strong blue) under F11: the models differ there (the default scene's largest).
  {
    const scene::Scene s = box("\"TCS12\"", "F11");
    auto [so, ro] = pair_options(64);
    so.bounces = ro.bounces = 2;
    const PairResult p = render_pair(s, so, ro);
    const std::vector<int> ids = object_ids(s);
    const Comparison c = compare(s, p.spectral, p.rgb, ids, &p.cross);
    REQUIRE(c.significance);
    const MaterialRow& r = row(c, "patch");
    long long flagged = 0;
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == 4) flagged += c.significance->map[i];
    INFO("TCS12/F11: patch dE of mean " << r.delta_e2000_of_mean << " [" << r.ci_low << ", " << r.ci_high << "] z "
                                        << r.z << "; flagged " << flagged << " of " << r.stats.pixels);
    CHECK(r.z > 5.0);
    CHECK(r.ci_low > 1.0);
    CHECK(static_cast<double>(flagged) > 0.8 * static_cast<double>(r.stats.pixels));
    // The EXR carries the maps as computed.
    const io::ExrImage e = make_exr(s, &p.spectral, &p.rgb, &c, OcioPipeline::builtin(), {});
    REQUIRE(e.channels.count("significance") == 1);
    REQUIRE(e.channels.count("deltaE2000Noise") == 1);
    CHECK(e.channels.at("significance")[100] == c.significance_map[100]);
    CHECK(e.channels.at("deltaE2000Noise")[100] == c.noise_map[100]);
    CHECK(e.channels.at("spp.rgb")[100] == 64.0f);
  }
}

TEST_CASE("adaptive: --target-noise meets its target on the default scene", "[render][adaptive]") {
  scene::Scene s = scene::default_scene();
  s.camera.width = 48;
  s.camera.height = 36;
  auto [so, ro] = pair_options(1);
  so.wavelengths = s.defaults.wavelengths;
  so.bounces = ro.bounces = s.defaults.bounces;
  AdaptiveOptions a;
  a.target_noise = 2.0;
  a.max_spp = 2048;
  const PairResult p = render_pair(s, so, ro, a);
  const Comparison c = compare(s, p.spectral, p.rgb, object_ids(s), &p.cross);
  REQUIRE(c.noise);
  // The criterion is the expected noise per pixel: its mean square over the pixels that
  // did not stop at max_spp is at most the target's square.
  double s2 = 0;
  long long m = 0;
  for (std::size_t i = 0; i < c.noise_map.size(); ++i)
    if (p.spectral.spp_map[i] < a.max_spp) {
      s2 += static_cast<double>(c.noise_map[i]) * static_cast<double>(c.noise_map[i]);
      ++m;
    }
  INFO("RMS noise " << std::sqrt(s2 / static_cast<double>(m)) << " over " << m << " px; p95 " << c.noise->combined.p95
                    << "; at max " << p.pixels_at_max);
  CHECK(std::sqrt(s2 / static_cast<double>(m)) <= a.target_noise);
  CHECK(m > static_cast<long long>(0.9 * static_cast<double>(c.noise_map.size())));
}

TEST_CASE("delta E map: viridis end points, fixed scale, legible at any size", "[render][preview]") {
  // viridis' published end colours (matplotlib, van der Walt & Smith 2015): #440154, #fde725.
  CHECK(ramp_colour(0.0) == std::array<std::uint8_t, 3>{0x44, 0x01, 0x54});
  CHECK(ramp_colour(1.0) == std::array<std::uint8_t, 3>{0xfd, 0xe7, 0x25});
  // Lightness rises monotonically along the map (its perceptual ordering): sRGB luma here.
  double prev = -1;
  for (int k = 0; k <= 64; ++k) {
    const auto c = ramp_colour(k / 64.0);
    const double luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    CHECK(luma > prev - 0.5);
    prev = luma;
  }
  // An 80 x 60 map is enlarged to >= 480 pixels across; the same value has the same colour
  // whatever the image's other values (a fixed scale).
  std::vector<float> a(80 * 60, 5.0f), b(80 * 60, 5.0f);
  b[0] = 40.0f;
  const Raster ra = delta_e_map(a, 80, 60), rb = delta_e_map(b, 80, 60);
  CHECK(ra.width >= 480);
  const std::size_t mid = (static_cast<std::size_t>(ra.height / 2) * ra.width + ra.width / 2) * 3;
  CHECK(ra.rgb[mid] == rb.rgb[mid]);
  const auto half = ramp_colour(5.0 / kDefaultDeltaEScale);
  CHECK(ra.rgb[mid] == half[0]);
}

TEST_CASE("adaptive: progress covers the whole render, pilot and rounds, in proportion to the samples",
          "[render][adaptive]") {
  const scene::Scene s = scene::parse_scene(test::kF11Plane, "f11plane.json");
  auto [so, ro] = pair_options(1);
  so.bounces = ro.bounces = 0;
  so.wavelengths = 4;
  so.direct_colour = DirectColour::Sampled;  // wavelength noise, so that the rounds go on
  so.tile = ro.tile = 4;                     // many tiles: many reports
  std::vector<int> shares;
  so.progress = [&](int done, int total) {
    CHECK(total == 10000);
    shares.push_back(done);
  };
  AdaptiveOptions a;
  a.target_noise = 1.0;
  a.max_spp = 1024;
  const PairResult p = render_pair(s, so, ro, a);
  REQUIRE(shares.size() > 10);
  CHECK(std::is_sorted(shares.begin(), shares.end()));
  CHECK(std::adjacent_find(shares.begin(), shares.end()) == shares.end());  // each report moves on
  CHECK(shares.back() == 10000);
  // The main stage's pairs: the pixels' counts (spp_map) past the pilot's.
  double main = 0.0;
  for (int k : p.spectral.spp_map) main += k;
  const double n = static_cast<double>(p.spectral.spp_map.size()), pilot = n * a.pilot_spp;
  const double pilot_share = pilot / (pilot + main);
  REQUIRE(p.rounds >= 2);
  // Reported during the main stage (between the pilot's share and the end), never more than done.
  const auto during_main =
      std::count_if(shares.begin(), shares.end(), [&](int k) { return k > 10000 * pilot_share + 1 && k < 10000; });
  INFO("pilot share " << pilot_share << ", rounds " << p.rounds);
  CHECK(during_main >= 5);
  CHECK(shares.front() <= 10000 * pilot_share + 1);
}
