// spectrad render: RGB vs spectral renders of a scene, the Delta E map, EXR + PNG + summary.
#include <unistd.h>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/api/render_request.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/png.h"
#include "spectrad/io/text.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/plan.h"
#include "spectrad/render/preview.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::cli {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) { g_interrupted = true; }

struct Options {
  CommonOptions common;
  std::string scene, out, mode = "both", model = "spectral", density = "scene", sampler = "sobol", dispersion = "split",
                          size, observer, space, upsampling, extrapolate;
  api::RenderSettings rs;  ///< spp, bounces, wavelengths, seed, threads, lambda range, split_children
  int spectral_channels = 0;
  double target_delta_e = 0.0, target_noise = 0.0, time_limit = -1.0, delta_e_scale = 0.0;
  int max_spp = 0, pilot_spp = 0;  // 0: the scene's max_spp (4096), a 16-sample pilot
  std::vector<std::string> probes;
  bool force = false, no_png = false, quiet = false, dump = false, plan = false, no_plan = false;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Json xyz_json(const XYZ& c) { return Json::array({c.X, c.Y, c.Z}); }
Json vec_json(const Eigen::Vector3d& v) { return Json::array({v[0], v[1], v[2]}); }

// Progress on stderr, shown once a render has taken more than a second: a bar redrawn in place
// (at most every 0.2 s) on a terminal; elsewhere (a log, a pipe) a line at every tenth, so a
// log of `make demo` holds a dozen lines rather than a thousand carriage-return frames.
class Progress {
 public:
  Progress(std::string label, bool quiet)
      : label_(std::move(label)), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1), t0_(Clock::now()) {}
  void operator()(int done, int total) {
    if (quiet_ || since(t0_) < 1.0) return;
    const double now = since(t0_);
    const int percent = 100 * done / std::max(total, 1);
    if (!tty_) {
      const int tenth = percent / 10;
      if (tenth <= last_tenth_) return;
      last_tenth_ = tenth;
      std::cerr << label_ << " " << percent << "% " << fmt(now, 3) << " s" << remaining(done, total, now) << "\n"
                << std::flush;
      return;
    }
    if (done < total && now - last_ < 0.2) return;
    last_ = now;
    const int width = 30, fill = total > 0 ? width * done / total : width;
    std::cerr << "\r" << label_ << " [" << std::string(static_cast<std::size_t>(fill), '#')
              << std::string(static_cast<std::size_t>(width - fill), '.') << "] " << percent << "% " << fmt(now, 3)
              << " s" << remaining(done, total, now) << (done == total ? "\n" : "") << std::flush;
  }

 private:
  // The time left at the rate so far (the share done per second since the start), once 2 % is done.
  static std::string remaining(int done, int total, double now) {
    const double f = static_cast<double>(done) / std::max(total, 1);
    if (f < 0.02 || f >= 1.0) return "";
    return ", ~" + fmt(now * (1.0 - f) / f, 2) + " s left";
  }
  std::string label_;
  bool quiet_, tty_;
  Clock::time_point t0_;
  double last_ = -1.0;
  int last_tenth_ = -1;
};

