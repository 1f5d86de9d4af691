#pragma once
// The scene reader's value parsing (scene_json.cpp reads the structure): a JSON object's
// checked fields (Obj), and the spectral parameters of materials and lights in both colour
// models (ParamPair) from their JSON forms, every error naming the scene and the JSON path.
// Internal to scene/.
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/mesh.h"
#include "spectrad/scene/scene.h"
#include "spectrad/texture/texture.h"

namespace spectrad::scene::json_values {

using json = nlohmann::json;

// A JSON object being read: tracks its path and the keys used, so unknown keys are reported.
class Obj {
 public:
  Obj(const json& j, std::string path, const std::string& source) : j_(j), path_(std::move(path)), source_(source) {
    if (!j.is_object()) fail("must be an object");
  }
  [[noreturn]] void fail(const std::string& msg, const std::string& key = "") const {
    throw InputError({source_, 0, key.empty() ? path_ : at(key)}, msg);
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  bool has(const std::string& key) const { return j_.contains(key); }
  const json& raw(const std::string& key) {
    used_.insert(key);
    if (!j_.contains(key)) fail("is required", key);
    return j_.at(key);
  }
  double num(const std::string& key, std::optional<double> def = std::nullopt) {
    used_.insert(key);
    if (!j_.contains(key)) {
      if (def) return *def;
      fail("is required", key);
    }
    const json& v = j_.at(key);
    if (!v.is_number()) fail("must be a number", key);
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail("must be finite", key);
    return d;
  }
  double positive(const std::string& key, std::optional<double> def = std::nullopt) {
    const double d = num(key, def);
    if (!(d > 0.0)) fail("must be > 0", key);
    return d;
  }
  double non_negative(const std::string& key) {
    const double d = num(key);
    if (!(d >= 0.0)) fail("must be >= 0", key);
    return d;
  }
  int integer(const std::string& key, int def, int lo, int hi) {
    const double d = num(key, def);
    if (d != std::floor(d) || d < lo || d > hi)
      fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", key);
    return static_cast<int>(d);
  }
  std::string str(const std::string& key, std::optional<std::string> def = std::nullopt) {
    used_.insert(key);
    if (!j_.contains(key)) {
      if (def) return *def;
      fail("is required", key);
    }
    if (!j_.at(key).is_string()) fail("must be a string", key);
    return j_.at(key).get<std::string>();
  }
  bool boolean(const std::string& key, bool def) {
    used_.insert(key);
    if (!j_.contains(key)) return def;
    if (!j_.at(key).is_boolean()) fail("must be true or false", key);
    return j_.at(key).get<bool>();
  }
  Vec3 vec3(const std::string& key, const std::optional<Vec3>& def = std::nullopt) {
    used_.insert(key);
    if (!j_.contains(key)) {
      if (def) return *def;
      fail("is required", key);
    }
    const json& v = j_.at(key);
    if (!v.is_array() || v.size() != 3) fail("must be an array of 3 numbers", key);
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) fail("must be an array of 3 finite numbers", key);
      out[k] = v[k].get<double>();
    }
    return out;
  }
  Vec3 unit(const std::string& key, const std::optional<Vec3>& def = std::nullopt) {
    const Vec3 v = vec3(key, def);
    const double n = v.norm();
    if (!(n > 0.0)) fail("must not be the zero vector", key);
    return v / n;
  }
  /// Reports the first key that was not read.
  void done() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!used_.count(it.key())) fail("unknown key", it.key());
  }
  void mark(const std::string& key) { used_.insert(key); }

 private:
  const json& j_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

struct Context {
  std::string source, base_dir;
  RgbSpace space = RgbSpace::LinRec709;
  ObserverId observer = ObserverId::Cie1931_2;
  UpsampleMethod upsampling = UpsampleMethod::JakobHanika2019;
  /// Spectra read from files: Error, or Clamp ("extrapolate": "nearest", CIE 15 Sec. 7.2.2.1).
  Extrapolation files = Extrapolation::Error;
  const std::map<std::string, texture::Image>* images = nullptr;  ///< SceneOverrides::images
  std::vector<std::string>* files_read = nullptr;                 ///< Scene::files, appended to
  /// Records a file the scene reads (once).
  void read(const std::string& file) const;
};

