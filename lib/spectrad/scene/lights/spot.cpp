// "spot": a point light in a cone about `direction` (or towards `look_at`): full intensity
// within cone_deg - falloff_deg of the axis, pbrt-v4's smoothstep to zero at cone_deg
// (light::SpotCone).
#include <cmath>

#include "spectrad/light/delta.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/light_types.h"

namespace spectrad::scene {

LightType spot_light_type() {
  return {"spot",
          "a point in a cone (cone_deg, falloff_deg): intensity inside it",
          "intensity",
          false,
          [](json_values::Obj& o, Light& l) {
            l.position = o.vec3("position");
            if (o.has("look_at")) {
              const Vec3 d = o.vec3("look_at") - l.position;
              if (!(d.norm() > 0.0)) o.fail("must differ from position", "look_at");
              l.direction = d.normalized();
            } else {
              l.direction = o.unit("direction");
            }
            const double cone = o.num("cone_deg");
            const double falloff = o.num("falloff_deg", 0.0);
            if (!(cone > 0.0 && cone <= 90.0)) o.fail("must be in (0, 90]", "cone_deg");
            if (!(falloff >= 0.0 && falloff <= cone)) o.fail("must be in [0, cone_deg]", "falloff_deg");
            l.cos_outer = std::cos(cone * constants::kDegree);
            l.cos_inner = std::cos((cone - falloff) * constants::kDegree);
            // Solid-angle integral of the falloff: 2 pi [(1 - cos_inner) + (cos_inner - cos_outer) / 2]
            // (the smoothstep integrates to 1/2 over its interval).
            return json_values::EmissionGeometry{
                json_values::EmitterGeometry::Spot,
                2.0 * constants::kPi * ((1.0 - l.cos_inner) + 0.5 * (l.cos_inner - l.cos_outer)), 0.0};
          },
          [](const Light& l) -> light::LightPtr {
            return std::make_shared<light::PointLight>(l.position, l.emission.emission(),
                                                       light::SpotCone{l.direction, l.cos_inner, l.cos_outer},
                                                       light::Attenuation{}, l.name);
          },
          {{"position", "vec3", "where the light is [m]"},
           {"direction", "vec3", "the cone's axis: the direction the light travels", true, "look_at"},
           {"look_at", "vec3", "a point on the cone's axis (instead of direction) [m]", false},
           {"cone_deg", "number", "the cone's half-angle [deg]", true, nullptr, 0.0, 90.0, true},
           {"falloff_deg", "number", "the smoothstep's width inside the cone's edge [deg] (default 0)", false, nullptr,
            0.0}}};
}

}  // namespace spectrad::scene
