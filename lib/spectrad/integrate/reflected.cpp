#include "spectrad/integrate/reflected.h"

#include <cmath>
#include <random>

#include "spectrad/error.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators {
namespace {
constexpr double kPi = warp::kPi;

double heuristic(ReflectMethod m, double a, double b) {
  if (m == ReflectMethod::MisPower) return a * a / (a * a + b * b);
  return a / (a + b);
}
}  // namespace

ReflectMethod parse_reflect_method(std::string_view n) {
  if (n == "gauss") return ReflectMethod::Gauss;
  if (n == "mc-brdf") return ReflectMethod::McBrdf;
  if (n == "mc-light") return ReflectMethod::McLight;
  if (n == "mis" || n == "mis-power") return ReflectMethod::MisPower;
  if (n == "mis-balance") return ReflectMethod::MisBalance;
  throw InputError(
      {"reflected radiance", 0, "method"},
      "'" + std::string(n) + "' is not a method; use gauss, mc-brdf, mc-light, mis (power) or mis-balance");
}

Estimate reflected_radiance(const brdf::Brdf& f, const Light& light, const Vec3& wo_in, const SampledWavelengths& l,
                            const ReflectOptions& o) {
  l.check_size("reflected_radiance");
  const Vec3 wo = wo_in.normalized();
  const std::size_t k = l.size();
  Estimate e;
  if (wo.z() <= 0.0) {
    e.value = e.error = SampledSpectrum::Zero(k);
    return e;
  }
  if (auto d = std::get_if<DirectionalLight>(&light)) {
    e.method = "exact (delta light)";
    e.value = reflected_directional(f, d->to_light, wo, d->irradiance.at(l), l);
    e.error = SampledSpectrum::Zero(k);
    e.evaluations = 1;
    return e;
  }
  if (auto p = std::get_if<PointLight>(&light)) {
    e.method = "exact (delta light)";
    const double r2 = p->position.squaredNorm();
    e.value = reflected_directional(f, p->position, wo, p->intensity.at(l) / r2, l);
    e.error = SampledSpectrum::Zero(k);
    e.evaluations = 1;
    return e;
  }
  if (auto env = std::get_if<EnvironmentLight>(&light)) {
    // Uniform radiance: L_r = rho(wo) L, the albedo integral.
    Options ao;
    ao.samples = o.samples;
    ao.gauss_n = o.gauss_n;
    ao.seed = o.seed;
    ao.method = o.method == ReflectMethod::Gauss ? Method::Gauss : Method::McBrdf;
    Estimate a = directional_albedo(f, wo, l, ao);
    const SampledSpectrum L = env->radiance.at(l);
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
          s += f.eval(wi, wo, l) * incident_radiance(light, wi, l) * (mu * w);
          ++e.evaluations;
        }
      }
      return SampledSpectrum(s * (2.0 * kPi / m));
    };
    e.value = run(o.gauss_n);
    e.error = (e.value - run(std::max(1, o.gauss_n / 2))).abs();
    return e;
  }
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  SampledSpectrum sum = SampledSpectrum::Zero(k), sum2 = SampledSpectrum::Zero(k);
  const bool delta_brdf = f.flags() & brdf::kDelta;
  for (int i = 0; i < o.samples; ++i) {
    SampledSpectrum c = SampledSpectrum::Zero(k);
    if (o.method == ReflectMethod::McBrdf || o.method == ReflectMethod::MisBalance ||
        o.method == ReflectMethod::MisPower) {
      const brdf::Sample s = f.sample(wo, Vec2(U(rng), U(rng)), l);
      if (s.valid && s.wi.z() > 0.0) {
        double w = 1.0;
        if (!s.delta && o.method != ReflectMethod::McBrdf) w = heuristic(o.method, s.pdf, light_pdf(light, s.wi));
        c += s.weight * incident_radiance(light, s.wi, l) * w;
      } else if (!s.valid) {
        ++e.invalid_samples;
      }
    }
    if (!delta_brdf && (o.method == ReflectMethod::McLight || o.method == ReflectMethod::MisBalance ||
                        o.method == ReflectMethod::MisPower)) {
      const LightSample ls = sample_light(light, Vec2(U(rng), U(rng)));
      if (ls.valid && ls.pdf > 0.0 && ls.w.z() > 0.0) {
        double w = 1.0;
        if (o.method != ReflectMethod::McLight) w = heuristic(o.method, ls.pdf, f.pdf(ls.w, wo));
        c += f.eval(ls.w, wo, l) * incident_radiance(light, ls.w, l) * (ls.w.z() / ls.pdf * w);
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
  e.error = 3.0 * e.variance.sqrt();
  const char* names[] = {"gauss", "mc-brdf", "mc-light", "mis-balance", "mis-power"};
  e.method = names[static_cast<int>(o.method)];
  return e;
}

Estimate reflected_radiance(const brdf::Brdf& f, const std::vector<Light>& lights, const Vec3& wo,
                            const SampledWavelengths& l, const ReflectOptions& o) {
  l.check_size("reflected_radiance");
  Estimate total;
  total.value = total.error = SampledSpectrum::Zero(l.size());
  total.variance = SampledSpectrum::Zero(l.size());
  total.method = "sum over " + std::to_string(lights.size()) + " lights";
  ReflectOptions oi = o;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    oi.seed = o.seed + 7919 * i;  // independent streams per light
    const Estimate e = reflected_radiance(f, lights[i], wo, l, oi);
    total.value += e.value;
    total.error += e.error;
    if (e.variance.size()) total.variance += e.variance;
    total.evaluations += e.evaluations;
    total.invalid_samples += e.invalid_samples;
  }
  return total;
}

}  // namespace spectrad::integrators
