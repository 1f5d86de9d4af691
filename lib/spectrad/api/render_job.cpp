#include "spectrad/api/render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "spectrad/api/detail/bispectral_report.h"
#include "spectrad/api/detail/comparison_report.h"
#include "spectrad/api/detail/import_report.h"
#include "spectrad/api/detail/render_steps.h"
#include "spectrad/api/shard_jobs.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/png.h"
#include "spectrad/io/text.h"
#include "spectrad/render/output.h"
#include "spectrad/render/plan.h"
#include "spectrad/render/preview.h"
#include "spectrad/render/renderer.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api {
namespace {

constexpr const char* kJob = "render";
constexpr double kMaxSpp = 1 << 20;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ParamSpec number(const char* name, const char* unit, const char* help, Range r, std::optional<double> d = {}) {
  ParamSpec p = param(name, Kind::Number, unit, help);
  p.range = r;
  if (d) p.default_value = *d;
  return p;
}

ParamSpec whole(const char* name, const char* help, Range r, std::optional<double> d = {}, bool budget = false) {
  ParamSpec p = number(name, "1", help, r, d);
  p.integer = true;
  p.budget = budget;
  return p;
}

const ParamSpec& spec(std::string_view name) { return find_param(render_params(), name); }

[[noreturn]] void refuse(const char* field, const std::string& why) { throw InputError({kJob, 0, field}, why); }

// The request's fields against the parameters' specs: a C++ caller is held to the same rules as
// the front ends (the 0 and -1 of RenderSettings mean "the scene's").
void validate(const RenderRequest& q) {
  const RenderSettings& s = q.settings;
  if (q.scene && q.scene_json) refuse("scene_json", "give a scene file or `scene_json`, not both");
  if (q.scene) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*q.scene, ec)) refuse("scene", "'" + *q.scene + "': no such file");
  }
  if (q.model == render::ColorModel::Rgb) refuse("model", "the spectral side is spectral or bands");
  if (s.spp != 0) check_integer(spec("spp"), s.spp, kJob);
  if (s.wavelengths != 0) check_integer(spec("wavelengths"), s.wavelengths, kJob);
  if (s.bounces != -1) check_integer(spec("bounces"), s.bounces, kJob);
  if (s.seed != -1) check_integer(spec("seed"), static_cast<double>(s.seed), kJob);
  check_integer(spec("threads"), s.threads, kJob);
  check_integer(spec("split_children"), s.split_children, kJob);
  check_number(spec("lambda_min"), s.lambda_min, kJob);
  check_number(spec("lambda_max"), s.lambda_max, kJob);
  if (!(s.lambda_min < s.lambda_max)) refuse("lambda_max", "must be longer than `lambda_min`");
  check_integer(spec("spectral_channels"), q.spectral_channels, kJob);
  for (const auto& [v, field] :
       {std::pair{q.target_delta_e, "target_delta_e"}, std::pair{q.target_noise, "target_noise"}})
    if (v && check_number(spec(field), *v, kJob) == 0.0) refuse(field, "must be > 0 (or not given)");
  if (q.max_spp) check_integer(spec("max_spp"), *q.max_spp, kJob);
  if (q.pilot_spp) check_integer(spec("pilot_spp"), *q.pilot_spp, kJob);
  if (q.time_limit_s) check_number(spec("time_limit"), *q.time_limit_s, kJob);
  if (q.target_delta_e && s.wavelengths > 0) refuse("target_delta_e", "give either `wavelengths` or `target_delta_e`");
  for (const auto& p : q.probes) check_numbers(spec("probe"), {double(p[0]), double(p[1])}, kJob);
}

