#pragma once
// Tristimulus weighting factors for data at intervals coarser than the CMF tables (ASTM E2022-16,
// "Standard Practice for Calculation of Weighting Factors for Tristimulus Integration"; the
// tables of ASTM E308-15 Table 5 are computed this way), so that X = sum_j W_x,j R(lambda_j)
// over the measured wavelengths lambda_j reproduces the 1 nm calculation of CIE 15 with the
// data interpolated to 1 nm by Lagrange polynomials:
//
//   W_j = k sum_l S(l) cmf(l) c_j(l)          (l: every 1 nm wavelength of the CMF table)
//
// where c_j(l) is the coefficient of R(lambda_j) in the interpolation of R at l: cubic over
// the four points around l inside the range, quadratic in the first and last intervals
// (E2022 Sec. 6, its Tables of Lagrange coefficients), 1 at l = lambda_j. The 1 nm wavelengths
// outside the measured range are added to the end weights (E308-15 Sec. 7.3, the same as the
// nearest-value extrapolation of CIE 15:2004 Sec. 7.2.2.1). k = 100 / sum_l S(l) y-bar(l)
// (the perfect diffuser has Y = 100), or K_m with S = 1 for absolute emission. S between its
// own samples is its linear interpolation (a 5 nm table such as D65 to 1 nm).
//
// Bandpass: data measured with a triangular bandpass equal to the interval and not corrected
// for it (ASTM E308-15 Sec. 7.4, after Stearns & Stearns, Color Res. Appl. 13, 257 (1988)):
// the corrected data R'_j = (1 + 2a) R_j - a (R_(j-1) + R_(j+1)), a = 0.083, and at the
// ends R'_0 = (1 + a) R_0 - a R_1; the correction is folded into the weights (W' = C^T W),
// whose sum it keeps, so the perfect diffuser keeps Y = 100.
#include <array>

namespace spectrad {

/// The Lagrange coefficients of E2022 at the fraction r in (0, 1) of an interval:
/// inner (cubic) for the points at -1, 0, 1, 2 intervals; first-interval (quadratic) for the
/// points at 0, 1, 2.
std::array<double, 4> astm_e2022_inner_coefficients(double r);
std::array<double, 3> astm_e2022_boundary_coefficients(double r);

/// The bandpass-correction constant of ASTM E308-15 Sec. 7.4 (Stearns & Stearns 1988).
inline constexpr double kAstmBandpassA = 0.083;

}  // namespace spectrad
