#pragma once
// Microfacet BRDFs (Cook & Torrance 1982; Walter et al. 2007; Heitz 2014):
//
//   f(wi, wo) = D(h) F(wo . h) G2(wi, wo) / (4 cos(theta_i) cos(theta_o)),  h = (wi + wo) / |wi + wo|
//
// D: GGX / Trowbridge-Reitz or Beckmann, anisotropic with roughness alpha_x, alpha_y
// (alpha clamped to >= 1e-7, below which the lobe is narrower than double precision can
// sample: pbrt's fix for the alpha -> 0 NaN). make_microfacet with alpha_x = alpha_y = 0
// returns the limit itself: a specular (delta) reflection weighted by F(cos theta_o).
// Smith masking: G1 = 1 / (1 + Lambda); G2 separable G1(wi) G1(wo) or height-correlated
// 1 / (1 + Lambda(wi) + Lambda(wo)) (Heitz 2014, eqs. 43 and 99).
//   GGX:      Lambda = (-1 + sqrt(1 + alpha^2 tan^2 theta)) / 2
//   Beckmann: Lambda = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)),  a = 1 / (alpha tan theta)
// with alpha = alpha(phi) = sqrt(cos^2 phi alpha_x^2 + sin^2 phi alpha_y^2) for anisotropy.
// Sampling: GGX by its distribution of visible normals (Heitz 2018, JCGT 7(4)),
// pdf(wi) = G1(wo) D(h) / (4 cos theta_o); Beckmann by D(h) cos(theta_h) (Walter 2007),
// pdf(wi) = D(h) cos(theta_h) / (4 |wo . h|).
#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/fresnel.h"

namespace spectrad::brdf {

enum class Distribution { GGX, Beckmann };
enum class Masking { HeightCorrelated, Separable };

struct MicrofacetParams {
  Distribution distribution = Distribution::GGX;
  double alpha_x = 0.3, alpha_y = 0.3;
  Masking masking = Masking::HeightCorrelated;
  FresnelSpec fresnel = FresnelSpec::none();
};

class Microfacet final : public Brdf {
 public:
  explicit Microfacet(MicrofacetParams p);
  std::string name() const override;
  unsigned flags() const override;
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override;
  double pdf(const Vec3& wi, const Vec3& wo) const override;
  Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const override;

  double D(const Vec3& h) const;
  double Lambda(const Vec3& w) const;
  double G1(const Vec3& w) const { return 1.0 / (1.0 + Lambda(w)); }
  double G2(const Vec3& wi, const Vec3& wo) const;
  /// A visible normal (GGX) or a normal from D cos (Beckmann), for the given wo.
  Vec3 sample_normal(const Vec3& wo, const Vec2& u) const;
  const MicrofacetParams& params() const { return p_; }

 private:
  MicrofacetParams p_;
};

BrdfPtr make_microfacet(MicrofacetParams p);

/// A smooth dielectric interface (delta reflection with probability F, delta transmission
/// otherwise; wi below the surface for transmission). Its albedo (reflection) is F(theta_o).
/// The transmitted direction follows the index at the set's hero slot.
BrdfPtr make_smooth_dielectric(Param eta, double outside = 1.0);

}  // namespace spectrad::brdf
