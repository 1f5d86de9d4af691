#include "spectrad/brdf/microfacet.h"

#include <string>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/metals.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/spectrum/analytic.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;
constexpr double kMinAlpha = 1e-7;

double tan2(const Vec3& w) {
  const double c2 = w.z() * w.z();
  return c2 > 0.0 ? std::max(0.0, 1.0 - c2) / c2 : std::numeric_limits<double>::infinity();
}
// cos^2 phi and sin^2 phi of a direction (1, 0 at the pole).
void cs2(const Vec3& w, double& c2, double& s2) {
  const double r2 = w.x() * w.x() + w.y() * w.y();
  if (r2 <= 0.0) {
    c2 = 1.0;
    s2 = 0.0;
    return;
  }
  c2 = w.x() * w.x() / r2;
  s2 = w.y() * w.y() / r2;
}
}  // namespace

Microfacet::Microfacet(MicrofacetParams p) : p_(std::move(p)) {
  for (double a : {p_.alpha_x, p_.alpha_y})
    if (!(a >= 0.0) || !std::isfinite(a))
      throw InputError({"brdf", 0, "alpha"}, "roughness alpha must be finite and >= 0");
  p_.alpha_x = std::max(p_.alpha_x, kMinAlpha);
  p_.alpha_y = std::max(p_.alpha_y, kMinAlpha);
}

std::string Microfacet::name() const { return p_.distribution == Distribution::GGX ? "ggx" : "beckmann"; }

unsigned Microfacet::flags() const {
  // Reciprocal always; energy-conserving (albedo <= 1) with F <= 1, since single
  // scattering only loses energy.
  return kReciprocal | kEnergyConserving;
}

double Microfacet::D(const Vec3& h) const {
  if (h.z() <= 0.0) return 0.0;
  const double ax = p_.alpha_x, ay = p_.alpha_y;
  const double c2 = h.z() * h.z(), c4 = c2 * c2;
  double cp2, sp2;
  cs2(h, cp2, sp2);
  const double t2 = tan2(h);
  const double e = t2 * (cp2 / (ax * ax) + sp2 / (ay * ay));
  if (p_.distribution == Distribution::GGX) {
    const double d = 1.0 + e;
    return 1.0 / (kPi * ax * ay * c4 * d * d);
  }
  return std::exp(-e) / (kPi * ax * ay * c4);
}

double Microfacet::Lambda(const Vec3& w) const {
  if (w.z() >= 1.0) return 0.0;
  const double t2 = tan2(w);
  if (!std::isfinite(t2)) return std::numeric_limits<double>::infinity();
  double cp2, sp2;
  cs2(w, cp2, sp2);
  const double a2 = cp2 * p_.alpha_x * p_.alpha_x + sp2 * p_.alpha_y * p_.alpha_y;
  if (p_.distribution == Distribution::GGX) return 0.5 * (-1.0 + std::sqrt(1.0 + a2 * t2));
  const double a = 1.0 / std::sqrt(a2 * t2);
  if (a > 26.0) return 0.0;  // erfc(26) ~ 1e-296: Lambda underflows to 0
  return 0.5 * (std::erf(a) - 1.0) + std::exp(-a * a) / (2.0 * a * std::sqrt(kPi));
}

double Microfacet::G2(const Vec3& wi, const Vec3& wo) const {
  if (p_.masking == Masking::Separable) return G1(wi) * G1(wo);
  return 1.0 / (1.0 + Lambda(wi) + Lambda(wo));
}

SampledSpectrum Microfacet::eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const {
  if (below_horizon(wi) || below_horizon(wo)) return SampledSpectrum::Zero(l.size());
  const Vec3 hs = wi + wo;
  if (hs.squaredNorm() == 0.0) return SampledSpectrum::Zero(l.size());
  const Vec3 h = hs.normalized();
  const double common = D(h) * G2(wi, wo) / (4.0 * wi.z() * wo.z());
  // wi . h = wo . h exactly, but not in rounding: near grazing, opposite directions make
  // one of them cancel badly. Their mean is symmetric, so f stays reciprocal to the last
  // bit (spectrad stress found f(wi, wo) != f(wo, wi) by 1e-9 at cos 1e-12).
  return p_.fresnel.eval(0.5 * (wo.dot(h) + wi.dot(h)), l) * common;
}

