// Normalised modified Phong (Lafortune & Willems 1994; brdf.h).
#include <cmath>

#include "spectrad/brdf/detail/lobed.h"
#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

class PhongNormalized final : public MirrorLobedBase {
 public:
  using MirrorLobedBase::MirrorLobedBase;
  std::string name() const override { return "phong-normalized"; }
  unsigned flags() const override { return kReciprocal | kEnergyConserving; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    const double c = std::max(0.0, mirror(wi).dot(wo));
    return lobes(l, has_s_ ? (n_ + 2.0) / (2.0 * kPi) * std::pow(c, n_) : 0.0);
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    // At normal incidence the lobe integrates to exactly 1: rho = k_d + k_s.
    if (std::abs(wo.z() - 1.0) > 1e-15) return std::nullopt;
    return kd_.at(l) + ks_.at(l);
  }
};

}  // namespace

BrdfPtr make_phong_normalized(Param kd, Param ks, double n) {
  return std::make_shared<PhongNormalized>(std::move(kd), std::move(ks), n);
}

ModelSpec specs::phong_normalized() {
  return lobed_model(
      "phong-normalized",
      "normalised modified Phong, f = k_d / pi + k_s (n + 2) / (2 pi) max(0, r . wo)^n (Lafortune & Willems 1994)",
      make_phong_normalized);
}

}  // namespace spectrad::brdf
