#include "spectrad/api/render_request.h"

#include <cmath>

#include "spectrad/api/params.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api {

const Vocabulary<RenderMode>& render_mode_names() {
  static constexpr Entry<RenderMode> kTerms[] = {
      {RenderMode::Both,
       {"both", "the spectral and the RGB render, their difference (Delta E 2000) and its noise", ""}},
      {RenderMode::Spectral, {"spectral", "the spectral render alone", ""}},
      {RenderMode::Rgb, {"rgb", "the RGB (3-sample) render alone", ""}},
  };
  static constexpr Vocabulary<RenderMode> kVocabulary("render-mode", "a render mode", "what a render computes", kTerms);
  return kVocabulary;
}

scene::SceneOverrides scene_overrides(const std::optional<std::string>& observer,
                                      const std::optional<std::string>& space,
                                      const std::optional<std::string>& upsampling,
                                      const std::optional<std::string>& extrapolate, const std::string& job) {
  scene::SceneOverrides ov;
  if (observer) ov.observer = observer_names().parse(*observer, job, "observer");
  if (space) ov.space = rgb_space_names().parse(*space, job, "space");
  if (upsampling) ov.upsampling = upsample_method_names().parse(*upsampling, job, "upsampling");
  if (extrapolate) ov.extrapolate = file_extrapolation_names().parse(*extrapolate, job, "extrapolate");
  return ov;
}

void apply_size(scene::Scene& sc, const std::string& size, const std::string& job) {
  const auto wh = parse_int_pair(size, 1, 16384);
  if (!wh) throw InputError({job, 0, "size"}, "'" + size + "': must be WIDTHxHEIGHT with integers in [1, 16384]");
  const auto [w, h] = *wh;
  if (static_cast<double>(w) * h > static_cast<double>(scene::kMaxPixels))
    throw InputError({job, 0, "size"},
                     "more than 16 Mpixel (4096 x 4096): each pixel holds both renders, their XYZ and the Delta E map");
  sc.camera.width = w;
  sc.camera.height = h;
}

render::ColorModel spectral_model(const std::string& name, const std::string& job) {
  const render::ColorModel m = render::color_model_names().parse(name, job, "model");
  if (m == render::ColorModel::Rgb) throw InputError({job, 0, "model"}, "the spectral side is spectral or bands");
  return m;
}

render::RenderOptions render_options(const scene::Scene& sc, const RenderSettings& s) {
  render::RenderOptions ro;
  ro.spp = s.spp > 0 ? s.spp : sc.defaults.spp;
  ro.bounces = s.bounces >= 0 ? s.bounces : sc.defaults.bounces;
  ro.wavelengths = s.wavelengths > 0 ? s.wavelengths : sc.defaults.wavelengths;
  ro.seed = s.seed >= 0 ? static_cast<std::uint64_t>(s.seed) : sc.defaults.seed;
  ro.threads = s.threads;
  ro.lambda_min = s.lambda_min;
  ro.lambda_max = s.lambda_max;
  ro.density = s.density;
  ro.sampler = s.sampler;
  ro.dispersion = s.dispersion;
  ro.fluorescence = s.fluorescence;
  ro.split_children = s.split_children;
  ro.direct_colour = s.direct_colour;
  return ro;
}

}  // namespace spectrad::api