// Adaptive sampling: by target_noise, or by the scene's render.target_noise when both models run
// and no spp is given.
std::optional<render::AdaptiveOptions> adaptive_options(const RenderRequest& q, const scene::Scene& sc) {
  const bool both = q.mode == RenderMode::Both;
  const bool by_scene = !q.target_noise && q.settings.spp == 0 && both && sc.defaults.target_noise > 0.0;
  if (!q.target_noise && !by_scene) {
    for (const auto& [set, field] :
         {std::pair{q.max_spp.has_value(), "max_spp"}, std::pair{q.pilot_spp.has_value(), "pilot_spp"},
          std::pair{q.time_limit_s.has_value(), "time_limit"}})
      if (set)
        refuse(field,
               "applies to adaptive sampling only: give `target_noise` (or a scene's render.target_noise with "
               "`mode` both and no `spp`)");
    return std::nullopt;
  }
  if (!both) refuse("target_noise", "needs `mode` both (the noise of the models' difference)");
  if (q.settings.spp > 0) refuse("target_noise", "give either `spp` or `target_noise`");
  render::AdaptiveOptions ad;
  ad.target_noise = by_scene ? sc.defaults.target_noise : *q.target_noise;
  ad.max_spp = q.max_spp.value_or(sc.defaults.max_spp);
  ad.pilot_spp = q.pilot_spp.value_or(16);
  ad.min_spp = 16;
  ad.time_limit_s = q.time_limit_s.value_or(sc.defaults.time_limit_s);
  render::check_adaptive_options(ad);
  return ad;
}

}  // namespace

const std::vector<ParamSpec>& render_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec scene = param("scene", Kind::Text, "",
                            "a scene file: spectrad JSON (docs/scene-format.md), pbrt-v4 .pbrt or Mitsuba 3 .xml "
                            "(docs/scene-import.md); none: the built-in default");
    scene.positional = true;
    ParamSpec output = param("output", Kind::Text, "",
                             "the EXR (default spectrad-default.exr, or <scene>.exr); the PNGs and the summary go "
                             "beside it");
    output.short_name = 'o';
    ParamSpec probe = param("probe", Kind::Points, "",
                            "x,y: a pixel whose spectral radiance, XYZ and both models' RGB the report gives "
                            "(repeatable)");
    probe.count = 2;
    probe.integer = true;
    probe.range = Range::non_negative();
    auto flag = [](const char* name, const char* help) { return param(name, Kind::Flag, "", help); };
    // The spectral side's model: the colour models but rgb (the other side).
    ParamSpec model =
        choice_param("model", render::color_model_names(), "the spectral side", render::ColorModel::Spectral);
    model.choices.erase(std::remove(model.choices.begin(), model.choices.end(), "rgb"), model.choices.end());
    return std::vector<ParamSpec>{
        scene,
        param("scene_json", Kind::Text, "", "the scene itself as JSON text, instead of a file"),
        output,
        choice_param("mode", render_mode_names(), "what is rendered", RenderMode::Both),
        model,
        param("size", Kind::Text, "", "WIDTHxHEIGHT: the camera's resolution (the same field of view)"),
        whole("spp", "samples per pixel (default: the scene's)", Range::closed(1, kMaxSpp), {}, true),
        whole("wavelengths", "hero wavelengths per sample, or the band count (default: the scene's)",
              Range::closed(1, 1000)),
        whole("bounces", "indirect bounces (0: direct light only; default: the scene's)", Range::closed(0, 1000)),
        whole("seed", "random seed (default: the scene's)", Range::closed(0, kMaxExactInteger)),
        whole("threads", "worker threads (0: all cores)", Range::closed(0, 4096), 0.0),
        number("lambda_min", "nm", "the shortest wavelength", Range::closed(300, 900), kVisibleMinNm),
        number("lambda_max", "nm", "the longest wavelength", Range::closed(300, 900), kVisibleMaxNm),
        choice_param("wavelength_density", render::wavelength_density_names(), "the hero wavelengths' density",
                     render::WavelengthDensity::Scene),
        choice_param("sampler", render::sampler_names(), "the camera samples' numbers", numeric::SamplerKind::Sobol),
        choice_param("dispersion", render::dispersion_names(), "at dispersive glass", render::Dispersion::Split),
        choice_param("fluorescence", render::dispersion_names(),
                     "at a fluorescent surface: a path per wavelength (split) or one wavelength (terminate)",
                     render::Dispersion::Terminate),
        whole("split_children",
              "split: at most this many paths at a dispersive surface (with more wavelengths, one per group of "
              "adjacent wavelengths)",
              Range::closed(1, 1000), 8.0),
        choice_param(
            "direct_colour", render::direct_colour_names(),
            "the spectral model's direct light at the first two vertices: exact (integrated over wavelength "
            "where the surface is Lambertian and the light of one colour) or sampled (at the hero wavelengths)",
            render::DirectColour::Exact),
        choice_param("observer", observer_names().info(), "the colour-matching functions (overrides the scene's)", ""),
        choice_param("space", rgb_space_names().info(), "the RGB working space (overrides the scene's)", ""),
        choice_param("upsampling", upsample_method_names().info(), "RGB inputs to spectra (overrides the scene's)", ""),
        choice_param("extrapolate", file_extrapolation_names().info(),
                     "spectra from files that do not cover 360-830 nm (overrides the scene's color.extrapolate)", ""),
        whole("spectral_channels", "also write this many S0.<lambda>nm channels (Fichet et al. 2021's layout)",
              Range::closed(0, 1000), 0.0),
        probe,
        number("target_delta_e", "1",
               "choose the hero-wavelength count so that the wavelength sampling's colour error (CIEDE2000) is at "
               "most this (0: not given)",
               Range::non_negative()),
        number("target_noise", "1",
               "adaptive sampling: each pixel until the RMS noise of its Delta E 2000 is at most this (0: not given)",
               Range::non_negative()),
        whole("max_spp", "adaptive: the most samples per pixel and model (default: the scene's max_spp)",
              Range::closed(16, kMaxSpp), {}, true),
        whole("pilot_spp", "adaptive: the pilot's samples per pixel and model (default 16)", Range::closed(4, 1 << 16),
              {}, true),
        number("time_limit", "s", "adaptive: stop adding samples after this long (0: no limit; default the scene's)",
               Range::non_negative()),
        number("delta_e_scale", "1", "the Delta E maps' full scale (0: the fixed default, 10)", Range::non_negative(),
               0.0),
        flag("no_png", "do not write the PNG previews"),
        flag("lenient", "an imported scene (.pbrt): render without what the import does not support, listed"),
        flag("plan", "report what the render would skip and why (render/plan.h), and render nothing"),
        flag("no_plan", "do the full computation (no skipped work), for comparisons"),
        flag("force", "replace existing outputs"),
        param("ocio_config", Kind::Text, "",
              "an OpenColorIO config for the previews (default: the built-in; the command line reads $OCIO)"),
        param("shard", Kind::Text, "",
              "K/N: render shard K of N (from 0) of every pixel's samples into a part file for `merge` "
              "(default output <scene>-part-K-of-N.exr)"),
        flag("pilot",
             "adaptive: run the pilot only and write its per-pixel counts (default <scene>-pilot.exr) for the "
             "shards' `sample_plan`"),
        param("sample_plan", Kind::Text, "",
              "adaptive with `shard`: the pilot's plan (a render with `pilot` writes it)"),
    };
  }();
  return p;
}

