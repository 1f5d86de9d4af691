#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/statistics.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/validate/brdf_check.h"

using namespace spectrad;
using namespace spectrad::brdf;
namespace I = spectrad::integrators;

namespace {
Spectrum c(double v) { return constant_spectrum(v); }
Vec3 dir(double theta_deg) { return warp::spherical(std::cos(theta_deg * warp::kPi / 180.0), 0.3); }
const SampledWavelengths k550 = SampledWavelengths::single(550.0);

const CheckResult& find(const std::vector<CheckResult>& r, const std::string& n) {
  for (const auto& x : r)
    if (x.name == n) return x;
  FAIL("no check " << n);
  return r.front();
}
}  // namespace

TEST_CASE("chi-square p-values match closed forms", "[numeric][statistics]") {
  // dof = 2: p = exp(-x/2); dof = 1: p = erfc(sqrt(x/2)).
  for (double x : {0.1, 1.0, 5.0, 30.0}) {
    CHECK(numeric::chi2_p_value(x, 2) == Approx(std::exp(-0.5 * x)).epsilon(1e-12));
    CHECK(numeric::chi2_p_value(x, 1) == Approx(std::erfc(std::sqrt(0.5 * x))).epsilon(1e-10));
  }
  CHECK(numeric::sidak(0.01, 1) == Approx(0.01));
  CHECK(numeric::sidak(0.05, 4) == Approx(1 - std::pow(0.95, 0.25)));
}

TEST_CASE("warps: densities integrate to 1 and grazing u never gives NaN", "[brdf][warp]") {
  for (double u0 : {0.0, 0.5, 1.0 - 0x1p-53})
    for (double u1 : {0.0, 0.25, 1.0 - 0x1p-53}) {
      const Vec3 w = warp::cosine_hemisphere({u0, u1});
      CHECK(std::isfinite(w.z()));
      CHECK(w.z() > 0.0);
      CHECK(w.norm() == Approx(1.0).epsilon(1e-14));
    }
}

TEST_CASE("Lambert: every integrator reproduces rho and its error estimate covers the truth", "[brdf][integrate]") {
  const auto f = make_lambert(c(0.8));
  for (I::Method m : {I::Method::Gauss, I::Method::McUniform, I::Method::McCosine, I::Method::McBrdf,
                      I::Method::QmcSobol, I::Method::QmcHalton})
    for (double t : {0.0, 45.0, 89.0}) {
      I::Options o;
      o.method = m;
      o.samples = 20000;
      const auto e = I::directional_albedo(*f, dir(t), k550, o);
      INFO(I::to_string(m) << " theta " << t << ": " << e.value[0] << " +- " << e.error[0]);
      CHECK(std::abs(e.value[0] - 0.8) <= e.error[0] + 1e-12);
      CHECK(e.invalid_samples == 0);
    }
}

TEST_CASE("normalised Phong: albedo k_d + k_s at normal incidence, all methods", "[brdf][integrate]") {
  for (double n : {10.0, 100.0}) {
    const auto f = make_phong_normalized(c(0.2), c(0.7), n);
    const double truth = 0.9;
    REQUIRE(f->albedo(Vec3::UnitZ(), k550).has_value());
    CHECK((*f->albedo(Vec3::UnitZ(), k550))[0] == Approx(truth));
    for (I::Method m : {I::Method::McBrdf, I::Method::QmcSobol, I::Method::QmcHalton, I::Method::McCosine}) {
      I::Options o;
      o.method = m;
      o.samples = 40000;
      const auto e = I::directional_albedo(*f, Vec3::UnitZ(), k550, o);
      INFO("n = " << n << " " << I::to_string(m) << ": " << e.value[0] << " +- " << e.error[0]);
      CHECK(std::abs(e.value[0] - truth) <= e.error[0]);
    }
  }
}

