#pragma once
// The Mitsuba 3 importer's state (internal to scene/import): the XML documents (the scene and its
// <include>s, kept for their line numbers), <default> values for $name substitution, the objects
// declared with an id (bsdf, texture), and the spectrad JSON being built. mitsuba_import.cpp walks
// the scene (sensor, shapes, emitters, transforms); mitsuba_values.cpp reads properties (numbers,
// spectra, textures) and BSDFs. Conventions: Mitsuba 3's plugin reference (mitsuba.readthedocs.io)
// for names and defaults.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "spectrad/scene/import/common.h"

namespace spectrad::scene::mitsuba {

using import_detail::json;
using import_detail::Mat4;
using import_detail::Vec3;
using Node = pugi::xml_node;

/// What a spectrum property is for: reflectances at most 1, indices unbounded, emission in
/// spectrad's radiometric unit.
enum class Role { Albedo, Unbounded, Emission };

class Importer {
 public:
  Importer(const std::string& path, bool lenient);
  ImportedScene run(const std::string* text = nullptr);

  // ---- locations and reporting (mitsuba_import.cpp) -----------------------------------------
  InputLocation at(const Node& n, const std::string& item = "") const;
  static std::string label(const Node& n);  ///< e.g. `shape "cylinder"`, `float "radius"`
  [[noreturn]] void skip(const Node& n, const std::string& reason) const { report_.skip(at(n), reason); }
  void ignore(const Node& n, const std::string& reason) const { report_.ignore(at(n), reason); }
  void note(const Node& n, const std::string& text) const { report_.note(at(n), text); }
  [[noreturn]] void bad(const Node& n, const std::string& reason) const { throw InputError(at(n), reason); }

  // ---- properties (mitsuba_values.cpp) --------------------------------------------------------
  /// An attribute with $name defaults substituted; `def` when absent (none: required).
  std::string attr(const Node& n, const char* name, const std::optional<std::string>& def = std::nullopt) const;
  double number_of(const Node& n, const char* attr_name = "value") const;
  /// The plugin's properties by name; an unknown one is refused (ignore) unless in `known`.
  std::map<std::string, Node> properties(const Node& plugin, std::initializer_list<const char*> known) const;
  double number(const std::map<std::string, Node>& p, const char* name, double def) const;
  bool boolean(const std::map<std::string, Node>& p, const char* name, bool def) const;
  std::string text(const std::map<std::string, Node>& p, const char* name, const std::string& def) const;
  Vec3 vector(const Node& n) const;                         ///< a point or vector: x, y, z or value="x, y, z"
  Vec3 vector_attr(const Node& n, const char* name) const;  ///< an attribute "x, y, z"
  Mat4 transform(const Node& t) const;
  /// A spectrum-valued property (rgb, spectrum, float, texture, ref) as a spectrad colour
  /// value, or null when absent.
  json spectrum(const std::map<std::string, Node>& p, const char* name, Role role) const;
  json texture(const Node& t) const;
  /// The JSON material of a <bsdf> (made once per node), "" for none.
  std::string material(const Node& bsdf);
  std::string rel_file(const Node& n, const std::string& file) const;

  // ---- the walk (mitsuba_import.cpp) ----------------------------------------------------------
  void scene_children(const Node& scene);
  void sensor(const Node& n);
  void integrator(const Node& n);
  void shape(const Node& n);
  void emitter(const Node& n);
  json emission(const std::map<std::string, Node>& p, const char* name, const Node& at_node) const;

  struct Doc {
    std::string path, text;
    pugi::xml_document xml;
  };
  const Doc* doc_of(const Node& n) const;

  std::string path_, dir_;
  mutable ImportedScene out_;
  import_detail::Reporter report_;
  json doc_ = json::object();
  std::vector<std::unique_ptr<Doc>> docs_;
  std::map<std::string, std::string> defaults_;
  std::map<std::string, Node> ids_;
  std::map<const void*, std::string> materials_;  ///< a <bsdf> node -> its JSON material
  std::set<std::string> material_names_;
  std::set<std::string> textured_;  ///< the JSON materials with a texture (import_detail::has_texture)
  bool have_camera_ = false;
  double emission_scale_ = 0.0;  ///< K_m x the integral of y-bar: an RGB emission's unit (mitsuba_values.cpp)
};

}  // namespace spectrad::scene::mitsuba
