#pragma once
// Fresnel equations (Born & Wolf, Principles of Optics, 7th ed., Sec. 1.5.2-1.5.3 and 14.2).
//
// Dielectric interface, incident medium eta_i, transmitting eta_t, cos(theta_i) in [0, 1]:
//   r_s = (eta_i cos_i - eta_t cos_t) / (eta_i cos_i + eta_t cos_t)
//   r_p = (eta_t cos_i - eta_i cos_t) / (eta_t cos_i + eta_i cos_t)
//   R_s = r_s^2, R_p = r_p^2, R = (R_s + R_p) / 2 (unpolarised), T = 1 - R.
// Total internal reflection gives R = 1, T = 0. Conductors: the same amplitudes with the
// complex index eta_t = n + i k (exact, complex arithmetic); T is then the fraction
// absorbed by the metal. Schlick (1994): R ~ R0 + (1 - R0)(1 - cos)^5,
// R0 = ((eta_i - eta_t) / (eta_i + eta_t))^2, with the cosine of the angle in the less
// dense medium (cos_t when eta_i > eta_t, and R = 1 beyond the critical angle).
#include <algorithm>
#include <cmath>
#include <complex>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct FresnelResult {
  double Rs = 0.0, Rp = 0.0, R = 0.0;  ///< reflectances (s, p, unpolarised)
  double Ts = 0.0, Tp = 0.0, T = 0.0;  ///< transmittances (energy), 1 - R
  bool total_internal_reflection = false;
};

FresnelResult fresnel_dielectric(double cos_i, double eta_i, double eta_t);
FresnelResult fresnel_conductor(double cos_i, double eta_i, std::complex<double> eta_t);
double fresnel_schlick(double cos_i, double eta_i, double eta_t);

/// The unpolarised reflectance of fresnel_conductor in real arithmetic, for a renderer's
/// inner loop: cos_i in [0, 1] and the relative index eta + i kappa (eta > 0, kappa >= 0)
/// unchecked. With s^2 = 1 - cos_i^2, t = eta^2 - kappa^2 - s^2, A = a^2 + b^2 =
/// sqrt(t^2 + 4 eta^2 kappa^2) and a = sqrt((A + t) / 2) (a + i b = eta_rel cos_t):
///   R_s = (A - 2 a cos_i + cos_i^2) / (A + 2 a cos_i + cos_i^2),
///   R_p = R_s (A cos_i^2 - 2 a cos_i s^2 + s^4) / (A cos_i^2 + 2 a cos_i s^2 + s^4)
/// (|r_s|^2 and |r_p|^2 of the amplitudes above with a + i b = eta_rel cos_t written out in
/// real arithmetic; the same form as pbrt-v3's FrConductor, Pharr, Jakob & Humphreys 2016,
/// Sec. 8.2.1). No complex division: gold's shading went from 2.1x to 1.5x RGB's cost.
inline double fresnel_conductor_reflectance(double cos_i, double eta, double kappa) {
  const double c2 = cos_i * cos_i, s2 = 1.0 - c2;
  const double t = eta * eta - kappa * kappa - s2;
  const double A = std::sqrt(t * t + 4.0 * eta * eta * kappa * kappa);
  const double a = std::sqrt(std::max(0.0, 0.5 * (A + t)));
  const double ac2 = 2.0 * a * cos_i;
  const double ds = A + ac2 + c2;
  if (!(ds > 0.0)) return 1.0;  // grazing incidence on an index-1 medium: the limit of R is 1
  const double rs = (A - ac2 + c2) / ds;
  const double ps = A * c2 + s2 * s2, pa = ac2 * s2;
  const double rp = ps + pa > 0.0 ? rs * (ps - pa) / (ps + pa) : rs;
  return std::min(1.0, 0.5 * (rs + rp));
}

/// Unpolarised reflectance per wavelength on `grid`, for a far side of index n(lambda) +
/// i k(lambda) (k may be the zero spectrum for a dielectric).
Spectrum fresnel_reflectance_spectrum(double cos_i, double eta_i, const Spectrum& n, const Spectrum& k,
                                      const WavelengthGrid& grid);

}  // namespace spectrad
