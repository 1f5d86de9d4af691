#pragma once
// Both colour models sampled together, pixel by pixel: a fixed sample count, or adaptively
// until the noise of their difference meets a target.
//
// Pairs: sample k of a pixel is drawn in both models from streams seeded alike
// (ModelRenderer::stream), so the two share their camera ray and, until their paths part,
// their random numbers; their errors are positively correlated and the difference is less
// noisy than either render. The film of each model keeps its covariance of the mean; the
// pair keeps the cross-covariance of the two means (film.h's estimator over the pairs'
// replicates, the RGB side carried to XYZ), so compare.h tests the difference with its own
// covariance.
// With a fixed count the images equal render()'s of each model (same streams).
//
// Adaptive: the criterion is the RMS CIEDE2000 of the difference's noise per pixel
// (color/difference.h) at most `target_noise`. Two stages keep the images unbiased (a
// stopping rule that looks at the samples it averages biases the mean: a pixel whose early
// samples happen to be quiet stops early):
//   pilot  pilot_spp pairs per pixel (their own pass of random numbers, each pair its own
//          replicate) give the per-pair noise s = pilot noise x sqrt(pilot_spp); the count
//          is N = ceil(u max(s^2, its 5 x 5 neighbourhood's mean) / E^2), clamped to
//          [min_spp, max_spp], with u = (m - 1) / chi2_0.10(m - 1) the one-sided 90 %
//          upper confidence factor of a variance from m = pilot_spp samples (1.75 for 16):
//          a 16-sample variance of heavy-tailed radiance is mostly below the true one. The
//          pilot's samples are then set aside.
//   main   fresh pairs (independent passes), in rounds of pilot_spp, 2 pilot_spp,
//          4 pilot_spp, ... per pixel until each has its N, in replicates as a fixed count of N would have
//          (the covariance's estimator, render/film.h). The images are the means of
//          these samples only: each count depends on the pilot and, with a time limit, on
//          the clock, never on the samples averaged, so each pixel's mean is unbiased.
// The time limit is checked between tiles once the first round is done (every pixel then
// has min(N, pilot_spp) fresh pairs or more); pixels left short count as "at the time
// limit". The pilot's white (compare.h's scene_white on the pilot) is the criterion's.
#include <array>
#include <optional>
#include <vector>

#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

struct AdaptiveOptions {
  double target_noise = 1.0;  ///< RMS CIEDE2000 of the difference's noise per pixel
  int pilot_spp = 16;
  int min_spp = 16;  ///< at least 16 for a covariance (replicates_for)
  int max_spp = 4096;
  double time_limit_s = 0.0;  ///< 0: none
};

struct PairResult {
  Image spectral, rgb;  ///< spp_map holds each pixel's sample count; spp the largest
  /// Per pixel, the cross-covariance of the two means in XYZ (row-major, spectral rows,
  /// RGB-model columns) [(cd m^-2)^2]; zero with fewer than two pairs.
  std::vector<std::array<float, 9>> cross;
  // Adaptive only:
  XYZ white;  ///< the criterion's white (from the pilot)
  double pilot_seconds = 0, main_seconds = 0;
  long long pixels_at_max = 0, pixels_at_time_limit = 0;
  int rounds = 0;
};

/// Both models: `spectral` (Spectral or Bands) and `rgb` (Rgb) options, the same seed;
/// `spectral.spp` pairs per pixel, or adaptive when `adaptive` is given (spp ignored).
/// InputError for bad options; Cancelled when spectral.cancel is set. spectral.progress, when
/// set, receives (done, 10000): the share of the whole render's sample pairs done, pilot and
/// every round of the main stage included (until the pilot ends, the total counts the most the
/// main stage can take, so the share is never overstated; then the exact sum of the pixels'
/// counts), never decreasing, and
/// (10000, 10000) at the end.
PairResult render_pair(const scene::Scene& scene, const RenderOptions& spectral, const RenderOptions& rgb,
                       const std::optional<AdaptiveOptions>& adaptive = std::nullopt);

/// InputError (context "adaptive options") for options out of range.
void check_adaptive_options(const AdaptiveOptions& a);

/// The pilot's outcome: each pixel's count for the main stage, and what the report gives of it.
struct AdaptivePlan {
  AdaptiveOptions options;
  std::vector<int> need;  ///< per pixel, row-major: the main stage's sample pairs
  XYZ white;              ///< the criterion's white
  long long pixels_at_max = 0;
  double seconds = 0;
  int threads = 0;
  Counters spectral, rgb;  ///< the pilot's samples
};
/// The pilot alone (render_pair's stage 1, the same numbers): the plan a sharded adaptive render
/// takes its counts from (render/shard.h). Progress and cancellation as render_pair.
AdaptivePlan adaptive_plan(const scene::Scene& scene, const RenderOptions& spectral, const RenderOptions& rgb,
                           const AdaptiveOptions& adaptive);
/// The main stage's units of a pixel whose count is `need` (appended to `out`): round r
/// (pass 2 + r) adds min(pilot_spp 2^r, what is left), in replicates of the size
/// replicates_for(need) gives, so the pixel ends with replicates as a fixed count of `need`
/// would have them (render/film.h).
void adaptive_units(int need, int pilot_spp, std::vector<Unit>& out);

/// Closes the open replicate of a pixel's two models (s spectral, r RGB, from films fs, fr)
/// and adds its term to `cross`, the centred co-moment sum n_r (m_s,r - m_s)(m_r,r - m_r)^T by
/// film.h's pairwise update.
void close_pair_unit(const Film& fs, const Film& fr, Film::Pixel& s, Film::Pixel& r, Eigen::Matrix3d& cross);
/// The cross-covariance of the two means in XYZ, the replicate estimator of film.h over the
/// pairs' replicates: sum n_r (m_s,r - m_s)(m_r,r - m_r)^T / ((R - 1) N), the RGB side through
/// N (rgb_to_xyz); zero with fewer than two replicates. The replicates must be closed.
Eigen::Matrix3d cross_covariance(const Film::Pixel& s, const Film::Pixel& r, const Eigen::Matrix3d& cross,
                                 const Eigen::Matrix3d& rgb_to_xyz);

}  // namespace spectrad::render
