#include "spectrad/api/vocabularies.h"

#include <algorithm>
#include <cctype>

#include "spectrad/scene/light_types.h"

#include "spectrad/api/render_request.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/color/adaptation.h"
#include "spectrad/color/batch.h"
#include "spectrad/color/cct.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/upsample.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/integrate/reflected.h"
#include "spectrad/numeric/simd.h"
#include "spectrad/radiometry/flux.h"
#include "spectrad/render/options.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/shade_mesh.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/texture/texture.h"

namespace spectrad::api {
namespace {

// The BRDF registry's models as a vocabulary (their parameters: `spectrad brdf list`).
VocabularyInfo brdf_models() {
  VocabularyInfo v{"brdf", "a BRDF model", "reflection models (parameters: brdf list)", {}};
  for (const brdf::ModelSpec& m : brdf::models()) v.terms.push_back({m.name, m.summary, ""});
  return v;
}

// The built-in spectra by name, each with its quantity and source.
VocabularyInfo named_spectra() {
  static const std::vector<std::string> names = builtin_spectrum_names();
  static const std::vector<std::string> about = [] {
    std::vector<std::string> a;
    a.reserve(names.size());  // the terms view these strings: no reallocation may move them
    for (const std::string& n : names) {
      if (n.find('<') != std::string::npos) {
        a.emplace_back(n[0] == 'D' ? "CIE daylight at <cct> K, 4000-25000 (CIE 15:2004 Sec. 3.1)"
                                   : "Planck's law at <K> kelvin [W m^-2 sr^-1 nm^-1]");
        continue;
      }
      const Spectrum s = resolve_spectrum(n, "spectrum");
      const SpectrumInfo& i = s.info();
      a.push_back(i.quantity + " (" + i.source + ")");
    }
    return a;
  }();
  VocabularyInfo v{"spectrum", "a named spectrum", "built-in illuminants and test colour samples (or give a file)", {}};
  for (std::size_t i = 0; i < names.size(); ++i) v.terms.push_back({names[i], about[i], ""});
  return v;
}

}  // namespace

const std::vector<VocabularyInfo>& vocabularies() {
  static const std::vector<VocabularyInfo> all = {
      brdf_models(),
      scene::light_type_names().info(),
      integrators::method_names().info(),
      integrators::reflect_method_names().info(),
      flux::source_kind_names().info(),
      flux::detector_kind_names().info(),
      flux::method_names().info(),
      brdf::fresnel_kind_names().info(),
      render_mode_names().info(),
      render::color_model_names().info(),
      render::sampler_names().info(),
      render::wavelength_density_names().info(),
      render::dispersion_names().info(),
      render::direct_colour_names().info(),
      observer_names().info(),
      named_spectra(),
      tristimulus_method_names().info(),
      rgb_space_names().info(),
      adaptation_names().info(),
      cct_method_names().info(),
      delta_e_formula_names().info(),
      simd::isa_names().info(),
      upsample_method_names().info(),
      file_extrapolation_names().info(),
      shade::encoding_names().info(),
      shade::highlight_names().info(),
      texture::wrap_names().info(),
      texture::filter_names().info(),
      texture::out_of_range_names().info(),
      texture::spectral_rgb_names().info(),
  };
  return all;
}

const VocabularyInfo& vocabulary(std::string_view name) {
  std::vector<std::string> names;
  for (const VocabularyInfo& v : vocabularies()) {
    if (v.name == name) return v;
    names.emplace_back(v.name);
  }
  throw InputError({"list", 0, std::string(name)}, "no such vocabulary; choose one of " + either_of(names));
}

nlohmann::ordered_json to_json(const VocabularyInfo& v) {
  nlohmann::ordered_json terms = nlohmann::ordered_json::array();
  for (const Term& t : v.terms) {
    nlohmann::ordered_json aliases = nlohmann::ordered_json::array();
    for (std::string_view a : t.alias_list()) aliases.push_back(std::string(a));
    terms.push_back({{"name", t.name}, {"description", t.description}, {"aliases", aliases}});
  }
  return {{"name", v.name}, {"description", v.description}, {"terms", terms}};
}

ParamSpec choice_param(std::string name, const VocabularyInfo& v, std::string help, std::string default_name) {
  ParamSpec p = param(std::move(name), Kind::Choice, "", std::move(help));
  for (const Term& t : v.terms) {
    p.choices.emplace_back(t.name);
    for (std::string_view a : t.alias_list()) p.choice_aliases.emplace_back(std::string(a), std::string(t.name));
  }
  if (!default_name.empty()) p.default_value = std::move(default_name);
  return p;
}

namespace {

// What a light's emission key holds (the emission itself: docs/scene-format.md).
const char* emission_meaning(const std::string& key) {
  if (key == "intensity") return "spectral intensity [W sr^-1 nm^-1]";
  if (key == "irradiance") return "spectral irradiance on a surface facing it [W m^-2 nm^-1]";
  if (key == "radiance") return "spectral radiance [W m^-2 sr^-1 nm^-1]";
  return "the emission";
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

nlohmann::ordered_json light_schema() {
  using J = nlohmann::ordered_json;
  // Each key once, in the order the types first use it; its meaning per type ("Point and spot: ...").
  struct KeyUse {
    std::string name;
    J value;
    std::vector<std::pair<std::string, std::string>> uses;  // (meaning, type)
  };
  std::vector<KeyUse> keys;
  const auto use = [&](const std::string& name, const J& value, const std::string& meaning, const char* type) {
    auto it = std::find_if(keys.begin(), keys.end(), [&](const KeyUse& k) { return k.name == name; });
    if (it == keys.end()) it = keys.insert(keys.end(), KeyUse{name, value, {}});
    it->uses.emplace_back(meaning, type);
  };
  J types = J::array(), rules = J::array();
  for (const scene::LightType* t : scene::light_types()) {
    types.push_back(t->name);
    J required = J::array(), any_of = J::array();
    for (const scene::LightKey& k : t->keys) {
      const std::string kind = k.value;
      J value = kind == "vec3" ? J{{"$ref", "#/$defs/vec3"}}
                : kind == "matrix3"
                    ? J{{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 9}, {"maxItems", 9}}
                    : J{{"type", "number"}};
      if (kind.rfind("enum:", 0) == 0) {
        J names = J::array();
        std::string rest = kind.substr(5);
        for (std::size_t at = 0; at != std::string::npos;) {
          const std::size_t comma = rest.find(',', at);
          names.push_back(rest.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
          at = comma == std::string::npos ? comma : comma + 1;
        }
        value = J{{"enum", names}};
      }
      if (k.minimum > -1e308) value[k.exclusive_minimum ? "exclusiveMinimum" : "minimum"] = k.minimum;
      if (k.maximum < 1e308) value["maximum"] = k.maximum;
      use(k.name, value, k.description, t->name);
      if (!k.required) continue;
      if (k.instead)
        any_of = J::array({J{{"required", J::array({k.name})}}, J{{"required", J::array({k.instead})}}});
      else
        required.push_back(k.name);
    }
    // An environment's radiance may also be a map (light::EnvMapLight, docs/textures.md).
    use(t->emission_key,
        t->environment
            ? J{{"oneOf", J::array({J{{"$ref", "#/$defs/emission"}}, J{{"$ref", "#/$defs/emission_texture"}}})}}
            : J{{"$ref", "#/$defs/emission"}},
        emission_meaning(t->emission_key), t->name);
    required.push_back(t->emission_key);
    J then{{"required", required}};
    if (!any_of.empty()) then["anyOf"] = any_of;
    rules.push_back({{"if", {{"properties", {{"type", {{"const", t->name}}}}}}}, {"then", then}});
  }
  J properties{{"type", {{"enum", types}}}, {"name", {{"type", "string"}}}};
  for (KeyUse& k : keys) {
    // "Point and spot: where the light is [m]"; different meanings joined by "; ".
    std::vector<std::pair<std::string, std::vector<std::string>>> by_meaning;
    for (const auto& use_of : k.uses) {
      const std::string& meaning = use_of.first;
      auto it = std::find_if(by_meaning.begin(), by_meaning.end(), [&](const auto& m) { return m.first == meaning; });
      if (it == by_meaning.end()) it = by_meaning.insert(by_meaning.end(), {meaning, {}});
      it->second.push_back(use_of.second);
    }
    std::string text;
    for (const auto& [meaning, ts] : by_meaning) {
      std::string who = ts.front();
      for (std::size_t i = 1; i < ts.size(); ++i) {
        who += i + 1 == ts.size() ? " and " : ", ";
        who += ts[i];
      }
      text += text.empty() ? capitalised(who) : "; " + who;
      text += ": ";
      text += meaning;
    }
    k.value["description"] = text + ".";
    properties[k.name] = k.value;
  }
  return {{"type", "object"},
          {"additionalProperties", false},
          {"required", J::array({"type"})},
          {"properties", properties},
          {"allOf", rules}};
}

}  // namespace spectrad::api
