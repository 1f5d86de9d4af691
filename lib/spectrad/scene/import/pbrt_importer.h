#pragma once
// The pbrt-v4 importer's state (internal to scene/import): the graphics state pbrt's directives
// change (the current transformation matrix, reverse orientation, the material, the area light),
// the named materials, textures and coordinate systems, and the spectrad JSON being built.
// pbrt_import.cpp walks the directives (camera, transforms, shapes, lights); pbrt_values.cpp maps
// parameter values (spectra, textures, materials). Conventions: pbrt.org's file-format reference
// for pbrt-v4 and the pbrt-v4 source (lights.cpp, materials.cpp, shapes.cpp) for defaults and units.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "spectrad/scene/import.h"
#include "spectrad/scene/import/common.h"
#include "spectrad/scene/pbrt_parser.h"

namespace spectrad::scene::pbrt {

using json = nlohmann::json;
using Mat4 = Eigen::Matrix4d;
using Vec3 = Eigen::Vector3d;

/// What a spectrum parameter is for: pbrt-v4's SpectrumType (Albedo: at most 1; Unbounded;
/// Illuminant: normalised by the light).
enum class Role { Albedo, Unbounded, Illuminant };

struct State {
  Mat4 ctm = Mat4::Identity();
  bool reverse = false;
  std::string material;             ///< a key of `materials` ("" = pbrt's default diffuse)
  const Directive* area = nullptr;  ///< the AreaLightSource in effect, or none
};

class Importer {
 public:
  Importer(const std::string& path, bool lenient);
  /// The directives of the scene file, or of `text` (read as the file `path`) when given.
  ImportedScene run(const std::string* text = nullptr);

  // ---- reporting (pbrt_import.cpp) -------------------------------------------------------
  /// A directive outside the subset: InputError, or (lenient) SkipItem after recording it.
  [[noreturn]] void skip(const Directive& d, const std::string& reason) const;
  /// A parameter outside the subset: InputError, or (lenient) recorded and ignored.
  void ignore(const Directive& d, const std::string& param, const std::string& reason) const;
  void note(const Directive& d, const std::string& what, const std::string& text) const;
  /// Malformed input (a wrong type, a missing value): always an InputError.
  [[noreturn]] void bad(const Directive& d, const std::string& param, const std::string& reason) const;
  /// Refuses (via ignore) every parameter of `d` not in `known`.
  void only(const Directive& d, std::initializer_list<const char*> known) const;
  static std::string label(const Directive& d);

  // ---- parameter values (pbrt_values.cpp) ------------------------------------------------
  double number(const Directive& d, const char* name, double def) const;
  bool boolean(const Directive& d, const char* name, bool def) const;
  std::string text(const Directive& d, const char* name, const std::string& def) const;
  Vec3 point(const Directive& d, const char* name, const Vec3& def) const;
  std::vector<double> numbers(const Directive& d, const char* name, const char* type, std::size_t group) const;
  /// A spectrum-valued parameter as a spectrad colour value (docs/scene-format.md), or null when
  /// absent. Textures ("texture" parameters) are resolved for Albedo parameters.
  json spectrum(const Directive& d, const char* name, Role role) const;
  /// A float parameter that may be a float texture: a number or a number texture.
  json float_value(const Directive& d, const char* name, double def) const;
  /// pbrt-v4's Y-normalised light spectrum: the spectrad emission with its photometric total
  /// `total` [cd m^-2, cd, lx or lm] under `key` ("luminance_cd_m2", "intensity_cd", ...).
  json light_spectrum(const Directive& d, const char* name, const std::string& key, double total) const;
  /// The JSON material of the state's material (made on first use).
  std::string material_for(const State& s);
  /// The name of the JSON material of a Material / MakeNamedMaterial directive.
  std::string make_material(const Directive& d, const std::string& type, const std::string& name);
  json texture_value(const Directive& d, const std::string& name, bool is_float) const;
  /// A file a parameter names, relative to the scene's folder; an InputError when there is none.
  std::string rel_file(const Directive& d, const char* param, const std::string& file) const;

  // ---- the walk (pbrt_import.cpp) ----------------------------------------------------------
  void directive(const Directive& d);
  void shape(const Directive& d, const State& s);
  void light(const Directive& d, const State& s);
  json area_emission(const State& s) const;
  void camera(const Directive& d);
  void finish_camera();

  std::string path_, dir_;
  mutable ImportedScene out_;
  import_detail::Reporter report_;
  json doc_ = json::object();
  std::vector<Directive> directives_;
  State state_;
  std::vector<State> stack_;
  std::vector<Mat4> transform_stack_;
  std::map<std::string, Mat4> coordinate_systems_;
  // The camera: the CTM at Camera (camera from world), its directive, and a LookAt's arguments
  // when the CTM is that LookAt alone (after an optional Scale +-1 1 1), to write them exactly.
  std::optional<Mat4> camera_from_world_;
  const Directive* camera_ = nullptr;
  struct LookAt {
    Vec3 eye, look, up;
    bool mirrored = false;
  };
  std::optional<LookAt> lookat_, camera_lookat_;
  bool lookat_mirror_pending_ = false;
  int width_ = 1280, height_ = 720;
  bool in_world_ = false;
  // Materials: pbrt names (MakeNamedMaterial) and anonymous ones (key "@file:line") -> their
  // directive and, once used, their JSON name.
  struct MaterialDef {
    const Directive* d = nullptr;
    std::string type;
    std::optional<std::string> json_name;
  };
  std::map<std::string, MaterialDef> materials_;
  std::set<std::string> json_material_names_;
  std::set<std::string> textured_;  ///< the JSON materials with a texture (import_detail::has_texture)
  std::map<std::string, const Directive*> float_textures_, spectrum_textures_;
  // Instancing: the shapes of ObjectBegin ... ObjectEnd with their states, replayed per instance.
  std::map<std::string, std::vector<std::pair<const Directive*, State>>> objects_;
  std::string open_object_;
  int color_space_line_ = 0;
  std::string color_space_ = "srgb";
};

}  // namespace spectrad::scene::pbrt
