#pragma once
// The BRDF model options of the subcommands that are not yet jobs (brdf tabulate, the flux
// detector): one option per registry parameter (brdf/registry.h), as text, and the shorthands
// --ior, --material, --f0, handed to the library's model request (api/brdf_model.h).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/registry.h"

namespace spectrad::cli {

// The model options of every brdf subcommand come from the registry: --model picks the
// model, and only its parameters may be given.
struct ModelOptions {
  std::string model = "lambert", ior, material, f0;
  std::map<std::string, std::string> values;  ///< parameter -> text, as given
  /// True when any model parameter or shorthand was given.
  bool any_parameter() const { return !values.empty() || !ior.empty() || !material.empty() || !f0.empty(); }
};

/// "--rho-d,--rho_d" for "rho_d": the field's name with hyphens, and as written.
std::string flag_names(const std::string& name);

/// Adds `model_flag` (the model's name) and one option per registry parameter to `cmd`.
void add_model_options(CLI::App& cmd, ModelOptions& m, const std::string& model_flag = "--model");

/// The model the options name, built through the library's model request (api/brdf_model.h:
/// the shorthands expanded, the Fresnel type resolved); `job` names the request in errors.
brdf::BrdfPtr make_model(const ModelOptions& m, const std::string& job);

/// {"model_parameters": ..., "defaulted_parameters": [...]} of the model the options name.
nlohmann::ordered_json parameters_used(const ModelOptions& m, const std::string& job);

}  // namespace spectrad::cli
