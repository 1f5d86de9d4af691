// Lambert: f = rho / pi, reciprocal, directional albedo rho (J. H. Lambert, Photometria, 1760).
#include <cmath>

#include "spectrad/brdf/detail/lobed.h"
#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

class Lambert final : public Brdf {
 public:
  explicit Lambert(Param rho) : rho_(std::move(rho)) {}
  std::string name() const override { return "lambert"; }
  unsigned flags() const override { return kReciprocal | kEnergyConserving | kLambertian; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    return rho_.at(l) * kInvPi;
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    return !below_horizon(wo) ? rho_.at(l) : SampledSpectrum::Zero(l.size());
  }
  const Param* lambert_albedo() const override { return &rho_; }

 private:
  Param rho_;
};

}  // namespace

BrdfPtr make_lambert(Param a) { return std::make_shared<Lambert>(std::move(a)); }

ModelSpec specs::lambert() {
  ModelSpec m;
  m.name = "lambert";
  m.summary = "Lambert, f = rho / pi (Lambert 1760)";
  m.params = {colour("albedo", "reflectance rho")};
  m.make = [](const ModelArgs& a) { return BuiltModel{make_lambert(a.param("albedo")), nullptr, false}; };
  m.edges = {{"", {{"albedo", "0.8"}}, true}};
  return m;
}

}  // namespace spectrad::brdf