void run(const Options& o) {
  const auto t_start = Clock::now();
  if (o.dump) {
    std::cout << scene::default_scene_json();
    return;
  }
  (void)api::render_mode_names().parse(o.mode, "render", "mode");
  const render::ColorModel spectral_model = api::spectral_model(o.model, "render");

  // Outputs, checked before any work so an existing file is not found out after the render.
  std::string exr = o.out;
  if (exr.empty())
    exr = o.scene.empty() ? "spectrad-default.exr" : std::filesystem::path(o.scene).stem().string() + ".exr";
  if (std::filesystem::path(exr).extension() != ".exr") throw InputError({"-o", 0, exr}, "the output must end in .exr");
  const std::string stem = exr.substr(0, exr.size() - 4);
  const bool both = o.mode == "both";
  std::vector<std::string> outputs{exr};
  if (!o.no_png) {
    outputs.push_back(stem + (both ? "-compare.png" : ".png"));
    if (both) {
      outputs.push_back(stem + "-deltaE.png");
      outputs.push_back(stem + "-significant.png");
    }
  }
  outputs.push_back(stem + "-summary.json");
  for (const auto& p : outputs)
    if (!o.force && std::filesystem::exists(p)) throw InputError({"-o", 0, p}, "exists; pass --force to replace it");

  const auto t_load = Clock::now();
  const auto given = [](const std::string& s) { return s.empty() ? std::nullopt : std::optional<std::string>(s); };
  const scene::SceneOverrides ov =
      api::scene_overrides(given(o.observer), given(o.space), given(o.upsampling), given(o.extrapolate), "render");
  scene::Scene sc = o.scene.empty() ? scene::default_scene(ov) : scene::load_scene(o.scene, ov);
  const double load_s = since(t_load);
  if (!o.size.empty()) api::apply_size(sc, o.size, "render");

  api::RenderSettings rs = o.rs;
  rs.density = render::parse_wavelength_density(o.density, "wavelength_density");
  rs.sampler = render::parse_sampler(o.sampler, "sampler");
  rs.dispersion = render::parse_dispersion(o.dispersion, "dispersion");
  render::RenderOptions ro = api::render_options(sc, rs);
  ro.cancel = &g_interrupted;

  ro.use_plan = !o.no_plan;
  std::optional<render::WavelengthChoice> choice;
  if (o.target_delta_e != 0.0) {
    if (o.rs.wavelengths > 0)
      throw InputError({"--target-delta-e", 0, "--wavelengths"}, "give either --wavelengths or --target-delta-e");
    choice = render::choose_wavelength_count(sc, ro, o.target_delta_e);
    ro.wavelengths = choice->wavelengths;
  }
  if (!(o.delta_e_scale >= 0.0) || !std::isfinite(o.delta_e_scale))
    throw InputError({"--delta-e-scale", 0, fmt(o.delta_e_scale)}, "must be a positive number");
  render::AdaptiveOptions ad;
  // Adaptive with --target-noise, or by the scene's render.target_noise when both models run
  // and no --spp was given.
  const bool by_scene = o.target_noise == 0.0 && o.rs.spp == 0 && both && sc.defaults.target_noise > 0.0;
  const bool adaptive = o.target_noise != 0.0 || by_scene;
  if (adaptive) {
    if (!both)
      throw InputError({"--target-noise", 0, o.mode}, "needs --mode both (the noise of the models' difference)");
    if (o.rs.spp > 0) throw InputError({"--target-noise", 0, "--spp"}, "give either --spp or --target-noise");
    ad.target_noise = by_scene ? sc.defaults.target_noise : o.target_noise;
    ad.max_spp = o.max_spp > 0 ? o.max_spp : sc.defaults.max_spp;
    ad.pilot_spp = o.pilot_spp > 0 ? o.pilot_spp : 16;
    ad.min_spp = 16;
    ad.time_limit_s = o.time_limit >= 0.0 ? o.time_limit : sc.defaults.time_limit_s;
    render::check_adaptive_options(ad);  // its fields are the flags' names
  } else {
    for (const auto& [set, flag] : {std::pair{o.max_spp > 0, "--max-spp"}, std::pair{o.pilot_spp > 0, "--pilot-spp"},
                                    std::pair{o.time_limit >= 0.0, "--time-limit"}})
      if (set)
        throw InputError({flag, 0, "--target-noise"},
                         "applies to adaptive sampling only: give --target-noise (or a scene's render.target_noise "
                         "with --mode both and no --spp)");
  }
  if (o.plan) {
    // The plan alone (a dry run): what the render would skip, and why.
    const render::Plan p = render::make_plan(sc, ro.lambda_min, ro.lambda_max);
    if (o.common.json) {
      print_json(Json{{"scene", sc.source},
                      {"plan", p.notes},
                      {"shadow_rays", p.shadow_rays},
                      {"lambda_min", p.lambda_min},
                      {"lambda_max", p.lambda_max}});
    } else {
      std::cout << "plan for " << sc.source << ":\n";
      for (const auto& n : p.notes) std::cout << "  " << n << "\n";
    }
    return;
  }
  std::vector<std::pair<int, int>> probes;
  for (const auto& p : o.probes) {
    const auto v = parse_numbers(p, 2, "probe");
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
      throw InputError({"--probe", 0, p}, "pixel coordinates must be integers");
    const int x = static_cast<int>(v[0]), y = static_cast<int>(v[1]);
    if (x < 0 || y < 0 || x >= sc.camera.width || y >= sc.camera.height)
      throw InputError({"--probe", 0, p}, "outside the " + std::to_string(sc.camera.width) + "x" +
                                              std::to_string(sc.camera.height) + " image");
    probes.emplace_back(x, y);
  }

  g_interrupted = false;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  struct Restore {
    void (*i)(int);
    void (*t)(int);
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};

  // One render per colour model, each with its progress bar.
  auto render_model = [&](render::ColorModel m, int bins, const std::string& label) {
    render::RenderOptions mo = ro;
    mo.model = m;
    mo.spectral_bins = bins;
    Progress bar(label, o.quiet);
    mo.progress = [&bar](int d, int t) { bar(d, t); };
    return render::render(sc, mo);
  };
  std::optional<render::Image> spectral, rgb;
  std::optional<render::PairResult> pair;
  std::optional<render::AdaptiveOptions> adapt;
  if (adaptive) adapt = ad;
  if (both) {
    // Both models together, pixel by pixel (paired samples, render/adaptive.h).
    render::RenderOptions so = ro, rgbo = ro;
    so.model = spectral_model;
    so.spectral_bins = o.spectral_channels;
    rgbo.model = render::ColorModel::Rgb;
    Progress bar(std::string(render::to_string(spectral_model)) + "+rgb ", o.quiet);
    so.progress = [&bar](int d, int t) { bar(d, t); };
    if (adaptive && !o.quiet)
      std::cerr << "adaptive: a pilot of " << ad.pilot_spp << " spp, then each pixel to a noise of "
                << fmt(ad.target_noise) << "\n";
    pair = render::render_pair(sc, so, rgbo, adapt);
    spectral = std::move(pair->spectral);
    rgb = std::move(pair->rgb);
  } else if (o.mode == "spectral") {
    spectral = render_model(spectral_model, o.spectral_channels, std::string(render::to_string(spectral_model)) + " ");
  } else {
    rgb = render_model(render::ColorModel::Rgb, 0, "rgb      ");
  }
  const auto t_cmp = Clock::now();
  const std::vector<int> ids = render::object_ids(sc);
  std::optional<render::Comparison> cmp;
  if (spectral && rgb) cmp = render::compare(sc, *spectral, *rgb, ids, pair ? &pair->cross : nullptr);
  const XYZ white = cmp ? cmp->white : render::scene_white(sc, spectral ? *spectral : *rgb, &ids);
  const double cmp_s = since(t_cmp);

  // Probes: the spectral radiance at 5 nm, and the pixel's values in both renders.
  Json probes_json = Json::array();
  std::vector<double> nm;
  for (double l = ro.lambda_min; l <= ro.lambda_max + 1e-9; l += 5.0) nm.push_back(l);
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(sc.space).inverse();
  for (const auto& [x, y] : probes) {
    const std::size_t i = static_cast<std::size_t>(y) * sc.camera.width + x;
    Json p{{"x", x}, {"y", y}};
    p["radiance"] =
        Json{{"unit", "W m^-2 sr^-1 nm^-1"}, {"nm", nm}, {"values", render::probe_spectrum(sc, x, y, nm, ro)}};
    if (spectral) {
      p["XYZ"] = xyz_json(spectral->xyz[i]);
      p["rgb_spectral"] = vec_json(Ninv * Eigen::Vector3d(spectral->xyz[i].X, spectral->xyz[i].Y, spectral->xyz[i].Z));
    }
    if (rgb) {
      p["XYZ_rgb"] = xyz_json(rgb->xyz[i]);
      p["rgb_rgb"] = vec_json(rgb->rgb[i]);
    }
    if (cmp) p["delta_e2000"] = cmp->delta_e2000[i];
    const int id = ids[i];
    p["object"] = id >= 0 ? sc.objects[static_cast<std::size_t>(id)].name : "background";
    probes_json.push_back(p);
  }

  // Outputs.
  const auto t_write = Clock::now();
  const OcioPipeline ocio = pipeline_from_environment();
  std::map<std::string, std::string> attrs{
      {"spectrad.scene", sc.source},
      {"spectrad.observer", observer(sc.observer).name},
      {"spectrad.workingSpace", to_string(sc.space)},
      {"spectrad.upsampling", to_string(sc.upsampling)},
      {"spectrad.spectralModel", render::to_string(spectral_model)},
      {"spectrad.wavelengthSampling", render::describe_wavelength_sampling(spectral_model, ro)},
      {"spectrad.spp", adapt ? "adaptive to an RMS Delta E2000 noise of " + fmt(ad.target_noise) +
                                   " per pixel (channels spp.spectral, spp.rgb)"
                             : std::to_string(ro.spp)},
      {"spectrad.bounces", std::to_string(ro.bounces)},
      {"spectrad.units", "absolute: Y in cd m^-2 (K_m = 683 lm/W)"},
      {"spectrad.rgbModel", rgb_model_definition(sc.space)},
      {"spectrad.deltaEWhite", fmt(white.X, 9) + " " + fmt(white.Y, 9) + " " + fmt(white.Z, 9)},
      {"spectrad.ocioConfig", ocio.origin()}};
  // A signal during the writes stops before the next file: each file is atomic (temporary +
  // rename), so every output is either complete and new, or the previous one, or absent.
  std::vector<std::string> written;
  auto before_write = [&](const std::string& next) {
    if (!g_interrupted) return;
    std::string done;
    for (const auto& w : written) done += (done.empty() ? "" : ", ") + w;
    throw render::Cancelled("interrupted before writing " + next +
                            (done.empty() ? "; no output was written" : "; complete: " + done));
  };
  before_write(exr);
  io::write_exr(exr,
                render::make_exr(sc, spectral ? &*spectral : nullptr, rgb ? &*rgb : nullptr, cmp ? &*cmp : nullptr,
                                 ocio, attrs, ro.lambda_min, ro.lambda_max),
                true);
  written.push_back(exr);
  if (!o.no_png) {
    const int w = sc.camera.width, h = sc.camera.height;
    if (both) {
      const auto a = render::display_image(spectral->xyz, w, h, white, ocio);
      const auto b = render::display_image(rgb->xyz, w, h, white, ocio);
      const auto sb = render::side_by_side(a, b, "SPECTRAL", "RGB");
      before_write(outputs[1]);
      io::write_png(outputs[1], sb.width, sb.height, sb.rgb, true);
      written.push_back(outputs[1]);
      render::DeltaEMapStyle style;
      style.scale_max = o.delta_e_scale;
      const auto m = render::delta_e_map(cmp->delta_e2000, w, h, style);
      before_write(outputs[2]);
      io::write_png(outputs[2], m.width, m.height, m.rgb, true);
      written.push_back(outputs[2]);
      // Significant divergence only: the pixels that pass the false-discovery-rate rule.
      const std::vector<std::uint8_t> none(cmp->delta_e2000.size(), 0);
      style.mask = cmp->significance ? &cmp->significance->map : &none;
      style.title = "SIGNIFICANT DIVERGENCE (FDR 5 %)";
      const auto ms = render::delta_e_map(cmp->delta_e2000, w, h, style);
      before_write(outputs[3]);
      io::write_png(outputs[3], ms.width, ms.height, ms.rgb, true);
      written.push_back(outputs[3]);
    } else {
      const auto a = render::display_image((spectral ? *spectral : *rgb).xyz, w, h, white, ocio);
      before_write(outputs[1]);
      io::write_png(outputs[1], a.width, a.height, a.rgb, true);
      written.push_back(outputs[1]);
    }
  }

  Json j;
  j["scene"] = sc.source;
  j["width"] = sc.camera.width;
  j["height"] = sc.camera.height;
  j["mode"] = o.mode;
  j["spectral_model"] = render::to_string(spectral_model);
  j["spp"] = adapt ? Json(nullptr) : Json(ro.spp);
  j["wavelengths"] = ro.wavelengths;
  j["wavelength_density"] = render::to_string(ro.density);
  j["sampler"] = render::to_string(ro.sampler);
  j["dispersion"] = render::to_string(ro.dispersion);
  j["split_children"] = ro.split_children;
  j["bounces"] = ro.bounces;
  j["seed"] = ro.seed;
  j["threads"] = spectral ? spectral->threads_used : rgb->threads_used;
  j["observer"] = observer(sc.observer).name;
  j["space"] = to_string(sc.space);
  j["upsampling"] = to_string(sc.upsampling);
  j["rgb_model"] = rgb_model_definition(sc.space);
  j["white"] = Json{{"XYZ", xyz_json(white)}, {"source", cmp ? cmp->white_source : "scene white"}};
  if (cmp) {
    j["delta_e2000"] = stats_json(cmp->stats);
    Json rows = Json::array();
    for (const auto& r : cmp->per_material) {
      Json x = stats_json(r.stats);
      x["material"] = r.material;
      x["pixels"] = r.stats.pixels;
      x["delta_e2000_of_mean"] = r.delta_e2000_of_mean;
      if (cmp->noise) {
        x["delta_e2000_of_mean_se"] = r.se;
        x["delta_e2000_of_mean_ci95"] = Json::array({r.ci_low, r.ci_high});
        x["delta_e2000_of_mean_z"] = r.z;
        x["noise_share"] = r.noise_share;
      }
      rows.push_back(x);
    }
    j["per_material"] = rows;
    if (cmp->noise) {
      Json nj{{"spectral", stats_json(cmp->noise->spectral)},
              {"rgb", stats_json(cmp->noise->rgb)},
              {"combined", stats_json(cmp->noise->combined)},
              {"share", cmp->noise->share}};
      if (adapt) {
        long long above = 0;
        for (float v : cmp->noise_map) above += static_cast<double>(v) > ad.target_noise;
        nj["target"] = ad.target_noise;
        nj["frac_above_target"] = static_cast<double>(above) / static_cast<double>(cmp->noise_map.size());
      }
      j["noise_delta_e2000"] = nj;
    }
    if (cmp->significance) {
      const auto& g = *cmp->significance;
      j["significance"] = Json{{"alpha", g.alpha},
                               {"frac_pixels_at_alpha", g.frac_at_alpha},
                               {"fdr_q", g.fdr_q},
                               {"p_threshold", g.p_threshold},
                               {"significant_pixels", g.significant},
                               {"frac_significant", static_cast<double>(g.significant) /
                                                        static_cast<double>(std::max<std::size_t>(1, g.map.size()))}};
    }
  }
  if (adapt) {
    auto spp_json = [](const render::Image& im) {
      double sum = 0;
      int mx = 0;
      for (int v : im.spp_map) {
        sum += v;
        mx = std::max(mx, v);
      }
      return Json{{"mean", sum / static_cast<double>(std::max<std::size_t>(1, im.spp_map.size()))}, {"max", mx}};
    };
    j["adaptive"] = Json{{"target_noise", ad.target_noise},
                         {"pilot_spp", ad.pilot_spp},
                         {"min_spp", ad.min_spp},
                         {"max_spp", ad.max_spp},
                         {"time_limit_s", ad.time_limit_s},
                         {"spp", Json{{"spectral", spp_json(*spectral)}, {"rgb", spp_json(*rgb)}}},
                         {"pixels_at_max_spp", pair->pixels_at_max},
                         {"pixels_at_time_limit", pair->pixels_at_time_limit},
                         {"rounds", pair->rounds},
                         {"pilot_s", pair->pilot_seconds},
                         {"main_s", pair->main_seconds}};
  }
  Json ups = Json::array();
  for (const auto& m : sc.materials)
    for (const auto& [name, p] : m.params)
      if (p.upsample_delta_e2000 >= 0.0)
        ups.push_back(Json{{"material", m.name},
                           {"param", name},
                           {"input", p.description},
                           {"round_trip_delta_e2000", p.upsample_delta_e2000}});
  j["upsampling_round_trip"] = ups;
  j["outputs"] = outputs;
  Json timing{{"load", load_s}};
  double render_s = 0.0;
  if (spectral) {
    timing["render_spectral"] = spectral->seconds;
    render_s += spectral->seconds;
  }
  if (rgb) {
    timing["render_rgb"] = rgb->seconds;
    render_s += rgb->seconds;
  }
  timing["render"] = render_s;
  timing["compare"] = cmp_s;
  render::Counters total;
  if (spectral) total += spectral->counters;
  if (rgb) total += rgb->counters;
  j["samples"] = total.samples;
  j["rays"] = total.rays;
  j["counters"] = Json{{"nan", total.nan}, {"inf", total.inf}, {"zero_pdf", total.zero_pdf}};
  j["probes"] = probes_json;
  j["plan"] = (spectral ? spectral->plan : rgb->plan);
  if (choice) {
    Json tried = Json::array();
    for (const auto& [n, de] : choice->tried) tried.push_back(Json{{"wavelengths", n}, {"delta_e2000", de}});
    j["wavelength_choice"] = Json{{"target_delta_e", choice->target_delta_e},
                                  {"wavelengths", choice->wavelengths},
                                  {"predicted_delta_e", choice->predicted_delta_e},
                                  {"tried", tried}};
  }
  timing["write"] = since(t_write);
  timing["total"] = since(t_start);
  j["timing_s"] = timing;
  require_finite(j);
  before_write(outputs.back());
  write_file_atomically(outputs.back(), j.dump(1) + "\n", true);

  if (o.common.json) {
    print_json(j);
    return;
  }
  std::cout << "scene: " << sc.source << "  " << sc.camera.width << "x" << sc.camera.height << ", "
            << (adapt ? "adaptive" : std::to_string(ro.spp)) << " spp, " << ro.bounces << " bounces, "
            << render::to_string(spectral_model) << " with " << ro.wavelengths << " wavelengths, "
            << to_string(sc.space) << ", " << observer(sc.observer).name << "\n";
  if (cmp) {
    const auto& s = cmp->stats;
    std::cout << "RGB vs spectral, CIEDE2000 (white: " << cmp->white_source << ")\n";
    // What is systematic first: the materials' mean colours, where the noise averages out.
    std::cout << "  systematic, per material (Delta E of the mean colours"
              << (cmp->noise ? ", 95 % interval, z = significance in sigmas" : "") << "):\n";
    for (const auto& r : cmp->per_material) {
      std::string name = r.material;
      name.resize(std::max<std::size_t>(name.size(), 18), ' ');
      std::cout << "    " << name << " " << fmt(r.delta_e2000_of_mean, 3);
      if (cmp->noise) std::cout << "  [" << fmt(r.ci_low, 3) << ", " << fmt(r.ci_high, 3) << "]  z " << fmt(r.z, 3);
      std::cout << "  (" << r.stats.pixels << " px)\n";
    }
    std::cout << "  per pixel: mean " << fmt(s.mean, 4) << "  p95 " << fmt(s.p95, 4) << "  max " << fmt(s.max, 4)
              << "  >1: " << fmt(100 * s.frac_gt_1, 3) << " %  >2.3: " << fmt(100 * s.frac_gt_2_3, 3) << " %\n";
    if (cmp->noise)
      std::cout << "  noise (RMS Delta E of the difference): mean " << fmt(cmp->noise->combined.mean, 4) << "  p95 "
                << fmt(cmp->noise->combined.p95, 4) << " (spectral " << fmt(cmp->noise->spectral.mean, 3) << ", rgb "
                << fmt(cmp->noise->rgb.mean, 3) << "); noise share of the per-pixel Delta E^2 "
                << fmt(100 * cmp->noise->share, 3) << " %\n";
    if (cmp->significance)
      std::cout << "  significant pixels (false-discovery rate 5 %): " << cmp->significance->significant << " of "
                << cmp->significance->map.size() << "\n";
    if (adapt && j.contains("noise_delta_e2000")) {
      const Json& a = j["adaptive"];
      std::cout << "  adaptive: target noise " << fmt(ad.target_noise) << ", "
                << fmt(100 * j["noise_delta_e2000"]["frac_above_target"].get<double>(), 3)
                << " % of pixels above it; spp spectral mean " << fmt(a["spp"]["spectral"]["mean"].get<double>(), 4)
                << " max " << a["spp"]["spectral"]["max"] << ", rgb mean "
                << fmt(a["spp"]["rgb"]["mean"].get<double>(), 4) << " max " << a["spp"]["rgb"]["max"] << "; at max spp "
                << pair->pixels_at_max << ", at time limit " << pair->pixels_at_time_limit << " px\n";
    }
  }
  for (const auto& p : probes_json)
    std::cout << "probe (" << p["x"] << ", " << p["y"] << ") " << p["object"].get<std::string>() << ": "
              << (p.contains("XYZ") ? "XYZ " + p["XYZ"].dump() : std::string())
              << (p.contains("rgb_rgb") ? "  rgb " + p["rgb_rgb"].dump() : std::string()) << "\n";
  std::cout << "timing: render " << fmt(render_s, 3) << " s, total " << fmt(since(t_start), 3) << " s; counters: nan "
            << total.nan << ", inf " << total.inf << ", zero_pdf " << total.zero_pdf << "\n";
  std::cout << "wrote:";
  for (const auto& p : outputs) std::cout << " " << p;
  std::cout << "\n";
}

}  // namespace