Vec3 Microfacet::sample_normal(const Vec3& wo, const Vec2& u) const {
  const double ax = p_.alpha_x, ay = p_.alpha_y;
  if (p_.distribution == Distribution::GGX) {
    // Heitz 2018, listing 1.
    const Vec3 vh = Vec3(ax * wo.x(), ay * wo.y(), wo.z()).normalized();
    const double lensq = vh.x() * vh.x() + vh.y() * vh.y();
    const Vec3 t1 = lensq > 0.0 ? Vec3(-vh.y(), vh.x(), 0.0) / std::sqrt(lensq) : Vec3(1.0, 0.0, 0.0);
    const Vec3 t2 = vh.cross(t1);
    const double r = std::sqrt(u[0]), phi = 2.0 * kPi * u[1];
    const double p1 = r * std::cos(phi);
    double p2 = r * std::sin(phi);
    const double s = 0.5 * (1.0 + vh.z());
    p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * p2;
    const Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return Vec3(ax * nh.x(), ay * nh.y(), std::max(1e-12, nh.z())).normalized();
  }
  // Beckmann, D(h) cos(theta_h) (Walter et al. 2007 eqs. 28-29; anisotropic as in pbrt-v3).
  double phi;
  if (ax == ay) {
    phi = 2.0 * kPi * u[1];
  } else {
    phi = std::atan(ay / ax * std::tan(2.0 * kPi * u[1] + 0.5 * kPi));
    if (u[1] > 0.5) phi += kPi;
  }
  const double cp = std::cos(phi), sp = std::sin(phi);
  const double inv_a2 = cp * cp / (ax * ax) + sp * sp / (ay * ay);
  const double t2 = -std::log1p(-std::min(u[0], 1.0 - 1e-16)) / inv_a2;
  const double c = 1.0 / std::sqrt(1.0 + t2);
  return warp::spherical(c, phi);
}

double Microfacet::pdf(const Vec3& wi, const Vec3& wo) const {
  if (below_horizon(wi) || below_horizon(wo)) return 0.0;
  const Vec3 hs = wi + wo;
  if (hs.squaredNorm() == 0.0) return 0.0;
  const Vec3 h = hs.normalized();
  const double d = wo.dot(h);
  if (d <= 0.0) return 0.0;
  if (p_.distribution == Distribution::GGX) return G1(wo) * D(h) / (4.0 * wo.z());
  return D(h) * h.z() / (4.0 * d);
}

Sample Microfacet::sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const {
  Sample s;
  if (below_horizon(wo)) return s;
  const Vec3 h = sample_normal(wo, u);
  const double d = wo.dot(h);
  if (d <= 0.0) return s;
  s.wi = 2.0 * d * h - wo;
  if (below_horizon(s.wi)) return s;
  s.pdf = pdf(s.wi, wo);
  if (!(s.pdf > 0.0) || !std::isfinite(s.pdf)) return s;
  s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
  s.valid = s.weight.allFinite();
  return s;
}

BrdfPtr make_microfacet(MicrofacetParams p) {
  // alpha -> 0: D becomes a Dirac delta at h = n and G -> 1, leaving a specular reflection
  // weighted by the microfacet's Fresnel factor F(cos theta_o) (Walter et al. 2007, sec. 5).
  if (p.alpha_x == 0.0 && p.alpha_y == 0.0)
    return make_specular_reflector(
        p.distribution == Distribution::GGX ? "ggx" : "beckmann",
        [f = std::move(p.fresnel)](double c, const SampledWavelengths& l) { return f.eval(c, l); });
  return std::make_shared<Microfacet>(std::move(p));
}

std::vector<ParamSpec> specs::roughness(double min, bool exclusive) {
  const char* m = "roughness: the GGX / Beckmann alpha, or Ward's slope deviation";
  return {number("alpha", "1", std::string(m) + " (isotropic)", std::nullopt, min, kInf, exclusive),
          number("alpha_x", "1", "roughness along the tangent x (anisotropic)", std::nullopt, min, kInf, exclusive),
          number("alpha_y", "1", "roughness along the bitangent y (anisotropic)", std::nullopt, min, kInf, exclusive)};
}

