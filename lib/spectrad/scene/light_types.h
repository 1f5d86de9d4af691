#pragma once
// The scene's light types (a scene file's "lights": [{"type": ...}]), each declared once: its
// name and description (the vocabulary "light": `spectrad list light`, the schema's enum, the
// error that lists the types), the key of its emission, how its own keys are read and the
// transport light it becomes (light/light.h).
//
// Adding a light type: its transport class in light/ if it needs a new one, a file
// scene/lights/<name>.cpp defining `LightType <name>_light_type()`, and one line in
// light_types.cpp. The reader (scene_json.cpp), the scene's emitters (scene.cpp), the renderer
// and the listings take it from here. Area lights are not light types: they are shapes with an
// "emission".
#include <memory>
#include <vector>

#include "spectrad/light/light.h"
#include "spectrad/vocabulary.h"

namespace spectrad::scene {

struct Light;
namespace json_values {
class Obj;
struct EmissionGeometry;
}  // namespace json_values

/// One key a light type reads beside type, name and its emission: what the schema says of it
/// (the reader is held to the same list by a test: every declared key is read, every required
/// one refused when missing, no other accepted).
struct LightKey {
  const char* name;
  /// The schema's kind of value: "vec3" (three numbers), "number", "matrix3" (nine numbers, a 3 x 3
  /// matrix row by row) or "enum:a,b,..." (one of those strings).
  const char* value;
  const char* description;  ///< one line, with its unit
  bool required = true;
  const char* instead = nullptr;  ///< a key that may be given in its place (spot: look_at for direction)
  double minimum = -1e308, maximum = 1e308;
  bool exclusive_minimum = false;
};

struct LightType {
  const char* name;
  const char* description;
  const char* emission_key;  ///< "intensity" [W/sr], "irradiance" [W/m^2] or "radiance" [W/(m^2 sr)]
  bool environment = false;  ///< a uniform environment (the renderer plans for it)
  /// Reads the type's own keys (all but type, name and the emission) into `l`, and says how its
  /// emission is normalised (its geometry).
  json_values::EmissionGeometry (*read)(json_values::Obj& o, Light& l);
  /// The transport light of `l`.
  std::shared_ptr<const light::Light> (*make)(const Light& l);
  std::vector<LightKey> keys = {};  ///< its own keys (not type, name or the emission)
};

/// Every light type, in the order the docs list them.
const std::vector<const LightType*>& light_types();
/// The vocabulary "light" (the names of light_types()).
const Vocabulary<const LightType*>& light_type_names();

}  // namespace spectrad::scene
