// Normalised Blinn-Phong (Blinn 1977; Akenine-Moller et al., Real-Time Rendering, 3rd ed.; brdf.h).
#include <cmath>

#include "spectrad/brdf/detail/lobed.h"
#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

class BlinnPhong final : public LobedBase {
 public:
  using LobedBase::LobedBase;
  std::string name() const override { return "blinn-phong"; }
  unsigned flags() const override { return kReciprocal; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    if (!has_s_) return lobes(l, 0.0);
    const Vec3 h = (wi + wo).normalized();
    return lobes(l, (n_ + 8.0) / (8.0 * kPi) * std::pow(std::max(0.0, h.z()), n_));
  }

 protected:
  // Half-vector from cos^n(theta_h) around +z, pdf_h = (n+1)/(2 pi) cos^n; wi = reflect(wo, h);
  // pdf_wi = pdf_h / (4 |wo . h|).
  Vec3 glossy_sample(const Vec3& wo, const Vec2& u, double& p) const override {
    double ph;
    const Vec3 h = sample_lobe(Vec3::UnitZ(), n_, u, ph);
    const double d = wo.dot(h);
    if (d <= 0.0) {  // a normal facing away from wo reflects nothing: no sample
      p = 0.0;
      return -Vec3::UnitZ();
    }
    p = ph / (4.0 * d);
    return 2.0 * d * h - wo;
  }
  double glossy_pdf(const Vec3& wi, const Vec3& wo) const override {
    const Vec3 h = (wi + wo).normalized();
    const double d = wo.dot(h);
    return d > 0.0 ? lobe_pdf(Vec3::UnitZ(), n_, h) / (4.0 * d) : 0.0;
  }
};

}  // namespace

BrdfPtr make_blinn_phong(Param kd, Param ks, double n) {
  return std::make_shared<BlinnPhong>(std::move(kd), std::move(ks), n);
}

ModelSpec specs::blinn_phong() {
  return lobed_model(
      "blinn-phong",
      "normalised Blinn-Phong, f = k_d / pi + k_s (n + 8) / (8 pi) (n . h)^n (Real-Time Rendering 3rd ed. Sec. 7.6)",
      make_blinn_phong);
}

}  // namespace spectrad::brdf