TEST_CASE("harness: the lecture's Phong is reported non-reciprocal and, for large k_s, energy > 1", "[brdf][check]") {
  const auto r = check_brdf(*make_phong_classic(c(0.3), c(0.9), 1.0));
  CHECK_FALSE(find(r, "reciprocity").passed);
  CHECK_FALSE(find(r, "reciprocity").expected);
  CHECK_FALSE(find(r, "energy").passed);
  CHECK(find(r, "energy").figure > 1.0);
  CHECK(find(r, "chi2").passed);  // its sampling is still correct
  CHECK(find(r, "weight_identity").passed);
}

TEST_CASE("harness: energy is checked on the incident side for a non-reciprocal model, for any k_s > 0",
          "[brdf][check]") {
  // The outgoing-side albedo of the lecture's Phong with k_d 0.2, k_s 0.9, n 20 is below 1
  // everywhere (0.29 at most), but the reflected fraction of light arriving at theta_i is
  // k_d + k_s I(theta_i) / (pi cos theta_i), I the lobe's cosine-weighted integral, which
  // diverges at grazing incidence (experiment 3): the harness must flag it.
  for (double ks : {0.9, 1e-3}) {
    const auto r = check_brdf(*make_phong_classic(c(0.2), c(ks), 20.0));
    INFO("k_s " << ks << ": " << find(r, "energy").detail);
    CHECK_FALSE(find(r, "energy").passed);
    CHECK_FALSE(find(r, "energy").expected);
    CHECK(find(r, "energy").figure > 1.0);
  }
  // k_s = 0 leaves a Lambertian k_d, which reflects k_d of the light from every direction.
  const auto lambert_like = check_brdf(*make_phong_classic(c(0.2), c(0.0), 20.0));
  CHECK(find(lambert_like, "energy").passed);
  CHECK(find(lambert_like, "energy").figure == Approx(0.2).epsilon(1e-9));
}

TEST_CASE("harness: every physically based model passes every check", "[brdf][check]") {
  const Spectrum au_n = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10)).first;
  const Spectrum au_k = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10)).second;
  std::vector<BrdfPtr> models = {make_lambert(c(0.5)), make_phong_normalized(c(0.3), c(0.6), 30.0),
                                 make_blinn_phong(c(0.3), c(0.5), 30.0), make_mirror(c(0.9)),
                                 make_smooth_dielectric(c(1.5))};
  for (Distribution d : {Distribution::GGX, Distribution::Beckmann})
    for (Masking mk : {Masking::HeightCorrelated, Masking::Separable})
      for (double a : {0.1, 0.5}) {
        MicrofacetParams p;
        p.distribution = d;
        p.masking = mk;
        p.alpha_x = p.alpha_y = a;
        models.push_back(make_microfacet(p));
        p.fresnel = FresnelSpec::conductor(au_n, au_k);
        models.push_back(make_microfacet(p));
      }
  MicrofacetParams an;
  an.alpha_x = 0.1;
  an.alpha_y = 0.4;
  models.push_back(make_microfacet(an));
  CheckOptions o;
  o.chi2_samples = 100000;
  for (const auto& f : models) {
    for (const auto& c : check_brdf(*f, o)) {
      INFO(f->name() << " " << c.name << ": " << c.figure << " " << c.detail);
      if (c.expected) CHECK(c.passed);
    }
  }
}

TEST_CASE("microfacet: weak white furnace and G2 <= G1", "[brdf][microfacet]") {
  for (Distribution d : {Distribution::GGX, Distribution::Beckmann}) {
    MicrofacetParams p;
    p.distribution = d;
    p.alpha_x = p.alpha_y = 0.3;
    const Microfacet m(p);
    const auto r = check_brdf(m, {});
    CHECK(find(r, "furnace").passed);
    for (double t : {10.0, 50.0, 85.0}) {
      const Vec3 a = dir(t), b = dir(t / 2);
      CHECK(m.G2(a, b) <= std::min(m.G1(a), m.G1(b)) + 1e-15);
      CHECK(m.G1(a) <= 1.0);
    }
    CHECK(m.Lambda(Vec3::UnitZ()) == 0.0);
  }
  // GGX Lambda closed form at tan theta = 1, alpha = 1: (-1 + sqrt(2)) / 2.
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 1.0;
  CHECK(Microfacet(p).Lambda(Vec3(1, 0, 1).normalized()) == Approx(0.5 * (std::sqrt(2.0) - 1.0)).epsilon(1e-14));
}

