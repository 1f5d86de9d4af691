// The lecture's Phong model exactly as taught (Phong 1975; brdf.h).
#include <cmath>

#include "spectrad/brdf/detail/lobed.h"
#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

class PhongClassic final : public MirrorLobedBase {
 public:
  using MirrorLobedBase::MirrorLobedBase;
  std::string name() const override { return "phong-classic"; }
  unsigned flags() const override { return kNone; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    const double c = std::max(0.0, mirror(wi).dot(wo));
    return lobes(l, has_s_ ? std::pow(c, n_) * kInvPi / wi.z() : 0.0);
  }
};

}  // namespace

BrdfPtr make_phong_classic(Param kd, Param ks, double n) {
  return std::make_shared<PhongClassic>(std::move(kd), std::move(ks), n);
}

ModelSpec specs::phong_classic() {
  return lobed_model(
      "phong-classic",
      "the lecture's Phong as taught, f = k_d / pi + k_s max(0, e . r)^n / (pi cos theta_i) (Phong 1975): not "
      "reciprocal, not energy-conserving",
      make_phong_classic);
}

}  // namespace spectrad::brdf
