#pragma once
// The Fresnel factor of a microfacet or smooth interface, per slot of the call's set: the
// indices are Params (spectra for the spectral models, per-channel values for the RGB model),
// evaluated with optics/fresnel.h (dielectric and conductor reflectance for unpolarised
// light, Born & Wolf Sec. 1.5 and 14.2) or Schlick's approximation (Schlick 1994:
// F = F0 + (1 - F0) (1 - cos theta)^5).
#include "spectrad/spectrum/param.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/vocabulary.h"

namespace spectrad::brdf {

struct FresnelSpec {
  enum class Kind { None, Dielectric, Conductor, Schlick } kind = Kind::None;
  Param eta;             ///< Dielectric/Conductor: real part of the far side's index
  Param k;               ///< Conductor: extinction coefficient
  Param f0;              ///< Schlick: reflectance at normal incidence
  double outside = 1.0;  ///< index of the incident medium
  /// F at cos(theta) (clamped to [0, 1]) for every slot of `l`; 1 for Kind::None.
  SampledSpectrum eval(double cos_theta, const SampledWavelengths& l) const;
  static FresnelSpec none();
  static FresnelSpec dielectric(Param eta, double outside = 1.0);
  static FresnelSpec conductor(Param n, Param k, double outside = 1.0);
  static FresnelSpec schlick(Param f0);
};

/// The vocabulary "fresnel": none | schlick | dielectric | conductor (a scene's and the brdf
/// jobs' fresnel type).
const Vocabulary<FresnelSpec::Kind>& fresnel_kind_names();

}  // namespace spectrad::brdf
