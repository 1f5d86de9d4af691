#pragma once
// Colour differences between two noisy estimates: their noise in CIEDE2000 units and a test
// of whether they differ beyond it.
//
// Each estimate is a mean XYZ m with the covariance C of that mean (e.g. a pixel's sample
// covariance over its sample count, render/film.h). The covariances are carried to CIELAB
// (relative to `white`) by the Jacobian of XYZ -> L*a*b* (central differences; the delta
// method, e.g. Casella & Berger, Statistical Inference, 2nd ed., Sec. 5.5.4).
//   noise     the RMS CIEDE2000 of a perturbation with that covariance: with C_Lab = U diag(s)
//             U^T, sqrt(sum_k [dE00(Lab_m, Lab_m + sqrt(s_k) u_k)^2 + dE00(Lab_m, Lab_m -
//             sqrt(s_k) u_k)^2] / 2) (the CIEDE2000 metric locally quadratic, summed over the
//             principal axes; both ends of each, so that the sign the eigensolver gives u_k,
//             which can flip with the last bit of C, does not matter).
//   test      Hotelling's T^2 of the Lab difference d: T^2 = d^T (C_a + C_b)^-1 d, with
//             T^2 (n - 3) / (3 (n - 1)) ~ F(3, n - 3) under "no difference" (Hotelling 1931;
//             Anderson, An Introduction to Multivariate Statistical Analysis, 3rd ed.,
//             Sec. 5.2), n the smaller sample count (conservative for the pooled degrees of
//             freedom); n = 0 means "many" (chi-square with 3 degrees of freedom). With
//             the cross-covariance C_ab of the two means (paired samples: the renderer's
//             two models share their random numbers, render/adaptive.h) the difference's
//             covariance is C_a + C_b - C_ab - C_ab^T; without it the estimates are taken as
//             independent, which makes the test conservative for positively correlated ones.
//   z         the p-value as a standard-normal upper quantile ("sigmas"), capped at 37.5
//             (p = 1e-307); large = significant, negative = closer than the noise would put them.
//   se        the standard error of the CIEDE2000 itself along d (the delta method:
//             dE00 sqrt(d^T C d) / (d^T d)), for confidence intervals of a difference
//             that stands above the noise.
#include <Eigen/Core>

#include "spectrad/color/types.h"

namespace spectrad {

/// The covariance of Lab(m) for XYZ covariance C (relative to `white`, absolute like m).
Eigen::Matrix3d lab_covariance(const XYZ& m, const Eigen::Matrix3d& C, const XYZ& white);

/// The RMS CIEDE2000 of the noise of an estimate with Lab covariance C_lab at Lab(m).
double delta_e_noise(const XYZ& m, const Eigen::Matrix3d& C_lab, const XYZ& white);

struct DifferenceTest {
  double delta_e = 0;  ///< CIEDE2000 between the two means
  double noise = 0;    ///< RMS CIEDE2000 of the difference's noise (at a)
  double se = 0;       ///< standard error of delta_e along the difference (delta method)
  double t2 = 0;       ///< Hotelling's T^2
  double p = 1;        ///< p-value of "no difference"
  double z = 0;        ///< p as a standard-normal upper quantile
};

/// The test for means a, b with XYZ covariances Ca, Cb of the means and sample counts na,
/// nb (0: large); Cab, when given, the cross-covariance of the means (rows a, columns b).
DifferenceTest test_difference(const XYZ& a, const Eigen::Matrix3d& Ca, long long na, const XYZ& b,
                               const Eigen::Matrix3d& Cb, long long nb, const XYZ& white,
                               const Eigen::Matrix3d* Cab = nullptr);

}  // namespace spectrad
