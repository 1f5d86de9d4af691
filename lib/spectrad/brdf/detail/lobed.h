#pragma once
// The diffuse + glossy lobe models (the three Phongs): f = k_d / pi + k_s g(wi, wo) with a
// glossy lobe g of exponent n. They share their sampling: the lobe is chosen in proportion
// to the means of k_d and k_s in their own colour model (Param::mean; one-sample MIS with
// the mixture pdf), and a lobe whose coefficient is zero is never evaluated.
#include <algorithm>

#include "spectrad/brdf/brdf.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {

inline constexpr double kInvPi = 1.0 / warp::kPi;

/// InputError unless 0 <= n < infinity.
void check_exponent(double n);
/// A direction from the lobe cos^n(alpha) around axis `a`; pdf = (n + 1) / (2 pi) cos^n alpha
/// w.r.t. solid angle.
Vec3 sample_lobe(const Vec3& a, double n, const Vec2& u, double& pdf);
double lobe_pdf(const Vec3& a, double n, const Vec3& w);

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

/// A lobed model whose glossy lobe is sampled as cos^n around the mirror direction of wo
/// (the two Phongs; Lafortune & Willems 1994): pdf = (n + 1) / (2 pi) max(0, r . wi)^n.
class MirrorLobedBase : public LobedBase {
 public:
  using LobedBase::LobedBase;

 protected:
  Vec3 glossy_sample(const Vec3& wo, const Vec2& u, double& p) const override {
    return sample_lobe(mirror(wo), n_, u, p);
  }
  double glossy_pdf(const Vec3& wi, const Vec3& wo) const override { return lobe_pdf(mirror(wo), n_, wi); }
};

}  // namespace spectrad::brdf
