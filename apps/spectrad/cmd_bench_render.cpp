// spectrad bench, the renderer's sections: the BVH on a large mesh, cost per colour model
// and equal-noise ratios, and the samplers' variance against samples per pixel.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cmd_bench.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/geometry/bvh.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"
#include "spectrad/render/wavelengths.h"
#include "spectrad/scene/scene.h"

namespace spectrad::cli {

// The BVH on a generated mesh: a jittered sphere of `rings` x `segs` quads as triangles
// (about 2 rings segs triangles), build time, rays per second and tests per ray for random
// rays from inside (every ray hits), with each lever on and off (SAH build, near child
// first).
Json bvh_bench(bool quick) {
  using constants::kPi;
  const std::vector<geometry::Shape> tris = triangles_of(jittered_sphere(quick ? 150 : 500, quick ? 300 : 1000));
  Json rows = Json::array();
  const int rays = quick ? 20000 : 200000;
  for (const bool sah : {false, true})
    for (const bool near : {false, true}) {
      const auto t0 = std::chrono::steady_clock::now();
      // The own BVH: its levers are what this section measures (Auto would take Embree here).
      const geometry::Accelerator acc(&tris, geometry::BvhOptions{sah, near, geometry::BvhBackend::Own});
      const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      numeric::Rng rng(11);
      geometry::TraversalStats st;
      long long hits = 0;
      const auto t1 = std::chrono::steady_clock::now();
      for (int r = 0; r < rays; ++r) {
        geometry::Ray ray;
        ray.o = geometry::Vec3(0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5));
        const Eigen::Vector2d u = rng.uv();
        const double z = 1 - 2 * u[0], rr = std::sqrt(std::max(0.0, 1 - z * z));
        ray.d = geometry::Vec3(rr * std::cos(2 * kPi * u[1]), rr * std::sin(2 * kPi * u[1]), z);
        hits += acc.intersect(ray, st).has_value();
      }
      const double trace_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      rows.push_back(Json{{"sah", sah},
                          {"near_first", near},
                          {"triangles", tris.size()},
                          {"nodes", acc.node_count()},
                          {"build_s", build_s},
                          {"rays_per_s", rays / trace_s},
                          {"box_tests_per_ray", static_cast<double>(st.box_tests) / rays},
                          {"triangle_tests_per_ray", static_cast<double>(st.primitive_tests) / rays},
                          {"hit_fraction", static_cast<double>(hits) / rays}});
    }
  return Json{{"rows", rows}};
}

namespace {

using Clock = std::chrono::steady_clock;
volatile double g_stage_sink = 0.0;  // keeps timed loops from being optimised away

// The Cornell box of scenes/examples with its lamp's spectrum replaced (a CIE illuminant
// name, at the file's luminous flux; "" keeps the 3000 K blackbody) at width x height.
scene::Scene cornell_box(const std::string& lamp, int width, int height) {
  Json sj = Json::parse(scene::cornell_box_scene_json());
  if (!lamp.empty())
    for (auto& sh : sj["shapes"])
      if (sh.value("name", "") == "lamp") {
        sh["emission"].erase("blackbody_K");
        sh["emission"]["spectrum"] = lamp;
      }
  sj["camera"]["width"] = width;
  sj["camera"]["height"] = height;
  return scene::parse_scene(sj.dump(), "<builtin:cornell-box" + (lamp.empty() ? "" : ", lamp " + lamp) + ">");
}

// A colour model with its levers: the configurations the rows compare.
struct Config {
  const char* name;
  render::ColorModel model;
  int wavelengths;
  numeric::SamplerKind sampler = numeric::SamplerKind::Sobol;
  render::Dispersion dispersion = render::Dispersion::Split;
  bool memo = true;        ///< the per-sample memo of spectra (spectrum/sampled.h)
  int split_children = 8;  ///< render/options.h
  render::DirectColour direct_colour = render::DirectColour::Exact;  ///< render/options.h
};

render::RenderOptions options_for(const scene::Scene& sc, const Config& c, int spp, std::uint64_t seed) {
  render::RenderOptions o;
  o.model = c.model;
  o.wavelengths = c.wavelengths;
  o.sampler = c.sampler;
  o.dispersion = c.dispersion;
  o.split_children = c.split_children;
  o.direct_colour = c.direct_colour;
  o.bounces = sc.defaults.bounces;
  o.spp = spp;
  o.seed = seed;
  return o;
}

// The fastest of three renders (this machine's timings swing by 20 % between runs).
render::Image best_of_three(const scene::Scene& sc, const render::RenderOptions& o) {
  render::Image best = render::render(sc, o);
  for (int k = 0; k < 2; ++k) {
    render::Image im = render::render(sc, o);
    if (im.seconds < best.seconds) best = std::move(im);
  }
  return best;
}

double mean_delta_e(const render::Image& a, const render::Image& b, const XYZ& white) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.xyz.size(); ++i) sum += delta_e_2000(to_Lab(a.xyz[i], white), to_Lab(b.xyz[i], white));
  return sum / static_cast<double>(a.xyz.size());
}

