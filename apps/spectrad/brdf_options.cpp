#include "brdf_options.h"

#include <algorithm>
#include <iostream>

#include "cli_common.h"
#include "spectrad/api/brdf_model.h"
#include "spectrad/api/job.h"
#include "spectrad/error.h"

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

namespace {

// The options as the library's model request (api/brdf_model.h): the same conversion and
// checks as every job's, under the job's name `job`.
api::ResolvedBrdf resolved(const ModelOptions& m, const std::string& job) {
  static const std::vector<api::ParamSpec> params = api::brdf_model_params();
  api::Args args{{"model", m.model}};
  for (const auto& [name, text] : m.values) args.push_back({name, text});
  if (!m.ior.empty()) args.push_back({"ior", m.ior});
  if (!m.material.empty()) args.push_back({"material", m.material});
  if (!m.f0.empty()) args.push_back({"f0", m.f0});
  return api::resolve(api::brdf_model_request(api::Bound(job, params, args)), job);
}

}  // namespace

BrdfPtr make_model(const ModelOptions& m, const std::string& job) { return api::build(resolved(m, job)).outside; }

Json parameters_used(const ModelOptions& m, const std::string& job) { return api::parameters_json(resolved(m, job)); }

}  // namespace spectrad::cli
