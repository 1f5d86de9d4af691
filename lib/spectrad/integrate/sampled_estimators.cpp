// The sampled estimators of the hemispherical reflection integral (integrate/albedo.h): Monte
// Carlo with uniform, cosine-weighted or the BRDF's own sampling, MIS, and randomised QMC, each
// with its error from the sample variance (integrate/detail/error.h: unobserved, and the
// sampling check of albedo.cpp for uniform and cosine sampling).
#include <algorithm>
#include <cmath>
#include <vector>

#include "spectrad/integrate/detail/error.h"
#include "spectrad/integrate/detail/sampled_estimators.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sequences.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::integrators::detail {
namespace {

using brdf::Vec2;
using brdf::Vec3;

struct Accum {
  SampledSpectrum sum, sum2;
  long n = 0, invalid = 0;
  explicit Accum(std::size_t k) : sum(SampledSpectrum::Zero(k)), sum2(SampledSpectrum::Zero(k)) {}
  void add(const SampledSpectrum& v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
};

// The numerical counters: a discarded contribution that was NaN or infinite.
void count_non_finite(Estimate& e, const SampledSpectrum& c) {
  if (c.isNaN().any())
    ++e.nan_samples;
  else if (!c.allFinite())
    ++e.inf_samples;
}

// One sample's contribution f cos / pdf with the chosen strategy.
SampledSpectrum contribution(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, Method m, const Vec2& u,
                             bool& ok, const Vec2* u2 = nullptr) {
  ok = true;
  if (m == Method::Mis) {
    // BRDF sample with u, cosine sample with u2; power heuristic on the two pdfs.
    SampledSpectrum c = SampledSpectrum::Zero(l.size());
    // A BRDF sample that finds no direction (below the horizon, the sampler's dead region)
    // contributes 0 for its strategy only: the cosine sample below still counts. (Discarding
    // the whole pair biased MIS by -8 % on GGX alpha 0.5 at 60 deg; spectrad bench found it.)
    const brdf::Sample s = f.sample(wo, u, l);
    if (s.valid && !s.delta && s.wi.z() > 0.0) {
      const double pb = s.pdf, pc = warp::cosine_hemisphere_pdf(s.wi);
      c += s.weight * (pb * pb / (pb * pb + pc * pc));
    }
    const Vec3 wi = warp::cosine_hemisphere(*u2);
    const double pc = warp::cosine_hemisphere_pdf(wi), pb = f.pdf(wi, wo);
    if (pc > 0.0) c += f.eval(wi, wo, l) * (wi.z() / pc) * (pc * pc / (pb * pb + pc * pc));
    return c;
  }
  if (m == Method::McUniform) {
    const Vec3 wi = warp::uniform_hemisphere(u);
    return f.eval(wi, wo, l) * (wi.z() / warp::uniform_hemisphere_pdf(wi));
  }
  if (m == Method::McCosine) {
    const Vec3 wi = warp::cosine_hemisphere(u);
    const double p = warp::cosine_hemisphere_pdf(wi);
    if (!(p > 0.0)) {
      ok = false;
      return SampledSpectrum::Zero(l.size());
    }
    return f.eval(wi, wo, l) * (wi.z() / p);
  }
  const brdf::Sample s = f.sample(wo, u, l);
  if (!s.valid || s.delta || s.wi.z() <= 0.0) {
    ok = s.valid || s.wi.z() > 0.0;
    return SampledSpectrum::Zero(l.size());
  }
  return s.weight;
}

// What a sample of the BRDF's own sampler contributes to a sum.
enum class SampleUse { Counted, Zero, Invalid };

// The BRDF's samples at points(i), i < n, in chunks through Brdf::sample_many, drawn and
// visited in order: visit(weight, use). A sample is counted when it is valid, not a delta and
// above the horizon; it is zero when it leaves the hemisphere or is a delta; invalid (counted
// in e's counters) when the sampler failed or its weight is not finite.
template <class Points, class Visit>
void brdf_samples(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, int n, Points&& points, Estimate& e,
                  Visit&& visit) {
  constexpr int kChunk = 4096;
  const auto k = static_cast<Eigen::Index>(l.size());
  std::vector<Vec2> us;
  brdf::SampleBatch b;
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int nc = std::min(kChunk, n - i0);
    us.resize(static_cast<std::size_t>(nc));
    for (int j = 0; j < nc; ++j) us[static_cast<std::size_t>(j)] = points(i0 + j);
    f.sample_many(wo, us, l, b);
    for (std::size_t j = 0; j < us.size(); ++j) {
      const Eigen::Map<const SampledSpectrum> w(b.weight.data() + j * l.size(), k);
      if (!b.valid[j] || b.delta[j] || b.wi[j].z() <= 0.0) {
        visit(w, b.valid[j] || b.wi[j].z() > 0.0 ? SampleUse::Zero : SampleUse::Invalid);
      } else if (!w.allFinite()) {
        count_non_finite(e, w);
        visit(w, SampleUse::Invalid);
      } else {
        visit(w, SampleUse::Counted);
      }
    }
  }
}

}  // namespace

