#pragma once
// Blackbody radiation (Planck 1901): exitance, band exitance, Wien's law, luminous
// efficacy and chromaticity. Spectral radiance itself is spectrum/analytic.h
// (planck_radiance_per_nm / planck_radiance_per_m). Exitance M = pi L for a blackbody
// (a Lambertian emitter).
#include "spectrad/color/types.h"

namespace spectrad {

/// sigma = 2 pi^5 k^4 / (15 h^3 c^2) [W m^-2 K^-4], computed from the exact SI constants
/// (CODATA 2018 lists 5.670374419e-8).
double stefan_boltzmann_constant();
/// b = h c / (k x), x the root of x = 5 (1 - e^-x) [m K] (CODATA 2018: 2.897771955e-3).
double wien_displacement_constant();

/// sigma T^4 [W m^-2].
double blackbody_exitance(double temperature_K);
/// Peak of the per-wavelength spectral exitance [nm]: b / T.
double blackbody_peak_nm(double temperature_K);

/// Exitance between two wavelengths [W m^-2], exact: sigma T^4 (F(lambda2 T) - F(lambda1 T))
/// with the fractional function F from its convergent series (15/pi^4) sum_n e^{-n x} /n
/// (x^3 + 3x^2/n + 6x/n^2 + 6/n^3), x = c2 / (lambda T) (the standard series for the blackbody
/// fractional function, e.g. Siegel & Howell, Thermal Radiation Heat Transfer). lo_nm may be
/// 0, hi_nm infinity.
double blackbody_band_exitance(double temperature_K, double lo_nm, double hi_nm);

/// Total exitance by numerical integration of pi L_lambda over [lo_nm, hi_nm] (Gauss-Legendre
/// on logarithmic panels) plus the two tails from the exact series, reported separately
/// so nothing is truncated silently.
struct BlackbodyIntegral {
  double in_band = 0.0;     ///< numerical, W m^-2
  double tail_below = 0.0;  ///< [0, lo_nm], exact series
  double tail_above = 0.0;  ///< [hi_nm, inf], exact series
  double total() const { return in_band + tail_below + tail_above; }
};
BlackbodyIntegral blackbody_exitance_by_integration(double temperature_K, double lo_nm = 100.0, double hi_nm = 1e5);

/// Luminous efficacy of blackbody radiation [lm/W]: K_m integral M_lambda V / (sigma T^4).
double blackbody_luminous_efficacy(double temperature_K);

/// Chromaticity (x, y) of the Planckian radiator (CIE 1931 2 degree observer, c2 = 1.4388e-2).
xyY blackbody_chromaticity(double temperature_K);

}  // namespace spectrad
