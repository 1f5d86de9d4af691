// The light types' declared keys (scene/light_types.h, LightKey) are what the reader reads: the
// scene schema's light definition is generated from the declarations (api::light_schema), so a
// declaration that drifts from the reader would make the schema lie. For every type: a light
// with each declared key (at a value inside its range) and its emission is read; without a
// required key it is refused naming that key (or its alternative); a key declared by no type is
// refused; each range's edge is enforced by the reader as declared.
#include <catch2/catch.hpp>

#include <string>

#include "spectrad/api/vocabularies.h"
#include "spectrad/error.h"
#include "spectrad/scene/light_types.h"
#include "spectrad/scene/scene.h"

using namespace spectrad;
using namespace spectrad::scene;

namespace {

// A value inside a key's range (a vec3 other keys do not make degenerate).
std::string value_of(const LightKey& k, const std::string& name) {
  const std::string kind = k.value;
  if (kind == "vec3") return name == "look_at" ? "[0, 0, 0]" : name == "position" ? "[0, 0, 2]" : "[0, 0, -1]";
  if (kind == "matrix3") return "[0, 1, 0, -1, 0, 0, 0, 0, 1]";                              // a rotation
  if (kind.rfind("enum:", 0) == 0) return "\"" + kind.substr(5, kind.find(',') - 5) + "\"";  // the first
  const double lo = k.minimum > -1e308 ? k.minimum : 0.0, hi = k.maximum < 1e308 ? k.maximum : lo + 2.0;
  return std::to_string(0.5 * (lo + hi));
}

std::string scene_with(const std::string& light) {
  return R"({"camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 4, "height": 3},
    "materials": [{"name": "white", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "white"}],
    "lights": [)" +
         light + "]}";
}

// A key that stands in for another (spot's look_at for direction): left out of the full light.
bool is_alternative(const LightType& t, const LightKey& k) {
  for (const LightKey& other : t.keys)
    if (other.instead && std::string(other.instead) == k.name) return true;
  return false;
}

// The light with every declared key but `leave_out` (and the alternatives), and `extra`.
std::string light_json(const LightType& t, const std::string& leave_out = "", const std::string& extra = "") {
  std::string j = std::string(R"({"type": ")") + t.name + R"(", ")" + t.emission_key + R"(": 0.01)";
  if (leave_out == t.emission_key) j = std::string(R"({"type": ")") + t.name + R"(")";
  for (const LightKey& k : t.keys)
    if (k.name != leave_out && !is_alternative(t, k))
      j += std::string(R"(, ")") + k.name + R"(": )" + value_of(k, k.name);
  return j + extra + "}";
}

// The field of the InputError reading `json` raises ("" if none).
std::string refusal_of(const std::string& json) {
  try {
    (void)parse_scene(json, "lights.json");
  } catch (const InputError& e) {
    return e.where().field;
  }
  return "";
}

}  // namespace

TEST_CASE("light types: the declared keys are the keys the reader reads", "[scene][light]") {
  REQUIRE(light_types().size() == 4);
  for (const LightType* t : light_types()) {
    INFO(t->name);
    CHECK(refusal_of(scene_with(light_json(*t))).empty());
    // Without its emission, or without a required key, the light is refused at that key.
    for (const LightKey& k : t->keys) {
      if (!k.required) continue;
      const std::string field = refusal_of(scene_with(light_json(*t, k.name)));
      if (k.instead) {
        CHECK(field.empty() == false);  // the alternative is not given either
        // the alternative instead: read
        const std::string alt = light_json(*t, k.name, std::string(R"(, ")") + k.instead + R"(": [1, 0, 0])");
        CHECK(refusal_of(scene_with(alt)).empty());
      } else {
        CHECK(field.find(k.name) != std::string::npos);
      }
    }
    CHECK(refusal_of(scene_with(light_json(*t, t->emission_key))).find(t->emission_key) != std::string::npos);
    // A key no declaration names is refused.
    CHECK(refusal_of(scene_with(light_json(*t, "", R"(, "bogus": 1)"))).find("bogus") != std::string::npos);
    // A number's declared range is the reader's: just outside it is refused.
    for (const LightKey& k : t->keys) {
      if (std::string(k.value) != "number") continue;
      const std::string below = std::to_string(k.minimum - (k.exclusive_minimum ? 0.0 : 1.0));
      const std::string bad = light_json(*t, k.name, std::string(R"(, ")") + k.name + R"(": )" + below);
      CHECK(refusal_of(scene_with(bad)).find(k.name) != std::string::npos);
      if (k.maximum < 1e308) {
        const std::string above =
            light_json(*t, k.name, std::string(R"(, ")") + k.name + R"(": )" + std::to_string(k.maximum + 1.0));
        CHECK(refusal_of(scene_with(above)).find(k.name) != std::string::npos);
      }
    }
  }
}

TEST_CASE("light types: the schema's light definition is the registry's", "[scene][light]") {
  const auto s = api::light_schema();
  CHECK(s["properties"]["type"]["enum"] ==
        nlohmann::ordered_json::array({"point", "spot", "directional", "environment"}));
  CHECK(s["properties"]["cone_deg"]["exclusiveMinimum"] == 0.0);
  CHECK(s["properties"]["cone_deg"]["maximum"] == 90.0);
  const auto& spot = s["allOf"][1]["then"];
  CHECK(spot["required"] == nlohmann::ordered_json::array({"position", "cone_deg", "intensity"}));
  CHECK(spot["anyOf"][1]["required"][0] == "look_at");
  CHECK(s["allOf"][3]["then"]["required"] == nlohmann::ordered_json::array({"radiance"}));
}
