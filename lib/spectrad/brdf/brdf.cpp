// The Brdf interface's defaults, the transposed model and the specular reflector.
#include "spectrad/brdf/brdf.h"

#include <sstream>
#include <stdexcept>

#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {

// A specular (delta) reflection with a reflectance that may depend on cos(theta_o) and
// wavelength: the mirror, and the alpha -> 0 limit of the microfacet models.
class SpecularReflector final : public Brdf {
 public:
  SpecularReflector(std::string name, SpecularReflectance r) : name_(std::move(name)), r_(std::move(r)) {}
  std::string name() const override { return name_; }
  unsigned flags() const override { return kDelta | kReciprocal | kEnergyConserving; }
  SampledSpectrum eval(const Vec3&, const Vec3&, const SampledWavelengths& l) const override {
    return SampledSpectrum::Zero(l.size());
  }
  double pdf(const Vec3&, const Vec3&) const override { return 0.0; }
  Sample sample(const Vec3& wo, const Vec2&, const SampledWavelengths& l) const override {
    Sample s;
    if (below_horizon(wo)) return s;
    s.valid = s.delta = true;
    s.wi = mirror(wo);
    s.weight = r_(wo.z(), l);
    return s;
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    return !below_horizon(wo) ? r_(wo.z(), l) : SampledSpectrum::Zero(l.size());
  }

 private:
  std::string name_;
  SpecularReflectance r_;
};

class Transposed final : public Brdf {
 public:
  explicit Transposed(BrdfPtr f) : f_(std::move(f)) {}
  std::string name() const override { return f_->name() + " (transposed)"; }
  unsigned flags() const override { return f_->flags() & (kReciprocal | kTransmits); }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    return f_->eval(wo, wi, l);
  }

 private:
  BrdfPtr f_;
};

}  // namespace

BrdfPtr make_transposed(BrdfPtr f) {
  if (!f) throw std::invalid_argument("make_transposed: null model");
  if (f->flags() & kDelta)
    throw InputError({"brdf", 0, "model"},
                     "a delta model has no transposed density; its reflectance is symmetric already");
  return std::make_shared<Transposed>(std::move(f));
}

double Brdf::pdf(const Vec3& wi, const Vec3& wo) const {
  return !below_horizon(wo) ? warp::cosine_hemisphere_pdf(wi) : 0.0;
}

Sample Brdf::sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const {
  Sample s;
  if (below_horizon(wo)) return s;
  s.wi = warp::cosine_hemisphere(u);
  s.pdf = warp::cosine_hemisphere_pdf(s.wi);
  if (!(s.pdf > 0.0)) return s;
  s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
  s.valid = true;
  return s;
}

std::optional<SampledSpectrum> Brdf::albedo(const Vec3&, const SampledWavelengths&) const { return std::nullopt; }

BrdfPtr make_specular_reflector(std::string name, SpecularReflectance r) {
  return std::make_shared<SpecularReflector>(std::move(name), std::move(r));
}

std::string describe_flags(unsigned f) {
  std::ostringstream s;
  s << ((f & kDelta) ? "delta " : "") << ((f & kReciprocal) ? "reciprocal " : "non-reciprocal ")
    << ((f & kEnergyConserving) ? "energy-conserving" : "not energy-conserving by construction");
  return s.str();
}

}  // namespace spectrad::brdf
