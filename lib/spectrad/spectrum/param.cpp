#include "spectrad/spectrum/param.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/integrate.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad {
namespace {
// [lo, hi] intersected with where `s` may be evaluated.
std::pair<double, double> usable(const Spectrum& s, double lo, double hi) {
  if (s.extrapolation() != Extrapolation::Error) return {lo, hi};
  return {std::max(lo, s.domain_min()), std::min(hi, s.domain_max())};
}
[[noreturn]] void mismatch(const char* what) { throw std::logic_error(std::string("Param::at: ") + what); }
}  // namespace

Param::Param(double constant) : kind_(Kind::Constant), constant_(constant) {}

Param::Param(Spectrum spectrum) : kind_(Kind::Spectral), spectrum_(std::move(spectrum)) {}

Param Param::rgb(const Eigen::Vector3d& channels) {
  Param p;
  p.kind_ = Kind::Rgb;
  p.rgb_ = channels;
  return p;
}

Param Param::texels(const TexelMix& mix) {
  if (mix.source == nullptr || mix.n < 1 || mix.n > TexelMix::kMax)
    throw std::logic_error("Param::texels: an empty mix");
  Param p;
  p.kind_ = Kind::Texels;
  p.texels_ = mix;
  return p;
}

SampledSpectrum Param::at(const SampledWavelengths& l) const {
  if (l.size() > static_cast<std::size_t>(kMaxWavelengths))  // entry points check input sets
    throw std::logic_error("Param::at: more slots than a SampledSpectrum holds");
  const auto n = static_cast<Eigen::Index>(l.size());
  switch (kind_) {
    case Kind::Constant: return SampledSpectrum::Constant(n, constant_);
    case Kind::Rgb:
      if (!l.is_rgb()) mismatch("an RGB-model parameter evaluated at wavelengths");
      return SampledSpectrum(rgb_.array());
    case Kind::Spectral: {
      if (l.is_rgb()) mismatch("a spectral parameter evaluated at the RGB model's channels");
      SampledSpectrum v(n);
      if (memo_find(uid_, l, v)) return v;
      spectrum_.evaluate(l.nm(), v.data());
      memo_store(uid_, l, v);
      return v;
    }
    case Kind::Texels: {
      if (l.is_rgb()) mismatch("a texture's spectral texels evaluated at the RGB model's channels");
      SampledSpectrum v = SampledSpectrum::Zero(n);
      // The per-sample memo as for spectra: a vertex's model evaluates its parameter several
      // times (each light, the sample) at one wavelength set.
      if (memo_find(uid_, l, v)) return v;
      v.setZero();
      texels_.source->accumulate_mix(texels_, l, v.data());
      memo_store(uid_, l, v);
      return v;
    }
  }
  return SampledSpectrum::Zero(n);
}

double Param::at(const SampledWavelengths& l, std::size_t slot) const {
  switch (kind_) {
    case Kind::Constant: return constant_;
    case Kind::Rgb:
      if (!l.is_rgb()) mismatch("an RGB-model parameter evaluated at wavelengths");
      return rgb_[static_cast<Eigen::Index>(slot)];
    case Kind::Spectral:
      if (l.is_rgb()) mismatch("a spectral parameter evaluated at the RGB model's channels");
      return spectrum_(l.nm(slot));
    case Kind::Texels: {
      if (l.is_rgb()) mismatch("a texture's spectral texels evaluated at the RGB model's channels");
      double v = 0.0;
      for (int k = 0; k < texels_.n; ++k)
        v += texels_.weight[static_cast<std::size_t>(k)] *
             texels_.source->value(texels_.texel[static_cast<std::size_t>(k)], l.nm(slot));
      return v;
    }
  }
  return 0.0;
}

namespace {
// sum_k w_k f(texel_k) over a mix.
template <class F>
double mix_sum(const TexelMix& m, F f) {
  double s = 0.0;
  for (int k = 0; k < m.n; ++k) s += m.weight[static_cast<std::size_t>(k)] * f(m.texel[static_cast<std::size_t>(k)]);
  return s;
}
}  // namespace

double Param::mean() const {
  switch (kind_) {
    case Kind::Constant: return constant_;
    case Kind::Rgb: return rgb_.mean();
    case Kind::Spectral: {
      const auto [lo, hi] = usable(spectrum_, 380.0, 780.0);
      return hi > lo ? integrate(spectrum_, lo, hi) / (hi - lo) : 0.0;
    }
    case Kind::Texels: return mix_sum(texels_, [&](std::uint32_t t) { return texels_.source->mean(t); });
  }
  return 0.0;
}

bool Param::is_zero() const {
  switch (kind_) {
    case Kind::Constant: return constant_ == 0.0;
    case Kind::Rgb: return (rgb_.array() == 0.0).all();
    case Kind::Spectral: {
      if (!spectrum_.defined_on(300.0, 900.0)) return false;
      if (integrate(spectrum_, 300.0, 900.0) != 0.0) return false;
      for (double nm = 300.0; nm <= 900.0; nm += 1.0)
        if (spectrum_(nm) != 0.0) return false;
      return true;
    }
    case Kind::Texels:
      for (int k = 0; k < texels_.n; ++k)
        if (texels_.weight[static_cast<std::size_t>(k)] != 0.0 &&
            texels_.source->max(texels_.texel[static_cast<std::size_t>(k)]) != 0.0)
          return false;
      return true;
  }
  return false;
}

// The smallest and largest value in the parameter's own model.
std::pair<double, double> Param::extrema() const {
  if (kind_ == Kind::Constant) return {constant_, constant_};
  if (kind_ == Kind::Rgb) return {rgb_.minCoeff(), rgb_.maxCoeff()};
  if (kind_ == Kind::Texels)
    return {mix_sum(texels_, [&](std::uint32_t t) { return texels_.source->min(t); }),
            mix_sum(texels_, [&](std::uint32_t t) { return texels_.source->max(t); })};
  const auto [lo, hi] = usable(spectrum_, kVisibleMinNm, kVisibleMaxNm);
  double a = spectrum_(hi), b = a;
  for (double nm = lo; nm <= hi; nm += 1.0) {
    const double v = spectrum_(nm);
    a = std::min(a, v);
    b = std::max(b, v);
  }
  return {a, b};
}

Spectrum Param::spectrum() const {
  if (kind_ == Kind::Rgb) throw std::logic_error("Param::spectrum: an RGB-model parameter has no spectrum");
  if (kind_ == Kind::Texels) {
    const TexelMix m = texels_;
    return Spectrum::analytic(
        [m](double nm) { return mix_sum(m, [&](std::uint32_t t) { return m.source->value(t, nm); }); }, kVisibleMinNm,
        kVisibleMaxNm, Extrapolation::Clamp, {"texels", "reflectance", "1", "a texture's texels at a point"});
  }
  return kind_ == Kind::Constant ? constant_spectrum(constant_) : spectrum_;
}

Eigen::Vector3d Param::channels() const {
  if (kind_ == Kind::Spectral || kind_ == Kind::Texels)
    throw std::logic_error("Param::channels: a spectral parameter has no RGB channels");
  return kind_ == Kind::Constant ? Eigen::Vector3d::Constant(constant_) : rgb_;
}

}  // namespace spectrad
