#pragma once
// The renderer: one light-transport code path, three colour models.
//
// The pieces, one job per file:
//   options.h      RenderOptions, the colour models (rgb, bands, spectral) and their checks
//   wavelengths.h  the wavelength set of each camera sample (hero sampling, bands, lines)
//   path.h         the path integrator: radiance along a ray (NEE + MIS through light/light.h,
//                  Russian roulette, dispersion)
//   film.h         accumulation into the image (XYZ, its covariance, spectral bins)
//   plan.h         what a scene does not need (skipped shadow rays, closed forms, pruning)
//   tools.h        object ids, the spectral probe, the wavelength-count choice
//   adaptive.h     both models sampled per pixel to a noise target
//   renderer.h     this driver: a model's per-pixel sampling, tiles over threads, progress,
//                  cancellation
//
// Determinism: every pixel's random numbers come from generators seeded by (seed, pixel,
// pass) (numeric/random.h), so the image does not depend on the thread count or
// scheduling; both colour models use the same seeds, so their camera rays coincide.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sampler.h"
#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/tools.h"
#include "spectrad/render/wavelengths.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

/// The scene rendered in options.model (InputError for bad options; Cancelled when
/// options.cancel is set).
Image render(const scene::Scene& scene, const RenderOptions& options);

/// The replicates a pixel's `count` samples come in (render/film.h): one below 16 samples
/// (no covariance), else min(8, count / 8), so every replicate keeps at least 8 samples of
/// its stratified wavelength sequence and a pixel has up to 7 degrees of freedom. Smaller
/// replicates cost stratification: with one replicate per sample, spectral rendering at
/// equal colour noise cost 7.1x the RGB model's in `spectrad bench` against 3.4x.
inline int replicates_for(int count) { return count < 16 ? 1 : std::min(8, count / 8); }
/// Replicate r's share of `count` samples in `reps` replicates.
inline int replicate_size(int count, int reps, int r) { return count / reps + (r < count % reps ? 1 : 0); }

/// A unit of a pixel's samples: replicate `replicate` of pass `pass`, `size` samples drawn
/// from one stream (ModelRenderer::stream). A pixel's samples are a list of units, each
/// closed as one replicate of the covariance's estimator (render/film.h); a shard takes a
/// range of every unit (render/shard.h).
struct Unit {
  std::uint64_t pass = 0;
  int replicate = 0;
  int size = 0;
};
/// The units of a fixed count from pass `pass`: replicates_for(count) replicates of
/// replicate_size() samples each (appended to `out`).
void fixed_units(int count, std::uint64_t pass, std::vector<Unit>& out);

class PathIntegrator;
struct Plan;

/// One colour model's camera samples of single pixels: the plan, the path integrator and
/// the wavelength sampler built once for a scene and options (options.model), then
/// used from any number of threads.
class ModelRenderer {
 public:
  ModelRenderer(const scene::Scene& scene, const RenderOptions& options);
  ~ModelRenderer();
  ModelRenderer(const ModelRenderer&) = delete;
  ModelRenderer& operator=(const ModelRenderer&) = delete;

  /// A worker's scratch space (the wavelength set and its CMF weights).
  struct Scratch {
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> cmf_km;
  };
  /// The random numbers of one replicate of one pixel in one pass (pass 0 is render()'s;
  /// distinct passes and replicates are independent sample sets; both models' streams of a
  /// pixel, pass and replicate start alike).
  struct Stream {
    numeric::PathSampler path;  ///< the pixel position and the path's decisions
    std::uint64_t lam_seed;     ///< the wavelength sequence's (its rotations; a sample's band choice)
    WavelengthSampler::Offsets off;
    int k = 0;  ///< the next sample's index
  };
  /// `count`: the samples the replicate will take (the Sobol' sampler permutes that many).
  Stream stream(int x, int y, std::uint64_t pass, int replicate, int count) const;
  /// The stream's next camera sample of pixel (x, y), added to `px` (of `film`, one from
  /// make_film()); returns the value added (zero when dropped, Film::add).
  Eigen::Vector3d add_sample(const Film& film, int x, int y, Stream& st, Film::Pixel& px, Scratch& scratch,
                             Counters& c) const;
  /// Samples [lo, hi) of unit `u` of pixel (x, y) into px's open replicate (left open): each
  /// sample k is the one a render of the whole unit draws at k.
  void add_unit(const Film& film, int x, int y, const Unit& u, int lo, int hi, Film::Pixel& px, Scratch& scratch,
                Counters& c) const;
  /// `count` samples of pixel (x, y) from pass `pass`: its fixed_units(), each closed
  /// (Film::end_replicate).
  void add_samples(const Film& film, int x, int y, int count, std::uint64_t pass, Film::Pixel& px, Scratch& scratch,
                   Counters& c) const;
  Film make_film() const;
  const std::vector<std::string>& plan_notes() const;

 private:
  const scene::Scene& s_;
  RenderOptions o_;
  std::unique_ptr<Plan> plan_;
  std::unique_ptr<PathIntegrator> integ_;
  std::unique_ptr<WavelengthSampler> ws_;
};

/// Calls fn(x0, y0, x1, y1) for every tile of a width x height image (pixels [x0, x1) x
/// [y0, y1)) on `threads` threads (0: all), reporting progress(tiles done, total) and
/// stopping at the next tile when *cancel or stop() is true; returns the number of threads
/// used. The first exception thrown by fn is rethrown after the workers stop.
int for_each_tile(int width, int height, int tile, int threads, const std::function<void(int, int, int, int)>& fn,
                  const std::function<void(int, int)>& progress = {}, const std::atomic<bool>* cancel = nullptr,
                  const std::function<bool()>& stop = {});

}  // namespace spectrad::render
