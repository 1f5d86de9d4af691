#pragma once
// Jakob & Hanika 2019's sigmoid-polynomial reflectances, their fit, and the coefficient
// tables that upsample textures (W. Jakob, J. Hanika, "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling", Computer Graphics Forum 38(2), 147-155 (2019),
// doi:10.1111/cgf.13626).
//
//   R(lambda) = S(c0 t^2 + c1 t + c2),  S(x) = 1/2 + x / (2 sqrt(1 + x^2)),
//   t = (lambda - 360 nm) / 470 nm  (the paper's polynomial in lambda, rescaled to [0, 1]
//   over 360-830 nm for conditioning; a linear change of variable, so interpolating the
//   coefficients is the same operation in either form).
//
// The project's rules on top of the paper (docs/textures.md):
//   * Greys are exact: r = g = b = v is the flat spectrum R = v (pbrt-v4 #54: the fitted
//     coefficients of a near-white grey vary too fast to interpolate and tint it).
//   * The tail above 760 nm is bounded: R(lambda > 760 nm) <= max(r, g, b). The colour-matching
//     functions weigh 760-830 nm by < 1e-4 of their total, so an unconstrained fit of a dark
//     saturated colour may put R near 1 there (pbrt-v4 #82, RGB (1.07e-4, 0, 1.05e-5)); the
//     bound is part of the fitted model (the fit sees the clamped spectrum), so the round trip
//     is unchanged by it.
//   * The model is the project's RGB model of the working space (color/rgb_model.h: CIE 1931
//     2 degree, the space's reference white, native matrix, perfect diffuser = (1, 1, 1)),
//     integrated by two-point Gauss-Legendre in every 1 nm of 360-830 nm, and the objective is the CIE
//     1976 L*a*b* residual (the paper's), white = the perfect diffuser.
//
// The table (pbrt-v4's and Mitsuba 3's layout): float[3][res][res][res][3], indexed by the
// largest channel l, then z = that channel's value at nodes smoothstep(smoothstep(k / (res - 1))),
// then y = rgb[(l + 2) % 3] / z and x = rgb[(l + 1) % 3] / z on uniform nodes k / (res - 1);
// the three coefficients last. It is filled by the project's own Levenberg-Marquardt solver
// (below), chain by chain along z from k = res / 5 up and then down, each fit starting from
// its neighbour's coefficients (the paper's Sec. 4). The tables of every working space are
// made at build time by `spectrad-rgb2spec` and embedded in the library.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

/// Above this wavelength [nm] an upsampled reflectance never exceeds its colour's largest channel.
inline constexpr double kSigmoidTailNm = 760.0;

/// One sigmoid-polynomial reflectance [1] with the tail rule, or a flat one (greys).
struct SigmoidPolynomial {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();  ///< coefficients of t^2, t, 1
  double tail_cap = 1.0;                        ///< R(lambda > kSigmoidTailNm) <= tail_cap
  bool flat = false;                            ///< R = flat_value everywhere (greys)
  double flat_value = 0.0;

  static SigmoidPolynomial constant(double v);
  /// R at `nm` [nm]: for t outside [0, 1] the value at the nearer end (held, like the
  /// spectra the renderer reads, as Extrapolation::Clamp).
  double operator()(double nm) const;
  /// As a Spectrum (analytic, 360-830 nm, held beyond).
  Spectrum spectrum(std::string name = "jakob-hanika2019") const;
  /// out[j] += w R(nm[j]) (times weight[j] when given) for j < n: operator() over a set of
  /// wavelengths, inline and without branches in the loop (a texture's lookups at a path
  /// vertex); the same values to rounding.
  void accumulate(const double* nm, std::size_t n, double w, double* out, const double* weight = nullptr) const {
    constexpr double lo = 360.0, span = 470.0;  // t in [0, 1] over 360-830 nm (operator())
    if (flat) {
      for (std::size_t j = 0; j < n; ++j) out[j] += w * flat_value * (weight ? weight[j] : 1.0);
      return;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double t = std::clamp((nm[j] - lo) / span, 0.0, 1.0);
      const double x = (c.x() * t + c.y()) * t + c.z();
      // The sigmoid, with |x| beyond 1e150 (where x^2 overflows) taken at its limits.
      double r = std::abs(x) < 1e150 ? 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)) : (x > 0.0 ? 1.0 : 0.0);
      r = nm[j] > kSigmoidTailNm ? std::min(r, tail_cap) : r;
      out[j] += w * r * (weight ? weight[j] : 1.0);
    }
  }
};

/// S(x) = 1/2 + x / (2 sqrt(1 + x^2)): the paper's sigmoid, R^1 -> (0, 1).
double sigmoid(double x);