RenderRequest render_request(const Bound& b) {
  RenderRequest q;
  q.scene = b.text("scene");
  q.scene_json = b.text("scene_json");
  q.overrides =
      scene_overrides(b.choice("observer"), b.choice("space"), b.choice("upsampling"), b.choice("extrapolate"), kJob);
  q.overrides.lenient = b.flag("lenient");
  q.size = b.text("size");
  q.mode = render_mode_names().parse(*b.choice("mode"), kJob, "mode");
  q.model = spectral_model(*b.choice("model"), kJob);
  RenderSettings& s = q.settings;
  const auto integer = [&](const char* name) { return b.integer(name); };
  const auto number = [&](const char* name) -> std::optional<double> {
    const std::optional<double> v = b.number(name);
    if (v) check_number(spec(name), *v, kJob);
    return v;
  };
  s.spp = static_cast<int>(integer("spp").value_or(0));
  s.wavelengths = static_cast<int>(integer("wavelengths").value_or(0));
  s.bounces = static_cast<int>(integer("bounces").value_or(-1));
  s.seed = integer("seed").value_or(-1);
  s.threads = static_cast<int>(*integer("threads"));
  s.lambda_min = *number("lambda_min");
  s.lambda_max = *number("lambda_max");
  s.density = render::wavelength_density_names().parse(*b.choice("wavelength_density"), kJob, "wavelength_density");
  s.sampler = render::sampler_names().parse(*b.choice("sampler"), kJob, "sampler");
  s.dispersion = render::dispersion_names().parse(*b.choice("dispersion"), kJob, "dispersion");
  s.fluorescence = render::dispersion_names().parse(*b.choice("fluorescence"), kJob, "fluorescence");
  s.split_children = static_cast<int>(*integer("split_children"));
  s.direct_colour = render::direct_colour_names().parse(*b.choice("direct_colour"), kJob, "direct_colour");
  q.spectral_channels = static_cast<int>(*integer("spectral_channels"));
  // 0 is "not given" (as the command line has always read it).
  const auto positive = [&](const char* name) {
    const std::optional<double> v = number(name);
    return v && *v > 0.0 ? v : std::nullopt;
  };
  q.target_delta_e = positive("target_delta_e");
  q.target_noise = positive("target_noise");
  if (auto v = integer("max_spp")) q.max_spp = static_cast<int>(*v);
  if (auto v = integer("pilot_spp")) q.pilot_spp = static_cast<int>(*v);
  q.time_limit_s = number("time_limit");
  if (auto pts = b.points("probe"))
    for (const auto& p : *pts) q.probes.push_back({static_cast<int>(p[0]), static_cast<int>(p[1])});
  q.use_plan = !b.flag("no_plan");
  return q;
}

