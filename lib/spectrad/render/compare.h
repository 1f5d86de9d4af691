#pragma once
// RGB vs spectral, per pixel: CIEDE2000 in CIELAB relative to the scene's white, the
// noise of that difference, its significance, and a per-material table that leads with
// the systematic part (the difference of the materials' mean colours, with a confidence
// interval).
//
// The white: chromaticity of Scene::reference_white (its emissive XYZ), luminance Y_w =
// Scene::white_Y when the scene gives it, else the 99th percentile of the spectral
// image's Y over the pixels that do not see an emitter directly (an exposure choice: the
// brightest diffuse surfaces come out near L* = 100,
// as a photographer exposes; emitters and highlights above it give L* > 100, which
// CIELAB and CIEDE2000 accept). Both renders use the same white.
//
// Noise and significance come from each pixel's covariance of the mean (render/film.h) by
// color/difference.h: per pixel the RMS CIEDE2000 of each render's noise, their hypot
// (the difference's noise), and Hotelling's T^2 test of "the models agree here" as a
// z-score. The significant pixels of the map are those that pass the Benjamini-Hochberg
// rule at a false-discovery rate of 5 % (numeric/statistics.h); the per-pixel rate at
// alpha = 1e-3 is reported beside it. A material's mean colour is the mean over its
// pixels, its covariance the sum of the pixels' covariances over the pixel count squared
// (distinct pixels have independent samples). With the pairs' cross-covariances
// (render_pair) the difference is tested with its own covariance; without them the two
// renders count as independent.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spectrad/color/types.h"
#include "spectrad/render/renderer.h"

namespace spectrad::render {

struct DeltaEStats {
  double mean = 0, p95 = 0, max = 0;
  double frac_gt_1 = 0, frac_gt_2_3 = 0;  ///< fraction of pixels with Delta E > 1 and > 2.3 (a JND, Sharma 2003)
  long long pixels = 0;
};
/// Statistics of a set of values (p95 by the nearest-rank method).
DeltaEStats delta_e_stats(std::vector<double> values);

struct MaterialRow {
  std::string material;  ///< material name, "emitter:<object>", or "background"
  DeltaEStats stats;     ///< of the per-pixel Delta E
  /// CIEDE2000 between the two renders' mean XYZ over the material's pixels (noise averages out).
  double delta_e2000_of_mean = 0;
  /// Its standard error and 95 % confidence interval (+-1.96 se, clipped at 0); present
  /// when both images carry covariances.
  double se = 0, ci_low = 0, ci_high = 0;
  double z = 0;  ///< significance of the mean colours' difference (color/difference.h)
  /// The noise's share of the per-pixel Delta E: mean noise^2 / mean Delta E^2.
  double noise_share = 0;
};

/// The Monte Carlo noise in Delta E terms, per pixel the RMS CIEDE2000 of each render's
/// noise and of the difference's (with the pairs' cross-covariance when given).
struct NoiseEstimate {
  DeltaEStats spectral, rgb;
  DeltaEStats combined;  ///< the Delta E that noise alone would give (RMS)
  double share = 0;      ///< mean combined^2 / mean Delta E^2 over the image
};

struct Significance {
  double alpha = 1e-3;            ///< the per-pixel level
  double frac_at_alpha = 0;       ///< share of pixels with p < alpha
  double fdr_q = 0.05;            ///< the false-discovery rate of the map
  double p_threshold = 0;         ///< the Benjamini-Hochberg threshold (0: no pixel passes)
  long long significant = 0;      ///< pixels passing it
  std::vector<std::uint8_t> map;  ///< per pixel, 1 = significant at fdr_q
};

struct Comparison {
  XYZ white;  ///< absolute (same unit as the images)
  std::string white_source;
  std::vector<float> delta_e2000;  ///< per pixel
  DeltaEStats stats;
  std::vector<MaterialRow> per_material;  ///< in the order materials first appear in the scene
  /// Present when both images carry covariances (every pixel 16 samples or more: two
  /// replicates, renderer.h replicates_for).
  std::optional<NoiseEstimate> noise;
  std::optional<Significance> significance;
  std::vector<float> noise_map;         ///< per pixel, the difference's RMS noise (with `noise`)
  std::vector<float> significance_map;  ///< per pixel, the z-score (with `significance`)
};

/// Two images of one size against a given white; `group` holds each pixel's index into
/// `group_names` (the rows of per_material, in that order; groups without pixels left out), or
/// -1 for a pixel in no row (counted in the image's statistics only);
/// `cross`, when given, each pixel's cross-covariance of the two means (render/adaptive.h).
Comparison compare_images(const Image& a, const Image& b, const XYZ& white, const std::vector<int>& group,
                          const std::vector<std::string>& group_names,
                          const std::vector<std::array<float, 9>>* cross = nullptr);

/// The scene's comparison: its white (scene_white) and its materials as groups.
Comparison compare(const scene::Scene& scene, const Image& spectral, const Image& rgb,
                   const std::vector<int>& object_ids, const std::vector<std::array<float, 9>>* cross = nullptr);

/// The Lab white for a scene given its spectral image (see the header comment). With
/// `object_ids`, pixels that see an emitter directly are left out of the percentile.
XYZ scene_white(const scene::Scene& scene, const Image& spectral, const std::vector<int>* object_ids = nullptr,
                std::string* source = nullptr);

/// The covariance of pixel i's mean XYZ (zero when the image has none).
Eigen::Matrix3d pixel_covariance(const Image& im, std::size_t i);

}  // namespace spectrad::render
