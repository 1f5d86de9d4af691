#pragma once
// The random numbers of one camera-sample stream: a pixel's replicate (render/renderer.h).
//
// Two kinds, selected per render (RenderOptions::sampler):
//   independent  SplitMix64 (numeric/random.h): every request the next uniform, whatever its
//                dimension; the samples of a stream are i.i.d.
//   sobol        a padded, Owen-scrambled Sobol' sequence (as pbrt-v4's PaddedSobolSampler;
//                Pharr, Jakob & Humphreys, pbrt 4th ed., Sec. 8.7.3): every request
//                dimension d draws from the 2D Sobol' sequence (dimensions 0 and 1), Owen-
//                scrambled by the hash-based nested uniform scramble of Burley 2020
//                ("Practical hash-based Owen scrambling", JCGT 9(4)) seeded by hash(stream
//                seed, d), at index pi_d(k) for sample k, pi_d a pseudo-random permutation of
//                the stream's `count` samples seeded the same way (numeric/sequences.h). So
//                each dimension pair keeps the sequence's stratification (the first 2^m
//                points form a (0, m, 2)-net: an integrand of one request converges faster
//                than 1/N) while the permutations decouple dimensions from each other. (An
//                Owen scramble of the index instead, as Burley's shuffle, keeps the pairing
//                of samples by their low bits, so every dimension's first stratum bit is the
//                same function of k: a chi-square test of two dimensions fails, measured.)
//                Distinct streams (seeds) are independent randomisations, so replicate means
//                stay independent (render/film.h).
// Dimensions name decisions, not call order (the path integrator's layout is in
// render/path.h): a request's value depends only on (seed, sample index, dimension), so the
// two colour models, which may make different numbers of requests on one path (a dispersive
// slot choice), keep the same numbers for the same decision.
#include <cstdint>

#include <Eigen/Core>

#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sequences.h"

namespace spectrad::numeric {

enum class SamplerKind { Independent, Sobol };

class PathSampler {
 public:
  /// A stream of `count` samples (>= 1; the Sobol' index permutation's length) from `seed`.
  PathSampler(SamplerKind kind, std::uint64_t seed, int count)
      : rng_(seed),
        seed_(mix32(static_cast<std::uint32_t>(seed ^ (seed >> 32)))),
        count_(static_cast<std::uint32_t>(count < 1 ? 1 : count)),
        kind_(kind) {}
  /// Begins sample `index` (< count) of the stream (the independent stream just goes on).
  void start(std::uint32_t index) { index_ = index; }
  /// Uniform on [0, 1) for decision `dim` of the current sample.
  double get1d(std::uint32_t dim) {
    if (kind_ == SamplerKind::Independent) return ++draws_, rng_.uniform();
    const std::uint32_t h = dim_seed(dim);
    return sobol_scrambled_1d(permuted(h), h);
  }
  /// Two uniforms on [0, 1)^2 for decision `dim`.
  Eigen::Vector2d get2d(std::uint32_t dim) {
    if (kind_ == SamplerKind::Independent) return draws_ += 2, rng_.uv();
    const std::uint32_t h = dim_seed(dim);
    return sobol_scrambled(permuted(h), h);
  }
  /// Uniforms drawn so far (the independent kind's position in its stream; 0 for Sobol').
  std::uint64_t draws() const { return draws_; }

 private:
  // Samples past the count keep their own index (the sequence goes on unpermuted).
  std::uint32_t permuted(std::uint32_t h) const {
    return index_ < count_ ? permutation_element(index_, count_, h) : index_;
  }
  // seed_ is already a hash (of the stream seed): one mix per dimension suffices.
  std::uint32_t dim_seed(std::uint32_t dim) const { return mix32(seed_ + dim * 0x9e3779b9u); }
  Rng rng_;
  std::uint32_t seed_;
  std::uint32_t count_, index_ = 0;
  std::uint64_t draws_ = 0;
  SamplerKind kind_;
};

}  // namespace spectrad::numeric