TEST_CASE("metal vs plastic: the highlight takes the metal's colour but the light's colour on plastic",
          "[brdf][microfacet]") {
  // Specular lobe only: a gold conductor reflects red far more than blue at the highlight;
  // a dielectric (n = 1.5) reflects them equally.
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10));
  MicrofacetParams gold;
  gold.alpha_x = gold.alpha_y = 0.2;
  gold.fresnel = FresnelSpec::conductor(n, k);
  MicrofacetParams plastic = gold;
  plastic.fresnel = FresnelSpec::dielectric(c(1.5));
  const SampledWavelengths rgbish = SampledWavelengths::at({450.0, 550.0, 650.0});
  const Vec3 wo = dir(30), wi = Vec3(-wo.x(), -wo.y(), wo.z());
  const SampledSpectrum g = Microfacet(gold).eval(wi, wo, rgbish), q = Microfacet(plastic).eval(wi, wo, rgbish);
  CHECK(g[2] / g[0] > 2.0);
  CHECK(q[2] / q[0] == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("integrators agree on a hard case and their estimates cover the reference", "[brdf][integrate]") {
  // GGX alpha = 0.05 at 80 degrees: reference from VNDF-sampled QMC with many samples.
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.05;
  const Microfacet f(p);
  I::Options ref;
  ref.method = I::Method::QmcSobol;
  ref.samples = 1 << 16;
  const auto r = I::directional_albedo(f, dir(80), k550, ref);
  REQUIRE(r.error[0] < 1e-3);
  for (I::Method m : {I::Method::McBrdf, I::Method::QmcHalton, I::Method::McCosine}) {
    I::Options o;
    o.method = m;
    o.samples = 50000;
    const auto e = I::directional_albedo(f, dir(80), k550, o);
    INFO(I::to_string(m) << ": " << e.value[0] << " +- " << e.error[0] << " vs " << r.value[0] << " +- " << r.error[0]);
    CHECK(std::abs(e.value[0] - r.value[0]) <= e.error[0] + r.error[0]);
  }
}

TEST_CASE("delta BRDFs: no integral; smooth dielectric's albedo is Fresnel", "[brdf]") {
  const auto d = make_smooth_dielectric(c(1.5));
  I::Options o;
  const auto e = I::directional_albedo(*d, dir(60), k550, o);
  CHECK(e.value[0] == Approx(fresnel_dielectric(std::cos(60 * warp::kPi / 180), 1.0, 1.5).R).epsilon(1e-12));
  CHECK(e.error[0] == 0.0);
  const Sample s = d->sample(dir(60), {0.99, 0.5}, k550);
  CHECK(s.delta);
  CHECK(s.wi.z() < 0.0);  // transmitted
}

TEST_CASE("grazing angles and bad parameters: never NaN, clear errors", "[brdf][bad-input]") {
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.0;  // clamped to 1e-4
  const Microfacet m(p);
  for (double t : {0.0, 89.999, 90.0}) {
    const auto e = I::directional_albedo(m, dir(t), k550, {I::Method::McBrdf, 1000, 16, 3});
    CHECK(e.value.allFinite());
  }
  CHECK_THROWS_AS(make_phong_normalized(c(0.5), c(0.5), -1.0), InputError);
  p.alpha_x = -1;
  CHECK_THROWS_AS(Microfacet(p), InputError);
  CHECK_THROWS_AS(I::parse_method("simpson"), InputError);
  CHECK(I::reflected_directional(*make_lambert(c(1.0)), Vec3::UnitZ(), Vec3::UnitZ(), SampledSpectrum::Constant(1, 2.0),
                                 k550)[0] == Approx(2.0 / warp::kPi));
}

TEST_CASE("Ward and Oren-Nayar: harness, Lambert limit, normal-incidence closed form", "[brdf][check]") {
  CheckOptions o;
  o.chi2_samples = 100000;
  for (const auto& f :
       {make_ward(c(0.3), c(0.4), 0.2, 0.2), make_ward(c(0.3), c(0.4), 0.1, 0.4), make_oren_nayar(c(0.8), 0.5)})
    for (const auto& r : check_brdf(*f, o)) {
      INFO(f->name() << " " << r.name << ": " << r.detail);
      if (r.expected) CHECK(r.passed);
    }
  // sigma = 0 is Lambert.
  const auto on0 = make_oren_nayar(c(0.6), 0.0);
  CHECK(on0->eval(dir(30), dir(70), k550)[0] == Approx(0.6 / warp::kPi).epsilon(1e-15));
  // Normal incidence: rho A, A = 1 - 0.5 s^2 / (s^2 + 0.33); checked by quadrature.
  const double s = 0.5, A = 1.0 - 0.5 * s * s / (s * s + 0.33);
  const auto on = make_oren_nayar(c(0.8), s);
  CHECK((*on->albedo(Vec3::UnitZ(), k550))[0] == Approx(0.8 * A).epsilon(1e-14));
  const auto e = I::directional_albedo(*on, Vec3::UnitZ(), k550, {});
  CHECK(std::abs(e.value[0] - 0.8 * A) <= e.error[0] + 1e-12);
}

TEST_CASE("adaptive and lobe-aligned quadrature: closed forms and hard cases", "[brdf][integrate]") {
  // Lambert and normalised Phong at normal incidence.
  I::Options a;
  a.method = I::Method::Adaptive;
  a.tolerance = 1e-9;
  const auto lam = I::directional_albedo(*make_lambert(c(0.8)), dir(40), k550, a);
  CHECK(std::abs(lam.value[0] - 0.8) <= lam.error[0] + 1e-14);
  CHECK(lam.error[0] <= 1e-9);
  const auto ph = make_phong_normalized(c(0.0), c(1.0), 1e4);  // n = 10^4: a very narrow lobe
  I::Options lo;
  lo.method = I::Method::Lobe;
  lo.gauss_n = 64;
  const auto el = I::directional_albedo(*ph, Vec3::UnitZ(), k550, lo);
  INFO("lobe: " << el.value[0] << " +- " << el.error[0]);
  CHECK(std::abs(el.value[0] - 1.0) <= el.error[0] + 1e-12);
  CHECK(el.error[0] < 1e-6);
  a.tolerance = 1e-6;
  const auto ea = I::directional_albedo(*ph, Vec3::UnitZ(), k550, a);
  INFO("adaptive: " << ea.value[0] << " +- " << ea.error[0] << " (" << ea.evaluations << " evaluations)");
  CHECK(std::abs(ea.value[0] - 1.0) <= ea.error[0] + 1e-12);
  // GGX alpha = 0.01 at 80 degrees: lobe quadrature against high-sample QMC.
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.01;
  const Microfacet g(p);
  I::Options q;
  q.method = I::Method::QmcSobol;
  q.samples = 1 << 15;
  const auto ref = I::directional_albedo(g, dir(80), k550, q);
  const auto gl = I::directional_albedo(g, dir(80), k550, lo);
  INFO("ggx 0.01 @ 80: lobe " << gl.value[0] << " +- " << gl.error[0] << ", qmc " << ref.value[0] << " +- "
                              << ref.error[0]);
  CHECK(std::abs(gl.value[0] - ref.value[0]) <= gl.error[0] + ref.error[0]);
}

TEST_CASE("hemispherical-hemispherical albedo: Lambert is rho", "[brdf][integrate]") {
  const auto h = I::hemispherical_albedo(*make_lambert(c(0.6)), k550, {});
  CHECK(std::abs(h.value[0] - 0.6) <= h.error[0] + 1e-12);
  CHECK(h.value[0] == Approx(0.6).epsilon(1e-12));
}

TEST_CASE("hard cases: every method's error estimate covers the true error", "[brdf][integrate]") {
  // GGX alpha = 0.01 at 80 degrees, and normalised Phong n = 1e4 at normal incidence (truth 1).
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.01;
  const Microfacet g(p);
  I::Options q;
  q.method = I::Method::QmcSobol;
  q.samples = 1 << 15;
  const auto ref = I::directional_albedo(g, dir(80), k550, q);
  const auto ph = make_phong_normalized(c(0.0), c(1.0), 1e4);
  for (I::Method m : {I::Method::Gauss, I::Method::Lobe, I::Method::McUniform, I::Method::McCosine, I::Method::McBrdf,
                      I::Method::QmcSobol, I::Method::QmcHalton}) {
    I::Options o;
    o.method = m;
    o.samples = 8192;
    const auto e = I::directional_albedo(g, dir(80), k550, o);
    INFO("ggx: " << I::to_string(m) << " " << e.value[0] << " +- " << e.error[0] << " vs " << ref.value[0]);
    CHECK(std::abs(e.value[0] - ref.value[0]) <= e.error[0] + ref.error[0]);
    CHECK(e.value.allFinite());
    const auto e2 = I::directional_albedo(*ph, Vec3::UnitZ(), k550, o);
    INFO("phong 1e4: " << I::to_string(m) << " " << e2.value[0] << " +- " << e2.error[0]);
    CHECK(std::abs(e2.value[0] - 1.0) <= e2.error[0] + 1e-12);
  }
}

TEST_CASE("MIS albedo and the closed-form harness check", "[brdf][integrate][check]") {
  I::Options o;
  o.method = I::Method::Mis;
  o.samples = 20000;
  const auto e = I::directional_albedo(*make_phong_normalized(c(0.3), c(0.6), 50.0), Vec3::UnitZ(), k550, o);
  CHECK(std::abs(e.value[0] - 0.9) <= e.error[0]);
  const auto r = check_brdf(*make_lambert(c(0.4)));
  CHECK(find(r, "closed_form").passed);
  CHECK(find(r, "closed_form").figure < 1e-12);
}

TEST_CASE("zero-weight lobes: skipping them leaves eval, pdf and samples unchanged", "[brdf][plan]") {
  using namespace spectrad::brdf;
  const SampledWavelengths l = SampledWavelengths::at({450.0, 550.0, 650.0});
  const Vec3 wi = Vec3(0.3, -0.2, 0.9).normalized(), wo = Vec3(-0.4, 0.1, 0.8).normalized();
  const double n = 30.0;
  const double c = std::max(0.0, Vec3(-wi.x(), -wi.y(), wi.z()).dot(wo));
  const double inv_pi = 1.0 / 3.14159265358979323846;
  // k_s = 0: only the diffuse lobe, k_d / pi; k_d = 0: only the normalised Phong lobe.
  const auto diffuse_only =
      make_phong_normalized(spectrad::constant_spectrum(0.6), spectrad::constant_spectrum(0.0), n);
  const auto glossy_only = make_phong_normalized(spectrad::constant_spectrum(0.0), spectrad::constant_spectrum(0.7), n);
  CHECK(diffuse_only->eval(wi, wo, l)[1] == Approx(0.6 * inv_pi).epsilon(1e-15));
  CHECK(glossy_only->eval(wi, wo, l)[1] == Approx(0.7 * (n + 2.0) / 2.0 * inv_pi * std::pow(c, n)).epsilon(1e-13));
  CHECK(diffuse_only->pdf(wi, wo) == Approx(wi.z() * inv_pi).epsilon(1e-15));
  const auto blinn = make_blinn_phong(spectrad::constant_spectrum(0.5), spectrad::constant_spectrum(0.0), n);
  CHECK(blinn->eval(wi, wo, l)[2] == Approx(0.5 * inv_pi).epsilon(1e-15));
  // A tabulated k_s that is zero on part of the range is not skipped.
  const auto tcs = make_phong_normalized(spectrad::constant_spectrum(0.0), spectrad::resolve_spectrum("TCS09"), n);
  CHECK(tcs->eval(wi, wo, l)[2] > 0.0);
  for (int k = 0; k < 64; ++k) {
    const Sample s = diffuse_only->sample(wo, Vec2((k + 0.5) / 64.0, 0.37), l);
    REQUIRE(s.valid);
    CHECK(s.weight[0] == Approx(0.6).epsilon(1e-12));  // f cos / pdf = rho for a cosine sample
  }
}

TEST_CASE("wavelength sets: 1 to kMaxWavelengths evaluate, more are refused before any storage is touched", "[brdf]") {
  // SampledSpectrum keeps its storage inline (no allocation per path vertex); a set beyond its
  // capacity must be an error, not an overflow.
  const auto f = make_lambert(c(0.8));
  SampledWavelengths full;
  for (int j = 0; j < kMaxWavelengths; ++j) full.add(380.0 + 0.4 * j, 1.0);
  I::Options o;
  o.method = I::Method::Gauss;
  const auto e = I::directional_albedo(*f, dir(30.0), full, o);
  REQUIRE(e.value.size() == kMaxWavelengths);
  CHECK(e.value.minCoeff() == Approx(0.8).epsilon(1e-12));
  CHECK(e.value.maxCoeff() == Approx(0.8).epsilon(1e-12));
  SampledWavelengths over = full;
  over.add(800.0, 1.0);
  CHECK_THROWS_AS(I::directional_albedo(*f, dir(30.0), over, o), InputError);
  CHECK_THROWS_AS(Param(Spectrum()).at(over), std::logic_error);
}

TEST_CASE("microfacet alpha = 0 is the specular limit: a delta reflection weighted by F(cos theta_o)",
          "[brdf][microfacet]") {
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10));
  const SampledWavelengths l = SampledWavelengths::at({450.0, 550.0, 650.0});
  for (const Distribution d : {Distribution::GGX, Distribution::Beckmann}) {
    MicrofacetParams p;
    p.distribution = d;
    p.alpha_x = p.alpha_y = 0.0;
    p.fresnel = FresnelSpec::conductor(n, k);
    const auto f = make_microfacet(p);
    CHECK((f->flags() & kDelta) != 0);
    for (double t : {0.0, 40.0, 80.0, 89.999}) {
      const Vec3 wo = dir(t);
      const Sample s = f->sample(wo, Vec2(0.3, 0.7), l);
      REQUIRE(s.valid);
      CHECK(s.delta);
      CHECK((s.wi - Vec3(-wo.x(), -wo.y(), wo.z())).norm() < 1e-15);
      for (std::size_t q = 0; q < l.size(); ++q) {
        // At normal incidence the closed form ((n-1)^2 + k^2) / ((n+1)^2 + k^2) (Born & Wolf
        // 14.2); at oblique angles the optics module's conductor Fresnel (tests/optics).
        const double nn = n(l.nm(q)), kk = k(l.nm(q));
        const double R = t == 0.0 ? ((nn - 1) * (nn - 1) + kk * kk) / ((nn + 1) * (nn + 1) + kk * kk)
                                  : fresnel_conductor(wo.z(), 1.0, {nn, kk}).R;
        CHECK(s.weight[static_cast<Eigen::Index>(q)] == Approx(R).epsilon(1e-12));
      }
      CHECK(f->eval(s.wi, wo, l).maxCoeff() == 0.0);
    }
    CHECK_FALSE(f->sample(dir(30.0).cwiseProduct(Vec3(1, 1, -1)), Vec2(0.5, 0.5), l).valid);
  }
}

