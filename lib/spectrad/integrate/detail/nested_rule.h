#pragma once
// The nested adaptive Gauss-Kronrod albedo rule (integrate/albedo.h, method "nested"): QUADPACK's
// QAG (Piessens et al. 1983) in phi outside and cos(theta) inside, with breaks graded about the
// integrand's peak. Internal to integrate/albedo.cpp.
#include "spectrad/brdf/brdf.h"

namespace spectrad::integrators::detail {

/// The albedo integral of f cos over the hemisphere at wo to the absolute `tolerance` (or
/// `max_evaluations`), its error estimate into `err`, evaluations added to `evals`.
SampledSpectrum nested_rule(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, double tolerance,
                            long max_evaluations, SampledSpectrum& err, long& evals);

}  // namespace spectrad::integrators::detail
