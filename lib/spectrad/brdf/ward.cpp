// Ward, anisotropic, with Walter 2005's normalisation and sampling (brdf.h).
#include <algorithm>
#include <cmath>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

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

}  // namespace

BrdfPtr make_ward(Param rho_d, Param rho_s, double alpha_x, double alpha_y) {
  return std::make_shared<Ward>(std::move(rho_d), std::move(rho_s), alpha_x, alpha_y);
}

ModelSpec specs::ward() {
  ModelSpec m;
  m.name = "ward";
  m.summary = "Ward 1992, anisotropic, Walter 2005 normalisation and sampling";
  m.params = {colour("rho_d", "diffuse reflectance", "0"), colour("rho_s", "specular reflectance", "0")};
  for (ParamSpec& p : roughness(0.0, true)) m.params.push_back(std::move(p));
  m.alternatives = {{{{"alpha"}, {"alpha_x", "alpha_y"}}}};
  m.make = [](const ModelArgs& a) {
    const bool iso = a.given("alpha");
    return BuiltModel{make_ward(a.param("rho_d"), a.param("rho_s"), a.number(iso ? "alpha" : "alpha_x"),
                                a.number(iso ? "alpha" : "alpha_y")),
                      nullptr, false};
  };
  for (const char* al : {"0.5", "0.05", "1e-3"})
    m.edges.push_back({std::string("_a") + al, {{"rho_d", "0.3"}, {"rho_s", "0.6"}, {"alpha", al}}, true});
  return m;
}

}  // namespace spectrad::brdf