RenderOutputRequest render_output_request(const Bound& b) {
  RenderOutputRequest o;
  o.output = b.text("output");
  o.force = b.flag("force");
  o.png = !b.flag("no_png");
  o.delta_e_scale = check_number(spec("delta_e_scale"), *b.number("delta_e_scale"), kJob);
  o.ocio_config = b.text("ocio_config");
  return o;
}

scene::Scene request_scene(const RenderRequest& q) {
  scene::Scene sc = q.scene        ? scene::load_scene(*q.scene, q.overrides)
                    : q.scene_json ? scene::parse_scene(*q.scene_json, "scene_json",
                                                        std::filesystem::current_path().string(), q.overrides)
                                   : scene::default_scene(q.overrides);
  if (q.size) apply_size(sc, *q.size, kJob);
  return sc;
}

render::RenderOptions request_options(const RenderRequest& q, const scene::Scene& sc) {
  render::RenderOptions ro = render_options(sc, q.settings);
  ro.use_plan = q.use_plan;
  render::check_options(ro);
  return ro;
}

Report render_plan(const RenderRequest& q) {
  validate(q);
  const scene::Scene sc = request_scene(q);
  const render::RenderOptions ro = request_options(q, sc);
  const render::Plan p = render::make_plan(sc, ro.lambda_min, ro.lambda_max);
  return {{"scene", sc.source},
          {"plan", p.notes},
          {"shadow_rays", p.shadow_rays},
          {"lambda_min", p.lambda_min},
          {"lambda_max", p.lambda_max}};
}

namespace detail {

RenderResult prepare_render(const RenderRequest& q, RenderSteps& steps) {
  steps.start = Clock::now();
  validate(q);
  RenderResult r;
  r.scene = request_scene(q);
  steps.load_s = since(steps.start);
  const scene::Scene& sc = r.scene;
  r.options = request_options(q, sc);
  r.spectral_model = q.model;
  render::RenderOptions& ro = r.options;
  ro.cancel = steps.cancel;
  if (q.target_delta_e) {
    steps.choice = render::choose_wavelength_count(sc, ro, *q.target_delta_e);
    ro.wavelengths = steps.choice->wavelengths;
  }
  r.adaptive = adaptive_options(q, sc);
  for (const auto& [x, y] : q.probes)
    if (x >= sc.camera.width || y >= sc.camera.height)
      refuse("probe", std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                          std::to_string(sc.camera.width) + "x" + std::to_string(sc.camera.height) + " image");
  return r;
}

std::vector<render::RenderOptions> model_options(const RenderRequest& q, const RenderResult& r) {
  std::vector<render::RenderOptions> out;
  const render::RenderOptions& ro = r.options;
  if (q.mode == RenderMode::Both) {
    render::RenderOptions so = ro, rgbo = ro;
    so.model = q.model;
    so.spectral_bins = q.spectral_channels;
    rgbo.model = render::ColorModel::Rgb;
    out = {so, rgbo};
  } else {
    render::RenderOptions mo = ro;
    const bool rgb = q.mode == RenderMode::Rgb;
    mo.model = rgb ? render::ColorModel::Rgb : q.model;
    mo.spectral_bins = rgb ? 0 : q.spectral_channels;
    out = {mo};
  }
  return out;
}

std::function<void(int, int)> stage_progress(const RunContext& context, const std::string& stage) {
  if (!context.progress) return {};
  return [&context, stage](int d, int t) { context.progress(stage, d, t); };
}

std::string stage_name(const RenderRequest& q) {
  const std::string spectral_name = render::to_string(q.model);
  return q.mode == RenderMode::Both ? spectral_name + "+rgb" : q.mode == RenderMode::Rgb ? "rgb" : spectral_name;
}

}  // namespace detail

