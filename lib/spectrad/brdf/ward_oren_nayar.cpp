// Ward (anisotropic, Walter 2005 normalisation) and Oren-Nayar (qualitative model).
#include <algorithm>
#include <cmath>

#include "spectrad/brdf/brdf.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
constexpr double kPi = warp::kPi;

// Ward 1992 with the normalisation and sampling of B. Walter, "Notes on the Ward BRDF",
// Cornell PCG-05-06 (2005):
//   f = rho_d / pi + rho_s exp(-tan^2 theta_h (cos^2 phi_h / ax^2 + sin^2 phi_h / ay^2))
//                    / (4 pi ax ay sqrt(cos theta_i cos theta_o))
// half-vector sampling: phi_h = atan(ay / ax tan(2 pi u1)), tan^2 theta_h = -ln(u0) / (cos^2 phi_h / ax^2 + sin^2 phi_h
// / ay^2), p(h) = exp(...) / (4 pi ax ay ... ) -> p(wi) = exp(-tan^2 theta_h (..)) / (4 pi ax ay (h.n)^3 (h.wo)).
class Ward final : public Brdf {
 public:
  Ward(Param rd, Param rs, double ax, double ay) : rd_(std::move(rd)), rs_(std::move(rs)), ax_(ax), ay_(ay) {
    if (!(ax > 0.0) || !(ay > 0.0) || !std::isfinite(ax) || !std::isfinite(ay))
      throw InputError({"brdf", 0, "alpha"}, "Ward roughness must be finite and > 0");
    // Lobe selection from the coefficients' means in their own colour model (brdf.h).
    const double d = rd_.mean(), g = rs_.mean();
    pd_ = (d + g) > 0.0 ? std::clamp(d / (d + g), 0.0, 1.0) : 0.5;
  }
  std::string name() const override { return ax_ == ay_ ? "ward" : "ward-anisotropic"; }
  unsigned flags() const override { return kReciprocal; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    const Vec3 h = (wi + wo).normalized();
    return rd_.at(l) / kPi + rs_.at(l) * (lobe(h) / (4.0 * kPi * ax_ * ay_ * std::sqrt(wi.z() * wo.z())));
  }
  double pdf(const Vec3& wi, const Vec3& wo) const override {
    if (below_horizon(wi) || below_horizon(wo)) return 0.0;
    const Vec3 h = (wi + wo).normalized();
    const double d = h.dot(wo);
    const double ps = d > 0.0 ? lobe(h) / (4.0 * kPi * ax_ * ay_ * h.z() * h.z() * h.z() * d) : 0.0;
    return pd_ * warp::cosine_hemisphere_pdf(wi) + (1.0 - pd_) * ps;
  }
  std::vector<double> sample_breaks() const override { return {pd_}; }
  Sample sample(const Vec3& wo, const Vec2& u_in, const SampledWavelengths& l) const override {
    Sample s;
    if (below_horizon(wo)) return s;
    Vec2 u = u_in;
    if (u[0] < pd_) {
      u[0] /= pd_;
      s.wi = warp::cosine_hemisphere(u);
    } else {
      u[0] = (u[0] - pd_) / (1.0 - pd_);
      double phi = std::atan(ay_ / ax_ * std::tan(2.0 * kPi * u[1]));
      if (u[1] > 0.25 && u[1] <= 0.75)
        phi += kPi;
      else if (u[1] > 0.75)
        phi += 2.0 * kPi;
      const double cp = std::cos(phi), sp = std::sin(phi);
      const double t2 = -std::log(std::max(u[0], 1e-300)) / (cp * cp / (ax_ * ax_) + sp * sp / (ay_ * ay_));
      const Vec3 h = warp::spherical(1.0 / std::sqrt(1.0 + t2), phi);
      const double d = wo.dot(h);
      if (d <= 0.0) return s;
      s.wi = 2.0 * d * h - wo;
    }
    if (below_horizon(s.wi)) return s;
    s.pdf = pdf(s.wi, wo);
    if (!(s.pdf > 0.0)) return s;
    s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
    s.valid = s.weight.allFinite();
    return s;
  }

 private:
  double lobe(const Vec3& h) const {
    if (h.z() <= 0.0) return 0.0;
    const double r2 = h.x() * h.x() + h.y() * h.y();
    if (r2 == 0.0) return 1.0;
    const double t2 = r2 / (h.z() * h.z());
    return std::exp(-t2 * (h.x() * h.x() / r2 / (ax_ * ax_) + h.y() * h.y() / r2 / (ay_ * ay_)));
  }
  Param rd_, rs_;
  double ax_, ay_, pd_ = 0.5;
};

// Oren & Nayar 1994, the qualitative model (their eq. 30):
//   f = rho / pi (A + B max(0, cos(phi_i - phi_o)) sin(alpha) tan(beta)),
//   A = 1 - 0.5 s^2 / (s^2 + 0.33), B = 0.45 s^2 / (s^2 + 0.09), alpha = max, beta = min of theta_i, theta_o.
// Reciprocal; sigma = 0 is Lambert.
class OrenNayar final : public Brdf {
 public:
  OrenNayar(Param rho, double sigma_rad) : rho_(std::move(rho)) {
    if (!(sigma_rad >= 0.0) || !std::isfinite(sigma_rad))
      throw InputError({"brdf", 0, "sigma"}, "sigma must be finite and >= 0");
    const double s2 = sigma_rad * sigma_rad;
    A_ = 1.0 - 0.5 * s2 / (s2 + 0.33);
    B_ = 0.45 * s2 / (s2 + 0.09);
  }
  std::string name() const override { return "oren-nayar"; }
  unsigned flags() const override { return kReciprocal; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    const double si = std::sqrt(std::max(0.0, 1.0 - wi.z() * wi.z())),
                 so = std::sqrt(std::max(0.0, 1.0 - wo.z() * wo.z()));
    double cdphi = 0.0;
    if (si > 1e-12 && so > 1e-12) cdphi = std::max(0.0, (wi.x() * wo.x() + wi.y() * wo.y()) / (si * so));
    // alpha = the larger polar angle (smaller cosine), beta = the smaller one.
    const double sin_a = wi.z() < wo.z() ? si : so;
    const double tan_b = wi.z() < wo.z() ? so / wo.z() : si / wi.z();
    return rho_.at(l) / kPi * (A_ + B_ * cdphi * sin_a * tan_b);
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    // At normal incidence beta = theta_o = 0, so tan(beta) = 0 and f = rho A / pi: rho A.
    if (std::abs(wo.z() - 1.0) > 1e-15) return std::nullopt;
    return rho_.at(l) * A_;
  }

 private:
  Param rho_;
  double A_ = 1.0, B_ = 0.0;
};
}  // namespace

BrdfPtr make_ward(Param rho_d, Param rho_s, double alpha_x, double alpha_y) {
  return std::make_shared<Ward>(std::move(rho_d), std::move(rho_s), alpha_x, alpha_y);
}
BrdfPtr make_oren_nayar(Param rho, double sigma_rad) { return std::make_shared<OrenNayar>(std::move(rho), sigma_rad); }

}  // namespace spectrad::brdf
