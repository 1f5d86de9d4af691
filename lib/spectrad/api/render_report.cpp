// The render job's report (render/compare.h's comparison, the probes, the figures and timings)
// of a one-process or merged render: detail::analyze_render (api/detail/render_steps.h), split
// from render_job.cpp so that both callers share it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "spectrad/api/detail/bispectral_report.h"
#include "spectrad/api/detail/comparison_report.h"
#include "spectrad/api/detail/import_report.h"
#include "spectrad/api/detail/render_steps.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/render/output.h"
#include "spectrad/render/plan.h"
#include "spectrad/render/renderer.h"

namespace spectrad::api::detail {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Report triple(double a, double b, double c) { return Report::array({a, b, c}); }
Report xyz_json(const XYZ& c) { return triple(c.X, c.Y, c.Z); }
Report vec_json(const Eigen::Vector3d& v) { return triple(v[0], v[1], v[2]); }

Report spp_json(const render::Image& im) {
  double sum = 0;
  int mx = 0;
  for (int v : im.spp_map) {
    sum += v;
    mx = std::max(mx, v);
  }
  return {{"mean", sum / static_cast<double>(std::max<std::size_t>(1, im.spp_map.size()))}, {"max", mx}};
}

Report comparison_json(const render::Comparison& cmp, const std::optional<render::AdaptiveOptions>& adapt) {
  Report j;
  j["delta_e2000"] = stats_json(cmp.stats);
  j["per_material"] = group_rows(cmp, "material");
  if (cmp.noise) {
    Report nj = noise_json(cmp, "spectral", "rgb");
    if (adapt) {
      long long above = 0;
      for (float v : cmp.noise_map) above += static_cast<double>(v) > adapt->target_noise;
      nj["target"] = adapt->target_noise;
      nj["frac_above_target"] = static_cast<double>(above) / static_cast<double>(cmp.noise_map.size());
    }
    j["noise_delta_e2000"] = nj;
  }
  if (cmp.significance) j["significance"] = significance_json(*cmp.significance);
  return j;
}

}  // namespace