RenderResult render_scene(const RenderRequest& q, const RunContext& context, const std::function<void()>& ready) {
  detail::RenderSteps steps;
  steps.cancel = context.cancel;
  RenderResult r = detail::prepare_render(q, steps);
  if (ready) ready();
  std::vector<render::RenderOptions> models = detail::model_options(q, r);
  for (auto& m : models) m.cancel = context.cancel;
  models[0].progress = detail::stage_progress(context, detail::stage_name(q));
  std::optional<render::PairResult> pair;
  if (q.mode == RenderMode::Both) {
    // Both models together, pixel by pixel (paired samples, render/adaptive.h).
    if (r.adaptive && context.note)
      context.note("adaptive: a pilot of " + std::to_string(r.adaptive->pilot_spp) +
                   " spp, then each pixel to a noise of " + short_number(r.adaptive->target_noise));
    pair = render::render_pair(r.scene, models[0], models[1], r.adaptive);
    r.spectral = std::move(pair->spectral);
    r.rgb = std::move(pair->rgb);
  } else {
    (q.mode == RenderMode::Rgb ? r.rgb : r.spectral) = render::render(r.scene, models[0]);
  }
  detail::analyze_render(r, q, pair ? &*pair : nullptr, steps);
  detail::require_finite(r.report, "the render's report");
  return r;
}

std::vector<std::string> render_output_paths(const RenderRequest& q, const RenderOutputRequest& o) {
  const std::string exr = o.output       ? *o.output
                          : q.scene      ? std::filesystem::path(*q.scene).stem().string() + ".exr"
                          : q.scene_json ? std::string("spectrad-scene.exr")
                                         : std::string("spectrad-default.exr");
  if (std::filesystem::path(exr).extension() != ".exr") refuse("output", "'" + exr + "' must end in .exr");
  const std::string stem = exr.substr(0, exr.size() - 4);
  const bool both = q.mode == RenderMode::Both;
  std::vector<std::string> paths{exr};
  if (o.png) {
    paths.push_back(stem + (both ? "-compare.png" : ".png"));
    if (both) {
      paths.push_back(stem + "-deltaE.png");
      paths.push_back(stem + "-significant.png");
    }
  }
  paths.push_back(stem + "-summary.json");
  return paths;
}

void refuse_existing(const std::vector<std::string>& paths, bool force) {
  for (const auto& p : paths) {
    std::error_code ec;
    if (!force && std::filesystem::exists(p, ec)) refuse("output", "'" + p + "' exists (`force` replaces it)");
  }
}