// {min, median, max} of repeated figures (the median of an even count the mean of the middle two).
Json spread(std::vector<double> r) {
  std::sort(r.begin(), r.end());
  const std::size_t h = r.size() / 2;
  const double median = r.size() % 2 == 1 ? r[h] : 0.5 * (r[h - 1] + r[h]);
  return Json{{"min", r.front()}, {"median", median}, {"max", r.back()}};
}

// Time for a configuration to reach a mean Delta E of `target` against its reference: from
// the two budgets that bracket it, interpolated in log-log (noise ~ t^-s, s fitted there),
// or extrapolated from the last two budgets.
double time_to(const std::vector<double>& t, const std::vector<double>& de, double target) {
  std::size_t i = 1;
  while (i + 1 < t.size() && de[i] > target) ++i;
  const double s = std::log(de[i - 1] / de[i]) / std::log(t[i] / t[i - 1]);
  if (!(s > 0.0) || !std::isfinite(s)) return t[i] * (de[i] / target) * (de[i] / target);  // the 1/sqrt(t) law
  return t[i] * std::pow(de[i] / target, 1.0 / s);
}

// One scene's rows: time per sample per configuration (the fastest of the interleaved
// rounds), and equal noise:
// each configuration against its own converged render (16x the largest budget, another
// seed), mean CIEDE2000 over the pixels at the scene white, and its time to a mean Delta E
// of 1 (its samples times its time per sample). The noise renders are repeated with several
// seeds: the time to Delta E 1 is taken from the mean Delta E over the seeds at each budget,
// and each seed's own ratio is reported as the spread (on the default scene one seed's ratio
// of spectral (16 split 8) to RGB read 1.99 and another's 2.16, Python-timed: the 768 pixels'
// mean Delta E moves by 5-10 % between seeds, with the fireflies behind the glass).
Json scene_bench(const scene::Scene& timing_scene, const scene::Scene& noise_scene, bool quick, bool threads_row) {
  const std::vector<Config> configs = {
      {"rgb", render::ColorModel::Rgb, 3},
      {"spectral4", render::ColorModel::Spectral, 4},
      {"spectral8", render::ColorModel::Spectral, 8},
      {"spectral8_independent", render::ColorModel::Spectral, 8, numeric::SamplerKind::Independent},
      {"spectral8_terminate", render::ColorModel::Spectral, 8, numeric::SamplerKind::Sobol,
       render::Dispersion::Terminate},
      {"rgb_independent", render::ColorModel::Rgb, 3, numeric::SamplerKind::Independent},
      {"spectral8_no_memo", render::ColorModel::Spectral, 8, numeric::SamplerKind::Sobol, render::Dispersion::Split,
       false},
      {"spectral16", render::ColorModel::Spectral, 16, numeric::SamplerKind::Sobol, render::Dispersion::Split, true,
       16},
      {"spectral16_split8", render::ColorModel::Spectral, 16},
      {"spectral24_split8", render::ColorModel::Spectral, 24},
      {"spectral16_split8_sampled_direct", render::ColorModel::Spectral, 16, numeric::SamplerKind::Sobol,
       render::Dispersion::Split, true, 8, render::DirectColour::Sampled}};
  Json rows = Json::array(), per_sample = Json::object();
  (void)render::render(timing_scene, options_for(timing_scene, configs[0], 2, 1));  // warm-up (tables, caches)
  // Each row sized to take at least `min_row_s` (issue 32: the Cornell box's rows took 15 ms
  // at 16 spp, and their per-sample ratio swung from 1.17 to 1.43 between runs): a pilot at
  // 4 spp sets each configuration's spp.
  const double min_row_s = quick ? 0.02 : 0.5;
  const int rounds = quick ? 3 : 5;
  std::vector<int> row_spp(configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    set_spectral_memo(configs[i].memo);
    const double t = render::render(timing_scene, options_for(timing_scene, configs[i], 4, 1)).seconds;
    set_spectral_memo(true);
    row_spp[i] = static_cast<int>(std::clamp(std::ceil(4.0 * 1.2 * min_row_s / std::max(t, 1e-4)), 4.0, 65536.0));
  }
  // Rounds over all the configurations, each keeping its fastest: interleaved, a slow spell of
  // this machine (runs swing by 20-30 %) slows every configuration of a round rather than all
  // repeats of one, which skewed the ratios (spectral (8) / RGB per sample read 1.15 and 1.74 on
  // the same code in consecutive runs when each was timed three times in a row). Every round's
  // time per sample is kept: its spread is reported with the rows and the ratios.
  std::vector<render::Image> fastest(configs.size());
  std::vector<std::vector<double>> round_ps(configs.size());
  for (int round = 0; round < rounds; ++round)
    for (std::size_t i = 0; i < configs.size(); ++i) {
      set_spectral_memo(configs[i].memo);
      render::Image im = render::render(timing_scene, options_for(timing_scene, configs[i], row_spp[i], 1));
      set_spectral_memo(true);
      round_ps[i].push_back(im.seconds / static_cast<double>(im.counters.samples));
      if (round == 0 || im.seconds < fastest[i].seconds) fastest[i] = std::move(im);
    }
  auto index_of = [&](const char* name) {
    for (std::size_t i = 0; i < configs.size(); ++i)
      if (std::string(configs[i].name) == name) return i;
    return std::size_t{0};
  };
  // A ratio of two configurations per round (the same round: the same spell of the machine),
  // as {min, median, max} over the rounds.
  auto ratio_spread = [&](const char* a, const char* b) {
    const auto& x = round_ps[index_of(a)];
    const auto& y = round_ps[index_of(b)];
    std::vector<double> r;
    r.reserve(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) r.push_back(x[k] / y[k]);
    return spread(std::move(r));
  };
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const Config& c = configs[i];
    const render::Image& im = fastest[i];
    const double ps = im.seconds / static_cast<double>(im.counters.samples);
    per_sample[c.name] = ps;
    const auto [lo, hi] = std::minmax_element(round_ps[i].begin(), round_ps[i].end());
    rows.push_back(
        Json{{"config", c.name},
             {"wavelengths", c.wavelengths},
             {"sampler", render::to_string(c.sampler)},
             {"dispersion", render::to_string(c.dispersion)},
             {"memo", c.memo},
             {"split_children", c.split_children},
             {"direct_colour", render::to_string(c.direct_colour)},
             {"threads", im.threads_used},
             {"samples", im.counters.samples},
             {"rays_per_sample", static_cast<double>(im.counters.rays) / static_cast<double>(im.counters.samples)},
             {"spp", row_spp[i]},
             {"time_s", im.seconds},
             {"time_per_sample_s", ps},
             {"rounds_time_per_sample_s", round_ps[i]},
             {"spread", *hi / *lo - 1.0}});
  }
  Json out{
      {"scene", timing_scene.source},
      {"rows", rows},
      {"spectral4_over_rgb", per_sample["spectral4"].get<double>() / per_sample["rgb"].get<double>()},
      {"spectral8_over_rgb", per_sample["spectral8"].get<double>() / per_sample["rgb"].get<double>()},
      {"spectral16_split8_over_rgb", per_sample["spectral16_split8"].get<double>() / per_sample["rgb"].get<double>()},
      {"spectral24_split8_over_rgb", per_sample["spectral24_split8"].get<double>() / per_sample["rgb"].get<double>()},
      {"min_row_s", min_row_s},
      {"rounds", rounds},
      {"ratio_spread", Json{{"spectral4_over_rgb", ratio_spread("spectral4", "rgb")},
                            {"spectral8_over_rgb", ratio_spread("spectral8", "rgb")},
                            {"spectral16_split8_over_rgb", ratio_spread("spectral16_split8", "rgb")},
                            {"spectral24_split8_over_rgb", ratio_spread("spectral24_split8", "rgb")}}}};
  if (threads_row) {
    render::RenderOptions o = options_for(timing_scene, configs[2], row_spp[2], 1);
    o.threads = 1;
    const render::Image im = best_of_three(timing_scene, o);
    out["speedup_1_to_2_threads"] =
        (im.seconds / static_cast<double>(im.counters.samples)) / per_sample["spectral8"].get<double>();
  }
  const std::vector<int> budgets = quick ? std::vector<int>{16, 64} : std::vector<int>{16, 64, 128};
  const std::vector<std::uint64_t> seeds =
      quick ? std::vector<std::uint64_t>{7, 8} : std::vector<std::uint64_t>{7, 8, 9, 10};
  Json noise = Json::array(), to_one = Json::object();
  std::vector<Json> to_one_seed(seeds.size(), Json::object());
  XYZ white{};
  for (const Config& c : configs) {
    if (!c.memo) continue;  // the memo changes time, not values: its equal-noise time is its per-sample ratio
    const render::Image ref = render::render(noise_scene, options_for(noise_scene, c, 16 * budgets.back(), 1000003));
    if (white.Y == 0.0) white = render::scene_white(noise_scene, ref);
    // Times from the configuration's time per sample (the timing rows: best of the rounds at
    // a larger size; a 32 x 24 render's own clock is mostly thread start-up).
    std::vector<double> t(budgets.size()), de_mean(budgets.size(), 0.0);
    const double ps = per_sample[c.name].get<double>();
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      std::vector<double> de;
      for (std::size_t b = 0; b < budgets.size(); ++b) {
        const render::Image im = render::render(noise_scene, options_for(noise_scene, c, budgets[b], seeds[s]));
        t[b] = ps * static_cast<double>(im.counters.samples);
        de.push_back(mean_delta_e(im, ref, white));
        de_mean[b] += de.back() / static_cast<double>(seeds.size());
        noise.push_back(Json{{"config", c.name},
                             {"spp", budgets[b]},
                             {"seed", seeds[s]},
                             {"time_s", t[b]},
                             {"delta_e_vs_reference", de.back()}});
      }
      to_one_seed[s][c.name] = time_to(t, de, 1.0);
    }
    to_one[c.name] = time_to(t, de_mean, 1.0);
  }
  out["equal_noise"] = noise;
  out["noise_seeds"] = seeds;
  out["time_to_mean_delta_e_1_s"] = to_one;
  const double rgb_t = to_one["rgb"].get<double>();
  out["equal_noise_spectral8_over_rgb"] = to_one["spectral8"].get<double>() / rgb_t;
  out["equal_noise_spectral4_over_rgb"] = to_one["spectral4"].get<double>() / rgb_t;
  out["equal_noise_spectral16_split8_over_rgb"] = to_one["spectral16_split8"].get<double>() / rgb_t;
  out["equal_noise_spectral24_split8_over_rgb"] = to_one["spectral24_split8"].get<double>() / rgb_t;
  // Each seed's own ratio, as {min, median, max} over the seeds.
  auto seed_spread = [&](const char* name) {
    std::vector<double> r;
    r.reserve(to_one_seed.size());
    for (const Json& ts : to_one_seed) r.push_back(ts[name].get<double>() / ts["rgb"].get<double>());
    return spread(std::move(r));
  };
  out["equal_noise_seed_spread"] = Json{{"spectral8_over_rgb", seed_spread("spectral8")},
                                        {"spectral16_split8_over_rgb", seed_spread("spectral16_split8")},
                                        {"spectral24_split8_over_rgb", seed_spread("spectral24_split8")}};
  out["equal_noise_levers"] =
      Json{{"sobol_over_independent_spectral8",
            to_one["spectral8"].get<double>() / to_one["spectral8_independent"].get<double>()},
           {"sobol_over_independent_rgb", rgb_t / to_one["rgb_independent"].get<double>()},
           {"split_over_terminate_spectral8",
            to_one["spectral8"].get<double>() / to_one["spectral8_terminate"].get<double>()},
           {"memo_over_no_memo_spectral8",
            per_sample["spectral8"].get<double>() / per_sample["spectral8_no_memo"].get<double>()},
           {"split8_over_split16_spectral16",
            to_one["spectral16_split8"].get<double>() / to_one["spectral16"].get<double>()},
           {"spectral16_split8_over_spectral8",
            to_one["spectral16_split8"].get<double>() / to_one["spectral8"].get<double>()},
           {"exact_over_sampled_direct_spectral16_split8",
            to_one["spectral16_split8"].get<double>() / to_one["spectral16_split8_sampled_direct"].get<double>()}};
  return out;
}