// Monte Carlo: Options::samples samples of the chosen strategy; 3 standard errors.
Estimate by_monte_carlo(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o,
                        Estimate e) {
  const std::size_t k = l.size();
  numeric::Rng rng(o.seed);
  Accum a(k);
  if (o.method == Method::McBrdf) {
    brdf_samples(
        f, wo, l, o.samples, [&](int) { return rng.uv(); }, e,
        [&](const Eigen::Map<const SampledSpectrum>& w, SampleUse use) {
          if (use == SampleUse::Invalid) ++a.invalid;
          if (use == SampleUse::Counted)
            a.add(w);
          else
            a.add(SampledSpectrum::Zero(static_cast<Eigen::Index>(k)));
        });
  } else {
    for (int i = 0; i < o.samples; ++i) {
      bool ok;
      const Vec2 u = rng.uv();
      const Vec2 u2 = o.method == Method::Mis ? rng.uv() : Vec2(0.5, 0.5);
      const SampledSpectrum c = contribution(f, wo, l, o.method, u, ok, &u2);
      if (!ok || !c.allFinite()) {
        ++a.invalid;
        count_non_finite(e, c);
        a.add(SampledSpectrum::Zero(static_cast<Eigen::Index>(k)));
      } else {
        a.add(c);
      }
    }
  }
  const double n = static_cast<double>(a.n);
  e.value = a.sum / n;
  e.variance = ((a.sum2 / n - e.value * e.value).max(0.0)) / (n - 1.0);
  e.error = (3.0 * e.variance.sqrt()).max(unobserved(e.value, n));
  e.evaluations = a.n;
  e.invalid_samples = a.invalid;
  // Effective sample size (sum w)^2 / sum w^2 of the first wavelength.
  if (a.sum2[0] > 0.0) e.effective_samples = a.sum[0] * a.sum[0] / a.sum2[0];
  // Uniform and cosine sampling of a concentrated integrand rarely hit it, and their
  // sample variance then underestimates the error (heavy tails): cross-check.
  e.error_basis = "3 standard errors, at least 4.6 |mean| / N (what N samples cannot have seen)";
  if (o.method == Method::McUniform || o.method == Method::McCosine) {
    widen_by_sampling_check(e, f, wo, l, o, true);
    if (!o.sampling_check) {
      e.error_basis += "; without the sampling check no bound for a concentrated integrand";
      e.error_is_bound = false;
    }
  }
  return e;
}

// Randomised QMC: 8 independently randomised replicas of Options::samples points through the
// BRDF's sampler; 3.5 standard errors of their means (Student t, 7 degrees of freedom, 99 %).
Estimate by_qmc(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Options& o, Estimate e) {
  constexpr int kReplicas = 8;
  const auto k = static_cast<Eigen::Index>(l.size());
  numeric::Rng rng(o.seed);
  std::vector<SampledSpectrum> means;
  for (int r = 0; r < kReplicas; ++r) {
    const auto seed = static_cast<std::uint32_t>(rng.next());
    const Vec2 shift(rng.uniform(), rng.uniform());
    SampledSpectrum sum = SampledSpectrum::Zero(k);
    const auto point = [&](int i) {
      const auto u = static_cast<std::uint32_t>(i);
      return o.method == Method::QmcSobol ? Vec2(numeric::sobol_owen(u, seed))
                                          : Vec2(numeric::halton_rotated(u, shift));
    };
    brdf_samples(f, wo, l, o.samples, point, e, [&](const Eigen::Map<const SampledSpectrum>& w, SampleUse use) {
      if (use == SampleUse::Invalid) ++e.invalid_samples;
      if (use == SampleUse::Counted) sum += w;
      ++e.evaluations;
    });
    means.push_back(sum / o.samples);
  }
  e.value = SampledSpectrum::Zero(k);
  for (const auto& m : means) e.value += m / kReplicas;
  SampledSpectrum var = SampledSpectrum::Zero(k);
  for (const auto& m : means) var += (m - e.value) * (m - e.value) / (kReplicas - 1);
  e.variance = var / kReplicas;
  e.error = (3.5 * e.variance.sqrt()).max(unobserved(e.value, static_cast<double>(kReplicas) * o.samples));
  e.error_basis = "3.5 standard errors of 8 randomised replicas (Student t, 99 %), at least 4.6 |mean| / N";
  return e;
}

}  // namespace spectrad::integrators::detail
