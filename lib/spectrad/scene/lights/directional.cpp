// "directional": parallel light travelling along `direction`, of irradiance E [W/m^2 per nm] on
// a surface facing it (light/delta.h; the light itself takes the direction towards it).
#include "spectrad/light/delta.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/light_types.h"

namespace spectrad::scene {

LightType directional_light_type() {
  return {"directional",
          "parallel light from direction: irradiance [W/m^2 per nm]",
          "irradiance",
          false,
          [](json_values::Obj& o, Light& l) {
            l.direction = o.unit("direction");
            return json_values::EmissionGeometry{json_values::EmitterGeometry::Directional, 0.0, 0.0};
          },
          [](const Light& l) -> light::LightPtr {
            // The scene gives the direction light travels; the light takes the one towards it.
            return std::make_shared<light::DirectionalLight>(-l.direction, l.emission.emission(), l.name);
          },
          {{"direction", "vec3", "the direction the light travels"}}};
}

}  // namespace spectrad::scene
