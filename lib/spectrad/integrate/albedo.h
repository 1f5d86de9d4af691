#pragma once
// The hemispherical reflection integral for a BRDF:
//   rho(wo, lambda) = integral over the upper hemisphere of f_r(wi, wo, lambda) cos(theta_i) d wi
// (directional albedo; the reflected radiance under a uniform environment of radiance L is
// rho L), by several methods, each reporting its own error.
//
//   gauss      product Gauss-Legendre in cos(theta) (n nodes) x periodic trapezoid in phi
//              (2n nodes)
//   adaptive   h-adaptive cubature on (cos theta, phi): each cell by 8 x 8 and 4 x 4
//              Gauss-Legendre, the cell with the largest error split in four until the total
//              is below `tolerance`; the cells holding directions drawn through the BRDF's
//              sampling map (its 8 x 8 cell centres and its tails) are split first, so no
//              narrow lobe falls between the nodes of the first rules
//   nested     nested adaptive Gauss-Kronrod (7, 15) (QUADPACK's QAG, Piessens et al. 1983, as
//              scipy's nquad nests it): in phi round the circle from the integrand's peak, of
//              each row's integral in cos(theta) (a break at the peak's cos(theta)), each level
//              bisecting its interval of largest error until its share of `tolerance` is met
//   lobe       lobe-aligned quadrature: the BRDF's own sampling map u -> wi is a change of
//              variables centred on its lobe; the integrand f cos / pdf is integrated over the
//              unit square by product Gauss-Legendre (split at the lobe-selection breaks)
//   peak       peak-centred quadrature: the integrand's peak and half-maximum widths found
//              from 256 directions of the BRDF's sampling map; in cos(theta), Gauss-Legendre
//              after a tangent map on a core of 4 widths about the peak and on geometrically
//              graded panels beyond it (and up from the horizon); per row in phi, the periodic
//              trapezoid after a Moebius map of the circle that gathers nodes about the peak.
//              The domain stays the hemisphere, so a lobe cut by the horizon leaves no kink
//   mc-uniform, mc-cosine, mc-brdf
//              Monte Carlo with uniform, cosine-weighted or the BRDF's own sampling; variance
//              and effective sample size reported
//   mis        one BRDF sample and one cosine sample per iteration, power heuristic
//              (Veach 1997): robust when the BRDF's sampler misses part of the integrand
//   qmc-sobol, qmc-halton
//              randomised QMC (Owen-scrambled Sobol' / Cranley-Patterson-rotated Halton) with
//              the BRDF's sampling, 8 independent replicas
// Delta BRDFs have no integral: their albedo is their delta weight (exact).
//
// Every method reports its own error estimate, and Estimate::error_basis says what it rests
// on. The contract, tested over a matrix of models, roughnesses and exponents, viewing angles
// from normal to grazing and budgets (tests/integrate/error_estimates_test.cpp): the estimate
// covers the true error in at least 95 % of cases and is never below a third of it. The
// pieces (integrate/detail/error.h):
//   rules (gauss, lobe, peak) the differences of the n, n/2 and n/4 rules, the larger one unless
//                        they fall 16-fold; lobe adds what its nodes cannot see near the map's
//                        edges (a lobe's tail leaving the hemisphere, 1e-4 of GGX alpha 0.01);
//   adaptive             the sum over cells of |G8 - G4| plus, for cells on the horizon, the
//                        layer between mu = 0 and their lowest node;
//   nested               QUADPACK's estimate per interval, r min(1, (200 |K15 - G7| / r)^1.5)
//                        with r the rule's integral of |h - mean|, summed over the outer
//                        intervals, plus the rows' estimates integrated by the outer rule;
//   MC and QMC           3 standard errors (QMC: 3.5 over its 8 replicas, Student t, 99 %), and
//                        at least 4.6 |mean| / N: what N samples cannot have seen;
//   gauss, adaptive, nested, peak widened when a 4096-sample BRDF-sampled check disagrees significantly;
//   mc-uniform, cosine   their sample variance is no bound on a concentrated integrand: the
//                        error is |value - check| + the check's error at least, the check with
//                        as many BRDF samples;
//   all                  at least the rounding of the sum, N u |value| (Higham 2002).
// Options::sampling_check = false (spectrad bench, to time a method alone) drops the check,
// and error_basis says that the estimate is then not a bound (error_is_bound false).
#include <cstdint>
#include <string>
#include <string_view>

#include "spectrad/brdf/brdf.h"
#include "spectrad/vocabulary.h"

namespace spectrad::integrators {

enum class Method { Gauss, Adaptive, Nested, Lobe, Peak, McUniform, McCosine, McBrdf, Mis, QmcSobol, QmcHalton };
/// The vocabulary "albedo-method" (the methods above, in this order).
const Vocabulary<Method>& method_names();
Method parse_method(std::string_view name);
const char* to_string(Method m);

struct Options {
  Method method = Method::Gauss;
  int samples = 4096;                ///< MC/QMC samples (per replica for QMC)
  int gauss_n = 64;                  ///< Gauss-Legendre nodes in cos(theta)
  std::uint64_t seed = 1;            ///< MC/QMC seed (reported)
  double tolerance = 1e-6;           ///< adaptive, nested: target absolute error
  long max_evaluations = 4'000'000;  ///< adaptive, nested: budget
  /// The BRDF-sampled cross-check of gauss, adaptive, peak, mc-uniform and mc-cosine (above). Off
  /// only to time a method alone (spectrad bench): their own error estimate can then miss a
  /// narrow lobe (error_basis says so).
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
  /// What the error estimate rests on (header comment), and whether it is a bound the
  /// contract holds for (false: reported for information, e.g. without the sampling check).
  std::string error_basis;
  bool error_is_bound = true;
};

Estimate directional_albedo(const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l, const Options& o);

/// Widens e.error by a BRDF-sampled MC cross-check: for a deterministic rule (4096 samples)
/// where the two disagree by more than both errors; for a `weak` estimator (uniform and
/// cosine sampling, max(4096, samples) samples) to at least |e - check| + the check's error.
void widen_by_sampling_check(Estimate& e, const brdf::Brdf& f, const brdf::Vec3& wo, const SampledWavelengths& l,
                             const Options& o, bool weak = false);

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
