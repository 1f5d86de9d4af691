#pragma once
// The BRDF model options shared by the brdf subcommands and the flux detector: one option
// per registry parameter (brdf/registry.h), as text, and the shorthands --ior, --material,
// --f0.
#include <CLI/CLI.hpp>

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

/// The model and its parameters as text, with the shorthands expanded and the Fresnel type
/// of a microfacet model resolved from what was given (--fresnel auto, the default).
std::pair<const brdf::ModelSpec*, std::map<std::string, std::string>> model_values(const ModelOptions& m);

brdf::BrdfPtr make_model(const ModelOptions& m);

/// Every parameter value the model is built with, as text: those given (shorthands expanded)
/// and the registry's defaults for the rest, with the names that took a default.
struct ParametersUsed {
  std::map<std::string, std::string> values;
  std::vector<std::string> defaulted;
};
ParametersUsed parameters_used(const ModelOptions& m);

}  // namespace spectrad::cli
