#pragma once
// A BRDF model as a job's request: the parameters that choose and configure one (the brdf
// jobs, and the flux detector's reflectance), declared once from the BRDF registry.
//
//   model            a registry name (brdf/registry.h), or merl:FILE / table:FILE (shorthands
//                    for model merl / table with file FILE)
//   <registry name>  one parameter per distinct name of the registry (rho_d, alpha, eta, ...):
//                    a number, or for a colour or an index a spectrum's name or file (an
//                    index also a glass); only the chosen model's parameters may be given
//   ior              shorthand: n (a dielectric's eta) or n,k (a conductor's eta and k)
//   material         shorthand: a metal (Au, Ag, Cu, Al: metal) or a glass (N-BK7, BK7,
//                    fused-silica: eta)
//   f0               Schlick's reflectance at normal incidence
// A microfacet model's Fresnel type (fresnel: auto, the default) follows from what was given:
// metal or k a conductor, f0 Schlick, eta a dielectric, nothing none; fresnel schlick with an
// index takes F0 = ((n - 1) / (n + 1))^2 (Schlick 1994).
//
// Values travel typed: a number stays a double from either front end to the model (no
// formatting to text and back).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/brdf/registry.h"

namespace spectrad::api {

/// The model parameters, as ParamSpecs, the model's name first as `model_param`: "model"
/// (default lambert) for the brdf jobs; "detector_brdf" (no default: no reflection unless named)
/// for the flux detector.
std::vector<ParamSpec> brdf_model_params(const std::string& model_param = "model");

struct BrdfModelRequest {
  std::string model = "lambert";                   ///< a registry name, merl:FILE or table:FILE
  std::map<std::string, brdf::ModelValue> values;  ///< the registry parameters given
  std::optional<std::vector<double>> ior;          ///< n, or n,k
  std::optional<std::string> material;             ///< a metal or a glass
  std::optional<brdf::ModelValue> f0;              ///< Schlick's F0
  /// True when anything besides the model's name was given.
  bool any_parameter() const { return !values.empty() || ior || material || f0; }
};

/// The request's model parameters from bound arguments (the model's name under `model_param`).
BrdfModelRequest brdf_model_request(const Bound& b, const std::string& model_param = "model");

/// The model and its values with the shorthands expanded and the Fresnel type resolved.
struct ResolvedBrdf {
  const brdf::ModelSpec* spec = nullptr;
  std::map<std::string, brdf::ModelValue> values;
};
ResolvedBrdf resolve(const BrdfModelRequest& r, const std::string& job);

/// The model built for the spectral (rgb = false) or the RGB model.
brdf::BuiltModel build(const ResolvedBrdf& r, bool rgb = false);

/// Every parameter value the model is built with (those given, and the registry's defaults for
/// the rest) as {"model_parameters": {name: value}, "defaulted_parameters": [names]}: numbers as
/// numbers, names as text.
Report parameters_json(const ResolvedBrdf& r);

}  // namespace spectrad::api
