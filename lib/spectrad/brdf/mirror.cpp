// A smooth mirror: a delta reflection into the mirror direction with a reflectance (brdf.h).
#include "spectrad/brdf/detail/model_specs.h"

namespace spectrad::brdf {

BrdfPtr make_mirror(Param r) {
  return make_specular_reflector("mirror", [r = std::move(r)](double, const SampledWavelengths& l) { return r.at(l); });
}

ModelSpec specs::mirror() {
  ModelSpec m;
  m.name = "mirror";
  m.summary = "a perfect mirror with a reflectance (delta reflection)";
  m.params = {colour("reflectance", "reflectance into the mirror direction", "1")};
  m.make = [](const ModelArgs& a) { return BuiltModel{make_mirror(a.param("reflectance")), nullptr, false}; };
  m.edges = {{"", {{"reflectance", "0.9"}}, true}};
  return m;
}

}  // namespace spectrad::brdf
