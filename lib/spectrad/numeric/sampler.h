#pragma once
// The random numbers of one camera-sample stream: a pixel's replicate (render/renderer.h).
//
// Two kinds, selected per render (RenderOptions::sampler):
//   independent  SplitMix64 (numeric/random.h): within a sample every request the next uniform,
//                whatever its dimension; each sample k its own generator, seeded by hash(stream
//                seed, k), so the samples of a stream are i.i.d. and any sample can be drawn
//                without the ones before it (a shard's range, render/shard.h).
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
//   zsobol       blue noise across pixels (Ahmed & Wonka 2020, "Screen-space blue-noise
//                diffusion of Monte Carlo sampling error via hierarchical ordering of pixels",
//                ACM TOG 39(6); pbrt-v4's ZSobolSampler): one Owen-scrambled Sobol' sequence
//                per (pass, replicate) shared by the whole image, pixel (x, y) taking the block
//                of `count` consecutive indices at its Morton code, z(x, y) * 2^ceil(log2
//                count). Each base-4 digit of that index is permuted by a permutation of
//                {0, 1, 2, 3} chosen by hash(the higher digits, dimension), so neighbouring
//                pixels hold complementary parts of one low-discrepancy set and their errors
//                cancel at low spatial frequencies. Every point is still uniform (Owen
//                scrambling), so each pixel's estimate is unbiased and replicates (new seeds)
//                stay independent; pixels within a replicate are correlated, which is the
//                point. The index is 32 bits: Morton codes and sample counts beyond that wrap.
// Dimensions name decisions, not call order (the path integrator's layout is in
// render/detail/path.h): a request's value depends only on (seed, sample index, dimension), so the
// two colour models, which may make different numbers of requests on one path (a dispersive
// slot choice), keep the same numbers for the same decision.
#include <cstdint>

#include <Eigen/Core>

#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sequences.h"

namespace spectrad::numeric {

enum class SamplerKind { Independent, Sobol, ZSobol };

/// The Morton code of (x, y): their bits interleaved, x in the even positions.
inline std::uint64_t morton2d(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint64_t v) {
    v &= 0xffffffffu;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

class PathSampler {
 public:
  /// A stream of `count` samples (>= 1; the Sobol' index permutation's length) from `seed`.
  PathSampler(SamplerKind kind, std::uint64_t seed, int count)
      : rng_(seed),
        base_(seed),
        seed_(mix32(static_cast<std::uint32_t>(seed ^ (seed >> 32)))),
        count_(static_cast<std::uint32_t>(count < 1 ? 1 : count)),
        kind_(kind) {}
  /// A zsobol stream: `seed` the image-wide seed of the pass and replicate, `morton` the
  /// pixel's Morton code (morton2d).
  PathSampler(SamplerKind kind, std::uint64_t seed, int count, std::uint64_t morton) : PathSampler(kind, seed, count) {
    int bits = 0;
    while ((1u << bits) < count_) ++bits;
    log2c_ = bits;
    morton_ = morton;
  }
  /// Begins sample `index` of the stream (< count for the Sobol' kinds' permutation; the
  /// independent kind reseeds from (seed, index)).
  void start(std::uint32_t index) {
    index_ = index;
    if (kind_ == SamplerKind::Independent) rng_ = Rng(make_seed(base_, index, 0, 0x51a7ull));
  }
  /// Uniform on [0, 1) for decision `dim` of the current sample.
  double get1d(std::uint32_t dim) {
    if (kind_ == SamplerKind::Independent) return ++draws_, rng_.uniform();
    const std::uint32_t h = dim_seed(dim);
    return sobol_scrambled_1d(kind_ == SamplerKind::ZSobol ? zindex(h) : permuted(h), h);
  }
  /// Two uniforms on [0, 1)^2 for decision `dim`.
  Eigen::Vector2d get2d(std::uint32_t dim) {
    if (kind_ == SamplerKind::Independent) return draws_ += 2, rng_.uv();
    const std::uint32_t h = dim_seed(dim);
    return sobol_scrambled(kind_ == SamplerKind::ZSobol ? zindex(h) : permuted(h), h);
  }
  /// Uniforms drawn so far (the independent kind's position in its stream; 0 for Sobol').
  std::uint64_t draws() const { return draws_; }

 private:
  // Samples past the count keep their own index (the sequence goes on unpermuted).
  std::uint32_t permuted(std::uint32_t h) const {
    return index_ < count_ ? permutation_element(index_, count_, h) : index_;
  }
  // The zsobol index: (morton << log2 count | sample) with each base-4 digit permuted by a
  // permutation of {0, 1, 2, 3} picked by hash(higher digits, dimension seed); an odd bit
  // count leaves a last binary digit, flipped by the hash's low bit.
  std::uint32_t zindex(std::uint32_t h) const {
    static constexpr unsigned char kPerm[24][4] = {
        {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1}, {1, 0, 2, 3}, {1, 0, 3, 2},
        {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0},
        {2, 3, 0, 1}, {2, 3, 1, 0}, {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};
    const std::uint64_t code = (morton_ << log2c_) | index_;
    // Every pixel's code at one length: 16 bits each of x and y, and the sample bits.
    std::uint64_t out = 0;
    int i = log2c_ + 32;
    if (i & 1) {  // the top binary digit
      --i;
      out |= (((code >> i) & 1u) ^ (mix32(h ^ 0x5bd1e995u) & 1u)) << i;
    }
    for (i -= 2; i >= 0; i -= 2) {
      const std::uint64_t higher = code >> (i + 2);
      const std::uint32_t r = mix32(static_cast<std::uint32_t>(higher ^ (higher >> 32)) ^ h);
      out |= static_cast<std::uint64_t>(kPerm[r % 24][(code >> i) & 3u]) << i;
    }
    return static_cast<std::uint32_t>(out);
  }
  // seed_ is already a hash (of the stream seed): one mix per dimension suffices.
  std::uint32_t dim_seed(std::uint32_t dim) const { return mix32(seed_ + dim * 0x9e3779b9u); }
  Rng rng_;
  std::uint64_t base_;
  std::uint32_t seed_;
  std::uint32_t count_, index_ = 0;
  std::uint64_t morton_ = 0;
  int log2c_ = 0;
  std::uint64_t draws_ = 0;
  SamplerKind kind_;
};

}  // namespace spectrad::numeric
