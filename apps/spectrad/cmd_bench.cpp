// spectrad bench: run time against error for the integrals, kernel throughput against the
// machine's arithmetic bound, and the renderer's cost per colour model and thread count.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.h"
#include "cmd_bench.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/numeric/simd.h"
#include "spectrad/optics/metals.h"
#include "spectrad/render/options.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/bispectral.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/texture/texture.h"
#include "spectrad/validate/bench_suite.h"
#include "spectrad/validate/simd_bench.h"

namespace spectrad::cli {
namespace {

struct Options {
  CommonOptions common;
  bool quick = false, force = false, no_render = false;
  std::vector<std::string> cases, methods, only;
  std::string out = "spectrad-bench";
};

using Clock = std::chrono::steady_clock;

// The core's peak for the instruction set this build targets, by the model of this
// project's machine (AMD EPYC, Zen 4; AMD's Software Optimization Guide for family 19h):
// four floating-point pipes (two multiply/FMA, two add) on a 256-bit datapath (512-bit
// operations are split in two) and three loads per cycle (two when they are 512-bit). So per cycle 4 x w vector-lane
// flops (two multiplies and two adds, or two FMAs of 2 flops) and 3 x w loads, with w the
// build's vector width in doubles capped at 4. The clock comes from /proc/cpuinfo, read
// here in the application.
struct Machine {
  double hz = 0;
  int width = 1;
  bool fma = false;
  std::string isa;
  int lanes() const { return std::min(width, 4); }
  double flops_per_cycle() const { return 4.0 * lanes(); }
  double loads_per_cycle() const { return width >= 8 ? 16.0 : 3.0 * lanes(); }  // two 512-bit loads per cycle
};

Machine machine() {
  Machine m;
#if defined(__AVX512F__)
  m.width = 8, m.isa = "avx512";
#elif defined(__AVX__)
  m.width = 4, m.isa = "avx";
#elif defined(__SSE2__)
  m.width = 2, m.isa = "sse2";
#else
  m.width = 1, m.isa = "scalar";
#endif
#if defined(__FMA__)
  m.fma = true;
  m.isa += "+fma";
#endif
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("cpu MHz", 0) == 0) {
      m.hz = std::stod(line.substr(line.find(':') + 1)) * 1e6;
      break;
    }
  return m;
}

Json kernels(const Machine& mc) {
  Json out = Json::array();
  const Observer& obs = observer(ObserverId::Cie1931_2);
  for (double step : {5.0, 1.0}) {
    const WavelengthGrid g = WavelengthGrid::regular(kVisibleMinNm, kVisibleMaxNm, step);
    const TristimulusWeights W = TristimulusWeights::emissive(g, obs);
    std::vector<double> v(g.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + 0.001 * static_cast<double>(i);
    const double per_s = per_second([&] { g_sink = g_sink + W.apply(v).Y; });
    // 3N multiplies + 3N adds; 6N loads (3N weights, the N values once per row: three
    // contiguous dot products).
    const double n = static_cast<double>(g.size());
    const double cycles = std::max(6.0 * n / mc.flops_per_cycle(), 6.0 * n / mc.loads_per_cycle());
    Json k{{"name", "spectrum_to_xyz_" + std::to_string(g.size())},
           {"per_s", per_s},
           {"flops", 6.0 * n},
           {"loads", 6.0 * n}};
    if (mc.hz > 0) {
      k["bound_per_s"] = mc.hz / cycles;
      k["fraction_of_bound"] = per_s / (mc.hz / cycles);
    }
    out.push_back(k);
  }
  const Lab a{50, 2.6772, -79.7751}, b{50, 0, -82.7485};
  out.push_back(Json{{"name", "delta_e2000"}, {"per_s", per_second([&] { g_sink = g_sink + delta_e_2000(a, b); })}});
  const auto [n_au, k_au] = metal("Au").index_spectra(WavelengthGrid::regular(kVisibleMinNm, kVisibleMaxNm, 5.0));
  brdf::MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.2;
  p.fresnel = brdf::FresnelSpec::conductor(n_au.with_extrapolation(Extrapolation::Clamp),
                                           k_au.with_extrapolation(Extrapolation::Clamp));
  const auto ggx = brdf::make_microfacet(p);
  const brdf::Vec3 wi = brdf::Vec3(0.3, 0.2, 0.9).normalized(), wo = brdf::Vec3(-0.4, 0.1, 0.8).normalized();
  for (int nw : {4, 8}) {
    SampledWavelengths l;
    for (int j = 0; j < nw; ++j) l.add(400.0 + 300.0 * j / nw, 1.0);
    out.push_back(Json{{"name", "ggx_conductor_eval_" + std::to_string(nw) + "wl"},
                       {"per_s", per_second([&] { g_sink = g_sink + ggx->eval(wi, wo, l)[0]; })}});
    double u = 0.1;
    out.push_back(Json{{"name", "ggx_conductor_sample_" + std::to_string(nw) + "wl"},
                       {"per_s", per_second([&] {
                          u = u + 0.618;
                          u -= std::floor(u);
                          const brdf::Sample smp = ggx->sample(wo, brdf::Vec2(u, 1.0 - u), l);
                          g_sink = g_sink + (smp.weight.size() > 0 ? smp.weight[0] : 0.0);
                        })}});
    out.push_back(Json{{"name", "fresnel_conductor_" + std::to_string(nw) + "wl"},
                       {"per_s", per_second([&] { g_sink = g_sink + p.fresnel.eval(0.7, l)[0]; })}});
  }
  const scene::Scene sc = scene::default_scene();
  double x = 0.0;
  out.push_back(Json{{"name", "ray_scene_intersection_default"}, {"per_s", per_second([&] {
                                                                    x = x + 0.37;
                                                                    if (x > 320.0) x -= 320.0;
                                                                    const auto h = sc.accel().intersect(
                                                                        sc.camera.ray(x, 0.61 * x));
                                                                    g_sink = g_sink + (h ? h->t : 0.0);
                                                                  })}});
  return out;
}

// The vectorised kernels on every instruction-set path against each path's probed peak
// (validate/simd_bench.h).
Json simd_rows(double min_time) {
  const perf::SimdBench b = perf::run_simd_bench(min_time);
  Json peaks = Json::object();
  for (const auto& p : b.peaks)
    peaks[simd::to_string(p.isa)] = Json{{"flops_per_s", p.flops_per_s},
                                         {"divisions_per_s", p.divisions_per_s},
                                         {"square_roots_per_s", p.square_roots_per_s}};
  Json rows = Json::array();
  for (const auto& r : b.rows)
    rows.push_back(Json{{"name", r.name},
                        {"isa", simd::to_string(r.isa)},
                        {"per_s", r.per_s},
                        {"flops", r.flops},
                        {"divisions", r.divisions},
                        {"square_roots", r.square_roots},
                        {"bound_per_s", r.bound_per_s},
                        {"fraction_of_bound", r.fraction_of_bound},
                        {"limit", r.limit}});
  return Json{{"active", simd::to_string(simd::active_isa())}, {"peaks", peaks}, {"rows", rows}};
}

// A bench render's options: `spp` samples, 8 wavelengths, `bounces`.
render::RenderOptions bench_options(render::ColorModel model, int spp, int bounces) {
  render::RenderOptions ro;
  ro.model = model;
  ro.spp = spp;
  ro.wavelengths = 8;
  ro.bounces = bounces;
  return ro;
}

// The fastest of three renders [s] (the timer's and the machine's noise above it).
double best_of_3(const scene::Scene& s, const render::RenderOptions& ro) {
  double t = 1e300;
  for (int k = 0; k < 3; ++k) t = std::min(t, render::render(s, ro).seconds);
  return t;
}

// Textures (docs/textures.md): lookups per second, the two upsampling strategies' cost per
// lookup (per texel at load, blended: what spectrad does; pbrt-v4's per lookup: bilinear RGB,
// then the table), the load cost, and a textured Cornell box against the same box untextured
// per colour model at equal spp (issue 28's target: the spectral model <= 1.15x per sample).
Json texture_bench(bool quick) {
  Json out;
  const texture::Image grid = texture::uv_grid_image(256, 8);
  texture::RgbImageOptions opt;
  opt.space = "lin_rec709";
  const InputLocation where{"bench", 0, "texture"};
  (void)SigmoidTable::builtin(RgbSpace::LinRec709);  // the table's one-time parse is not the texture's load
  const auto t0 = Clock::now();
  texture::UpsampleStats st;
  const auto bilinear = texture::make_rgb_image(grid, opt, RgbSpace::LinRec709, where, &st);
  const double load_s = std::chrono::duration<double>(Clock::now() - t0).count();
  opt.sampling.filter = texture::Filter::Nearest;
  const auto nearest = texture::make_rgb_image(grid, opt, RgbSpace::LinRec709, where);
  SampledWavelengths l;
  for (int j = 0; j < 4; ++j) l.add(400.0 + 75.0 * j, 1.0);
  double u = 0.1;
  auto next = [&] {
    u = u + 0.618034;
    u -= std::floor(u);
    return texture::Vec2(u, 1.0 - 0.7 * u);
  };
  out["load"] = Json{{"texels", st.texels},
                     {"distinct_colours", st.distinct},
                     {"seconds", load_s},
                     {"per_distinct_colour_s", load_s / static_cast<double>(std::max(1L, st.distinct))}};
  out["lookups_per_s"] = Json{{"rgb_nearest", per_second([&] { g_sink = g_sink + nearest->rgb(next(), 0.0).x(); })},
                              {"rgb_bilinear", per_second([&] { g_sink = g_sink + bilinear->rgb(next(), 0.0).x(); })},
                              {"spectral_bilinear_4wl_per_texel_at_load",
                               per_second([&] { g_sink = g_sink + bilinear->spectral(next(), 0.0).at(l)[0]; })},
                              {"spectral_bilinear_4wl_per_lookup_table", per_second([&] {
                                 const SigmoidPolynomial s =
                                     SigmoidTable::builtin(RgbSpace::LinRec709).lookup(bilinear->rgb(next(), 0.0));
                                 double acc = 0.0;
                                 for (std::size_t j = 0; j < l.size(); ++j) acc += s(l.nm(j));
                                 g_sink = g_sink + acc;
                               })}};
  // The Cornell box with its white (floor, ceiling, back wall) as the UV grid, and as a
  // checkerboard of 0.75 and 0.75 (the texture machinery at a hit without an image).
  const int size = quick ? 48 : 128, spp = quick ? 2 : 8;  // full: renders of about 0.2 s, above the timer's noise
  auto box = [&](const char* albedo) {
    nlohmann::json j = nlohmann::json::parse(scene::cornell_box_scene_json());
    for (auto& m : j["materials"])
      if (m["name"] == "white" && albedo) m["albedo"] = nlohmann::json::parse(albedo);
    j["camera"]["width"] = size;
    j["camera"]["height"] = size;
    return scene::parse_scene(j.dump(), "<bench cornell box>", ".");
  };
  const scene::Scene plain = box(nullptr), grid_box = box(R"({"uv_grid": 8})"),
                     checks = box(R"({"checkerboard": [0.75, 0.75]})");
  Json renders = Json::object();
  for (const auto model : {render::ColorModel::Spectral, render::ColorModel::Rgb}) {
    const render::RenderOptions ro = bench_options(model, spp, plain.defaults.bounces);
    auto best = [&](const scene::Scene& s) { return best_of_3(s, ro); };
    const double a = best(plain), b = best(grid_box), c = best(checks);
    renders[render::color_model_names().name_of(model)] = Json{{"untextured_s", a},
                                                               {"uv_grid_s", b},
                                                               {"checkerboard_s", c},
                                                               {"textured_over_untextured", b / a},
                                                               {"checkerboard_over_untextured", c / a}};
  }
  out["cornell_box"] = Json{{"size", size}, {"spp", spp}, {"models", renders}};
  out["mip"] = mip_bench(quick);
  return out;
}

// Fluorescence (docs/fluorescence.md): the sticker scene (an area light: next-event estimation,
// MIS and the continuation's children all work) per colour model against the same scene with
// the stickers plain Lambertian at equal spp; the path rules' noise and time (Split, Terminate);
// the per-vertex costs of the matrix (albedo, excitation sampling).
Json fluorescence_bench(bool quick) {
  const int size = quick ? 32 : 96, spp = quick ? 4 : 16;
  auto stickers = [&](bool fluorescent) {
    auto mat = [&](const char* m) {
      return fluorescent ? std::string(R"("type": "fluorescent", "matrix": ")") + m + "\""
                         : std::string(R"("type": "lambert", "albedo": 0.6)");
    };
    const std::string j = R"({"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 22,
        "width": )" + std::to_string(size) +
                          R"(, "height": )" + std::to_string(size) + R"(},
      "materials": [{"name": "card", "type": "lambert", "albedo": 0.18}, {"name": "yellow", )" +
                          mat("postit-yellow") + R"(}, {"name": "pink", )" + mat("postit-pink") + R"(}],
      "shapes": [{"type": "quad", "corner": [-2, -1.5, -0.01], "edge_u": [4, 0, 0], "edge_v": [0, 3, 0], "material": "card"},
        {"type": "quad", "corner": [-1.1, -0.5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 1, 0], "material": "yellow"},
        {"type": "quad", "corner": [0.1, -0.5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 1, 0], "material": "pink"},
        {"type": "quad", "corner": [1.5, -1, 2.5], "edge_u": [0, 2, 0], "edge_v": [2, 0, 0],
         "emission": {"spectrum": "D65", "luminance_cd_m2": 2000}}]})";
    return scene::parse_scene(j, "<bench stickers>", ".");
  };
  const scene::Scene fl = stickers(true), plain = stickers(false);
  Json out;
  Json models = Json::object();
  for (const auto model : {render::ColorModel::Spectral, render::ColorModel::Rgb}) {
    const render::RenderOptions ro = bench_options(model, spp, 2);
    const double a = best_of_3(plain, ro), b = best_of_3(fl, ro);
    models[render::color_model_names().name_of(model)] =
        Json{{"plain_s", a}, {"fluorescent_s", b}, {"fluorescent_over_plain", b / a}};
  }
  out["scene"] = Json{{"size", size}, {"spp", spp}, {"wavelengths", 8}, {"bounces", 2}, {"models", models}};
  // The rules' noise where they differ: a yellow sticker lit only by a white ceiling (a small lamp
  // below the ceiling faces it, its back to the sticker), so all its light comes through the
  // continuation. The relative RMS difference of Y between two seeds over the sticker's pixels
  // (the middle of the image), / sqrt 2: one render's noise per pixel.
  const scene::Scene lit =
      scene::parse_scene(R"({"camera": {"eye": [0, -2.2, 1.1], "look_at": [0, 0, 0], "fov_deg": 20, "width": )" +
                             std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(},
      "materials": [{"name": "ceiling", "type": "lambert", "albedo": 0.9},
                    {"name": "yellow", "type": "fluorescent", "matrix": "postit-yellow"}],
      "shapes": [{"type": "quad", "corner": [-0.6, -0.6, 0], "edge_u": [1.2, 0, 0], "edge_v": [0, 1.2, 0], "material": "yellow"},
        {"type": "quad", "corner": [-3, -3, 1.5], "edge_u": [0, 6, 0], "edge_v": [6, 0, 0], "material": "ceiling"},
        {"type": "quad", "corner": [-0.2, -0.2, 1.2], "edge_u": [0.4, 0, 0], "edge_v": [0, 0.4, 0],
         "emission": {"spectrum": "D65", "luminance_cd_m2": 20000}}]})",
                         "<bench ceiling-lit sticker>", ".");
  Json rules = Json::array();
  for (const auto rule : {render::Dispersion::Split, render::Dispersion::Terminate}) {
    render::RenderOptions ro = bench_options(render::ColorModel::Spectral, spp, 2);
    ro.fluorescence = rule;
    ro.seed = 1;
    const render::Image a = render::render(lit, ro);
    ro.seed = 2;
    const render::Image b = render::render(lit, ro);
    double num = 0.0, den = 0.0;
    for (int y = size * 2 / 5; y < size * 3 / 5; ++y)
      for (int x = size * 2 / 5; x < size * 3 / 5; ++x) {
        const std::size_t k =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x);
        num += (a.xyz[k].Y - b.xyz[k].Y) * (a.xyz[k].Y - b.xyz[k].Y);
        den += 0.25 * (a.xyz[k].Y + b.xyz[k].Y) * (a.xyz[k].Y + b.xyz[k].Y);
      }
    const double noise = std::sqrt(num / den / 2.0), t = 0.5 * (a.seconds + b.seconds);
    rules.push_back(Json{{"rule", render::to_string(rule)},
                         {"seconds", t},
                         {"relative_noise_Y", noise},
                         {"efficiency", 1.0 / (noise * noise * t)}});
  }
  out["path_rules"] = rules;
  // Per-vertex costs: the kernel's albedo and one excitation sample at a wavelength.
  const Bispectral& y = *fl.materials[1].fluorescence;
  double nm = 400.0;
  auto next = [&] {
    nm += 61.8;
    if (nm > 780.0) nm -= 400.0;
    return nm;
  };
  double u = 0.1;
  out["per_vertex_per_s"] =
      Json{{"fluorescent_albedo", per_second([&] { g_sink = g_sink + y.fluorescent_albedo(next()); })},
           {"excitation_sample", per_second([&] {
              u += 0.618034;
              u -= std::floor(u);
              g_sink = g_sink + y.sample(next(), u).nm;
            })}};
  return out;
}

