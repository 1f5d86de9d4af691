// Normalised modified Phong (Lafortune & Willems 1994; brdf.h).
#include <cmath>

#include "spectrad/brdf/lobed.h"
#include "spectrad/brdf/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
constexpr double kPi = warp::kPi;

class PhongNormalized final : public LobedBase {
 public:
  using LobedBase::LobedBase;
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

 protected:
  Vec3 glossy_sample(const Vec3& wo, const Vec2& u, double& p) const override {
    return sample_lobe(mirror(wo), n_, u, p);
  }
  double glossy_pdf(const Vec3& wi, const Vec3& wo) const override { return lobe_pdf(mirror(wo), n_, wi); }
};

}  // namespace

BrdfPtr make_phong_normalized(Param kd, Param ks, double n) {
  return std::make_shared<PhongNormalized>(std::move(kd), std::move(ks), n);
}

ModelSpec specs::phong_normalized() {
  ModelSpec m;
  m.name = "phong-normalized";
  m.summary =
      "normalised modified Phong, f = k_d / pi + k_s (n + 2) / (2 pi) max(0, r . wo)^n (Lafortune & Willems 1994)";
  m.params = {colour("kd", "diffuse coefficient k_d", "0"), colour("ks", "specular coefficient k_s", "0"),
              number("exponent", "1", "lobe exponent n", std::nullopt, 0.0, kInf)};
  m.make = [](const ModelArgs& a) {
    return BuiltModel{make_phong_normalized(a.param("kd"), a.param("ks"), a.number("exponent")), nullptr, false};
  };
  // The exponent over eleven decades (spectrad stress).
  for (const char* n : {"1", "100", "1e6"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, true});
  for (const char* n : {"0", "10", "1e4"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, false});
  return m;
}

}  // namespace spectrad::brdf