namespace {
// A deliberately broken model: NaN weights for u < 0.25, infinite ones for 0.25 <= u < 0.5.
class BrokenBrdf final : public Brdf {
 public:
  std::string name() const override { return "broken"; }
  unsigned flags() const override { return kNone; }
  SampledSpectrum eval(const Vec3&, const Vec3&, const SampledWavelengths& l) const override {
    return SampledSpectrum::Constant(l.size(), 0.1);
  }
  Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const override {
    Sample s = Brdf::sample(wo, u, l);
    if (u[0] < 0.25)
      s.weight = SampledSpectrum::Constant(l.size(), std::nan(""));
    else if (u[0] < 0.5)
      s.weight = SampledSpectrum::Constant(l.size(), std::numeric_limits<double>::infinity());
    return s;
  }
};
}  // namespace

TEST_CASE("integrators count NaN and infinite contributions and keep the estimate finite", "[brdf][integrate]") {
  const BrokenBrdf f;
  for (I::Method m : {I::Method::McBrdf, I::Method::QmcSobol}) {
    I::Options o;
    o.method = m;
    o.samples = 4000;
    const auto e = I::directional_albedo(f, dir(20.0), k550, o);
    INFO(I::to_string(m));
    CHECK(std::isfinite(e.value[0]));
    // About a quarter of the samples each (u uniform); the binomial sd is ~ 27 of 4000 (MC).
    const double n = static_cast<double>(e.evaluations);
    CHECK(std::abs(static_cast<double>(e.nan_samples) / n - 0.25) < 0.03);
    CHECK(std::abs(static_cast<double>(e.inf_samples) / n - 0.25) < 0.03);
    CHECK(e.invalid_samples == e.nan_samples + e.inf_samples);
  }
}

