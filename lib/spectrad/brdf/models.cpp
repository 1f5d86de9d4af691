#include <algorithm>
#include <cmath>
#include <sstream>

#include "spectrad/brdf/brdf.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {

constexpr double kPi = warp::kPi;
constexpr double kInvPi = 1.0 / kPi;

Vec3 mirror(const Vec3& w) { return {-w.x(), -w.y(), w.z()}; }

void check_exponent(double n) {
  if (!(n >= 0.0) || !std::isfinite(n))
    throw InputError({"brdf", 0, "exponent"}, "the exponent must be finite and >= 0");
}

// Samples a lobe cos^n(alpha) around axis `a` (pdf (n + 1) / (2 pi) cos^n alpha).
Vec3 sample_lobe(const Vec3& a, double n, const Vec2& u, double& pdf) {
  const double c = std::pow(std::max(u[0], 1e-300), 1.0 / (n + 1.0));
  const Vec3 l = warp::spherical(c, 2.0 * kPi * u[1]);
  Vec3 t, b;
  warp::orthonormal_basis(a, t, b);
  pdf = (n + 1.0) / (2.0 * kPi) * std::pow(c, n);
  return (l.x() * t + l.y() * b + l.z() * a).normalized();
}
double lobe_pdf(const Vec3& a, double n, const Vec3& w) {
  const double c = a.dot(w);
  return c > 0.0 ? (n + 1.0) / (2.0 * kPi) * std::pow(c, n) : 0.0;
}

class Lambert final : public Brdf {
 public:
  explicit Lambert(Param rho) : rho_(std::move(rho)) {}
  std::string name() const override { return "lambert"; }
  unsigned flags() const override { return kReciprocal | kEnergyConserving; }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
    return rho_.at(l) * kInvPi;
  }
  std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const override {
    return !below_horizon(wo) ? rho_.at(l) : SampledSpectrum::Zero(l.size());
  }

 private:
  Param rho_;
};

// Diffuse + glossy lobe models share the sampling strategy: choose the lobe in proportion
// to the mean k_d and k_s over the wavelengths of the call (one-sample MIS with the
// mixture pdf).
class LobedBase : public Brdf {
 public:
  LobedBase(Param kd, Param ks, double n) : kd_(std::move(kd)), ks_(std::move(ks)), n_(n) {
    check_exponent(n);
    // Lobe-selection probability from the parameters' means in their own colour model (over
    // 380-780 nm for spectra, over the channels for RGB; fixed, so pdf() needs no
    // wavelengths): any positive split is unbiased; this one tracks the lobes' energy.
    const double d = kd_.mean(), g = ks_.mean();
    pd_ = (d + g) > 0.0 ? std::clamp(d / (d + g), 0.0, 1.0) : 0.5;
    // A lobe whose coefficient is zero wherever a path can evaluate it is never evaluated
    // (a zero-weight lobe adds exactly 0; the plan of docs/performance.md).
    has_d_ = !kd_.is_zero();
    has_s_ = !ks_.is_zero();
  }
  Sample sample(const Vec3& wo, const Vec2& u_in, const SampledWavelengths& l) const override {
    Sample s;
    if (below_horizon(wo)) return s;
    Vec2 u = u_in;
    const double pd = pd_;
    if (u[0] < pd) {
      u[0] = pd > 0 ? u[0] / pd : 0.0;
      s.wi = warp::cosine_hemisphere(u);
    } else {
      u[0] = (u[0] - pd) / (1.0 - pd);
      double p;
      s.wi = glossy_sample(wo, u, p);
    }
    if (below_horizon(s.wi)) return s;
    s.pdf = pdf(s.wi, wo);
    if (!(s.pdf > 0.0)) return s;
    s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
    s.valid = true;
    return s;
  }
  double pdf(const Vec3& wi, const Vec3& wo) const override {
    if (below_horizon(wi) || below_horizon(wo)) return 0.0;
    const double d = pd_ > 0.0 ? pd_ * warp::cosine_hemisphere_pdf(wi) : 0.0;
    return pd_ < 1.0 ? d + (1.0 - pd_) * glossy_pdf(wi, wo) : d;
  }
  std::vector<double> sample_breaks() const override { return {pd_}; }

 protected:
  virtual Vec3 glossy_sample(const Vec3& wo, const Vec2& u, double& pdf) const = 0;
  virtual double glossy_pdf(const Vec3& wi, const Vec3& wo) const = 0;
  /// k_d / pi + k_s * glossy(), leaving out a lobe whose coefficient is identically zero.
  SampledSpectrum lobes(const SampledWavelengths& l, double glossy) const {
    if (!has_s_) return kd_.at(l) * kInvPi;
    if (!has_d_) return ks_.at(l) * glossy;
    return kd_.at(l) * kInvPi + ks_.at(l) * glossy;
  }
  Param kd_, ks_;
  double n_;
  double pd_ = 0.5;  ///< probability of sampling the diffuse lobe
  bool has_d_ = true, has_s_ = true;
};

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

BrdfPtr make_lambert(Param a) { return std::make_shared<Lambert>(std::move(a)); }
BrdfPtr make_phong_classic(Param kd, Param ks, double n) {
  return std::make_shared<PhongClassic>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_phong_normalized(Param kd, Param ks, double n) {
  return std::make_shared<PhongNormalized>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_blinn_phong(Param kd, Param ks, double n) {
  return std::make_shared<BlinnPhong>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_specular_reflector(std::string name, SpecularReflectance r) {
  return std::make_shared<SpecularReflector>(std::move(name), std::move(r));
}
BrdfPtr make_mirror(Param r) {
  return make_specular_reflector("mirror", [r = std::move(r)](double, const SampledWavelengths& l) { return r.at(l); });
}

std::string describe_flags(unsigned f) {
  std::ostringstream s;
  s << ((f & kDelta) ? "delta " : "") << ((f & kReciprocal) ? "reciprocal " : "non-reciprocal ")
    << ((f & kEnergyConserving) ? "energy-conserving" : "not energy-conserving by construction");
  return s.str();
}

}  // namespace spectrad::brdf
