#pragma once
// A material parameter in one colour model: a reflectance, a transmittance, an index of
// refraction, an extinction coefficient.
//
//   constant   the same number in every colour model (a grey reflectance, alpha-free IOR);
//   spectral   a Spectrum, evaluated at the wavelengths of a set (spectral and bands models);
//   rgb        the RGB model's three channel values in the working space
//              (docs/conventions.md, "The RGB model");
//   texels     a texture's spectral texels at one surface point: up to eight texels of a
//              TexelSource (texture/texture.h) and their filter weights, evaluated at the
//              wavelengths of a set as the weighted sum of the texels' spectra.
//
// at() evaluates the parameter at the slots of a SampledWavelengths set of the matching
// kind; an RGB parameter at wavelengths, or a spectrum at RGB channels, is a programming
// error (std::logic_error), never a silent reinterpretation. Every reduction a model
// computes once from its parameters (the lobe-selection probability, "is this lobe zero")
// is taken in the parameter's own model by mean() and is_zero().
#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

/// The spectral texels of a texture (texture/texture.h implements it), as a Param reads them.
class TexelSource {
 public:
  virtual ~TexelSource() = default;
  /// out[j] += w * R_texel(l.nm(j)) for every slot j of `l`.
  virtual void accumulate(std::uint32_t texel, double w, const SampledWavelengths& l, double* out) const = 0;
  /// out[j] += sum over the mix's texels of weight * R_texel(l.nm(j)): accumulate() for each,
  /// or fewer evaluations where a source knows texels with the same spectrum (defined below).
  virtual void accumulate_mix(const struct TexelMix& m, const SampledWavelengths& l, double* out) const;
  /// R_texel(nm).
  virtual double value(std::uint32_t texel, double nm) const = 0;
  /// The texel's mean over 380-780 nm, and its smallest and largest value over 360-830 nm.
  virtual double mean(std::uint32_t texel) const = 0;
  virtual double min(std::uint32_t texel) const = 0;
  virtual double max(std::uint32_t texel) const = 0;
};

/// Up to eight texels of one source with their weights (a filter's footprint: four of a
/// bilinear lookup, eight of a trilinear one).
struct TexelMix {
  static constexpr int kMax = 8;
  const TexelSource* source = nullptr;
  std::array<std::uint32_t, kMax> texel{};
  std::array<double, kMax> weight{};
  int n = 0;
};

inline void TexelSource::accumulate_mix(const TexelMix& m, const SampledWavelengths& l, double* out) const {
  for (int k = 0; k < m.n; ++k)
    accumulate(m.texel[static_cast<std::size_t>(k)], m.weight[static_cast<std::size_t>(k)], l, out);
}

class Param {
 public:
  enum class Kind { Constant, Spectral, Rgb, Texels };

  /// A constant (dimension as the parameter's).
  Param(double constant = 0.0);  // NOLINT(google-explicit-constructor): a number is a parameter
  /// A spectral parameter.
  Param(Spectrum spectrum);  // NOLINT(google-explicit-constructor): a spectrum is a parameter
  /// The RGB model's channel values.
  static Param rgb(const Eigen::Vector3d& channels);
  /// A texture's texels at a point (the source must outlive the parameter: the scene owns it).
  static Param texels(const TexelMix& mix);

  Kind kind() const noexcept { return kind_; }
  bool is_constant() const noexcept { return kind_ == Kind::Constant; }

  /// SampledSpectrum at every slot of `l`. std::logic_error when the kinds do not match (header).
  SampledSpectrum at(const SampledWavelengths& l) const;
  /// The value at one slot of `l` (same rule).
  double at(const SampledWavelengths& l, std::size_t slot) const;

  /// The mean in the parameter's own model: a constant's value; a spectrum's mean over
  /// 380-780 nm (CIE 15:2004 Sec. 7.1's minimum range for colorimetry); the RGB channels'
  /// arithmetic mean.
  double mean() const;
  /// True when the parameter is 0 wherever a path can evaluate it: a constant 0, RGB
  /// (0, 0, 0), or a spectrum that is zero over 300-900 nm (the renderer's widest range;
  /// false for a spectrum not defined on all of it, so nothing is skipped wrongly).
  bool is_zero() const;
  /// The smallest and largest value in the parameter's own model (a spectrum sampled every
  /// 1 nm over 360-830 nm, within its domain; for texels the weighted sums of the texels'
  /// extremes, bounds that hold).
  double min() const { return extrema().first; }
  double max() const { return extrema().second; }

  /// The spectrum (Kind::Spectral), the constant as a spectrum (Kind::Constant), or the
  /// texels' weighted spectrum (valid while the texture lives); std::logic_error for an RGB
  /// parameter.
  Spectrum spectrum() const;
  /// The channels (Kind::Rgb) or the constant three times; std::logic_error for a spectrum.
  Eigen::Vector3d channels() const;

 private:
  std::pair<double, double> extrema() const;
  Kind kind_ = Kind::Constant;
  double constant_ = 0.0;
  Spectrum spectrum_;
  Eigen::Vector3d rgb_ = Eigen::Vector3d::Zero();
  TexelMix texels_;
  std::uint64_t uid_ = fresh_identity();  ///< the content's memo key (sampled.h)
};

}  // namespace spectrad
