#include "spectrad/scene/light_types.h"

#include "spectrad/scene/detail/json_values.h"

namespace spectrad::scene {

// The light types' registrations: one line each (each type is its own file under lights/).
LightType point_light_type();
LightType spot_light_type();
LightType directional_light_type();
LightType environment_light_type();

const std::vector<const LightType*>& light_types() {
  static const LightType all[] = {
      point_light_type(),        // lights/point.cpp
      spot_light_type(),         // lights/spot.cpp
      directional_light_type(),  // lights/directional.cpp
      environment_light_type(),  // lights/environment.cpp
  };
  static const std::vector<const LightType*> pointers = [] {
    std::vector<const LightType*> p;
    for (const LightType& t : all) p.push_back(&t);
    return p;
  }();
  return pointers;
}

const Vocabulary<const LightType*>& light_type_names() {
  static const std::vector<Entry<const LightType*>> terms = [] {
    std::vector<Entry<const LightType*>> t;
    for (const LightType* l : light_types()) t.push_back({l, {l->name, l->description, ""}});
    return t;
  }();
  static const Vocabulary<const LightType*> vocabulary(
      "light", "a light type", "the scene's lights (an area light is a shape with an emission)", terms);
  return vocabulary;
}

}  // namespace spectrad::scene