void run(const Options& o) {
  const Machine mc = machine();
  std::filesystem::create_directories(o.out);
  const std::string csv = o.out + "/bench.csv", json_path = o.out + "/bench.json";
  for (const auto& p : {csv, json_path})
    if (!o.force && std::filesystem::exists(p)) throw InputError({"-o", 0, p}, "exists; pass --force to replace it");

  perf::SuiteOptions so;
  so.quick = o.quick;
  so.cases = o.cases;
  so.methods = o.methods;
  auto last = Clock::now();
  // Redrawn in place on a terminal; elsewhere (a log) only the final count.
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  so.progress = [&](int d, int t) {
    if (o.common.json || (!tty && d < t) || (d < t && std::chrono::duration<double>(Clock::now() - last).count() < 0.5))
      return;
    last = Clock::now();
    std::cerr << (tty ? "\r" : "") << "integrals " << d << "/" << t << (d == t ? "\n" : "") << std::flush;
  };
  const auto t0 = Clock::now();
  auto want = [&](const char* section) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), section) != o.only.end();
  };
  const perf::SuiteResult res = want("integrals") ? perf::run_integral_suite(so) : perf::SuiteResult{};

  Json j;
  Json rows = Json::array();
  for (const auto& r : res.rows)
    rows.push_back(Json{{"case", r.case_name},
                        {"method", r.method},
                        {"budget", r.budget},
                        {"budget_kind", r.budget_kind},
                        {"time_s", r.time_s},
                        {"error", r.error},
                        {"error_estimate", r.error_estimate},
                        {"evaluations", r.evaluations},
                        {"value", r.value},
                        {"reference", r.reference}});
  j["rows"] = rows;
  Json cases = Json::array();
  for (const auto& c : res.cases)
    cases.push_back(Json{{"case", c.name},
                         {"reference", c.reference},
                         {"reference_error", c.reference_error},
                         {"source", c.reference_source}});
  j["cases"] = cases;
  if (want("kernels")) {
    j["kernels"] = kernels(mc);
    j["simd"] = simd_rows(o.quick ? 0.02 : 0.2);
  }
  j["machine"] =
      Json{{"clock_hz", mc.hz},
           {"isa", mc.isa},
           {"flops_per_cycle", mc.flops_per_cycle()},
           {"loads_per_cycle", mc.loads_per_cycle()},
           {"model", "AMD Zen 4: 2 mul/FMA + 2 add pipes, 256-bit datapath, 3 loads per cycle (2 x 512-bit)"}};
  if (!o.no_render && o.cases.empty()) {
    if (want("render")) j["render"] = render_bench(o.quick);
    if (want("bvh")) j["bvh"] = bvh_bench(o.quick);
    if (want("embree")) j["embree"] = embree_bench(o.quick);
    if (want("sampler")) j["sampler"] = sampler_bench(o.quick);
    if (want("textures")) j["textures"] = texture_bench(o.quick);
    if (want("fluorescence")) j["fluorescence"] = fluorescence_bench(o.quick);
  }
  // Minutes on the needle lobes (scipy's nested adaptive rule at tight tolerances): in the full
  // run and when asked for, not in --quick.
  if ((!o.quick && o.only.empty()) || std::find(o.only.begin(), o.only.end(), "scipy") != o.only.end())
    j["scipy"] = scipy_bench(o.cases);

  // Targets of issue 6 that the rows answer.
  Json targets = Json::object();
  const std::string ggx = "ggx_a0.1_t60";
  double best_det_err = 1.0;
  long best_det_evals = 0;
  double t_best = 1e300, t_uniform = 1e300, uniform_budget = 0.0;
  for (const auto& r : res.rows) {
    if (r.case_name != ggx) continue;
    const bool det = r.method == "gauss" || r.method == "lobe" || r.method == "peak" || r.method == "adaptive" ||
                     r.method == "nested";
    if (det && r.evaluations <= 10000 && r.error < best_det_err) {
      best_det_err = r.error;
      best_det_evals = r.evaluations;
    }
    if (r.error <= 1e-3) t_best = std::min(t_best, r.time_s);
    // Plain uniform MC: its time to an RMS error of 1e-3 from the 1/sqrt(N) law at its largest
    // budget, with the standard error (its estimate is 3 standard errors) rather than the
    // realised error, which is a single draw and made the ratio swing by 10x between runs.
    if (r.method == "mc-uniform" && r.error_estimate > 0 && r.budget > uniform_budget) {
      uniform_budget = r.budget;
      t_uniform = r.time_s * std::pow(r.error_estimate / 3.0 / 1e-3, 2.0);
    }
  }
  if (best_det_evals > 0) targets["ggx_a0.1_t60_best_deterministic_error_within_1e4_evaluations"] = best_det_err;
  if (t_best < 1e300 && t_uniform < 1e300)
    targets["ggx_a0.1_t60_time_to_1e-3_uniform_mc_over_best"] = t_uniform / t_best;
  j["targets"] = targets;
  j["timing_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  require_finite(j);

  std::ostringstream c;
  c.precision(17);
  c << "case,method,budget_kind,budget,time_s,error,error_estimate,evaluations\n";
  for (const auto& r : res.rows)
    c << r.case_name << "," << r.method << "," << r.budget_kind << "," << r.budget << "," << r.time_s << "," << r.error
      << "," << r.error_estimate << "," << r.evaluations << "\n";
  write_file_atomically(csv, c.str(), true);
  write_file_atomically(json_path, j.dump(1) + "\n", true);
  std::vector<std::string> plots;
  for (const auto& ci : res.cases) {
    std::vector<perf::BenchRow> rs;
    for (const auto& r : res.rows)
      if (r.case_name == ci.name) rs.push_back(r);
    const std::string svg = o.out + "/" + ci.name + ".svg";
    write_file_atomically(svg, perf::error_time_svg(ci.name, rs), true);
    plots.push_back(svg);
  }
  j["outputs"] = Json{{"csv", csv}, {"json", json_path}, {"plots", plots}};
  if (o.common.json) {
    print_json(j);
    return;
  }
  std::cout << "case                 method        budget      time [s]   rel. error  estimate   evals\n";
  for (const auto& r : res.rows) {
    std::string cn = r.case_name, m = r.method;
    cn.resize(std::max<std::size_t>(cn.size(), 20), ' ');
    m.resize(std::max<std::size_t>(m.size(), 12), ' ');
    std::cout << cn << " " << m << "  " << fmt(r.budget, 4) << "\t" << fmt(r.time_s, 3) << "\t" << fmt(r.error, 3)
              << "\t" << fmt(r.error_estimate, 3) << "\t" << r.evaluations << "\n";
  }
  if (j.contains("kernels")) std::cout << "kernels:\n";
  for (const auto& k : j.value("kernels", Json::array())) {
    std::cout << "  " << k["name"].get<std::string>() << ": " << fmt(k["per_s"].get<double>(), 4) << " /s";
    if (k.contains("bound_per_s"))
      std::cout << " (bound " << fmt(k["bound_per_s"].get<double>(), 4) << " /s, "
                << fmt(100 * k["fraction_of_bound"].get<double>(), 3) << " %)";
    std::cout << "\n";
  }
  if (j.contains("simd")) {
    std::cout << "simd paths (one thread; active " << j["simd"]["active"].get<std::string>() << "):\n";
    for (const auto& [isa, p] : j["simd"]["peaks"].items())
      std::cout << "  " << isa << " peak: " << fmt(p["flops_per_s"].get<double>(), 3) << " flops/s, "
                << fmt(p["divisions_per_s"].get<double>(), 3) << " divisions/s, "
                << fmt(p["square_roots_per_s"].get<double>(), 3) << " square roots/s\n";
    for (const auto& r : j["simd"]["rows"])
      std::cout << "  " << r["isa"].get<std::string>() << " " << r["name"].get<std::string>() << ": "
                << fmt(r["per_s"].get<double>(), 4) << " /s (bound " << fmt(r["bound_per_s"].get<double>(), 4)
                << " /s by " << r["limit"].get<std::string>() << ", "
                << fmt(100 * r["fraction_of_bound"].get<double>(), 3) << " %)\n";
  }
  // A configuration's equal-noise ratio over the seeds' mean dE, and its seeds' range.
  auto with_seeds = [](const Json& r, const std::string& config) {
    const Json& s = r["equal_noise_seed_spread"][config + "_over_rgb"];
    return fmt(r["equal_noise_" + config + "_over_rgb"].get<double>(), 3) + " (seeds " +
           fmt(s["min"].get<double>(), 3) + "-" + fmt(s["max"].get<double>(), 3) + ")";
  };
  if (j.contains("render"))
    for (const Json* r : {&j["render"], &j["render"]["cornell_box"]}) {
      const Json& lv = (*r)["equal_noise_levers"];
      std::cout << "render " << (*r)["scene"].get<std::string>() << ": per sample spectral(4)/rgb "
                << fmt((*r)["spectral4_over_rgb"].get<double>(), 3) << ", spectral(8)/rgb "
                << fmt((*r)["spectral8_over_rgb"].get<double>(), 3) << " (rounds "
                << fmt((*r)["ratio_spread"]["spectral8_over_rgb"]["min"].get<double>(), 3) << "-"
                << fmt((*r)["ratio_spread"]["spectral8_over_rgb"]["max"].get<double>(), 3) << ", "
                << (*r)["rounds"].get<int>() << " rounds of >= " << fmt((*r)["min_row_s"].get<double>(), 2) << " s)"
                << "; at equal colour noise (mean dE 1) spectral(8)/rgb "
                << fmt((*r)["equal_noise_spectral8_over_rgb"].get<double>(), 3) << ", spectral(16 split 8)/rgb "
                << with_seeds(*r, "spectral16_split8") << ", spectral(24 split 8)/rgb "
                << with_seeds(*r, "spectral24_split8") << "; Sobol'/independent time "
                << fmt(lv["sobol_over_independent_spectral8"].get<double>(), 3) << " (spectral 8), "
                << fmt(lv["sobol_over_independent_rgb"].get<double>(), 3) << " (rgb); split/terminate "
                << fmt(lv["split_over_terminate_spectral8"].get<double>(), 3) << "; memo/none per sample "
                << fmt(lv["memo_over_no_memo_spectral8"].get<double>(), 3) << "; exact/sampled direct colour time "
                << fmt(lv["exact_over_sampled_direct_spectral16_split8"].get<double>(), 3)
                << " (spectral 16 split 8)\n";
    }
  if (j.contains("embree")) {
    const Json& e = j["embree"];
    if (e.contains("skipped")) {
      std::cout << "embree: skipped (" << e["skipped"].get<std::string>() << ")\n";
    } else {
      for (const char* k : {"mesh", "default_scene"})
        std::cout << "embree " << k << ": spectrad " << fmt(e[k]["spectrad_rays_per_s"].get<double>(), 3)
                  << " rays/s, Embree " << fmt(e[k]["embree_rays_per_s"].get<double>(), 3) << " rays/s ("
                  << fmt(e[k]["embree_over_spectrad"].get<double>(), 3) << "x); hit by one side only "
                  << e[k]["agreement"]["hit_by_one_side_only"].get<long long>() << " of "
                  << e[k]["agreement"]["rays"].get<long long>() << "\n";
      std::cout << "embree backend (Embree's traversal, spectrad's double primitive tests) over the own BVH: mesh "
                << fmt(e["mesh_backend"]["embree_backend_over_own"].get<double>(), 3) << "x (t differs on "
                << e["mesh_backend"]["t_differs"].get<long long>() << " rays), default scene "
                << fmt(e["default_scene_backend"]["embree_backend_over_own"].get<double>(), 3) << "x\n";
      std::cout << "embree watertight: " << e["watertight"]["rays"].get<long long>()
                << " rays through shared edges and vertices, misses: spectrad "
                << e["watertight"]["spectrad_misses"].get<long long>() << ", Embree "
                << e["watertight"]["embree_misses"].get<long long>() << ", Embree backend "
                << e["watertight"]["embree_backend_misses"].get<long long>() << "\n";
    }
  }
  if (j.contains("render") && j["render"].contains("stages")) {
    const Json& st = j["render"]["stages"];
    std::cout << "render stages (default scene): primary " << fmt(st["primary_rays_per_s"].get<double>(), 3)
              << " rays/s, shadow " << fmt(st["shadow_rays_per_s"].get<double>(), 3) << " rays/s, wavelength sets "
              << fmt(st["wavelength_sets_per_s"].get<double>(), 3) << " /s; shading spectral(8)/rgb time:";
    for (auto it = st["shading"].begin(); it != st["shading"].end(); ++it)
      std::cout << " " << it.key() << " " << fmt(it.value()["spectral8_over_rgb_time"].get<double>(), 3);
    std::cout << "\n";
  }
  if (j.contains("textures")) {
    const Json& t = j["textures"];
    const Json& lk = t["lookups_per_s"];
    std::cout << "textures: lookups/s rgb nearest " << fmt(lk["rgb_nearest"].get<double>(), 3) << ", bilinear "
              << fmt(lk["rgb_bilinear"].get<double>(), 3) << "; spectral 4 wl, per texel at load "
              << fmt(lk["spectral_bilinear_4wl_per_texel_at_load"].get<double>(), 3) << ", per lookup (pbrt) "
              << fmt(lk["spectral_bilinear_4wl_per_lookup_table"].get<double>(), 3) << "; load "
              << fmt(t["load"]["per_distinct_colour_s"].get<double>() * 1e6, 3) << " us per distinct colour\n";
    for (auto it = t["cornell_box"]["models"].begin(); it != t["cornell_box"]["models"].end(); ++it)
      std::cout << "textures: cornell box " << it.key() << ", textured / untextured time "
                << fmt(it.value()["textured_over_untextured"].get<double>(), 3) << " (checkerboard "
                << fmt(it.value()["checkerboard_over_untextured"].get<double>(), 3) << ")\n";
    for (const auto& r : t["mip"]["filters"])
      std::cout << "textures: MIP " << r["name"].get<std::string>() << ": " << fmt(r["lookups_per_s"].get<double>(), 3)
                << " lookups/s, off the box filter rms " << fmt(r["rms_error"].get<double>(), 3) << " max "
                << fmt(r["max_error"].get<double>(), 3) << "\n";
    std::cout << "textures: MIP spectrad trilinear spectral 4 wl "
              << fmt(t["mip"]["spectrad_trilinear_spectral_4wl_per_s"].get<double>(), 3) << " lookups/s; pyramid load "
              << fmt(t["mip"]["spectrad_load_s"].get<double>(), 3) << " s\n";
  }
  if (j.contains("fluorescence")) {
    const Json& f = j["fluorescence"];
    for (auto it = f["scene"]["models"].begin(); it != f["scene"]["models"].end(); ++it)
      std::cout << "fluorescence: stickers " << it.key() << ", fluorescent / plain Lambertian time "
                << fmt(it.value()["fluorescent_over_plain"].get<double>(), 3) << "\n";
    for (const auto& r : f["path_rules"])
      std::cout << "fluorescence: rule " << r["rule"].get<std::string>() << ": " << fmt(r["seconds"].get<double>(), 3)
                << " s, relative noise of Y " << fmt(r["relative_noise_Y"].get<double>(), 3)
                << ", efficiency 1/(var t) " << fmt(r["efficiency"].get<double>(), 3) << "\n";
    std::cout << "fluorescence: per vertex, albedo "
              << fmt(f["per_vertex_per_s"]["fluorescent_albedo"].get<double>(), 3) << " /s, excitation sample "
              << fmt(f["per_vertex_per_s"]["excitation_sample"].get<double>(), 3) << " /s\n";
  }
  if (j.contains("bvh"))
    for (const auto& r : j["bvh"]["rows"])
      std::cout << "bvh (" << r["triangles"] << " triangles, sah " << r["sah"] << ", near first " << r["near_first"]
                << "): " << fmt(r["rays_per_s"].get<double>(), 4) << " rays/s, "
                << fmt(r["box_tests_per_ray"].get<double>(), 4) << " boxes and "
                << fmt(r["triangle_tests_per_ray"].get<double>(), 4) << " triangles per ray, build "
                << fmt(r["build_s"].get<double>(), 3) << " s\n";
  if (j.contains("sampler"))
    for (const auto& f : j["sampler"]["fits"])
      std::cout << "sampler " << f["sampler"].get<std::string>() << ", lamp " << f["lamp"].get<std::string>() << ", "
                << f["model"].get<std::string>() << ": variance ~ N^" << fmt(f["slope_log_variance_Y"].get<double>(), 3)
                << ", /" << fmt(f["variance_ratio_last_two_budgets"].get<double>(), 3) << " over the last 4x, "
                << fmt(f["relative_variance_Y_last"].get<double>(), 3) << " at " << f["spp_last"] << " spp; to "
                << fmt(j["sampler"]["target_relative_variance_Y"].get<double>(), 2) << ": "
                << fmt(f["time_to_target_s"].get<double>(), 3) << " s\n";
  if (j.contains("sampler"))
    for (const auto& [k, v] : j["sampler"]["time_to_target_spectral8_over_rgb"].items())
      std::cout << "sampler " << k << ": spectral(8)/rgb time to equal variance " << fmt(v.get<double>(), 3) << "\n";
  if (j.contains("scipy")) {
    if (j["scipy"].contains("skipped"))
      std::cout << "scipy: skipped, " << j["scipy"]["skipped"].get<std::string>() << "\n";
    for (const auto& sc : j["scipy"].value("cases", Json::array()))
      for (const char* tol : {"0.001", "1e-06"}) {
        const Json& b = sc["fastest"][tol];
        auto side = [](const Json& r) {
          return r.is_null() ? std::string("not reached")
                             : r["method"].get<std::string>() + " " + fmt(r["budget"].get<double>(), 3) + ": " +
                                   fmt(r["time_s"].get<double>(), 3) + " s, " +
                                   std::to_string(r["evaluations"].get<long>()) + " evals";
        };
        std::cout << "scipy " << sc["case"].get<std::string>() << " to " << tol << ": spectrad " << side(b["spectrad"])
                  << "; scipy " << side(b["scipy"]);
        if (!b["ratio"].is_null()) std::cout << "; scipy/spectrad time " << fmt(b["ratio"].get<double>(), 3);
        std::cout << "\n";
      }
  }
  for (auto it = targets.begin(); it != targets.end(); ++it)
    std::cout << "target " << it.key() << ": " << fmt(it.value().get<double>(), 4) << "\n";
  std::cout << "wrote " << csv << ", " << json_path << " and " << plots.size() << " plots\n";
}

}  // namespace

void register_bench(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("bench", "Run time against error of the integrals; kernel throughput; renderer cost");
  cmd->add_flag("--quick", o->quick, "A subset that finishes in under a minute");
  cmd->add_option("--case", o->cases, "Only this case, e.g. ggx_a0.1_t60 (repeatable; skips the render benchmark)");
  cmd->add_option("--method", o->methods, "Only this method, e.g. lobe (repeatable)");
  cmd->add_option("-o,--output", o->out, "Folder for bench.csv, bench.json and the SVG plots")->capture_default_str();
  cmd->add_flag("--no-render", o->no_render, "Skip the render benchmark");
  cmd->add_option(
         "--only", o->only,
         "Only these sections (repeatable): integrals kernels render bvh embree sampler textures fluorescence scipy")
      ->check(CLI::IsMember(
          {"integrals", "kernels", "render", "bvh", "embree", "sampler", "textures", "fluorescence", "scipy"}));
  cmd->add_flag("--force", o->force, "Replace existing outputs");
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
