#include "spectrad/color/difference.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/numeric/statistics.h"

namespace spectrad {

namespace {

Eigen::Vector3d lab_vec(const Eigen::Vector3d& x, const XYZ& white) {
  const Lab l = to_Lab(XYZ{x[0], x[1], x[2]}, white);
  return {l.L, l.a, l.b};
}
Lab as_lab(const Eigen::Vector3d& v) { return Lab{v[0], v[1], v[2]}; }

}  // namespace

namespace {
Eigen::Matrix3d lab_jacobian(const XYZ& m, const XYZ& white) {
  const Eigen::Vector3d x(m.X, m.Y, m.Z);
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) {
    // Step: relative to the component, with a floor at 1e-7 of the white (black pixels).
    const double h = std::max(1e-5 * std::abs(x[k]), 1e-7 * white.Y);
    Eigen::Vector3d hi = x, lo = x;
    hi[k] += h;
    lo[k] -= h;
    J.col(k) = (lab_vec(hi, white) - lab_vec(lo, white)) / (2.0 * h);
  }
  return J;
}
}  // namespace

Eigen::Matrix3d lab_covariance(const XYZ& m, const Eigen::Matrix3d& C, const XYZ& white) {
  const Eigen::Matrix3d J = lab_jacobian(m, white);
  return J * C * J.transpose();
}

double delta_e_noise(const XYZ& m, const Eigen::Matrix3d& C_lab, const XYZ& white) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C_lab);
  const Eigen::Vector3d c = lab_vec(Eigen::Vector3d(m.X, m.Y, m.Z), white);
  double s2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lam = std::max(0.0, es.eigenvalues()[k]);
    if (lam == 0.0) continue;
    // Both ends of the axis: an eigenvector's sign is the solver's (it can flip with the last
    // bit of C), and CIEDE2000 over a finite step is not symmetric in it; the mean of the two
    // squares does not depend on the sign.
    const Eigen::Vector3d step = std::sqrt(lam) * es.eigenvectors().col(k);
    const double dp = delta_e_2000(as_lab(c), as_lab(c + step)), dm = delta_e_2000(as_lab(c), as_lab(c - step));
    s2 += 0.5 * (dp * dp + dm * dm);
  }
  return std::sqrt(s2);
}

DifferenceTest test_difference(const XYZ& a, const Eigen::Matrix3d& Ca, long long na, const XYZ& b,
                               const Eigen::Matrix3d& Cb, long long nb, const XYZ& white, const Eigen::Matrix3d* Cab) {
  DifferenceTest t;
  const Eigen::Vector3d la = lab_vec(Eigen::Vector3d(a.X, a.Y, a.Z), white),
                        lb = lab_vec(Eigen::Vector3d(b.X, b.Y, b.Z), white);
  t.delta_e = delta_e_2000(as_lab(la), as_lab(lb));
  const Eigen::Matrix3d Ja = lab_jacobian(a, white), Jb = lab_jacobian(b, white);
  Eigen::Matrix3d Cd = Ja * Ca * Ja.transpose() + Jb * Cb * Jb.transpose();
  if (Cab) {
    const Eigen::Matrix3d X = Ja * *Cab * Jb.transpose();
    Cd -= X + X.transpose();
  }
  // Estimated from samples, C_a + C_b - 2 C_ab can come out slightly indefinite: clamp its
  // eigenvalues at 0. A floor of (1e-4)^2 on it stands for the float32 rounding of stored
  // means, so that two exact, equal estimates are not "significantly" different.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Cd);
  Cd = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
  t.noise = delta_e_noise(a, Cd, white);
  const Eigen::Vector3d d = la - lb;
  const Eigen::Matrix3d C = Cd + 1e-8 * Eigen::Matrix3d::Identity();
  const double dd = d.squaredNorm();
  t.se = dd > 0.0 ? t.delta_e * std::sqrt(d.dot(C * d)) / dd : t.noise;
  t.t2 = d.dot(C.ldlt().solve(d));
  const long long n = na > 0 && nb > 0 ? std::min(na, nb) : std::max(na, nb);
  if (n == 0)
    t.p = numeric::chi2_p_value(t.t2, 3.0);
  else if (n > 3)
    t.p = numeric::f_p_value(t.t2 * static_cast<double>(n - 3) / (3.0 * static_cast<double>(n - 1)), 3.0,
                             static_cast<double>(n - 3));
  else
    t.p = 1.0;  // too few samples to estimate a covariance: no evidence either way
  t.z = t.p <= 1e-307 ? 37.5 : std::min(37.5, numeric::normal_upper_quantile(std::min(t.p, 1.0 - 1e-16)));
  return t;
}

}  // namespace spectrad