void register_render(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "render", "Render a scene spectrally and with the RGB model; EXR, PNG previews, Delta E summary");
  cmd->add_option("scene", o->scene, "Scene JSON (docs/scene-format.md); none = the built-in default scene");
  cmd->add_option("-o,--output", o->out,
                  "EXR output (default spectrad-default.exr, or <scene>.exr); PNGs and the summary go beside it");
  cmd->add_option("--mode", o->mode, "both | spectral | rgb")->capture_default_str();
  cmd->add_option("--model", o->model, "The spectral side: spectral (hero wavelengths) | bands")->capture_default_str();
  cmd->add_option(
      "--target-delta-e", o->target_delta_e,
      "Choose the hero-wavelength count so the wavelength sampling's colour error is at most this (CIEDE2000)");
  cmd->add_option("--wavelength-density", o->density, "Hero-wavelength density: scene (emission x CMF) | visible")
      ->capture_default_str();
  cmd->add_option("--sampler", o->sampler,
                  "Camera-sample numbers: sobol (Owen-scrambled, per pixel) | zsobol (one sequence over the image "
                  "in Morton order: blue-noise error) | independent (i.i.d. SplitMix64)")
      ->capture_default_str();
  cmd->add_option("--dispersion", o->dispersion,
                  "At dispersive glass: split (a path per wavelength) | terminate (keep the hero wavelength)")
      ->capture_default_str();
  cmd->add_option("--split-children", o->rs.split_children,
                  "Split: at most this many paths at a dispersive surface; with more wavelengths, one per group of "
                  "adjacent wavelengths, drawn in the group")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--observer", o->observer, "cie1931-2 | cie1964-10 | cie2015-2 | cie2015-10 (overrides the scene's)");
  cmd->add_option("--space", o->space,
                  "RGB working space: lin_rec709 | acescg | lin_rec2020 | lin_p3d65 (overrides the scene's)");
  cmd->add_option("--upsampling", o->upsampling,
                  "RGB inputs -> spectra: smits1999 | jakob-hanika2019 (overrides the scene's)");
  cmd->add_option("--extrapolate", o->extrapolate,
                  "Spectra from files that do not cover 360-830 nm: error | nearest (carry the end values outwards, "
                  "CIE 15:2004 Sec. 7.2.2.1; overrides the scene's color.extrapolate)");
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT: override the camera's resolution (same field of view)");
  // Explicit values are checked here: 0 and negatives mean "unset" inside, never silently.
  cmd->add_option("--spp", o->rs.spp, "Samples per pixel (default: the scene's)")->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--wavelengths", o->rs.wavelengths,
                  "Hero wavelengths per sample, or the band count (default: the scene's)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--bounces", o->rs.bounces,
                  "Indirect bounces (0 = direct light only, one reflection; default: the scene's)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--seed", o->rs.seed, "Random seed (default: the scene's)");
  cmd->add_option("--threads", o->rs.threads, "Worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--lambda-min", o->rs.lambda_min, "Shortest wavelength [nm]")->capture_default_str();
  cmd->add_option("--lambda-max", o->rs.lambda_max, "Longest wavelength [nm]")->capture_default_str();
  cmd->add_option("--spectral-channels", o->spectral_channels,
                  "Also write this many S0.<lambda>nm channels (Fichet et al. 2021 spectral EXR layout)");
  cmd->add_option("--probe", o->probes,
                  "X,Y: print the pixel's spectral radiance, XYZ and both RGB results (repeatable)");
  cmd->add_option("--target-noise", o->target_noise,
                  "Adaptive sampling: sample each pixel until the noise of its RGB-vs-spectral Delta E2000 is at "
                  "most this (RMS; render/adaptive.h)");
  cmd->add_option("--max-spp", o->max_spp,
                  "Adaptive: the most samples per pixel and model (>= 16; default the scene's max_spp, 4096)")
      ->check(CLI::Range(16, 1 << 20));
  cmd->add_option("--pilot-spp", o->pilot_spp, "Adaptive: the pilot's samples per pixel and model (default 16)")
      ->check(CLI::Range(4, 1 << 16));
  cmd->add_option("--time-limit", o->time_limit,
                  "Adaptive: stop adding samples after this many seconds (0 = none; default the scene's time_limit_s)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--delta-e-scale", o->delta_e_scale,
                  "The Delta E map's full scale (default 10, fixed so maps compare between runs)");
  cmd->add_flag("--no-png", o->no_png, "Do not write the PNG previews");
  cmd->add_flag("--plan", o->plan, "Print what the render would skip and why (render/plan.h), and exit");
  cmd->add_flag("--no-plan", o->no_plan, "Do the full computation (no skipped work), for comparisons");
  cmd->add_flag("--force", o->force, "Replace existing outputs");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->add_flag("--print-default-scene", o->dump, "Print the built-in default scene's JSON and exit");
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
