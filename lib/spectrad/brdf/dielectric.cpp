// A smooth dielectric interface (Fresnel-weighted delta reflection and refraction; brdf.h).
#include <algorithm>
#include <cmath>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/error.h"

namespace spectrad::brdf {

namespace {
class SmoothDielectric final : public Brdf {
 public:
  SmoothDielectric(Param eta, double outside) : f_(FresnelSpec::dielectric(std::move(eta), outside)) {}
  std::string name() const override { return "smooth-dielectric"; }
  unsigned flags() const override { return kDelta | kReciprocal | kEnergyConserving | kTransmits; }
  SampledSpectrum eval(const Vec3&, const Vec3&, const SampledWavelengths& l) const override {
    return SampledSpectrum::Zero(l.size());
  }
  double pdf(const Vec3&, const Vec3&) const override { return 0.0; }
  Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const override {
    // Reflection vs transmission chosen by the mean F over the wavelengths; the weight
    // carries F / P or (1 - F) / (1 - P) per wavelength. The transmitted direction uses
    // the index at the set's hero slot (dispersion is per wavelength; the caller keeps only
    // the hero on a transmitted path, SampledWavelengths::terminate_secondary).
    Sample s;
    if (below_horizon(wo)) return s;
    const SampledSpectrum F = f_.eval(wo.z(), l);
    const double P = std::clamp(F.mean(), 1e-6, 1.0);
    s.valid = s.delta = true;
    if (u[0] < P) {
      s.wi = Vec3(-wo.x(), -wo.y(), wo.z());
      s.weight = F / P;
      return s;
    }
    const double eta = f_.outside / f_.eta.at(l, l.hero());
    const double sin2 = eta * eta * std::max(0.0, 1.0 - wo.z() * wo.z());
    const double ct = std::sqrt(std::max(0.0, 1.0 - sin2));
    s.wi = (-eta * wo + (eta * wo.z() - ct) * Vec3::UnitZ()).normalized();
    s.weight = (1.0 - F) / (1.0 - P);
    return s;
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    return f_.eval(wo.z(), l);
  }

 private:
  FresnelSpec f_;
};
}  // namespace

BrdfPtr make_smooth_dielectric(Param eta, double outside) {
  return std::make_shared<SmoothDielectric>(std::move(eta), outside);
}

ModelSpec specs::dielectric() {
  ModelSpec m;
  m.name = "dielectric";
  m.summary = "a smooth dielectric interface: reflection and refraction, dispersive when eta varies";
  m.params = {index("eta", "refractive index of the far side (a number, a spectrum, or a glass: N-BK7, fused-silica)")};
  m.make = [](const ModelArgs& a) {
    const Param eta = a.dual("eta").spectral;
    if (!(eta.min() > 0.0)) throw InputError({"brdf dielectric", 0, "eta"}, "index of refraction must be > 0");
    BuiltModel b;
    if (!a.rgb_model()) {
      b.dispersive = eta.max() - eta.min() > 1e-12;
      if (eta.is_constant()) {
        const double n = eta.at(SampledWavelengths::single(550.0), 0);
        b.outside = make_smooth_dielectric(Param(n));
        b.inside = make_smooth_dielectric(Param(1.0 / n));
      } else {
        const Spectrum s = eta.spectrum();
        b.outside = make_smooth_dielectric(Param(s));
        b.inside = make_smooth_dielectric(Param(Spectrum::analytic(
            [s](double nm) { return 1.0 / s(nm); }, s.domain_min(), s.domain_max(), Extrapolation::Clamp)));
      }
    } else {
      // RGB renderers specify glass by one index: the value at the Fraunhofer d line
      // (587.5618 nm; ISO 7944), so the RGB model has no dispersion.
      const double nd = eta.at(SampledWavelengths::single(587.5618), 0);
      b.outside = make_smooth_dielectric(Param(nd));
      b.inside = make_smooth_dielectric(Param(1.0 / nd));
    }
    return b;
  };
  for (const char* e : {"1.000000001", "1.5", "10"}) m.edges.push_back({std::string("_eta") + e, {{"eta", e}}, true});
  return m;
}

}  // namespace spectrad::brdf
