#pragma once
// spectrad render (Python: spectrad.run('render', ...), and spectrad.render(...) for the images
// in memory): a scene rendered spectrally and with the RGB (3-sample) model, their CIEDE2000
// difference, its noise and significance, per material; EXR, PNG previews and the summary JSON.
//
// One request for both front ends, one validation and one report: the command line prints the
// report (and writes it beside the EXR as <stem>-summary.json); Python returns it as a dict, with
// the images as numpy arrays (spectrad.render). The request's pieces shared with other jobs
// (size, scene overrides, the render settings' defaults) are in api/render_request.h.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/api/render_request.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/tools.h"

namespace spectrad::api {

struct RenderRequest {
  std::optional<std::string> scene;       ///< a scene file (docs/scene-format.md); none: the built-in default
  std::optional<std::string> scene_json;  ///< or the scene itself as JSON text (relative files: the working folder)
  scene::SceneOverrides overrides;        ///< observer, space, upsampling, extrapolate over the scene's
  std::optional<std::string> size;        ///< "WxH": the camera's resolution (the same field of view)
  RenderMode mode = RenderMode::Both;
  render::ColorModel model = render::ColorModel::Spectral;  ///< the spectral side: spectral or bands
  RenderSettings settings;                 ///< spp, bounces, wavelengths, seed, threads, lambda range, sampler, ...
  int spectral_channels = 0;               ///< S0.<lambda>nm channels in the EXR (Fichet et al. 2021)
  std::optional<double> target_delta_e;    ///< choose the hero-wavelength count for this colour error (> 0)
  std::optional<double> target_noise;      ///< adaptive sampling to this RMS Delta E 2000 noise per pixel (> 0)
  std::optional<int> max_spp, pilot_spp;   ///< adaptive: the most samples per pixel; the pilot's
  std::optional<double> time_limit_s;      ///< adaptive: stop adding samples after this [s] (0: none)
  std::vector<std::array<int, 2>> probes;  ///< pixels whose spectral radiance the report gives
  bool use_plan = true;                    ///< skip what the scene does not need (render/plan.h)
};

/// Where a render's files go: <stem>.exr, with --no-png none of the PNGs, else <stem>.png (one
/// model) or <stem>-compare.png, -deltaE.png and -significant.png (both), and <stem>-summary.json.
struct RenderOutputRequest {
  std::optional<std::string> output;  ///< the EXR (default spectrad-default.exr, or <scene stem>.exr)
  bool force = false;                 ///< replace existing files
  bool png = true;
  double delta_e_scale = 0.0;              ///< the Delta E maps' full scale (0: the fixed default, 10)
  std::optional<std::string> ocio_config;  ///< the PNGs' and the EXR's display config (default: built-in)
};

/// A render's images, comparison and report (the report is what `spectrad render --json`
/// prints; `outputs` is filled once they are written).
struct RenderResult {
  scene::Scene scene;
  render::RenderOptions options;
  render::ColorModel spectral_model = render::ColorModel::Spectral;  ///< the spectral side's model
  std::optional<render::Image> spectral, rgb;
  std::optional<render::Comparison> comparison;
  std::optional<render::AdaptiveOptions> adaptive;
  /// The comparison by report cell (objects with report_cells; per_cell in the report), if any.
  std::optional<render::Comparison> cells;
  std::vector<int> object_ids;  ///< per pixel: an index into scene.objects, -1 for the background
  XYZ white;                    ///< the Delta E's white (absolute)
  Report report;
};

/// The scene of a request: loaded (or the default), overridden and resized. InputError naming
/// the field (scene, scene_json, size, ...) or the scene file's line and field.
scene::Scene request_scene(const RenderRequest& q);

/// The request's render options over the scene's defaults, checked (InputError naming the field).
render::RenderOptions request_options(const RenderRequest& q, const scene::Scene& sc);

/// The dry run: what the render would skip and why (render/plan.h): {scene, plan, shadow_rays,
/// lambda_min, lambda_max}.
Report render_plan(const RenderRequest& q);

/// Renders (progress and cancellation through `context`). The report: scene, width, height,
/// mode, spectral_model, spp (null when adaptive), wavelengths, wavelength_density, sampler,
/// dispersion, split_children, bounces, seed, threads, observer, space, upsampling, rgb_model,
/// white {XYZ, source}; with both models delta_e2000, per_material, noise_delta_e2000,
/// significance; adaptive; upsampling_round_trip; samples, rays, counters; probes; plan;
/// wavelength_choice; timing_s {load, render_*, render, compare, total} (wall clock).
/// `ready`, when given, runs once the request is checked and the scene loaded, before any
/// rendering (the job checks its outputs there, so that every input error comes first and no
/// existing file is found out after the work).
RenderResult render_scene(const RenderRequest& q, const RunContext& context = {},
                          const std::function<void()>& ready = {});

/// The files a render of `q` writes (InputError naming "output" for an output that does not end
/// in .exr).
std::vector<std::string> render_output_paths(const RenderRequest& q, const RenderOutputRequest& o);
/// InputError naming "output" for a path that exists, unless `force`.
void refuse_existing(const std::vector<std::string>& paths, bool force);

/// Writes the EXR, the PNGs and last the summary (the report, with "outputs" and the write time
/// added), each atomically (a temporary and a rename). A cancellation between two files stops
/// before the next, naming those complete.
void write_render_outputs(RenderResult& r, const RenderOutputRequest& o, const std::vector<std::string>& paths,
                          const RunContext& context = {});

/// The render job's parameters (Python's spectrad.render takes the same keywords).
const std::vector<ParamSpec>& render_params();

/// The typed request from bound arguments (InputError naming the parameter).
RenderRequest render_request(const Bound& b);
RenderOutputRequest render_output_request(const Bound& b);

}  // namespace spectrad::api
