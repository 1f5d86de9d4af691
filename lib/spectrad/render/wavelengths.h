#pragma once
// The wavelength sets of one camera sample, per colour model (render/options.h).
//
//   spectral  hero-wavelength sampling (Wilkie et al. 2014): N wavelengths per camera
//             sample, stratified in u (u_j = (j + u) / N, u from a rotated golden-ratio
//             sequence over the pixel's samples) and mapped through the wavelength density:
//             the visible density p(lambda) proportional to sech^2(0.0072 (lambda - 538))
//             (Radziszewski et al. 2009, as pbrt-v4 SampleVisibleWavelengths), normalised on
//             [lambda_min, lambda_max] in closed form (the tanh antiderivative), or the scene
//             density (options.h): one 1 nm table holding both parts of its mixture, sampled
//             through its inverse CDF at 8 knots per nm of range in u (equal-probability
//             cells; within a cell the map is linear, so the density sampled and weighted is
//             piecewise constant on the cells: the table's where a cell lies in one bin, the
//             cell's mean where it spans several, positive everywhere). Slot j
//             carries the estimator weight 1 / (N p(lambda_j)) [nm], so
//             XYZ = K_m sum_j L(lambda_j) cmf(lambda_j) / (N p(lambda_j)) is unbiased. Which
//             stratum leads (slot 0, the hero a dispersive interface keeps) follows its own
//             sequence, so the hero's marginal density is p.
//   bands     N fixed bands; the leading band is rotated per sample so each is followed
//             equally often through dispersive glass; weight = the band width, and the
//             per-slot CMF the band's mean (exact integrals, color/xyz_kernel.h).
//   lines     emission lines of the scene's lights inside the range are appended as exact
//             slots (weight 1, the value an integral over the line).
// The RGB model needs no sampler: its set is SampledWavelengths::rgb().
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/observer.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/options.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::render {

/// The visible-wavelength density [1/nm] on [lo, hi] and its sampling (header comment).
double visible_wavelength_pdf(double nm, double lo = kVisibleMinNm, double hi = kVisibleMaxNm);
double sample_visible_wavelength(double u, double lo = kVisibleMinNm, double hi = kVisibleMaxNm);

/// The visible density on [lo, hi] with its range's constants computed once.
struct VisibleDensity {
  double lo, hi, ta, tb, norm;
  VisibleDensity(double lo_nm, double hi_nm);
  double pdf(double nm) const;            ///< [1/nm]
  double sample(double u) const;          ///< the inverse CDF
  double mass(double a, double b) const;  ///< the probability of [a, b] (exact)
};

class WavelengthSampler {
 public:
  /// For `o.model` (spectral or bands) over [o.lambda_min, o.lambda_max]; with `lines`, the
  /// scene's emission lines within `line_range` become exact slots. InputError when the
  /// wavelengths and lines exceed kMaxWavelengths.
  WavelengthSampler(const scene::Scene& s, const RenderOptions& o, bool lines = false,
                    std::pair<double, double> line_range = {0.0, 0.0});

  /// A pixel's rotations of the offset sequences (Cranley & Patterson 1976), two uniforms.
  struct Offsets {
    double rot = 0.0, rot2 = 0.0;
    /// Sample k's offset in [0, 1): a Weyl sequence k / golden ratio mod 1, rotated.
    double u0(int k) const;
    /// Which stratum leads, in [0, 1): k (sqrt 2 - 1) mod 1, rotated.
    double lead(int k) const;
  };
  static Offsets offsets(numeric::Rng& rng);

  /// Sample k's wavelengths into `l` and, per slot, K_m times the CMFs there (the band mean
  /// for bands) into `cmf_km`, so its XYZ is sum_j L_j cmf_km_j l.weight(j).
  void draw(const Offsets& off, int k, numeric::Rng& rng, SampledWavelengths& l,
            std::vector<Eigen::Vector3d>& cmf_km) const;
  std::size_t line_count() const { return line_nm_.size(); }

 private:
  void build_scene_density(const scene::Scene& s);
  /// The scene density's equal-probability cells in u (header comment): cell k of M holds
  /// u in [k / M, (k + 1) / M) and maps it linearly onto [lo, lo + width] [nm], so its
  /// density is 1 / (M width) [1/nm]. One cache line per drawn wavelength, no search, no
  /// branch that depends on u, no division (the table and guide lookups they replace took
  /// 13 % of an RGB render's time at 16 wavelengths, docs/performance.md).
  struct Cell {
    double lo, width;
  };
  RenderOptions o_;
  const Observer& obs_;
  VisibleDensity vis_;
  std::vector<Cell> cells_;  ///< empty: the visible density
  /// K_m times the CMFs at the 1 nm table's nodes lambda_min + b step, when the observer's
  /// linear interpolation is linear between them (its knots are nodes: build_scene_density),
  /// so a drawn wavelength's CMFs interpolate these in its node interval; empty otherwise
  /// (each wavelength's CMFs looked up).
  std::vector<Eigen::Vector3d> node_cmf_km_;
  double step_ = 1.0;
  std::vector<double> band_nm_;
  std::vector<Eigen::Vector3d> band_w_;
  std::vector<double> line_nm_;
  std::vector<Eigen::Vector3d> line_w_;
};

}  // namespace spectrad::render
