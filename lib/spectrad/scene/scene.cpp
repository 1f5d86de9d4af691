#include "spectrad/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "spectrad/light/shape_light.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/detail/embedded_tables.h"

namespace spectrad::scene {

Param ParamPair::in(bool rgb_model) const {
  if (constant) return Param(*constant);
  return rgb_model ? Param::rgb(rgb) : Param(spectral);
}

light::Emission ParamPair::emission() const {
  // A scene's analytic emissions (blackbodies) are looked up in a table within 1e-6 relative
  // on 300-1100 nm, beyond any default render range (360-830 nm); outside it, exactly.
  return light::Emission(spectral, lines, rgb).with_lookup_table(300.0, 1100.0).with_floor(floor_nm);
}

brdf::BuiltModel Material::at(const Vec2& uv, double width, bool rgb_model) const {
  auto build = [&](brdf::ModelArgs& a) {
    for (const ColourTexture& t : colour_textures)
      a.set(t.name, rgb_model ? brdf::DualParam{Param(0.0), Param::rgb(t.texture->rgb(uv, width))}
                              : brdf::DualParam{t.texture->spectral(uv, width), Param(0.0)});
    for (const NumberTexture& t : number_textures) a.set(t.name, t.texture->value(uv, width));
    return spec->make(a);
  };
  const brdf::ModelArgs& base = rgb_model ? *args_rgb : *args_spectral;
  if (serial == 0) {  // a material made by hand, without a serial: a copy per hit
    brdf::ModelArgs a = base;
    return build(a);
  }
  // Each thread keeps its own copy of the material's arguments and overwrites the textured
  // ones per hit (copying the arguments' maps per hit cost a tenth of a textured render).
  // Keyed by the material's process-unique serial, never by its address; a few dozen at most.
  struct Cached {
    std::uint64_t serial;
    bool rgb;
    std::unique_ptr<brdf::ModelArgs> args;
  };
  thread_local std::vector<Cached> cache;
  auto it = std::find_if(cache.begin(), cache.end(),
                         [&](const Cached& c) { return c.serial == serial && c.rgb == rgb_model; });
  if (it == cache.end()) {
    if (cache.size() >= 64) cache.clear();
    cache.push_back({serial, rgb_model, std::make_unique<brdf::ModelArgs>(base)});
    it = cache.end() - 1;
  }
  return build(*it->args);
}

Ray Camera::ray(double x, double y) const {
  // Pinhole: the image plane at unit distance spans tan(fov/2) vertically.
  const Vec3 w = (look_at - eye).normalized();
  const Vec3 right = w.cross(up).normalized();  // image right of a right-handed camera
  const Vec3 v = right.cross(w);                // image up
  const Vec3 u = left_handed ? Vec3(-right) : right;
  const double th = std::tan(0.5 * fov_deg * constants::kDegree);
  const double aspect = static_cast<double>(width) / height;
  const double sx = (2.0 * x / width - 1.0) * th * aspect;
  const double sy = (1.0 - 2.0 * y / height) * th;
  Ray r;
  r.o = eye;
  r.d = (w + sx * u + sy * v).normalized();
  return r;
}

void Scene::finalize() {
  accel_ = Accelerator(&shapes);
  emitters_.clear();
  // Fluorescence: excitation may reach below the observer's range, where a lamp's table may
  // end. There its emission is none (ParamPair::floor_nm), not its end value held: inside the
  // observer's range the CIE's rule (the end value held) stays as in every other scene.
  excitation_min_nm_ = 0.0;
  for (const Material& m : materials)
    if (m.fluorescence && m.fluorescence->fluorescent())
      excitation_min_nm_ = excitation_min_nm_ == 0.0
                               ? m.fluorescence->min_excitation_nm()
                               : std::min(excitation_min_nm_, m.fluorescence->min_excitation_nm());
  auto floor_of = [&](const ParamPair& e) { return excitation_min_nm_ > 0.0 ? excitation_floor_nm(e.spectral) : 0.0; };
  for (Light& l : lights) l.emission.floor_nm = floor_of(l.emission);
  for (AreaLight& a : area_lights) a.radiance.floor_nm = floor_of(a.radiance);
  for (const Light& l : lights) {
    if (l.type == nullptr) throw Error("scene light '" + l.name + "' has no type (scene/light_types.h)");
    emitters_.push_back(l.type->make(l));
  }
  for (const AreaLight& a : area_lights) {
    // An area light's shapes are consecutive in `shapes` (one JSON shape or mesh).
    std::vector<Shape> own;
    for (int k : a.shapes) own.push_back(shapes[static_cast<std::size_t>(k)]);
    emitters_.push_back(std::make_shared<light::ShapeLight>(std::move(own), a.radiance.emission(), a.two_sided,
                                                            a.shapes.front(), a.name, a.texture));
  }
}

bool Scene::has_environment() const {
  return std::any_of(lights.begin(), lights.end(),
                     [](const Light& l) { return l.type != nullptr && l.type->environment; });
}

std::string_view default_scene_json() { return embedded::table("spectrad/scene_default").text; }
std::string_view cornell_box_scene_json() { return embedded::table("spectrad/scene_cornell_box").text; }

Scene default_scene(const SceneOverrides& o) { return parse_scene(default_scene_json(), "<builtin:default>", ".", o); }

}  // namespace spectrad::scene