void write_render_outputs(RenderResult& r, const RenderOutputRequest& o, const std::vector<std::string>& paths,
                          const RunContext& context) {
  const auto t_write = Clock::now();
  const scene::Scene& sc = r.scene;
  const render::RenderOptions& ro = r.options;
  const render::Image* spectral = r.spectral ? &*r.spectral : nullptr;
  const render::Image* rgb = r.rgb ? &*r.rgb : nullptr;
  const render::Comparison* cmp = r.comparison ? &*r.comparison : nullptr;
  const OcioPipeline ocio = o.ocio_config ? OcioPipeline::from_file(*o.ocio_config) : OcioPipeline::builtin();
  const render::ColorModel spectral_model = r.spectral_model;
  const std::map<std::string, std::string> attrs{
      {"spectrad.scene", sc.source},
      {"spectrad.observer", observer(sc.observer).name},
      {"spectrad.workingSpace", to_string(sc.space)},
      {"spectrad.upsampling", to_string(sc.upsampling)},
      {"spectrad.spectralModel", render::to_string(spectral_model)},
      {"spectrad.wavelengthSampling", render::describe_wavelength_sampling(spectral_model, ro)},
      {"spectrad.spp", r.adaptive
                           ? "adaptive to an RMS Delta E2000 noise of " + short_number(r.adaptive->target_noise) +
                                 " per pixel (channels spp.spectral, spp.rgb)"
                           : std::to_string(ro.spp)},
      {"spectrad.bounces", std::to_string(ro.bounces)},
      {"spectrad.units", "absolute: Y in cd m^-2 (K_m = 683 lm/W)"},
      {"spectrad.rgbModel", rgb_model_definition(sc.space)},
      {"spectrad.deltaEWhite",
       detail::digits9(r.white.X) + " " + detail::digits9(r.white.Y) + " " + detail::digits9(r.white.Z)},
      {"spectrad.ocioConfig", ocio.origin()}};
  // A cancellation during the writes stops before the next file: each file is atomic (a
  // temporary and a rename), so every output is either complete and new, the previous one, or absent.
  std::vector<std::string> written;
  auto before_write = [&](const std::string& next) {
    if (!context.cancel || !context.cancel->load()) return;
    std::string done;
    for (const auto& w : written) done += (done.empty() ? "" : ", ") + w;
    throw render::Cancelled("interrupted before writing " + next +
                            (done.empty() ? "; no output was written" : "; complete: " + done));
  };
  auto png = [&](const std::string& path, const render::Raster& im) {
    before_write(path);
    io::write_png(path, im.width, im.height, im.rgb, true);
    written.push_back(path);
  };
  before_write(paths[0]);
  io::write_exr(paths[0], render::make_exr(sc, spectral, rgb, cmp, ocio, attrs, ro.lambda_min, ro.lambda_max), true);
  written.push_back(paths[0]);
  if (o.png) {
    const int w = sc.camera.width, h = sc.camera.height;
    if (cmp) {
      const auto a = render::display_image(spectral->xyz, w, h, r.white, ocio);
      const auto b = render::display_image(rgb->xyz, w, h, r.white, ocio);
      png(paths[1], render::side_by_side(a, b, "SPECTRAL", "RGB"));
      render::DeltaEMapStyle style;
      style.scale_max = o.delta_e_scale;
      png(paths[2], render::delta_e_map(cmp->delta_e2000, w, h, style));
      // Significant divergence only: the pixels that pass the false-discovery-rate rule.
      const std::vector<std::uint8_t> none(cmp->delta_e2000.size(), 0);
      style.mask = cmp->significance ? &cmp->significance->map : &none;
      style.title = "SIGNIFICANT DIVERGENCE (FDR 5 %)";
      png(paths[3], render::delta_e_map(cmp->delta_e2000, w, h, style));
    } else {
      png(paths[1], render::display_image((spectral ? *spectral : *rgb).xyz, w, h, r.white, ocio));
    }
  }
  Report& j = r.report;
  j["outputs"] = paths;
  j["timing_s"]["write"] = since(t_write);
  j["timing_s"]["total"] = j["timing_s"]["total"].get<double>() + since(t_write);
  detail::require_finite(j, "the render's report");
  before_write(paths.back());
  io::write_file_atomically(
      paths.back(), [&](std::ostream& out) { out << j.dump(1) << "\n"; }, true);
}

Job make_render_job() {
  using P = std::vector<std::vector<double>>;
  Job job{kJob,
          "Render a scene spectrally and with the RGB model: EXR, PNG previews and the Delta E 2000 summary",
          render_params(),
          {},
          {{{"size", std::string("16x12")}, {"spp", 2.0}, {"no_png", true}},
           {{"size", std::string("12x8")}, {"spp", 2.0}, {"mode", std::string("spectral")}, {"probe", P{{3, 4}}}},
           {{"size", std::string("12x8")}, {"spp", 16.0}, {"mode", std::string("rgb")}, {"plan", true}},
           {{"size", std::string("8x6")}, {"target_noise", 3.0}, {"max_spp", 64.0}, {"pilot_spp", 16.0}}}};
  job.run_in_context = [](const Bound& b, const RunContext& context) {
    const RenderRequest q = render_request(b);
    if (b.flag("plan")) return render_plan(q);
    if (b.given("shard") || b.flag("pilot") || b.given("sample_plan")) return render_part(b, q, context);
    const RenderOutputRequest o = render_output_request(b);
    const std::vector<std::string> paths = render_output_paths(q, o);
    RenderResult r = render_scene(q, context, [&] { refuse_existing(paths, o.force); });
    write_render_outputs(r, o, paths, context);
    return r.report;
  };
  return job;
}

}  // namespace spectrad::api
