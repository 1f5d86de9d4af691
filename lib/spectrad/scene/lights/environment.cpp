// "environment": uniform radiance L [W/(m^2 sr) per nm] from every direction, or an environment
// map (a latitude-longitude emission texture, light/infinite.h EnvMapLight).
#include "spectrad/light/infinite.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/light_types.h"

namespace spectrad::scene {

LightType environment_light_type() {
  return {"environment",
          "uniform radiance from every direction [W/(m^2 sr) per nm]",
          "radiance",
          true,
          [](json_values::Obj&, Light&) {
            return json_values::EmissionGeometry{json_values::EmitterGeometry::Environment, 0.0, 0.0};
          },
          [](const Light& l) -> light::LightPtr {
            if (l.map) return std::make_shared<light::EnvMapLight>(l.map, l.map_weights, l.emission.emission(), l.name);
            return std::make_shared<light::EnvironmentLight>(l.emission.emission(), l.name);
          }};
}

}  // namespace spectrad::scene