// The stages of a spectral sample on the default scene, each timed alone: primary rays
// (camera ray and its nearest hit), a sample's wavelength set (hero sampling with CMF
// weights), and whole samples (rays per sample from the counters).
Json stage_profile(bool quick) {
  const scene::Scene sc = scene::default_scene();
  const int w = sc.camera.width, h = sc.camera.height, reps = quick ? 1 : 4;
  Json out;
  {
    const auto t0 = Clock::now();
    long long hits = 0;
    for (int r = 0; r < reps; ++r)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) hits += sc.accel().intersect(sc.camera.ray(x + 0.5, y + 0.5)).has_value();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    out["primary_rays_per_s"] = static_cast<double>(reps) * w * h / s;
    out["primary_hit_fraction"] = static_cast<double>(hits) / (static_cast<double>(reps) * w * h);
  }
  {
    render::RenderOptions o;
    o.wavelengths = 8;
    const render::WavelengthSampler ws(sc, o, true, {o.lambda_min, o.lambda_max});
    numeric::Rng rng(3);
    const render::WavelengthSampler::Offsets off = render::WavelengthSampler::offsets(rng);
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> cmf;
    const int n = quick ? 200000 : 2000000;
    const auto t0 = Clock::now();
    double sink = 0.0;
    for (int k = 0; k < n; ++k) {
      ws.draw(off, k, rng, l, cmf);
      sink += l.nm(0);
    }
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    out["wavelength_sets_per_s"] = n / s;
    g_stage_sink = g_stage_sink + sink;
  }
  {
    // Shadow rays: from the camera's primary hits towards the lamp's centre (occlusion only).
    std::vector<geometry::Ray> shadow;
    const geometry::Vec3 lamp(0.0, 0.0, 2.3);
    for (int y = 0; y < h; y += 2)
      for (int x = 0; x < w; x += 2)
        if (const auto hit = sc.accel().intersect(sc.camera.ray(x + 0.5, y + 0.5))) {
          geometry::Ray r;
          r.o = geometry::offset_origin(hit->p, hit->ng, hit->front ? 1.0 : -1.0);
          const geometry::Vec3 d = lamp - r.o;
          r.t_max = d.norm() * (1.0 - 1e-9);
          r.d = d / d.norm();
          shadow.push_back(r);
        }
    long long blocked = 0;
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r)
      for (const auto& ray : shadow) blocked += sc.accel().occluded(ray);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    out["shadow_rays_per_s"] = static_cast<double>(reps) * static_cast<double>(shadow.size()) / s;
    out["shadow_blocked_fraction"] =
        static_cast<double>(blocked) / (static_cast<double>(reps) * static_cast<double>(shadow.size()));
  }
  {
    // Shading: one BRDF sample and one evaluation per call, per material, at 8 hero
    // wavelengths and in the RGB model (wo at 45 degrees, the random numbers fixed per call).
    Json mats = Json::object();
    const int n = quick ? 20000 : 200000;
    SampledWavelengths l8;
    for (int q = 0; q < 8; ++q) l8.add(400.0 + 37.5 * q, 1.0);
    const SampledWavelengths lr = SampledWavelengths::rgb();
    const brdf::Vec3 wo(std::sqrt(0.5), 0.0, std::sqrt(0.5));
    for (const auto& m : sc.materials) {
      if (!m.spectral || !m.rgb || mats.contains(m.type)) continue;  // one per model type
      auto rate = [&](const brdf::Brdf& f, const SampledWavelengths& l) {
        numeric::Rng rng(5);
        double sink = 0.0;
        const auto t0 = Clock::now();
        for (int k = 0; k < n; ++k) {
          const brdf::Sample smp = f.sample(wo, rng.uv(), l);
          if (smp.valid && !smp.delta) sink += f.eval(smp.wi, wo, l)[0];
          sink += smp.weight[0];
        }
        g_stage_sink = g_stage_sink + sink;
        return n / std::chrono::duration<double>(Clock::now() - t0).count();
      };
      const double s8 = rate(*m.spectral, l8), sr = rate(*m.rgb, lr);
      mats[m.type] = Json{{"material", m.name},
                          {"spectral8_sample_eval_per_s", s8},
                          {"rgb_sample_eval_per_s", sr},
                          {"spectral8_over_rgb_time", sr / s8}};
    }
    out["shading"] = mats;
  }
  return out;
}

}  // namespace

