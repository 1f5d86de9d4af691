#pragma once
// Analytic spectra: Planck's law, Gaussian, constant, and the CIE daylight series.
#include <cstddef>
#include <optional>
#include <utility>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

/// Planck's law, spectral radiance per metre of wavelength [W m^-2 sr^-1 m^-1]:
///   L_lambda = c1L / lambda^5 / (exp(c2 / (lambda T)) - 1),  c1L = 2 h c^2
/// (Planck 1901; CIE 15:2004 eq. 3.1 with c1 = 2 pi h c^2 for exitance). `c2_m_K`
/// defaults to the exact h c / k_B; CIE colorimetry passes constants::kC2Cie.
/// Returns 0 for T <= 0 or lambda -> 0 (no overflow), NaN for NaN input.
double planck_radiance_per_m(double wavelength_nm, double temperature_K, double c2_m_K);
double planck_radiance_per_m(double wavelength_nm, double temperature_K);
/// The same per nanometre of wavelength [W m^-2 sr^-1 nm^-1] (= per-m value * 1e-9).
double planck_radiance_per_nm(double wavelength_nm, double temperature_K, double c2_m_K);
double planck_radiance_per_nm(double wavelength_nm, double temperature_K);

/// A blackbody's spectral radiance [W m^-2 sr^-1 nm^-1] as an analytic spectrum (zero
/// outside [1e-3, 1e9] nm, where it is below any double's resolution anyway).
Spectrum blackbody_spectrum(double temperature_K, double c2_m_K);
Spectrum blackbody_spectrum(double temperature_K);

/// peak * exp(-(lambda - mean)^2 / (2 sigma^2)); unit as given.
Spectrum gaussian_spectrum(double mean_nm, double sigma_nm, double peak, SpectrumInfo info = {});

/// A constant on all wavelengths (Extrapolation irrelevant). E (equi-energy) is
/// constant_spectrum(1).
Spectrum constant_spectrum(double value, SpectrumInfo info = {});

/// CIE illuminant A from its defining formula (CIE 15:2004 eq. 3.1): relative spectral
/// power normalised to 100 at 560 nm. The formula keeps the 1931 constants
/// c2 = 1.435e-2 m K and T = 2848 K (= 2856 K with today's c2).
Spectrum cie_illuminant_a_formula(const WavelengthGrid& grid);

/// Chromaticity (x_D, y_D) of CIE daylight at correlated colour temperature `cct_K`
/// (CIE 15:2004 eqs. 3.3 and 3.4), valid for 4000 K <= cct <= 25000 K (InputError
/// outside, naming `source`).
std::pair<double, double> daylight_chromaticity(double cct_K);

/// The CIE daylight illuminant at `cct_K` from the S0, S1, S2 basis
/// (CIE 15:2004 eq. 3.5): S = S0 + M1 S1 + M2 S2, relative (S = 100 at 560 nm for S0).
/// With `round_m` the factors M1, M2 are rounded to three decimals as CIE 15:2004
/// Sec. 3.1 prescribes for consistency with the published tables. The basis is the
/// CIE 1986 daylight table from colord-data (ref/CIE-1986-daylight-SPD).
Spectrum daylight_spectrum(double cct_K, bool round_m = true);

/// A lookup table for a renderer's inner loop: `s` (analytic) on a regular grid
/// over [lo_nm, hi_nm] whose linear interpolation is within `rel_tol` of `s` at the midpoint
/// and both quarter points of every segment (relative to the larger of the local value and
/// 1e-6 of the largest tabulated |value|), the step refined from 1 nm until it is. For a
/// smooth function the interpolation error h^2 |s''| / 8 is largest near the midpoints.
/// std::nullopt when `s` is tabulated already, is not finite on the range, or needs more than
/// `max_points` nodes (a kink off the grid's nodes never meets the tolerance).
std::optional<Spectrum> lookup_table(const Spectrum& s, double lo_nm, double hi_nm, double rel_tol = 1e-6,
                                     std::size_t max_points = std::size_t{1} << 16);
/// M1, M2 of CIE 15:2004 eq. 3.6 for chromaticity (x_D, y_D) (unrounded).
std::pair<double, double> daylight_m_factors(double x_d, double y_d);

}  // namespace spectrad
