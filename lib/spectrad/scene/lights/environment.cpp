// "environment": uniform radiance L [W/(m^2 sr) per nm] from every direction, or an environment
// map (a latitude-longitude or equal-area octahedral emission texture in its frame, light/infinite.h
// EnvMapLight).
#include <cmath>

#include "spectrad/light/infinite.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/light_types.h"

namespace spectrad::scene {

LightType environment_light_type() {
  return {"environment",
          "uniform radiance from every direction [W/(m^2 sr) per nm]",
          "radiance",
          true,
          [](json_values::Obj& o, Light& l) {
            if (o.has("frame")) {
              // World directions to the map's coordinates: an orthogonal 3 x 3 matrix, row by row.
              const json_values::json& f = o.raw("frame");
              if (!f.is_array() || f.size() != 9) o.fail("must be 9 numbers, a 3 x 3 matrix row by row", "frame");
              Eigen::Matrix3d m;
              for (int i = 0; i < 9; ++i) {
                const json_values::json& v = f[static_cast<std::size_t>(i)];
                if (!v.is_number() || !std::isfinite(v.get<double>())) o.fail("must be finite numbers", "frame");
                m(i / 3, i % 3) = v.get<double>();
              }
              if (!((m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9))
                o.fail("must be orthogonal (a rotation, possibly with a reflection)", "frame");
              l.map_frame = m;
            }
            const std::string mapping = o.str("mapping", "latlong");
            if (mapping != "latlong" && mapping != "equal-area-octahedral")
              o.fail("must be \"latlong\" or \"equal-area-octahedral\"", "mapping");
            if (mapping != "latlong" && !json_values::is_texture(o.raw("radiance")))
              o.fail("applies to an environment map (a radiance texture)", "mapping");
            l.map_mapping = mapping == "latlong" ? light::EnvMapping::LatLong : light::EnvMapping::EqualAreaOctahedral;
            return json_values::EmissionGeometry{json_values::EmitterGeometry::Environment, 0.0, 0.0};
          },
          [](const Light& l) -> light::LightPtr {
            if (l.map)
              return std::make_shared<light::EnvMapLight>(l.map, l.map_weights, l.emission.emission(), l.name,
                                                          l.map_frame, l.map_mapping);
            return std::make_shared<light::EnvironmentLight>(l.emission.emission(), l.name);
          },
          {{"frame", "matrix3",
            "an environment map's frame: world directions to the map's coordinates (orthogonal, row by row)", false},
           {"mapping", "enum:latlong,equal-area-octahedral",
            "how an environment map covers the sphere (default latlong; equal-area-octahedral: pbrt-v4's)", false}}};
}

}  // namespace spectrad::scene
