#pragma once
// The BRDF consistency harness (used by `spectrad brdf check` and the test suite).
//
//   chi2             sample() against pdf(): directions binned in (cos theta_i, phi) for
//                    several wo; expected counts from integrating pdf over each bin (a
//                    16 x 16 Gauss-Legendre rule per bin), invalid samples in a bin of their
//                    own, bins with expected < 5 pooled; p-value against alpha = 0.01 with a
//                    Sidak correction over the wo tested; fixed seed (reported).
//   weight_identity  weight = f cos / pdf for every valid non-delta sample (relative 1e-6).
//   reciprocity      max |f(wi, wo) - f(wo, wi)| / f over random pairs.
//   energy           max directional albedo over theta_o and the wavelengths (Gauss-Legendre,
//                    checked to <= 1 + its error estimate).
//   furnace          microfacet only: Heitz 2014's weak white furnace test,
//                    integral of G1(wo) max(0, wo . h) D(h) / cos(theta_o) dh = 1.
// `expected` is what the model claims (its flags): a non-reciprocal model is expected to
// fail reciprocity, and the report says so instead of hiding it.
#include <cstdint>
#include <string>
#include <vector>

#include "spectrad/brdf/brdf.h"

namespace spectrad::brdf {

struct CheckResult {
  std::string name;
  bool passed = false;
  bool expected = true;  ///< false when the model does not claim the property
  double figure = 0.0;   ///< the check's statistic (p-value, max error, max albedo, ...)
  std::string detail;
};

struct CheckOptions {
  std::uint64_t seed = 12345;
  int chi2_samples = 200000;
  int theta_bins = 10, phi_bins = 20;
  std::vector<double> theta_o_deg = {0.0, 30.0, 60.0, 80.0};
  double wavelength_nm = 550.0;
};

std::vector<CheckResult> check_brdf(const Brdf& f, const CheckOptions& o = {});

}  // namespace spectrad::brdf