/// The RGB model of one working space as the fit sees it (header comment).
class SigmoidModel {
 public:
  static const SigmoidModel& of(RgbSpace space);

  RgbSpace space() const { return space_; }
  /// The RGB-model reflectance (linear RGB of `space`, white = (1, 1, 1)) of `s` on the model's grid.
  Eigen::Vector3d rgb(const SigmoidPolynomial& s) const;
  /// CIELAB of linear RGB reflectance `rgb` (white = the perfect diffuser under the space's white).
  Eigen::Vector3d lab(const Eigen::Vector3d& rgb) const;

  struct Fit {
    SigmoidPolynomial spectrum;
    double delta_e76 = 0;  ///< the residual, CIE 1976 Delta E
    int iterations = 0;
  };
  /// Levenberg-Marquardt from `start` (coefficients) to `rgb` (each channel in [0, 1]), with
  /// the analytic Jacobian; stops at a residual of 1e-7 or after `max_iterations`.
  Fit solve(const Eigen::Vector3d& rgb, const Eigen::Vector3d& start, int max_iterations = 60) const;
  /// The per-colour fit: continuation from grey (8 steps, each solved from the last); greys
  /// exactly flat.
  Fit fit(const Eigen::Vector3d& rgb) const;
  /// A table's interpolated start polished to `rgb`: solve() from it, and the per-colour fit
  /// instead where that is closer (a start the solver cannot leave). Greys exactly flat.
  Fit refine(const Eigen::Vector3d& rgb, const SigmoidPolynomial& start) const;

 private:
  explicit SigmoidModel(RgbSpace space);
  static constexpr int kSamples = 940;    // two nodes in each 1 nm interval of 360-830 nm
  static constexpr int kTailStart = 800;  // the first node above 760 nm
  RgbSpace space_;
  std::array<Eigen::Vector3d, kSamples> w_;  // rho = sum_k w_k R(lambda_k)
  std::array<double, kSamples> t_;           // t at the nodes
  Eigen::Matrix3d N_;                        // linear RGB -> XYZ (white Y = 1)
  Eigen::Vector3d white_;                    // N (1, 1, 1)
};

/// A Jakob-Hanika coefficient table of one working space (header comment).
class SigmoidTable {
 public:
  static constexpr int kDefaultResolution = 64;

  /// The table embedded in the library for `space` (made at build time).
  static const SigmoidTable& builtin(RgbSpace space);
  /// Fits a whole table (minutes of one core at res 64; `threads` 0 = all).
  static SigmoidTable generate(RgbSpace space, int res = kDefaultResolution, int threads = 0);
  /// One chain of generate(): the coefficients at every z node k for largest channel l and
  /// grid position (xi, yi), as generate() stores them (float).
  static std::vector<std::array<float, 3>> fit_chain(RgbSpace space, int res, int l, int yi, int xi);

  /// The reflectance for linear RGB `rgb` of the table's space, each channel in [0, 1]
  /// (checked by the caller; values outside are clamped here): the coefficients interpolated
  /// trilinearly (pbrt-v4's and Mitsuba 3's lookup). Its round trip is a few 1e-2 Delta E76
  /// between the nodes (docs/textures.md); upsample() polishes it.
  SigmoidPolynomial lookup(const Eigen::Vector3d& rgb) const;
  /// lookup() polished by SigmoidModel::refine: the round trip to the fit's residual (< 1e-6
  /// Delta E76 for reachable colours), what textures use per texel.
  SigmoidModel::Fit upsample(const Eigen::Vector3d& rgb) const;

  RgbSpace space() const { return space_; }
  int resolution() const { return res_; }
  double z_node(int k) const { return z_[static_cast<std::size_t>(k)]; }
  /// The stored coefficients at (l, z index k, y index j, x index i).
  std::array<float, 3> at(int l, int k, int j, int i) const;

  /// The binary form (a 64-byte header: magic, version, resolution, space; then the z nodes
  /// and the coefficients, little-endian float32), and its reader (InputError naming
  /// `origin` on a bad header or size).
  std::string serialize() const;
  static SigmoidTable parse(std::string_view bytes, const std::string& origin);

 private:
  RgbSpace space_ = RgbSpace::LinRec709;
  int res_ = 0;
  std::vector<float> z_, data_;
  std::size_t index(int l, int k, int j, int i) const {
    return ((((static_cast<std::size_t>(l) * res_ + k) * res_ + j) * res_ + i) * 3);
  }
};

/// smoothstep(smoothstep(x)): the table's z nodes at x = k / (res - 1).
double sigmoid_table_z(double x);

}  // namespace spectrad
