#pragma once
// The render request's pieces both front ends share (the render is not yet a job of its own,
// issue 27): the scene overrides, the image size, the mode, the spectral side's colour model
// and the render options with the scene's own defaults for what is not given. The command line
// (spectrad render, compare) and Python (spectrad.render) call these, so "WxH", the limits and
// the defaults' merge are written once.
#include <optional>
#include <string>

#include "spectrad/render/options.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/vocabulary.h"

namespace spectrad::api {

/// What is rendered: both models (and their difference), or one.
enum class RenderMode { Both, Spectral, Rgb };
/// The vocabulary "render-mode".
const Vocabulary<RenderMode>& render_mode_names();

/// The scene's colour settings overridden by name (each optional; InputError naming the field:
/// observer, space, upsampling, extrapolate).
scene::SceneOverrides scene_overrides(const std::optional<std::string>& observer,
                                      const std::optional<std::string>& space,
                                      const std::optional<std::string>& upsampling,
                                      const std::optional<std::string>& extrapolate, const std::string& job);

/// The camera's size from "WxH": integers in [1, 16384], at most scene::kMaxPixels pixels
/// (InputError naming the field "size" otherwise).
void apply_size(scene::Scene& sc, const std::string& size, const std::string& job);

/// The spectral side's colour model: spectral or bands (InputError "model" for rgb or another).
render::ColorModel spectral_model(const std::string& name, const std::string& job);

/// The render settings a request gives; 0 (spp, wavelengths) and -1 (bounces, seed) take the
/// scene's render defaults.
struct RenderSettings {
  int spp = 0, bounces = -1, wavelengths = 0, threads = 0;
  long long seed = -1;
  double lambda_min = kVisibleMinNm, lambda_max = kVisibleMaxNm;
  render::WavelengthDensity density = render::WavelengthDensity::Scene;
  numeric::SamplerKind sampler = numeric::SamplerKind::Sobol;
  render::Dispersion dispersion = render::Dispersion::Split;
  render::Dispersion fluorescence = render::Dispersion::Terminate;  ///< at fluorescent surfaces (same rules)
  int split_children = 8;
  render::DirectColour direct_colour = render::DirectColour::Exact;
};

/// The render options of `s` over the scene's defaults.
render::RenderOptions render_options(const scene::Scene& sc, const RenderSettings& s);

}  // namespace spectrad::api