TEST_CASE("transposed models: the incident albedo of the lecture's Phong is 2 k_s / (n + 2) and diverges at grazing",
          "[brdf][integrate]") {
  // rho_i(theta_i) = integral of f(wi, wo) cos(theta_o) d wo; for f = k_s cos^n(alpha) / (pi cos theta_i)
  // at theta_i = 0 the lobe is around the normal: k_s / pi * 2 pi / (n + 2).
  I::Options o;
  o.method = I::Method::Adaptive;
  for (double n : {1.0, 10.0}) {
    const auto f = make_transposed(make_phong_classic(c(0.0), c(0.9), n));
    CHECK(I::directional_albedo(*f, dir(0.0), k550, o).value[0] == Approx(1.8 / (n + 2.0)).epsilon(1e-9));
  }
  const auto lecture = make_transposed(make_phong_classic(c(0.0), c(0.9), 1.0));
  const double r80 = I::directional_albedo(*lecture, dir(80.0), k550, o).value[0];
  const double r89 = I::directional_albedo(*lecture, dir(89.0), k550, o).value[0];
  CHECK(r80 > 1.0);  // more light out than in
  // Towards grazing incidence the integral over wo tends to a constant, so rho_i ~ 1/cos(theta_i).
  const double r899 = I::directional_albedo(*lecture, dir(89.9), k550, o).value[0];
  CHECK(r89 > 10.0);
  CHECK(r899 / r89 == Approx(std::cos(89.0 * warp::kPi / 180.0) / std::cos(89.9 * warp::kPi / 180.0)).epsilon(0.05));
  // A reciprocal model: transposing changes nothing.
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.3;
  const auto g = make_microfacet(p);
  CHECK(I::directional_albedo(*make_transposed(g), dir(60.0), k550, o).value[0] ==
        Approx(I::directional_albedo(*g, dir(60.0), k550, o).value[0]).epsilon(1e-6));
  CHECK_THROWS_AS(make_transposed(make_mirror(c(0.9))), InputError);
}

