// Oren & Nayar 1994, the qualitative model (brdf.h).
#include <algorithm>
#include <cmath>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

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

BrdfPtr make_oren_nayar(Param rho, double sigma_rad) { return std::make_shared<OrenNayar>(std::move(rho), sigma_rad); }

ModelSpec specs::oren_nayar() {
  ModelSpec m;
  m.name = "oren-nayar";
  m.summary = "Oren & Nayar 1994, the qualitative model (eq. 30); sigma 0 is Lambert";
  m.params = {colour("albedo", "reflectance rho"),
              number("sigma_deg", "deg", "standard deviation of the facet slope angle", std::nullopt, 0.0, 90.0)};
  m.params.back().deprecated_names = {"sigma"};  // the command line's --sigma until 0.1.0
  m.make = [](const ModelArgs& a) {
    return BuiltModel{make_oren_nayar(a.param("albedo"), a.number("sigma_deg") * constants::kDegree), nullptr, false};
  };
  m.edges = {{"_s20", {{"albedo", "0.8"}, {"sigma_deg", "20"}}, true},
             {"_s0", {{"albedo", "0.8"}, {"sigma_deg", "0"}}, true}};
  return m;
}

}  // namespace spectrad::brdf
