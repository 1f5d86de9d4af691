#pragma once
// The models' registry entries (brdf/registry.h), one function per model file, and small
// helpers to write ParamSpecs. Private to brdf/: registry.cpp lists the entries.
#include <limits>
#include <string>

#include "spectrad/brdf/registry.h"

namespace spectrad::brdf::specs {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

ModelSpec lambert();
ModelSpec oren_nayar();
ModelSpec phong_classic();
ModelSpec phong_normalized();
ModelSpec blinn_phong();
ModelSpec ward();
ModelSpec ggx();
ModelSpec beckmann();
ModelSpec conductor();
ModelSpec mirror();
ModelSpec dielectric();
ModelSpec merl();
ModelSpec table();

inline ParamSpec colour(std::string name, std::string meaning, std::optional<std::string> def = std::nullopt) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Colour;
  p.unit = "1";
  p.meaning = std::move(meaning);
  p.default_value = std::move(def);
  return p;
}
inline ParamSpec index(std::string name, std::string meaning) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Index;
  p.unit = "1";
  p.meaning = std::move(meaning);
  return p;
}
inline ParamSpec number(std::string name, std::string unit, std::string meaning, std::optional<std::string> def,
                        double min, double max, bool min_exclusive = false) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Number;
  p.unit = std::move(unit);
  p.meaning = std::move(meaning);
  p.default_value = std::move(def);
  p.min = min;
  p.max = max;
  p.min_exclusive = min_exclusive;
  return p;
}
inline ParamSpec choice(std::string name, std::string meaning, std::vector<std::string> choices,
                        std::optional<std::string> def) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Choice;
  p.unit = "";
  p.meaning = std::move(meaning);
  p.choices = std::move(choices);
  p.default_value = std::move(def);
  return p;
}
/// The registry entry of a diffuse + glossy lobe model (brdf/detail/lobed.h): parameters kd, ks,
/// exponent, and the stress edges over the exponent's eleven decades; `make` builds it.
ModelSpec lobed_model(std::string name, std::string summary, BrdfPtr (*make)(Param kd, Param ks, double n));

/// The registry entry of a measured model read from a file (parameter `file`): `read` builds
/// the spectral instance; the RGB model projects it (brdf/rgb_projected.h).
ModelSpec measured_model(std::string name, std::string summary, BrdfPtr (*read)(const std::string& path));

/// The anisotropic roughness triple alpha | alpha_x + alpha_y (>= min; `exclusive`: > min).
std::vector<ParamSpec> roughness(double min, bool exclusive);

}  // namespace spectrad::brdf::specs