TEST_CASE("MIS keeps the cosine sample when the BRDF sample finds no direction (GGX alpha 0.5 at 60 deg)",
          "[brdf][integrate]") {
  // Reference: the adaptive cubature to 1e-9 (a deterministic, independent method). At 60 deg
  // a fifth of GGX's visible-normal samples fall below the horizon; discarding the whole MIS
  // pair for them biased the estimate by -8 %.
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.5;
  const auto f = make_microfacet(p);
  I::Options ref;
  ref.method = I::Method::Adaptive;
  ref.tolerance = 1e-9;
  const double truth = I::directional_albedo(*f, dir(60.0), k550, ref).value[0];
  I::Options o;
  o.method = I::Method::Mis;
  o.samples = 65536;
  const auto e = I::directional_albedo(*f, dir(60.0), k550, o);
  INFO(e.value[0] << " +- " << e.error[0] << " vs " << truth);
  CHECK(std::abs(e.value[0] - truth) <= e.error[0]);
  CHECK(e.invalid_samples == 0);
}

TEST_CASE("set evaluations equal the single calls, transposed models included", "[brdf][batch]") {
  // Brdf::eval_many, eval_pairs, pdf_many and sample_many (the integrators' and the harness's
  // calls) must give exactly what eval, pdf and sample give one at a time.
  const SampledWavelengths l = SampledWavelengths::at({450.0, 550.0, 650.0});
  numeric::Rng rng(5);
  std::vector<Vec3> wi, wo;
  std::vector<Vec2> us;
  for (int i = 0; i < 200; ++i) {
    Vec3 v = warp::uniform_hemisphere(rng.uv());
    if (i % 5 == 0) v.z() = -v.z();  // some below the horizon
    wi.push_back(v);
    wo.push_back(warp::cosine_hemisphere(rng.uv()));
    us.push_back(rng.uv());
  }
  const Vec3 w0 = dir(40.0);
  for (const BrdfPtr& f : {make_phong_normalized(c(0.2), c(0.5), 20.0), make_ward(c(0.1), c(0.3), 0.2, 0.4),
                           make_transposed(make_phong_classic(c(0.2), c(0.7), 8.0)),
                           make_transposed(make_ward(c(0.1), c(0.3), 0.2, 0.4))}) {
    INFO(f->name());
    const std::size_t k = l.size();
    std::vector<double> many(wi.size() * k), pairs(wi.size() * k), pdfs(wi.size());
    f->eval_many(wi, w0, l, many);
    f->eval_pairs(wi, wo, l, pairs);
    f->pdf_many(wi, w0, pdfs);
    SampleBatch b;
    f->sample_many(w0, us, l, b);
    for (std::size_t i = 0; i < wi.size(); ++i) {
      const SampledSpectrum a = f->eval(wi[i], w0, l), p = f->eval(wi[i], wo[i], l);
      const Sample s = f->sample(w0, us[i], l);
      for (std::size_t j = 0; j < k; ++j) {
        REQUIRE(many[i * k + j] == a[static_cast<Eigen::Index>(j)]);
        REQUIRE(pairs[i * k + j] == p[static_cast<Eigen::Index>(j)]);
        if (s.valid) REQUIRE(b.weight[i * k + j] == s.weight[static_cast<Eigen::Index>(j)]);
      }
      REQUIRE(pdfs[i] == f->pdf(wi[i], w0));
      REQUIRE(static_cast<bool>(b.valid[i]) == s.valid);
      REQUIRE(b.wi[i] == s.wi);
      REQUIRE(b.pdf[i] == s.pdf);
    }
  }
}