void analyze_render(RenderResult& r, const RenderRequest& q, const render::PairResult* pair, const RenderSteps& steps) {
  const scene::Scene& sc = r.scene;
  const render::RenderOptions& ro = r.options;
  const std::string spectral_name = render::to_string(q.model);
  const auto t_cmp = Clock::now();
  r.object_ids = render::object_ids(sc);
  if (r.spectral && r.rgb)
    r.comparison = render::compare(sc, *r.spectral, *r.rgb, r.object_ids, pair ? &pair->cross : nullptr);
  if (r.comparison) {  // objects with report cells: the same comparison by cell (scene::Object)
    std::vector<std::string> names;
    const std::vector<int> cells = render::cell_ids(sc, names);
    if (!names.empty())
      r.cells =
          render::compare_images(*r.spectral, *r.rgb, r.comparison->white, cells, names, pair ? &pair->cross : nullptr);
  }
  r.white =
      r.comparison ? r.comparison->white : render::scene_white(sc, r.spectral ? *r.spectral : *r.rgb, &r.object_ids);
  const double cmp_s = since(t_cmp);
  const render::Image& any = r.spectral ? *r.spectral : *r.rgb;

  // Probes: the spectral radiance every 5 nm, and the pixel's values in both renders.
  Report probes = Report::array();
  std::vector<double> nm;
  for (double l = ro.lambda_min; l <= ro.lambda_max + 1e-9; l += 5.0) nm.push_back(l);
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(sc.space).inverse();
  for (const auto& [x, y] : q.probes) {
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(sc.camera.width) + x;
    Report p{{"x", x}, {"y", y}};
    p["radiance"] = {{"unit", "W m^-2 sr^-1 nm^-1"}, {"nm", nm}, {"values", render::probe_spectrum(sc, x, y, nm, ro)}};
    if (r.spectral) {
      const XYZ& c = r.spectral->xyz[i];
      p["XYZ"] = xyz_json(c);
      p["rgb_spectral"] = vec_json(Ninv * Eigen::Vector3d(c.X, c.Y, c.Z));
    }
    if (r.rgb) {
      p["XYZ_rgb"] = xyz_json(r.rgb->xyz[i]);
      p["rgb_rgb"] = vec_json(r.rgb->rgb[i]);
    }
    if (r.comparison) p["delta_e2000"] = r.comparison->delta_e2000[i];
    const int id = r.object_ids[i];
    p["object"] = id >= 0 ? sc.objects[static_cast<std::size_t>(id)].name : "background";
    probes.push_back(p);
  }
  Report& j = r.report;
  j["scene"] = sc.source;
  j["width"] = sc.camera.width;
  j["height"] = sc.camera.height;
  j["mode"] = render_mode_names().name_of(q.mode);
  j["spectral_model"] = spectral_name;
  j["spp"] = r.adaptive ? Report(nullptr) : Report(ro.spp);
  j["wavelengths"] = ro.wavelengths;
  j["wavelength_density"] = render::to_string(ro.density);
  j["sampler"] = render::to_string(ro.sampler);
  j["dispersion"] = render::to_string(ro.dispersion);
  j["fluorescence"] = render::to_string(ro.fluorescence);
  j["split_children"] = ro.split_children;
  j["direct_colour"] = render::to_string(ro.direct_colour);
  j["bounces"] = ro.bounces;
  j["seed"] = ro.seed;
  j["threads"] = any.threads_used;
  j["observer"] = observer(sc.observer).name;
  j["space"] = to_string(sc.space);
  j["upsampling"] = to_string(sc.upsampling);
  j["rgb_model"] = rgb_model_definition(sc.space);
  if (Report f = fluorescent_materials_json(sc); !f.empty()) j["fluorescent_materials"] = f;
  if (sc.imported) j["import"] = import_json(*sc.imported);
  j["white"] = {{"XYZ", xyz_json(r.white)}, {"source", r.comparison ? r.comparison->white_source : "scene white"}};
  if (r.comparison) j.update(comparison_json(*r.comparison, r.adaptive));
  if (r.cells) j["per_cell"] = detail::group_rows(*r.cells, "cell");
  if (r.adaptive) {
    const render::AdaptiveOptions& ad = *r.adaptive;
    j["adaptive"] = {{"target_noise", ad.target_noise},
                     {"pilot_spp", ad.pilot_spp},
                     {"min_spp", ad.min_spp},
                     {"max_spp", ad.max_spp},
                     {"time_limit_s", ad.time_limit_s},
                     {"spp", {{"spectral", spp_json(*r.spectral)}, {"rgb", spp_json(*r.rgb)}}},
                     {"pixels_at_max_spp", pair->pixels_at_max},
                     {"pixels_at_time_limit", pair->pixels_at_time_limit},
                     {"rounds", pair->rounds},
                     {"pilot_s", pair->pilot_seconds},
                     {"main_s", pair->main_seconds}};
  }
  Report ups = Report::array();
  for (const auto& m : sc.materials)
    for (const auto& [name, p] : m.params)
      if (p.upsample_delta_e2000 >= 0.0)
        ups.push_back({{"material", m.name},
                       {"param", name},
                       {"input", p.description},
                       {"round_trip_delta_e2000", p.upsample_delta_e2000}});
  j["upsampling_round_trip"] = ups;
  Report timing{{"load", steps.load_s}};
  double render_s = 0.0;
  render::Counters total;
  for (const auto& [im, key] : {std::pair{&r.spectral, "render_spectral"}, std::pair{&r.rgb, "render_rgb"}})
    if (*im) {
      timing[key] = (*im)->seconds;
      render_s += (*im)->seconds;
      total += (*im)->counters;
    }
  timing["render"] = render_s;
  timing["compare"] = cmp_s;
  j["samples"] = total.samples;
  j["rays"] = total.rays;
  j["counters"] = {{"nan", total.nan}, {"inf", total.inf}, {"zero_pdf", total.zero_pdf}};
  j["probes"] = probes;
  j["plan"] = any.plan;
  if (steps.choice) {
    const render::WavelengthChoice& choice = *steps.choice;
    Report tried = Report::array();
    for (const auto& [n, de] : choice.tried) tried.push_back({{"wavelengths", n}, {"delta_e2000", de}});
    j["wavelength_choice"] = {{"target_delta_e", choice.target_delta_e},
                              {"wavelengths", choice.wavelengths},
                              {"predicted_delta_e", choice.predicted_delta_e},
                              {"tried", tried}};
  }
  timing["total"] = since(steps.start);
  j["timing_s"] = timing;
}

}  // namespace spectrad::api::detail