// The renderer on both bench scenes (the default scene and the Cornell box of
// scenes/examples), with the stage profile.
Json render_bench(bool quick) {
  scene::Scene def_t = scene::default_scene(), def_n = scene::default_scene();
  def_t.camera.width = quick ? 64 : 160;
  def_t.camera.height = quick ? 48 : 120;
  def_n.camera.width = 32;
  def_n.camera.height = 24;
  Json j = scene_bench(def_t, def_n, quick, true);
  j["cornell_box"] =
      scene_bench(cornell_box("", quick ? 48 : 96, quick ? 48 : 96), cornell_box("", 32, 32), quick, false);
  j["stages"] = stage_profile(quick);
  return j;
}

// How the error is distributed across pixels (zsobol's purpose, numeric/sampler.h): the
// Cornell box under CIE A at 64 x 64, RGB model, each sampler at 16 and 64 spp against a
// 2048-spp Sobol' render (another seed). e = Y - Y_ref per pixel; `rms_pixel` its RMS over the
// image; `rms_4x4` the RMS of e averaged over 4 x 4 blocks; `low_frequency_ratio` =
// rms_4x4 / (rms_pixel / 4), about 1 for errors independent between pixels (white noise) and
// below 1 when neighbours' errors cancel (blue noise). The reference's own error adds about
// 1/32 (16 spp) to 1/8 (64 spp) of the variance.
Json blue_noise_bench(bool quick) {
  constexpr int kSize = 64;
  const scene::Scene sc = cornell_box("A", kSize, kSize);
  auto render_y = [&](numeric::SamplerKind kind, int spp, std::uint64_t seed) {
    render::RenderOptions o;
    o.model = render::ColorModel::Rgb;
    o.bounces = sc.defaults.bounces;
    o.spp = spp;
    o.seed = seed;
    o.sampler = kind;
    const render::Image im = render::render(sc, o);
    std::vector<double> y(im.xyz.size());
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = im.xyz[i].Y;
    return y;
  };
  const std::vector<double> ref = render_y(numeric::SamplerKind::Sobol, quick ? 512 : 2048, 97);
  Json rows = Json::array();
  for (const auto kind : {numeric::SamplerKind::Independent, numeric::SamplerKind::Sobol, numeric::SamplerKind::ZSobol})
    for (int spp : {16, 64}) {
      const std::vector<double> y = render_y(kind, spp, 5);
      double e2 = 0.0, b2 = 0.0;
      for (std::size_t i = 0; i < y.size(); ++i) e2 += (y[i] - ref[i]) * (y[i] - ref[i]);
      for (int by = 0; by < kSize; by += 4)
        for (int bx = 0; bx < kSize; bx += 4) {
          double m = 0.0;
          for (int dy = 0; dy < 4; ++dy)
            for (int dx = 0; dx < 4; ++dx) {
              const std::size_t i = static_cast<std::size_t>(by + dy) * kSize + static_cast<std::size_t>(bx + dx);
              m += (y[i] - ref[i]) / 16.0;
            }
          b2 += m * m;
        }
      const double rms = std::sqrt(e2 / static_cast<double>(y.size()));
      const double rms4 = std::sqrt(b2 / (static_cast<double>(y.size()) / 16.0));
      rows.push_back(Json{{"sampler", render::to_string(kind)},
                          {"spp", spp},
                          {"rms_pixel", rms},
                          {"rms_4x4", rms4},
                          {"low_frequency_ratio", rms4 / (rms / 4.0)}});
    }
  return Json{{"scene", "cornell-box (CIE A), 64 x 64, rgb"}, {"rows", rows}};
}

