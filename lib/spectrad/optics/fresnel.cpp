#include "spectrad/optics/fresnel.h"

#include <cmath>

#include "spectrad/error.h"

namespace spectrad {
namespace {
double check_cos(double c) {
  if (std::isnan(c)) throw InputError({"fresnel", 0, "cos_i"}, "cos(theta_i) is NaN");
  if (c < -1e-9 || c > 1.0 + 1e-9) throw InputError({"fresnel", 0, "cos_i"}, "|cos(theta_i)| must be <= 1");
  return std::min(1.0, std::max(0.0, c));
}
}  // namespace

FresnelResult fresnel_dielectric(double cos_i_in, double eta_i, double eta_t) {
  if (!(eta_i > 0.0) || !(eta_t > 0.0) || !std::isfinite(eta_i) || !std::isfinite(eta_t))
    throw InputError({"fresnel", 0, "ior"}, "refractive indices must be finite and > 0");
  const double cos_i = check_cos(cos_i_in);
  FresnelResult r;
  if (eta_i == eta_t) {  // no interface: everything is transmitted (also at grazing incidence)
    r.Ts = r.Tp = r.T = 1.0;
    return r;
  }
  // cos^2(theta_t) = 1 - (eta_i/eta_t)^2 (1 - cos_i^2), written without cancellation as
  // ((eta_i cos_i)^2 - (eta_i - eta_t)(eta_i + eta_t)) / eta_t^2: eta_i - eta_t is exact for
  // nearby indices, so indices 1 + 1e-9 apart keep full precision at their critical angle.
  const double cos2_t = ((eta_i * cos_i) * (eta_i * cos_i) - (eta_i - eta_t) * (eta_i + eta_t)) / (eta_t * eta_t);
  if (cos2_t <= 0.0) {
    r.Rs = r.Rp = r.R = 1.0;
    r.total_internal_reflection = true;
    return r;
  }
  const double cos_t = std::sqrt(std::min(1.0, cos2_t));
  const double rs = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  const double rp = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  r.Rs = rs * rs;
  r.Rp = rp * rp;
  r.R = 0.5 * (r.Rs + r.Rp);
  r.Ts = 1.0 - r.Rs;
  r.Tp = 1.0 - r.Rp;
  r.T = 1.0 - r.R;
  return r;
}

FresnelResult fresnel_conductor(double cos_i_in, double eta_i, std::complex<double> eta_t) {
  if (!(eta_i > 0.0) || !std::isfinite(eta_i) || !std::isfinite(eta_t.real()) || !std::isfinite(eta_t.imag()) ||
      eta_t.real() <= 0.0 || eta_t.imag() < 0.0)
    throw InputError({"fresnel", 0, "ior"}, "need eta_i > 0 and eta_t = n + ik with n > 0, k >= 0");
  const double cos_i = check_cos(cos_i_in);
  using C = std::complex<double>;
  const C eta = eta_t / eta_i;  // relative index
  FresnelResult r;
  if (eta == C(1.0, 0.0)) {  // no interface
    r.Ts = r.Tp = r.T = 1.0;
    return r;
  }
  const C sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  const C cos_t = std::sqrt(1.0 - sin2_t);  // principal branch: Re >= 0
  const C rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const C rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  // |r| <= 1 for a passive medium (k >= 0); rounding can exceed it by a few ulp where the
  // reflection is total (n < 1, k = 0 beyond the critical angle), so clamp.
  r.Rs = std::min(1.0, std::norm(rs));
  r.Rp = std::min(1.0, std::norm(rp));
  r.R = 0.5 * (r.Rs + r.Rp);
  r.Ts = 1.0 - r.Rs;
  r.Tp = 1.0 - r.Rp;
  r.T = 1.0 - r.R;
  return r;
}

double fresnel_schlick(double cos_i_in, double eta_i, double eta_t) {
  if (!(eta_i > 0.0) || !(eta_t > 0.0)) throw InputError({"fresnel", 0, "ior"}, "refractive indices must be > 0");
  double c = check_cos(cos_i_in);
  if (eta_i > eta_t) {  // the angle in the less dense medium is the transmitted one
    const double sin2_t = (eta_i / eta_t) * (eta_i / eta_t) * (1.0 - c * c);
    if (sin2_t >= 1.0) return 1.0;
    c = std::sqrt(1.0 - sin2_t);
  }
  const double r0 = ((eta_i - eta_t) / (eta_i + eta_t)) * ((eta_i - eta_t) / (eta_i + eta_t));
  const double m = 1.0 - c;
  return r0 + (1.0 - r0) * m * m * m * m * m;
}

Spectrum fresnel_reflectance_spectrum(double cos_i, double eta_i, const Spectrum& n, const Spectrum& k,
                                      const WavelengthGrid& grid) {
  std::vector<double> r(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double nn = n(grid[i]), kk = k(grid[i]);
    r[i] = kk > 0.0 ? fresnel_conductor(cos_i, eta_i, {nn, kk}).R : fresnel_dielectric(cos_i, eta_i, nn).R;
  }
  return Spectrum(grid, std::move(r), Extrapolation::Error,
                  {"R(" + n.name() + ")", "reflectance", "1", "Fresnel equations"});
}

}  // namespace spectrad
