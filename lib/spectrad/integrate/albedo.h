#pragma once
// The hemispherical reflection integral for a BRDF:
//   rho(wo, lambda) = integral over the upper hemisphere of f_r(wi, wo, lambda) cos(theta_i) d wi
// (directional albedo; the reflected radiance under a uniform environment of radiance L is
// rho L), by several methods, each reporting its own error.
//
//   gauss      product Gauss-Legendre in cos(theta) (n nodes) x periodic trapezoid in phi
//              (2n nodes); error = |I(n) - I(n/2)| (an a-posteriori difference: reliable for
//              smooth integrands, blind to lobes narrower than the node spacing, so it is
//              widened by the same MC cross-check as `adaptive` when they disagree)
//   adaptive   h-adaptive cubature on (cos theta, phi): each cell by 8 x 8 and 4 x 4
//              Gauss-Legendre, the cell with the largest |G8 - G4| split in four until the
//              sum of |G8 - G4| (the reported error, conservative) is below `tolerance`;
//              cells holding 64 directions drawn through the BRDF's sampling map are split
//              first (narrow lobes otherwise fall between the nodes), and a 4096-sample
//              BRDF-sampled MC cross-check widens the error if the two disagree
//   lobe       lobe-aligned quadrature: the BRDF's own sampling map u -> wi is a change of
//              variables centred on its lobe; the integrand f cos / pdf is integrated over the
//              unit square by product Gauss-Legendre (split at the lobe-selection breaks);
//              error = |I(n) - I(n/2)|
//   mc-uniform, mc-cosine, mc-brdf
//              Monte Carlo with uniform, cosine-weighted or the BRDF's own sampling;
//              error = 3 standard errors (99.7 % for a normal mean); variance and effective
//              sample size reported. Uniform and cosine sampling of a narrow lobe rarely hit
//              it and their sample variance then underestimates the error: their error is
//              widened by the BRDF-sampling cross-check too
//   mis        one BRDF sample and one cosine sample per iteration, power heuristic
//              (Veach 1997): robust when the BRDF's sampler misses part of the integrand
//   qmc-sobol, qmc-halton
//              randomised QMC (Owen-scrambled Sobol' / Cranley-Patterson-rotated Halton) with
//              the BRDF's sampling, 8 independent replicas; error = 3.5 standard errors of
//              their mean (Student t, 7 d.o.f., 99 %)
// Delta BRDFs have no integral: their albedo is their delta weight (exact).
#include <cstdint>
#include <string>
#include <string_view>

#include "spectrad/brdf/brdf.h"

namespace spectrad::integrators {

enum class Method { Gauss, Adaptive, Lobe, McUniform, McCosine, McBrdf, Mis, QmcSobol, QmcHalton };
Method parse_method(std::string_view name);
const char* to_string(Method m);

struct Options {
  Method method = Method::Gauss;
  int samples = 4096;                ///< MC/QMC samples (per replica for QMC)
  int gauss_n = 64;                  ///< Gauss-Legendre nodes in cos(theta)
  std::uint64_t seed = 1;            ///< MC/QMC seed (reported)
  double tolerance = 1e-6;           ///< adaptive: target absolute error
  long max_evaluations = 4'000'000;  ///< adaptive: budget
  /// The 4096-sample BRDF-sampled cross-check that widens the error of gauss, adaptive,
  /// mc-uniform and mc-cosine (above). Off only to time a method alone (spectrad bench):
  /// their own error estimate can then miss a narrow lobe.
  bool sampling_check = true;
};

struct Estimate {
  SampledSpectrum value;
  SampledSpectrum error;           ///< the method's own error estimate (see above)
  SampledSpectrum variance;        ///< of the mean (MC/QMC); empty for quadrature
  long evaluations = 0;            ///< BRDF evaluations or samples
  long invalid_samples = 0;        ///< samples with pdf 0 or a non-finite weight (counted as 0)
  long nan_samples = 0;            ///< of those, samples whose contribution was NaN
  long inf_samples = 0;            ///< of those, samples whose contribution was infinite
  double effective_samples = 0.0;  ///< MC: (sum w)^2 / sum w^2 at the first wavelength
  std::string method;
};

Estimate directional_albedo(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, const Options& o);

/// Widens e.error where e disagrees with a 4096-sample BRDF-sampled MC estimate by more
/// than both errors (used by the deterministic rules).
void widen_by_sampling_check(Estimate& e, const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l,
                             const Options& o);

/// Hemispherical-hemispherical albedo rho_hh = (1/pi) integral rho(wo) cos(theta_o) d wo, by
/// 12-point Gauss-Legendre in cos(theta_o) x 8-point trapezoid in phi_o over directional
/// albedos computed with `o`; error = the cosine-weighted mean of their errors plus the
/// outer rule's |I(12) - I(6)|.
Estimate hemispherical_albedo(const brdf::Brdf& f, const SampledWavelengths& l, const Options& o);

/// Reflected radiance from a directional light (delta: no integral) of normal irradiance
/// E(lambda) arriving from `wi`: L_r = f(wi, wo) E cos(theta_i).
SampledSpectrum reflected_directional(const brdf::Brdf& f, const brdf::Vec3& wi, const brdf::Vec3& wo,
                                      const SampledSpectrum& irradiance, const SampledWavelengths& l);

}  // namespace spectrad::integrators
