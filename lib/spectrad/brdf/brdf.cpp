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
  // The sets as pairs of the original (a model evaluated elsewhere answers them in one call).
  void eval_many(std::span<const Vec3> wi, const Vec3& wo, const SampledWavelengths& l,
                 std::span<double> out) const override {
    const std::vector<Vec3> wos(wi.size(), wo);
    f_->eval_pairs(wos, wi, l, out);
  }
  void eval_pairs(std::span<const Vec3> wi, std::span<const Vec3> wo, const SampledWavelengths& l,
                  std::span<double> out) const override {
    f_->eval_pairs(wo, wi, l, out);
  }
  // Brdf::sample's cosine-weighted sampling, its weights f cos / pdf from one eval_many.
  void sample_many(const Vec3& wo, std::span<const Vec2> u, const SampledWavelengths& l,
                   SampleBatch& out) const override {
    const std::size_t n = u.size(), k = l.size();
    out.reset(n, k);
    if (below_horizon(wo)) return;
    for (std::size_t i = 0; i < n; ++i) {
      out.wi[i] = warp::cosine_hemisphere(u[i]);
      out.pdf[i] = warp::cosine_hemisphere_pdf(out.wi[i]);
    }
    std::vector<double> fv(n * k);
    eval_many(out.wi, wo, l, fv);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(out.pdf[i] > 0.0)) continue;
      out.valid[i] = 1;
      for (std::size_t j = 0; j < k; ++j) out.weight[i * k + j] = fv[i * k + j] * out.wi[i].z() / out.pdf[i];
    }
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

void Brdf::eval_many(std::span<const Vec3> wi, const Vec3& wo, const SampledWavelengths& l,
                     std::span<double> out) const {
  const std::size_t k = l.size();
  if (out.size() != wi.size() * k) throw std::invalid_argument("Brdf::eval_many: out has the wrong size");
  for (std::size_t i = 0; i < wi.size(); ++i) {
    const SampledSpectrum v = eval(wi[i], wo, l);
    std::copy(v.data(), v.data() + k, out.data() + i * k);
  }
}

void Brdf::eval_pairs(std::span<const Vec3> wi, std::span<const Vec3> wo, const SampledWavelengths& l,
                      std::span<double> out) const {
  const std::size_t k = l.size();
  if (wo.size() != wi.size() || out.size() != wi.size() * k)
    throw std::invalid_argument("Brdf::eval_pairs: sizes do not match");
  for (std::size_t i = 0; i < wi.size(); ++i) {
    const SampledSpectrum v = eval(wi[i], wo[i], l);
    std::copy(v.data(), v.data() + k, out.data() + i * k);
  }
}

void Brdf::pdf_many(std::span<const Vec3> wi, const Vec3& wo, std::span<double> out) const {
  if (out.size() != wi.size()) throw std::invalid_argument("Brdf::pdf_many: out has the wrong size");
  for (std::size_t i = 0; i < wi.size(); ++i) out[i] = pdf(wi[i], wo);
}

void Brdf::sample_many(const Vec3& wo, std::span<const Vec2> u, const SampledWavelengths& l, SampleBatch& out) const {
  const std::size_t n = u.size(), k = l.size();
  out.reset(n, k);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample s = sample(wo, u[i], l);
    out.wi[i] = s.wi;
    out.pdf[i] = s.pdf;
    out.valid[i] = s.valid ? 1 : 0;
    out.delta[i] = s.delta ? 1 : 0;
    if (s.valid && static_cast<std::size_t>(s.weight.size()) == k)
      std::copy(s.weight.data(), s.weight.data() + k, out.weight.data() + i * k);
  }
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
