// "point": an isotropic point light of intensity I [W/sr per nm] at `position`; irradiance
// falls as 1/r^2 (light/delta.h).
#include "spectrad/light/delta.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/light_types.h"

namespace spectrad::scene {

LightType point_light_type() {
  return {"point",
          "an isotropic point: intensity [W/sr per nm] at position, 1/r^2",
          "intensity",
          false,
          [](json_values::Obj& o, Light& l) {
            l.position = o.vec3("position");
            return json_values::EmissionGeometry{json_values::EmitterGeometry::Point, 0.0, 0.0};
          },
          [](const Light& l) -> light::LightPtr {
            return std::make_shared<light::PointLight>(l.position, l.emission.emission(), std::nullopt,
                                                       light::Attenuation{}, l.name);
          },
          {{"position", "vec3", "where the light is [m]"}}};
}

}  // namespace spectrad::scene
