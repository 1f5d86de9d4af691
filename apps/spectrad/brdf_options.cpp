#include "brdf_options.h"

#include <algorithm>
#include <iostream>

#include "cli_common.h"
#include "spectrad/api/job.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"

namespace spectrad::cli {

using brdf::BrdfPtr;
namespace registry = spectrad::brdf;

// "--rho-d,--rho_d" for "rho_d": the field's name with hyphens, and as written.
std::string flag_names(const std::string& name) {
  std::string h = name;
  std::replace(h.begin(), h.end(), '_', '-');
  return h == name ? "--" + name : "--" + h + ",--" + name;
}

void add_model_options(CLI::App& cmd, ModelOptions& m, const std::string& model_flag) {
  std::string names;
  for (const auto& spec : registry::models()) names += (names.empty() ? "" : " | ") + spec.name;
  auto* opt = cmd.add_option(model_flag, m.model, names + " (merl:FILE and table:FILE are shorthands for --file)");
  if (!m.model.empty()) opt->capture_default_str();
  // One option per distinct parameter name, described by the first model that has it.
  std::map<std::string, std::vector<std::string>> used_by;
  std::vector<const registry::ParamSpec*> order;
  for (const auto& spec : registry::models())
    for (const auto& p : spec.params) {
      if (used_by[p.name].empty()) order.push_back(&p);
      used_by[p.name].push_back(spec.name);
    }
  for (const registry::ParamSpec* p : order) {
    std::string help = p->meaning;
    if (!p->unit.empty() && p->unit != "1") help += " [" + p->unit + "]";
    if (p->kind == registry::ParamKind::Fresnel) help += "; auto: from --metal, --eta/--k, --f0 or --ior";
    std::string models;
    for (const auto& n : used_by[p->name]) models += (models.empty() ? "" : ", ") + n;
    help += " (" + models + (p->default_value ? "; default " + *p->default_value : std::string()) + ")";
    const std::string name = p->name;
    cmd.add_option_function<std::string>(
        flag_names(name), [&m, name](const std::string& v) { m.values[name] = v; }, help);
    for (const std::string& old : p->deprecated_names)  // hidden; warns (CHANGELOG.md's rule)
      cmd.add_option_function<std::string>(
             "--" + old,
             [&m, name, old](const std::string& v) {
               const std::string flags = flag_names(name);
               std::cerr << "spectrad: warning: --" << old << " is deprecated: use " << flags.substr(0, flags.find(','))
                         << " (removed in " << api::kDeprecatedRemovedIn << ")\n";
               m.values[name] = v;
             },
             help)
          ->group("");
  }
  cmd.add_option("--f0", m.f0, "Schlick Fresnel: reflectance at normal incidence (with --fresnel schlick)");
  cmd.add_option("--ior", m.ior, "shorthand: n (a dielectric's eta) or n,k (a conductor's eta and k)");
  cmd.add_option("--material", m.material,
                 "shorthand: a metal (Au, Ag, Cu, Al: --metal) or a glass (N-BK7, BK7, fused-silica: --eta)");
}

// The model and its parameters as text, with the shorthands expanded and the Fresnel type
// of a microfacet model resolved from what was given (--fresnel auto, the default).
std::pair<const brdf::ModelSpec*, std::map<std::string, std::string>> model_values(const ModelOptions& m) {
  std::string name = m.model;
  std::map<std::string, std::string> v = m.values;
  for (const char* prefix : {"merl:", "table:"})
    if (name.rfind(prefix, 0) == 0) {
      v["file"] = name.substr(std::string(prefix).size());
      name = std::string(prefix).substr(0, std::string(prefix).size() - 1);
    }
  const registry::ModelSpec& spec = registry::model(name);
  if (!m.material.empty() && !m.ior.empty())
    throw InputError({"--material", 0, m.material}, "--material and --ior exclude each other");
  if (!m.material.empty()) {
    if (is_metal(m.material)) {
      v["metal"] = m.material;
    } else {
      (void)glass(m.material);  // InputError for a name that is neither
      v["eta"] = m.material;
    }
  }
  if (!m.ior.empty()) {
    const std::size_t commas = std::count(m.ior.begin(), m.ior.end(), ',');
    const auto n = parse_numbers(m.ior, commas + 1, "ior");
    if (n.size() > 2 || n[0] <= 0.0 || (n.size() == 2 && n[1] < 0.0))
      throw InputError({"--ior", 0, m.ior}, "give n > 0 or n,k with k >= 0");
    v["eta"] = fmt(n[0], 17);
    if (n.size() == 2 && n[1] > 0.0) v["k"] = fmt(n[1], 17);
  }
  if (!m.f0.empty()) v["f0"] = m.f0;
  if (spec.param("fresnel") != nullptr) {
    std::string& type = v["fresnel"];
    if (type.empty() || type == "auto") {
      type = v.count("metal") || v.count("k") ? "conductor"
             : v.count("f0")                  ? "schlick"
             : v.count("eta")                 ? "dielectric"
                                              : "none";
    } else if (type == "schlick" && !v.count("f0") && v.count("eta")) {
      // Schlick from an index: F0 = ((n - 1) / (n + 1))^2.
      const auto n = parse_finite_double(v["eta"]);
      if (!n) throw InputError({"--ior", 0, v["eta"]}, "Schlick's F0 from an index needs a number");
      v["f0"] = fmt(((*n - 1) / (*n + 1)) * ((*n - 1) / (*n + 1)), 17);
    }
    if (type == "none")
      for (const char* field : {"eta", "k", "metal", "f0"}) v.erase(field);
  }
  return {&spec, v};
}

BrdfPtr make_model(const ModelOptions& m) {
  const auto [spec, values] = model_values(m);
  return registry::build_from_text(*spec, values, false).outside;
}

ParametersUsed parameters_used(const ModelOptions& m) {
  const auto [spec, v] = model_values(m);
  ParametersUsed u{v, {}};
  for (const auto& p : spec->params)
    if (!u.values.count(p.name) && p.default_value) {
      u.values[p.name] = *p.default_value;
      u.defaulted.push_back(p.name);
    }
  return u;
}

}  // namespace spectrad::cli
