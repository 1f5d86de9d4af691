#pragma once
// spectrad brdf eval | albedo | check (Python: brdf_eval, brdf_albedo, brdf_check): a model of
// the registry (api/brdf_model.h) evaluated, integrated by one of the albedo methods
// (integrate/albedo.h, each with its own error estimate) or put through the consistency
// harness (validate/brdf_check.h).
//
// Directions are given as angles from the normal +z: theta in [0, 90] deg, phi any [deg], both
// pointing away from the surface (wi towards the light, wo towards the viewer). Wavelengths: one
// (wavelength_nm), or 400-700 nm every 20 nm. f_r is per steradian [1/sr]; the albedo is
// dimensionless.
#include <cstdint>
#include <optional>
#include <vector>

#include "spectrad/api/brdf_model.h"
#include "spectrad/api/job.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/spectrum/sampled.h"

namespace spectrad::api {

/// An estimate as reports show it (the brdf albedo job, Python's Brdf.albedo): albedo and
/// error_estimate (numbers at one wavelength, else arrays), error_basis, error_is_bound,
/// evaluations, invalid_samples, counters {invalid, nan, inf}, effective_samples (MC), variance
/// (MC, QMC).
Report estimate_json(const integrators::Estimate& e, bool single);

/// The wavelengths of a BRDF job: one [nm] (finite, > 0), or 400-700 nm every 20 nm.
SampledWavelengths brdf_wavelengths(std::optional<double> nm, const std::string& job);

struct BrdfEvalRequest {
  BrdfModelRequest model;
  std::array<double, 2> wi_deg{}, wo_deg{};  ///< theta, phi [deg]
  std::optional<double> wavelength_nm;
};
Report brdf_eval(const BrdfEvalRequest& r);

struct BrdfAlbedoRequest {
  BrdfModelRequest model;
  double theta_o_deg = 0.0;
  std::optional<double> wavelength_nm;
  integrators::Options options;
  bool hemispherical = false, incident = false;
};
Report brdf_albedo(const BrdfAlbedoRequest& r);

struct BrdfCheckRequest {
  BrdfModelRequest model;
  std::uint64_t seed = 12345;
  int samples = 200000;  ///< chi2 samples per viewing angle
};
/// The report holds `unexpected_failures`: a check the model claims to pass failed.
Report brdf_check(const BrdfCheckRequest& r);

}  // namespace spectrad::api
