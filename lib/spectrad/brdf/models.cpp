#include <algorithm>
#include <cmath>
#include <sstream>

#include "spectrad/brdf/brdf.h"
#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/integrate.h"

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
  explicit Lambert(Spectrum rho) : rho_(std::move(rho)) {}
  std::string name() const override { return "lambert"; }
  unsigned flags() const override { return kReciprocal | kEnergyConserving; }
  Values eval(const Vec3& wi, const Vec3& wo, const Wavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return Values::Zero(l.size());
    return at(rho_, l) * kInvPi;
  }
  std::optional<Values> albedo(const Vec3& wo, const Wavelengths& l) const override {
    return !below_horizon(wo) ? at(rho_, l) : Values::Zero(l.size());
  }

 private:
  Spectrum rho_;
};

// Diffuse + glossy lobe models share the sampling strategy: choose the lobe in proportion
// to the mean k_d and k_s over the wavelengths of the call (one-sample MIS with the
// mixture pdf).
class LobedBase : public Brdf {
 public:
  LobedBase(Spectrum kd, Spectrum ks, double n) : kd_(std::move(kd)), ks_(std::move(ks)), n_(n) {
    check_exponent(n);
    // Lobe-selection probability from the parameters' means over 380-780 nm (fixed, so
    // pdf() needs no wavelengths): any positive split is unbiased; this one tracks energy.
    const double d = integrate(kd_, 380.0, 780.0), g = integrate(ks_, 380.0, 780.0);
    pd_ = (d + g) > 0.0 ? std::clamp(d / (d + g), 0.0, 1.0) : 0.5;
    // A lobe whose coefficient is zero everywhere is never evaluated (a zero-weight lobe
    // adds exactly 0; the plan of docs/performance.md). The check covers 300-900 nm, the
    // renderer's widest range, so no wavelength a call can use is skipped wrongly.
    has_d_ = integrate(kd_, 300.0, 900.0) != 0.0 || kd_.domain_min() > 300.0 || kd_.domain_max() < 900.0;
    has_s_ = integrate(ks_, 300.0, 900.0) != 0.0 || ks_.domain_min() > 300.0 || ks_.domain_max() < 900.0;
  }
  Sample sample(const Vec3& wo, const Vec2& u_in, const Wavelengths& l) const override {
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
  Values lobes(const Wavelengths& l, double glossy) const {
    if (!has_s_) return at(kd_, l) * kInvPi;
    if (!has_d_) return at(ks_, l) * glossy;
    return at(kd_, l) * kInvPi + at(ks_, l) * glossy;
  }
  Spectrum kd_, ks_;
  double n_;
  double pd_ = 0.5;  ///< probability of sampling the diffuse lobe
  bool has_d_ = true, has_s_ = true;
};

class PhongClassic final : public LobedBase {
 public:
  using LobedBase::LobedBase;
  std::string name() const override { return "phong-classic"; }
  unsigned flags() const override { return kNone; }
  Values eval(const Vec3& wi, const Vec3& wo, const Wavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return Values::Zero(l.size());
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
  Values eval(const Vec3& wi, const Vec3& wo, const Wavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return Values::Zero(l.size());
    const double c = std::max(0.0, mirror(wi).dot(wo));
    return lobes(l, has_s_ ? (n_ + 2.0) / (2.0 * kPi) * std::pow(c, n_) : 0.0);
  }
  std::optional<Values> albedo(const Vec3& wo, const Wavelengths& l) const override {
    // At normal incidence the lobe integrates to exactly 1: rho = k_d + k_s.
    if (std::abs(wo.z() - 1.0) > 1e-15) return std::nullopt;
    return at(kd_, l) + at(ks_, l);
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
  Values eval(const Vec3& wi, const Vec3& wo, const Wavelengths& l) const override {
    if (below_horizon(wi) || below_horizon(wo)) return Values::Zero(l.size());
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
  Values eval(const Vec3&, const Vec3&, const Wavelengths& l) const override { return Values::Zero(l.size()); }
  double pdf(const Vec3&, const Vec3&) const override { return 0.0; }
  Sample sample(const Vec3& wo, const Vec2&, const Wavelengths& l) const override {
    Sample s;
    if (below_horizon(wo)) return s;
    s.valid = s.delta = true;
    s.wi = mirror(wo);
    s.weight = r_(wo.z(), l);
    return s;
  }
  std::optional<Values> albedo(const Vec3& wo, const Wavelengths& l) const override {
    return !below_horizon(wo) ? r_(wo.z(), l) : Values::Zero(l.size());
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
  Values eval(const Vec3& wi, const Vec3& wo, const Wavelengths& l) const override { return f_->eval(wo, wi, l); }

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

void Wavelengths::check_size(const char* what) const {
  if (nm.empty() || nm.size() > static_cast<std::size_t>(kMaxWavelengths))
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(nm.size()) + " wavelengths; 1 to " +
                                std::to_string(kMaxWavelengths) + " are supported");
}

Values at(const Spectrum& s, const Wavelengths& l) {
  l.check_size("brdf::at");
  Values v(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) v[static_cast<Eigen::Index>(i)] = s(l.nm[i]);
  return v;
}

double Brdf::pdf(const Vec3& wi, const Vec3& wo) const {
  return !below_horizon(wo) ? warp::cosine_hemisphere_pdf(wi) : 0.0;
}

Sample Brdf::sample(const Vec3& wo, const Vec2& u, const Wavelengths& l) const {
  Sample s;
  if (below_horizon(wo)) return s;
  s.wi = warp::cosine_hemisphere(u);
  s.pdf = warp::cosine_hemisphere_pdf(s.wi);
  if (!(s.pdf > 0.0)) return s;
  s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
  s.valid = true;
  return s;
}

std::optional<Values> Brdf::albedo(const Vec3&, const Wavelengths&) const { return std::nullopt; }

BrdfPtr make_lambert(Spectrum a) { return std::make_shared<Lambert>(std::move(a)); }
BrdfPtr make_phong_classic(Spectrum kd, Spectrum ks, double n) {
  return std::make_shared<PhongClassic>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_phong_normalized(Spectrum kd, Spectrum ks, double n) {
  return std::make_shared<PhongNormalized>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_blinn_phong(Spectrum kd, Spectrum ks, double n) {
  return std::make_shared<BlinnPhong>(std::move(kd), std::move(ks), n);
}
BrdfPtr make_specular_reflector(std::string name, SpecularReflectance r) {
  return std::make_shared<SpecularReflector>(std::move(name), std::move(r));
}
BrdfPtr make_mirror(Spectrum r) {
  return make_specular_reflector("mirror", [r = std::move(r)](double, const Wavelengths& l) { return at(r, l); });
}

std::string describe_flags(unsigned f) {
  std::ostringstream s;
  s << ((f & kDelta) ? "delta " : "") << ((f & kReciprocal) ? "reciprocal " : "non-reciprocal ")
    << ((f & kEnergyConserving) ? "energy-conserving" : "not energy-conserving by construction");
  return s.str();
}

}  // namespace spectrad::brdf
