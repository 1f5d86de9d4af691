#pragma once
// Spectrum -> CIE XYZ (CIE 15:2004 Sec. 7).
//
// Emissive, absolute (CIE 15:2004 eq. 7.3 with K_m):
//   X = K_m * integral L_e,lambda(lambda) x-bar(lambda) d lambda,  K_m = 683 lm/W,
// so spectral radiance in W m^-2 sr^-1 nm^-1 gives Y = luminance in cd/m^2 (for the
// 2 degree observer; with the 10 degree observer Y10 is not an SI photometric quantity).
//
// Reflective, relative (CIE 15:2004 eqs. 7.1, 7.2):
//   X = k * integral S(lambda) R(lambda) x-bar d lambda,  k = 100 / integral S y-bar d lambda,
// so the perfect diffuser has Y = 100. k is computed from the data in use.
//
// All of them are TristimulusWeights (color/xyz_kernel.h, the one spectrum -> XYZ path) with
// the method resolved once per call for every spectrum involved: Auto is the CIE 15 summation
// when every tabulated input lies on the CMFs' 5 nm lattice (the CIE tables: their values are
// 5 nm band samples, and for the line spectra of the F series the two methods differ by up to
// 3e-4 in y), exact integration of the piecewise-linear product otherwise (1 nm or irregular
// data, analytic spectra). The range is the CMF table intersected with every spectrum whose
// extrapolation is Error (at least 380-780 nm, CIE 15:2004 Sec. 7.1). See docs/conventions.md.
#include <utility>

#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct TristimulusOptions {
  TristimulusMethod method = TristimulusMethod::Auto;
  /// The CIE summation's interval [nm]: 0 = the data's (5 nm for 5 nm data, 1 nm for 1 nm
  /// data); CIE 13.3 fixes 5 nm.
  double interval_nm = 0.0;
  /// AstmE308: fold in the triangular-bandpass correction (data not corrected for the
  /// instrument's bandpass; color/astm_e2022.h).
  bool bandpass = false;
};

/// Absolute XYZ of a spectral radiance (or irradiance, intensity...): K_m times the
/// integral; Y has the photometric unit matching the radiometric one (cd/m^2 for
/// W m^-2 sr^-1 nm^-1, lx for W m^-2 nm^-1).
XYZ emissive_xyz(const Spectrum& spectral_radiance, const Observer& obs, TristimulusOptions opt = {});

/// XYZ of an emission normalised to Y = `white_Y` (the colour of a light, any scale).
XYZ emission_xyz_relative(const Spectrum& spd, const Observer& obs, double white_Y = 100.0,
                          TristimulusOptions opt = {});

/// XYZ of a reflectance (or transmittance) under an illuminant, relative: Y = 100 for
/// the perfect diffuser. Its white is white_point(illuminant, obs, {method for both}):
/// pass the resolved method, or use TristimulusWeights::reflectance for both at once.
XYZ reflectance_xyz(const Spectrum& reflectance, const Spectrum& illuminant, const Observer& obs,
                    TristimulusOptions opt = {});

/// The illuminant's white point: reflectance_xyz of the perfect diffuser (Y = 100), with the
/// method resolved for the illuminant alone (pass the method of the samples it is a white
/// for, or use TristimulusWeights::reflectance).
XYZ white_point(const Spectrum& illuminant, const Observer& obs, TristimulusOptions opt = {});

}  // namespace spectrad
