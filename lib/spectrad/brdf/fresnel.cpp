#include "spectrad/brdf/fresnel.h"

#include <algorithm>

#include "spectrad/optics/detail/fresnel_kernels.h"
#include "spectrad/optics/fresnel.h"

namespace spectrad::brdf {

SampledSpectrum FresnelSpec::eval(double c, const SampledWavelengths& l) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  c = std::clamp(c, 0.0, 1.0);
  switch (kind) {
    case Kind::None: return SampledSpectrum::Ones(n);
    case Kind::Dielectric: {
      SampledSpectrum v = eta.at(l);
      for (Eigen::Index j = 0; j < n; ++j) v[j] = fresnel_dielectric(c, outside, v[j]).R;
      return v;
    }
    case Kind::Conductor: {
      SampledSpectrum v = eta.at(l);
      const SampledSpectrum kk = k.at(l);
      if (!(outside > 0.0) || (v <= 0.0).any() || (kk < 0.0).any() || !v.isFinite().all() || !kk.isFinite().all())
        for (Eigen::Index j = 0; j < n; ++j) fresnel_conductor(c, outside, {v[j], kk[j]});  // throws the error
      const double inv = 1.0 / outside;
      const SampledSpectrum e = v * inv, kr = kk * inv;
      // The whole set in one call, lanes across wavelengths (optics/detail/fresnel_kernels.h):
      // fresnel_conductor_reflectance's bits for each.
      fresnel_kernels().conductor_reflectance(c, e.data(), kr.data(), static_cast<std::size_t>(n), v.data());
      return v;
    }
    case Kind::Schlick: {
      const double m = 1.0 - c, m5 = m * m * m * m * m;
      const SampledSpectrum f = f0.at(l);
      return f + (1.0 - f) * m5;
    }
  }
  return SampledSpectrum::Ones(n);
}

FresnelSpec FresnelSpec::none() { return {}; }

const Vocabulary<FresnelSpec::Kind>& fresnel_kind_names() {
  using K = FresnelSpec::Kind;
  static constexpr Entry<K> kTerms[] = {
      {K::None, {"none", "no Fresnel factor: F = 1", ""}},
      {K::Schlick, {"schlick", "Schlick 1994's approximation from f0, the reflectance at normal incidence", ""}},
      {K::Dielectric, {"dielectric", "the exact dielectric factor of index eta (Born & Wolf Sec. 1.5)", ""}},
      {K::Conductor, {"conductor", "the exact conductor factor of complex index eta + i k, or a metal", ""}},
  };
  static constexpr Vocabulary<K> kVocabulary("fresnel", "a Fresnel type", "the Fresnel factor of a microfacet model",
                                             kTerms);
  return kVocabulary;
}
FresnelSpec FresnelSpec::dielectric(Param eta, double outside) {
  FresnelSpec f;
  f.kind = Kind::Dielectric;
  f.eta = std::move(eta);
  f.outside = outside;
  return f;
}
FresnelSpec FresnelSpec::conductor(Param n, Param k, double outside) {
  FresnelSpec f;
  f.kind = Kind::Conductor;
  f.eta = std::move(n);
  f.k = std::move(k);
  f.outside = outside;
  return f;
}
FresnelSpec FresnelSpec::schlick(Param f0) {
  FresnelSpec f;
  f.kind = Kind::Schlick;
  f.f0 = std::move(f0);
  return f;
}

}  // namespace spectrad::brdf
