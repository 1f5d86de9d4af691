#pragma once
// Sample-sharded renders (issue 29): shard K of N of a render and the pooling of shards.
//
// A pixel's samples are a list of units (renderer.h's Unit: one replicate's stream of m
// samples; the plan below says which). Shard K of N takes samples [floor(m K / N),
// floor(m (K + 1) / N)) of every unit of every pixel, each the very sample a render of the
// whole unit draws at that index: the samplers are random-access in the sample index
// (numeric/sampler.h: Sobol' indices with the unit's permutation over all m; the independent
// kind and the bands' rotation reseed per sample), so the N shards' samples are exactly the
// render's, none twice, none left out (Blender Cycles's sample offset; pbrt-v4 would draw
// new seeds per shard and average images, a different estimator).
// A shard keeps each unit's share unclosed: the sum of its XYZ (RGB-model channels for the
// RGB model) and the samples taken, and the spectral bins' sums. Pooling adds the shares in
// shard order (sums and counts are exact to add: double rounding only), then closes each
// unit as one replicate in the order a render closes them, through the film's arithmetic
// (film.h: mean, the replicate covariance, and the pair's cross-covariance, adaptive.h): the
// same estimator as one render of all the samples. Everything nonlinear (Delta E, noise,
// significance) is computed after pooling. One shard pooled alone equals the one-process
// render bit for bit; N shards differ from it by the association of each unit's sum, a few
// units in the last place of a double.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

/// Shard `index` of `count` (0 <= index < count).
struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};
/// "K/N" with 0 <= K < N <= 2^20; InputError (context, field) otherwise.
Shard parse_shard(std::string_view text, const std::string& context, const std::string& field);
std::string to_string(const Shard& s);
/// The shard's samples of a unit of `size`: [floor(size K / N), floor(size (K + 1) / N)).
std::pair<int, int> shard_range(int size, const Shard& s);

/// Which samples a render takes: a fixed count per pixel, or an adaptive pilot's counts
/// (adaptive.h: the main stage's units for each pixel's `need`, without a time limit).
struct SamplePlan {
  int spp = 0;            ///< a fixed count (need empty)
  std::vector<int> need;  ///< adaptive: per pixel, row-major
  int pilot_spp = 0;      ///< adaptive: the round size's base
  /// The units of pixel `pixel` (appended to `out`).
  void units(std::size_t pixel, std::vector<Unit>& out) const;
  /// The most units any of `pixels` pixels has.
  int max_units(std::size_t pixels) const;
};

/// One colour model's shares of a shard (or of several pooled): for every pixel and unit slot
/// (the pixel's units in order, slots beyond its count empty), the sum and the samples taken.
struct PartSums {
  ColorModel model = ColorModel::Spectral;
  int width = 0, height = 0;
  int slots = 0;                     ///< unit slots per pixel
  std::vector<double> sum;           ///< [(pixel * slots + slot) * 3 + channel]
  std::vector<std::uint32_t> taken;  ///< [pixel * slots + slot]
  int bin_count = 0;
  std::vector<double> bins;  ///< [pixel * bin_count + bin]: sums of L w / bin width (film.h)
  Counters counters;
  double seconds = 0;             ///< rendering time [s] (pooled: summed over the shards)
  std::vector<std::string> plan;  ///< the render plan's notes (render/plan.h)
};

/// Shard `shard` of a render of `models` (one model, or a spectral model then the RGB model
/// with one seed: both draw each sample from the same streams, adaptive.h) under `plan`.
/// Progress and cancellation from models[0] (Cancelled).
std::vector<PartSums> render_shard(const scene::Scene& scene, const std::vector<RenderOptions>& models,
                                   const SamplePlan& plan, const Shard& shard);

/// Adds `part` into `acc` (the same shape; the first part pooled may be copied).
void pool_into(PartSums& acc, const PartSums& part);

/// The images of pooled sums, one per model as in `models`, and for a pair the cross-covariance
/// of the two means (PairResult::cross). InputError (context "merge", field "taken") naming the
/// pixel when a unit has other than its planned samples (a shard missing or pooled twice).
struct Pooled {
  std::vector<Image> images;
  std::vector<std::array<float, 9>> cross;
};
Pooled finish_pooled(const scene::Scene& scene, const std::vector<PartSums>& pooled,
                     const std::vector<RenderOptions>& models, const SamplePlan& plan);

}  // namespace spectrad::render
