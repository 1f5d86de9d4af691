#pragma once
// The sampled estimator families of directional_albedo (integrate/albedo.h): Monte Carlo
// (mc-uniform, mc-cosine, mc-brdf, mis; 3 standard errors) and randomised QMC (qmc-sobol,
// qmc-halton; 3.5 standard errors of 8 replicas). Each takes the estimate albedo.cpp has begun
// (its method named) and fills its value, error, variance and counters. Internal to integrate/.
#include "spectrad/integrate/albedo.h"

namespace spectrad::integrators::detail {

Estimate by_monte_carlo(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, const Options& o,
                        Estimate e);
Estimate by_qmc(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, const Options& o, Estimate e);

}  // namespace spectrad::integrators::detail