namespace {

MicrofacetParams microfacet_args(const ModelArgs& a, Distribution d) {
  MicrofacetParams p;
  p.distribution = d;
  const bool iso = a.given("alpha");
  p.alpha_x = a.number(iso ? "alpha" : "alpha_x");
  p.alpha_y = a.number(iso ? "alpha" : "alpha_y");
  p.masking = a.text("masking") == "separable" ? Masking::Separable : Masking::HeightCorrelated;
  return p;
}

ModelSpec microfacet_spec(const char* name, Distribution d) {
  ModelSpec m;
  m.name = name;
  m.summary = std::string(d == Distribution::GGX ? "GGX / Trowbridge-Reitz" : "Beckmann") +
              " microfacet BRDF with Smith masking (Walter et al. 2007, Heitz 2014); alpha 0 is the specular limit";
  m.params = specs::roughness(0.0, false);
  m.params.push_back(
      specs::choice("masking", "Smith masking-shadowing", {"height-correlated", "separable"}, "height-correlated"));
  ParamSpec f;
  f.name = "fresnel";
  f.kind = ParamKind::Fresnel;
  f.meaning = "the Fresnel factor: none, schlick (f0), dielectric (eta), conductor (metal, or eta and k)";
  f.default_value = "none";
  m.params.push_back(f);
  m.alternatives = {{{{"alpha"}, {"alpha_x", "alpha_y"}}}};
  m.make = [d](const ModelArgs& a) {
    MicrofacetParams p = microfacet_args(a, d);
    p.fresnel = a.fresnel("fresnel");
    return BuiltModel{make_microfacet(p), nullptr, false};
  };
  const bool quick = true, full = false;
  for (const char* al : {"1", "0.1", "1e-3", "1e-5", "0"}) {
    m.edges.push_back({std::string("_a") + al, {{"alpha", al}}, quick});
    m.edges.push_back(
        {std::string("_a") + al + "_Au", {{"alpha", al}, {"fresnel", "conductor"}, {"metal", "Au"}}, quick});
  }
  for (const char* al : {"1", "0.5", "0.1", "0.01", "1e-3", "1e-4", "1e-5", "0"}) {
    m.edges.push_back(
        {std::string("_a") + al + "_glass", {{"alpha", al}, {"fresnel", "dielectric"}, {"eta", "1.5"}}, full});
    m.edges.push_back({std::string("_a") + al + "_glass_separable",
                       {{"alpha", al}, {"fresnel", "dielectric"}, {"eta", "1.5"}, {"masking", "separable"}},
                       full});
  }
  if (d == Distribution::GGX)
    m.edges.push_back({"_anisotropic_0.5_1e-5", {{"alpha_x", "0.5"}, {"alpha_y", "1e-5"}}, quick});
  return m;
}

}  // namespace

ModelSpec specs::ggx() { return microfacet_spec("ggx", Distribution::GGX); }
ModelSpec specs::beckmann() { return microfacet_spec("beckmann", Distribution::Beckmann); }

ModelSpec specs::conductor() {
  ModelSpec m;
  m.name = "conductor";
  m.summary = "GGX with a conductor's Fresnel factor (shorthand); metals from Rakic et al. 1998";
  m.params = roughness(0.0, false);
  m.params.push_back(
      choice("masking", "Smith masking-shadowing", {"height-correlated", "separable"}, "height-correlated"));
  ParamSpec metal;
  metal.name = "metal";
  metal.kind = ParamKind::Metal;
  metal.meaning = "a metal of the Lorentz-Drude catalogue (Rakic et al. 1998)";
  for (const auto& mm : metal_catalogue()) metal.choices.push_back(mm.name);
  m.params.push_back(metal);
  m.params.push_back(index("eta", "real part n of the complex index"));
  m.params.push_back(index("k", "extinction coefficient k"));
  m.alternatives = {{{{"alpha"}, {"alpha_x", "alpha_y"}}}, {{{"metal"}, {"eta", "k"}}}};
  m.make = [](const ModelArgs& a) {
    MicrofacetParams p = microfacet_args(a, Distribution::GGX);
    if (a.given("metal")) {
      const auto [n, k] = a.metal("metal");
      p.fresnel = FresnelSpec::conductor(n.in(a.rgb_model()), k.in(a.rgb_model()));
    } else {
      p.fresnel = FresnelSpec::conductor(a.param("eta"), a.param("k"));
    }
    return BuiltModel{make_microfacet(p), nullptr, false};
  };
  m.edges = {{"_Au", {{"alpha", "0.2"}, {"metal", "Au"}}, true},
             {"_nk", {{"alpha", "0.01"}, {"eta", "0.2"}, {"k", "3"}}, false}};
  return m;
}

}  // namespace spectrad::brdf
