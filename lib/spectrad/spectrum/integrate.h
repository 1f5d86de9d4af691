#pragma once
// Integrals of products of spectra over wavelength.
#include <span>
#include <vector>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

/// Integral over [lo_nm, hi_nm] of the product of `factors` (result in the product of
/// the factors' units times nm).
///
/// Breakpoints are the union of every tabulated factor's grid (and lo, hi). Between two
/// breakpoints each tabulated factor is linear (or constant, outside its table), so with
/// K tabulated factors the integrand is a polynomial of degree <= K and a
/// ceil((K + 1) / 2)-point Gauss-Legendre rule integrates it exactly: the result is
/// exact to rounding. Analytic factors (blackbody, Gaussian) are integrated with a
/// 12-point rule on sub-intervals of at most 1 nm, further split at the factors' knots
/// (a Gaussian puts knots every sigma/2 within 8 sigma of its mean), so features
/// narrower than 1 nm are resolved; tests/spectrum/integrate_test.cpp pins the error.
///
/// Throws RangeError when a factor with Extrapolation::Error does not cover [lo, hi].
double integrate_product(std::span<const Spectrum* const> factors, double lo_nm, double hi_nm);

/// A quadrature rule over wavelength: integral g d lambda ~= sum_k weights[k] g(nodes[k]).
struct WavelengthRule {
  std::vector<double> nodes;    ///< [nm], increasing
  std::vector<double> weights;  ///< [nm]
};

/// The rule integrate_product() uses for these factors over [lo_nm, hi_nm], so that any
/// product of them (and of further factors whose knots are in `extra_breaks`, counted in
/// `extra_tabulated`) is integrated exactly by it: Gauss-Legendre nodes between the
/// breakpoints (the factors' grids, knots, analytic domain ends, `extra_breaks`). `factors`
/// may hold null pointers (skipped). Throws RangeError like integrate_product().
WavelengthRule product_rule(std::span<const Spectrum* const> factors, double lo_nm, double hi_nm,
                            std::span<const double> extra_breaks = {}, int extra_tabulated = 0);

/// The CIE 15:2004 eq. (7.1) summation as a rule: the points of a regular `grid`, each
/// weighted by the grid's step (std::invalid_argument for an irregular grid).
WavelengthRule summation_rule(const WavelengthGrid& grid);

/// Integral of one spectrum over [lo_nm, hi_nm].
double integrate(const Spectrum& s, double lo_nm, double hi_nm);

/// CIE 15:2004 eq. (7.1)-style summation: sum over the points of `grid` of the product of
/// the factors times the grid's step (a regular grid is required). This is how CIE and
/// ASTM E308 tabulate tristimulus values; it equals the trapezoid rule up to the end
/// terms. Kept to reproduce published figures computed that way.
double sum_product_on_grid(std::span<const Spectrum* const> factors, const WavelengthGrid& grid);

}  // namespace spectrad
