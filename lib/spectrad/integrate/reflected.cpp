#include "spectrad/integrate/reflected.h"

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/integrate/detail/error.h"
#include "spectrad/light/infinite.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/mis.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators {
namespace {
using brdf::Vec2;
using brdf::Vec3;
using constants::kPi;
const Vec3 kOrigin = Vec3::Zero();

double heuristic(ReflectMethod m, double a, double b) {
  return m == ReflectMethod::MisPower ? numeric::power_heuristic(a, b) : numeric::balance_heuristic(a, b);
}
}  // namespace

const Vocabulary<ReflectMethod>& reflect_method_names() {
  static constexpr Entry<ReflectMethod> kTerms[] = {
      {ReflectMethod::Gauss, {"gauss", "product Gauss-Legendre x trapezoid on the hemisphere", ""}},
      {ReflectMethod::McBrdf, {"mc-brdf", "Monte Carlo, BRDF sampling", ""}},
      {ReflectMethod::McLight, {"mc-light", "Monte Carlo, light sampling", ""}},
      {ReflectMethod::MisPower, {"mis", "one BRDF and one light sample, power heuristic (Veach 1997)", "mis-power"}},
      {ReflectMethod::MisBalance, {"mis-balance", "one BRDF and one light sample, balance heuristic", ""}},
  };
  static constexpr Vocabulary<ReflectMethod> kVocabulary(
      "reflect-method", "a reflected-radiance method", "integrators of the reflection equation for one light", kTerms);
  return kVocabulary;
}

ReflectMethod parse_reflect_method(std::string_view n) {
  return reflect_method_names().parse(n, "reflected radiance", "method");
}

Estimate reflected_radiance(const brdf::Brdf& f, const light::Light& light, const Vec3& wo_in,
                            const SampledWavelengths& l, const ReflectOptions& o) {
  l.check_size("reflected_radiance");
  const Vec3 wo = wo_in.normalized();
  const auto k = static_cast<Eigen::Index>(l.size());
  Estimate e;
  if (wo.z() <= 0.0) {
    e.value = e.error = SampledSpectrum::Zero(k);
    return e;
  }
  if (light.is_delta()) {
    e.method = "exact (delta light)";
    const light::LightSample s = light.sample(kOrigin, Vec2(0.5, 0.5), l);
    e.value = s.valid && s.wi.z() > 0.0 ? SampledSpectrum(f.eval(s.wi, wo, l) * s.L * s.wi.z())
                                        : SampledSpectrum(SampledSpectrum::Zero(k));
    e.error = SampledSpectrum::Zero(k);
    e.evaluations = 1;
    return e;
  }
  if (dynamic_cast<const light::EnvironmentLight*>(&light) != nullptr) {
    // Uniform radiance: L_r = rho(wo) L, the albedo integral.
    Options ao;
    ao.samples = o.samples;
    ao.gauss_n = o.gauss_n;
    ao.seed = o.seed;
    ao.method = o.method == ReflectMethod::Gauss ? Method::Gauss : Method::McBrdf;
    Estimate a = directional_albedo(f, wo, l, ao);
    const SampledSpectrum L = light.emission().at(l);
    a.value *= L;
    a.error *= L;
    if (a.variance.size()) a.variance *= L * L;
    return a;
  }
  if (o.method == ReflectMethod::Gauss) {
    e.method = "gauss";
    auto run = [&](int n) {
      const auto& r = numeric::gauss_legendre(n);
      const int m = 2 * n;
      SampledSpectrum s = SampledSpectrum::Zero(k);
      for (int i = 0; i < n; ++i) {
        const double mu = 0.5 * (r.nodes[i] + 1.0), w = 0.5 * r.weights[i];
        for (int j = 0; j < m; ++j) {
          const Vec3 wi = warp::spherical(mu, 2.0 * kPi * (j + 0.5) / m);
          s += f.eval(wi, wo, l) * light.radiance(kOrigin, wi, l) * (mu * w);
          ++e.evaluations;
        }
      }
      return SampledSpectrum(s * (2.0 * kPi / m));
    };
    e.value = halving_estimate(run, o.gauss_n, e.error);
    e.error = e.error.max(rounding_floor(e.value, e.evaluations));
    return e;
  }
  numeric::Rng rng(o.seed);
  SampledSpectrum sum = SampledSpectrum::Zero(k), sum2 = SampledSpectrum::Zero(k);
  const bool delta_brdf = f.flags() & brdf::kDelta;
  const bool use_brdf = o.method != ReflectMethod::McLight, use_light = o.method != ReflectMethod::McBrdf;
  for (int i = 0; i < o.samples; ++i) {
    SampledSpectrum c = SampledSpectrum::Zero(k);
    if (use_brdf) {
      const brdf::Sample s = f.sample(wo, rng.uv(), l);
      if (s.valid && s.wi.z() > 0.0) {
        double w = 1.0;
        if (!s.delta && use_light) w = heuristic(o.method, s.pdf, light.pdf(kOrigin, s.wi));
        c += s.weight * light.radiance(kOrigin, s.wi, l) * w;
      } else if (!s.valid) {
        ++e.invalid_samples;
      }
    }
    if (!delta_brdf && use_light) {
      const light::LightSample ls = light.sample(kOrigin, rng.uv(), l);
      if (ls.valid && ls.pdf > 0.0 && ls.wi.z() > 0.0) {
        double w = 1.0;
        if (use_brdf) w = heuristic(o.method, ls.pdf, f.pdf(ls.wi, wo));
        c += f.eval(ls.wi, wo, l) * ls.L * (ls.wi.z() / ls.pdf * w);
      } else if (!ls.valid) {
        ++e.invalid_samples;
      }
    }
    if (!c.allFinite()) {
      ++e.invalid_samples;
      c = SampledSpectrum::Zero(k);
    }
    sum += c;
    sum2 += c * c;
    ++e.evaluations;
  }
  const double n = o.samples;
  e.value = sum / n;
  e.variance = ((sum2 / n - e.value * e.value).max(0.0)) / (n - 1.0);
  e.error = (3.0 * e.variance.sqrt()).max(unobserved(e.value, n)).max(rounding_floor(e.value, e.evaluations));
  const char* names[] = {"gauss", "mc-brdf", "mc-light", "mis-balance", "mis-power"};
  e.method = names[static_cast<int>(o.method)];
  return e;
}

Estimate reflected_radiance(const brdf::Brdf& f, const std::vector<light::LightPtr>& lights, const Vec3& wo,
                            const SampledWavelengths& l, const ReflectOptions& o) {
  l.check_size("reflected_radiance");
  Estimate total;
  total.value = total.error = SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  total.variance = SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  total.method = "sum over " + std::to_string(lights.size()) + " lights";
  ReflectOptions oi = o;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    oi.seed = numeric::make_seed(o.seed, i, 0, 11);  // independent streams per light
    const Estimate e = reflected_radiance(f, *lights[i], wo, l, oi);
    total.value += e.value;
    total.error += e.error;
    if (e.variance.size()) total.variance += e.variance;
    total.evaluations += e.evaluations;
    total.invalid_samples += e.invalid_samples;
  }
  return total;
}

}  // namespace spectrad::integrators
