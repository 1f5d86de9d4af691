// The lecture's Phong model exactly as taught (Phong 1975; brdf.h).
#include <cmath>

#include "spectrad/brdf/lobed.h"
#include "spectrad/brdf/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
constexpr double kPi = warp::kPi;

class PhongClassic final : public LobedBase {
 public:
  using LobedBase::LobedBase;
  std::string name() const override { return "phong-classic"; }
  unsigned flags() const override { return kNone; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    const double c = std::max(0.0, mirror(wi).dot(wo));
    return lobes(l, has_s_ ? std::pow(c, n_) * kInvPi / wi.z() : 0.0);
  }

 protected:
  Vec3 glossy_sample(const Vec3& wo, const Vec2& u, double& p) const override {
    return sample_lobe(mirror(wo), n_, u, p);
  }
  double glossy_pdf(const Vec3& wi, const Vec3& wo) const override { return lobe_pdf(mirror(wo), n_, wi); }
};

}  // namespace

BrdfPtr make_phong_classic(Param kd, Param ks, double n) {
  return std::make_shared<PhongClassic>(std::move(kd), std::move(ks), n);
}

ModelSpec specs::phong_classic() {
  ModelSpec m;
  m.name = "phong-classic";
  m.summary =
      "the lecture's Phong as taught, f = k_d / pi + k_s max(0, e . r)^n / (pi cos theta_i) (Phong 1975): not "
      "reciprocal, not energy-conserving";
  m.params = {colour("kd", "diffuse coefficient k_d", "0"), colour("ks", "specular coefficient k_s", "0"),
              number("exponent", "1", "lobe exponent n", std::nullopt, 0.0, kInf)};
  m.make = [](const ModelArgs& a) {
    return BuiltModel{make_phong_classic(a.param("kd"), a.param("ks"), a.number("exponent")), nullptr, false};
  };
  // The exponent over eleven decades (spectrad stress).
  for (const char* n : {"1", "100", "1e6"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, true});
  for (const char* n : {"0", "10", "1e4"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, false});
  return m;
}

}  // namespace spectrad::brdf
