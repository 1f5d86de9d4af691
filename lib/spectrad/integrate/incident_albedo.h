#pragma once
// The fraction of the light arriving from a direction that a surface reflects,
//   rho_i(theta_i, lambda) = integral over the hemisphere of f_r(wi, wo, lambda) cos(theta_o) d wo,
// as a function of mu = cos(theta_i), for an isotropic BRDF: what a detector with that BRDF
// reflects of the flux it receives (radiometry/flux.h double_quadrature takes it as the
// weight). For a reciprocal model rho_i is the directional albedo at wo = wi; otherwise the
// albedo of the transposed model (brdf.h make_transposed).
//
// Tabulated at the N = 33 Chebyshev points of the first kind on mu in (0, 1) (no node at the
// grazing mu = 0, where the models return 0 by convention) by integrators::directional_albedo
// with the given options, and held as the interpolant's Chebyshev series
//   rho_i(mu) = sum_j c_j T_j(1 - 2 mu),  c_j = (2 - [j = 0]) / N sum_k rho_k cos(j t_k)
// (the discrete cosine transform at the first-kind points t_k = (2k + 1) pi / 2N; Trefethen,
// Approximation Theory and Approximation Practice, 2013, ch. 3-4). The error of rho_i(mu) is
// bounded by
//   interpolation: 2 (|c_{N-1}| + |c_{N-2}| + |c_{N-3}|), the last Chebyshev coefficients
//                  (their geometric decay for a smooth function bounds the tail), and
//   integration:   the Lebesgue constant (2/pi) ln(N) + 1 times the largest node error.
#include <span>
#include <vector>

#include "spectrad/integrate/albedo.h"

namespace spectrad::integrators {

class IncidentAlbedoTable {
 public:
  /// InputError for an anisotropic model (rho_i depends on the azimuth: measured at three
  /// azimuths) or a model that transmits.
  IncidentAlbedoTable(const brdf::Brdf& f, const SampledWavelengths& l, const Options& o);

  /// rho_i(mu) per wavelength of the set, into out (size of the set); mu clamped to [0, 1].
  void eval(double mu, std::span<double> out) const;
  /// T_j(1 - 2 mu) for j < kNodes: rho_i(mu) = sum_j basis_j(mu) coefficient(j, c), so an integral
  /// of rho_i against any weight is the same sum over the integrals of the kNodes Chebyshev
  /// polynomials (what flux::double_quadrature integrates, however many wavelengths); the
  /// coefficients decay fast, so the high ones need little accuracy.
  void basis(double mu, std::span<double> out) const;
  /// c_j at wavelength slot c.
  double coefficient(int j, std::size_t c) const { return coef_[j * m_ + c]; }
  /// The error bound of rho_i(mu) per wavelength (interpolation + integration), any mu.
  const std::vector<double>& error() const { return error_; }
  long evaluations() const { return evaluations_; }
  std::size_t size() const { return m_; }
  const std::string& method() const { return method_; }

  static constexpr int kNodes = 33;

 private:
  std::size_t m_ = 0;
  std::vector<double> coef_;  // c_j, j-major, m_ per j
  std::vector<double> error_;
  long evaluations_ = 0;
  std::string method_;
};

}  // namespace spectrad::integrators