// The samplers (numeric/sampler.h; issue 14 item 7): variance of a pixel's mean against
// samples per pixel on the Cornell box (scenes/examples/cornell-box.json, 32 x 32 pixels)
// with its lamp's spectrum set to CIE A and to F11 (same luminous flux), per sampler and
// colour model. The variance is each pixel's from its independent replicates (render/film.h;
// valid for the scrambled sequences, whose replicates are independent randomisations),
// averaged over the pixels and divided by the squared mean, for Y and for X + Y + Z (the
// trace of the covariance over the squared mean of X + Y + Z). Independent samples give
// variance x N constant (slope -1 in log-log); the fitted slope and the ratio between the
// two largest budgets (4 for 1/N) say how much faster a sampler converges.
Json sampler_bench(bool quick) {
  const std::vector<int> budgets = quick ? std::vector<int>{16, 64, 256} : std::vector<int>{16, 64, 256, 1024};
  Json rows = Json::array(), fits = Json::array();
  // The Cornell box under a smooth (A, D65) and a spiky (F11) lamp, and the default scene
  // (its F11 area lamp and D65 sky, gold and dispersive glass) at 32 x 24; --quick: A and F11.
  std::vector<std::pair<std::string, scene::Scene>> scenes;
  for (const char* lamp : {"A", "D65", "F11"})
    if (!quick || std::string(lamp) != "D65") scenes.emplace_back(lamp, cornell_box(lamp, 32, 32));
  if (!quick) {
    scene::Scene d = scene::default_scene();
    d.camera.width = 32;
    d.camera.height = 24;
    scenes.emplace_back("default-scene", std::move(d));
  }
  // Relative variance of Y the time-to-equal-noise figures are for.
  constexpr double kTargetVariance = 1e-4;
  for (const auto& [lamp_name, sc] : scenes) {
    const char* lamp = lamp_name.c_str();
    for (const auto sampler :
         {numeric::SamplerKind::Independent, numeric::SamplerKind::Sobol, numeric::SamplerKind::ZSobol})
      for (const auto model : {render::ColorModel::Spectral, render::ColorModel::Rgb}) {
        std::vector<double> log_n, log_v;
        std::vector<double> var_y;
        double last_time_per_sample = 0.0;
        for (int spp : budgets) {
          render::RenderOptions o;
          o.model = model;
          o.wavelengths = 8;
          o.bounces = sc.defaults.bounces;
          o.spp = spp;
          o.seed = 11;
          o.sampler = sampler;
          const render::Image im = render::render(sc, o);
          double vy = 0, vt = 0, my = 0, mt = 0, rxy = 0, rzy = 0;
          long nr = 0;
          for (std::size_t i = 0; i < im.xyz.size(); ++i) {
            const auto& c = im.xyz_cov[i];
            vy += static_cast<double>(c[3]);
            vt += static_cast<double>(c[0]) + static_cast<double>(c[3]) + static_cast<double>(c[5]);
            // How much of the noise is luminance (X, Y, Z errors together) and how much colour:
            // the correlations of the X and Z errors with Y's (xyz_cov: XX, XY, XZ, YY, YZ, ZZ).
            const double sxy = std::sqrt(static_cast<double>(c[0]) * static_cast<double>(c[3]));
            const double szy = std::sqrt(static_cast<double>(c[5]) * static_cast<double>(c[3]));
            if (sxy > 0.0 && szy > 0.0) {
              rxy += static_cast<double>(c[1]) / sxy;
              rzy += static_cast<double>(c[4]) / szy;
              ++nr;
            }
            my += im.xyz[i].Y;
            mt += im.xyz[i].X + im.xyz[i].Y + im.xyz[i].Z;
          }
          const auto np = static_cast<double>(im.xyz.size());
          const double rel_y = (vy / np) / ((my / np) * (my / np)), rel_t = (vt / np) / ((mt / np) * (mt / np));
          rows.push_back(Json{{"lamp", lamp},
                              {"sampler", render::to_string(sampler)},
                              {"model", model == render::ColorModel::Rgb ? "rgb" : "spectral8"},
                              {"spp", spp},
                              {"time_s", im.seconds},
                              {"relative_variance_Y", rel_y},
                              {"relative_variance_XYZ", rel_t},
                              {"variance_times_spp_Y", rel_y * spp},
                              {"mean_correlation_XY", nr > 0 ? rxy / static_cast<double>(nr) : 0.0},
                              {"mean_correlation_ZY", nr > 0 ? rzy / static_cast<double>(nr) : 0.0}});
          last_time_per_sample = im.seconds / static_cast<double>(im.counters.samples);
          log_n.push_back(std::log(static_cast<double>(spp)));
          log_v.push_back(std::log(rel_y));
          var_y.push_back(rel_y);
        }
        // Least-squares slope of log variance against log N.
        const auto k = static_cast<double>(log_n.size());
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t i = 0; i < log_n.size(); ++i) {
          sx += log_n[i];
          sy += log_v[i];
          sxx += log_n[i] * log_n[i];
          sxy += log_n[i] * log_v[i];
        }
        const std::size_t last = var_y.size() - 1;
        const double slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
        // Time to the target relative variance of Y over the whole image: from the largest
        // budget along the fitted law N^slope (the samples it needs times the time per sample
        // measured there; pixels x spp samples per image).
        const double pixels = static_cast<double>(sc.camera.width) * sc.camera.height;
        const double n_target = budgets.back() * std::pow(var_y[last] / kTargetVariance, -1.0 / std::min(slope, -1e-3));
        fits.push_back(Json{{"lamp", lamp},
                            {"scene", lamp_name == "default-scene" ? "default" : "cornell_box"},
                            {"sampler", render::to_string(sampler)},
                            {"model", model == render::ColorModel::Rgb ? "rgb" : "spectral8"},
                            {"slope_log_variance_Y", slope},
                            {"variance_ratio_last_two_budgets", var_y[last - 1] / var_y[last]},
                            {"spp_last", budgets.back()},
                            {"relative_variance_Y_last", var_y[last]},
                            {"time_per_sample_s", last_time_per_sample},
                            {"time_to_target_s", n_target * pixels * last_time_per_sample}});
      }
  }
  // Sobol' against independent at the largest budget, per lamp and model.
  Json gain = Json::object();
  for (const auto& a : fits)
    for (const auto& b : fits)
      if (a["lamp"] == b["lamp"] && a["model"] == b["model"] && a["sampler"] == "independent" &&
          b["sampler"] == "sobol")
        gain[a["lamp"].get<std::string>() + "_" + a["model"].get<std::string>()] =
            a["relative_variance_Y_last"].get<double>() / b["relative_variance_Y_last"].get<double>();
  // Spectral (8) over RGB in time to the target variance, per lamp (or scene) and sampler.
  Json equal = Json::object();
  for (const auto& a : fits)
    for (const auto& b : fits)
      if (a["lamp"] == b["lamp"] && a["sampler"] == b["sampler"] && a["model"] == "spectral8" && b["model"] == "rgb")
        equal[a["lamp"].get<std::string>() + "_" + a["sampler"].get<std::string>()] =
            a["time_to_target_s"].get<double>() / b["time_to_target_s"].get<double>();
  return Json{{"rows", rows},
              {"fits", fits},
              {"target_relative_variance_Y", kTargetVariance},
              {"time_to_target_spectral8_over_rgb", equal},
              {"variance_independent_over_sobol", gain},
              {"blue_noise", blue_noise_bench(quick)}};
}

}  // namespace spectrad::cli
