#pragma once
// The peak-centred albedo rule (integrate/albedo.h, method "peak"): where the integrand
// f cos peaks and how wide it is, and the product rule gathered about it. Internal to
// integrate/albedo.cpp.
#include <algorithm>
#include <cmath>

#include "spectrad/brdf/brdf.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators::detail {

// Where the integrand f cos peaks, and how far it reaches: the lobe a peak-centred rule
// gathers its nodes around. Taken from the directions the BRDF's sampler gives at the centres
// of a 16 x 16 grid (inside its lobes by construction): the peak is the largest f cos among
// them, the widths the largest distance in mu and in azimuth from the peak of a direction whose
// f cos is at least half the peak's (two evaluations per probe, counted).
struct Peak {
  double mu = 0.5, phi = 0.0;  ///< the peak direction
  double w_mu = 1.0;           ///< half-maximum half-width in mu
  double d_phi = warp::kPi;    ///< half-maximum half-width in azimuth on the peak's row [rad]

  /// The azimuthal concentration s = tan(d / 2) (at most 1: the identity) of the row at mu:
  /// a lobe of the form g((dtheta / W)^2 + (dphi sin theta / D)^2) with g falling like a
  /// squared Cauchy density (GGX) has, on a row dtheta away from the peak, the half-width
  /// D sqrt(1 + (dtheta / W)^2) / sin theta in azimuth; W and D from the peak row's widths.
  [[nodiscard]] double s_phi(double row_mu) const {
    const double sp = std::sqrt(std::max(0.0, 1.0 - mu * mu)), sr = std::sqrt(std::max(0.0, 1.0 - row_mu * row_mu));
    const double w_theta = w_mu / std::max(sp, 1e-3);
    const double dt = (std::acos(std::clamp(row_mu, -1.0, 1.0)) - std::acos(std::clamp(mu, -1.0, 1.0))) / w_theta;
    const double d = d_phi * std::max(sp, 1e-3) * std::sqrt(1.0 + dt * dt) / std::max(sr, 1e-12);
    return std::clamp(std::tan(0.5 * std::min(d, 0.5 * warp::kPi)), 1e-7, 1.0);
  }
};

/// The peak and its widths from 256 directions of the BRDF's sampling map (two evaluations
/// per probe, added to `evals`).
Peak find_peak(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, long& evals);

/// The rule with n nodes-worth in mu and 2n in phi per row (evaluations added to `evals`).
SampledSpectrum peak_rule(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, const Peak& p, int n,
                          long& evals);

}  // namespace spectrad::integrators::detail