// Runs `f`, turning an input error of the library (which names a field, not where in the
// scene it was) into one that names the scene and the JSON path.
template <class F>
decltype(auto) at_path(const Context& c, const std::string& path, F&& f) {  // a reference stays one
  try {
    return f();
  } catch (const InputError& e) {
    if (e.where().source == c.source) throw;
    throw InputError({c.source, 0, path}, e.reason());
  }
}

// A spectrum name or a file path; relative paths resolve against the scene's folder.
Spectrum named_spectrum(const Context& c, const std::string& name, const std::string& path);
// A file named in the scene: absolute as given, otherwise relative to the scene's folder.
std::string scene_file(const Context& c, const std::string& file);
/// A reflectance parameter (0..1, RGB given as RGB) and an index of refraction, in both models.
ParamPair reflectance_param(const Context& c, const json& v, const std::string& path);

// Textures (scene/textures.cpp): the forms {"texture": FILE, ...}, {"checkerboard": [A, B]},
// {"uv_grid": CELLS} of a colour parameter, and {"texture": FILE, "channel", "range", ...} of a
// number parameter with the range [min, max] it must stay in.
bool is_texture(const json& v);
texture::TexturePtr colour_texture(const Context& c, const json& v, const std::string& path);
texture::ScalarTexturePtr number_texture(const Context& c, const json& v, const std::string& path, double min,
                                         double max, bool min_exclusive);
// An area light's emission texture {"texture": FILE, "space", "wrap", "filter", "uv_scale",
// "uv_offset", "scale", "out_of_range"}: an RGB image (texture::make_rgb_emission_image) or a
// spectral one with S0.<lambda>nm channels; `mean` gets its mean for reports and the plan. An
// `environment` map clamps v at the poles whatever its wrap mode (which then applies to u).
texture::TexturePtr emission_texture(const Context& c, const json& v, const std::string& path, ParamPair& mean,
                                     bool environment = false);
ParamPair index_param(const Context& c, const json& v, const std::string& path);

// A mesh shape's geometry given inline ("positions", "indices", optional "normals", "uv": flat
// arrays) and its placement ("scale" and "translate", or an affine 4 x 4 "transform", row by row;
// "flip_normals") (scene/mesh_json.cpp).
struct MeshPlacement {
  bool transformed = false;
  double scale = 1.0;
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity(), normals = Eigen::Matrix3d::Identity();
  Vec3 offset = Vec3::Zero();
  bool mirrors = false;  ///< the transform's determinant is negative
  bool flip = false;     ///< flip_normals: the winding and the vertex normals reversed
  Vec3 point(const Vec3& p) const { return transformed ? Vec3(linear * p + offset) : Vec3(scale * p + offset); }
  /// A vertex normal, placed (the inverse transpose) and normalised.
  Vec3 normal(const Vec3& n) const {
    const Vec3 v = transformed ? Vec3((normals * n).normalized()) : n.normalized();
    return flip ? Vec3(-v) : v;
  }
};
io::Mesh inline_mesh(Obj& o);
MeshPlacement mesh_placement(Obj& o);

enum class EmitterGeometry { Point, Spot, Directional, Environment, Area };

struct EmissionGeometry {
  EmitterGeometry kind;
  double spot_solid_factor = 0.0;  ///< spot: integral of the falloff over solid angle [sr]
  double area = 0.0;               ///< area lights: total area x sides
};

/// An emission in both models, scaled by its photometric or radiometric amount for the
/// light's geometry.
ParamPair emission_param(const Context& c, const json& v, const std::string& path, const EmissionGeometry& g);

}  // namespace spectrad::scene::json_values
