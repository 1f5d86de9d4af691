#pragma once
// The library's one random-number generator: SplitMix64 (G. L. Steele, D. Lea, C. H. Flood,
// "Fast splittable pseudorandom number generators", OOPSLA 2014), a 64-bit state advanced by
// the golden-ratio increment and finalised by two xor-shift-multiply rounds; it passes
// BigCrush and needs 8 bytes of state, so every pixel, replica or check gets its own
// generator from a seed (make_seed), which keeps results independent of thread count and
// scheduling. Doubles are the top 53 bits, uniform on [0, 1).
#include <cstdint>

#include <Eigen/Core>

namespace spectrad::numeric {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform on [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Two uniforms, in order.
  Eigen::Vector2d uv() {
    const double a = uniform();
    return {a, uniform()};
  }

 private:
  std::uint64_t s_;
};

/// A seed for stream `stream` of item (a, b) under a base seed, e.g. (pixel x, pixel y):
/// SplitMix64 of the packed inputs, so nearby items get unrelated streams.
inline std::uint64_t make_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t stream) {
  Rng r(seed * 0x9e3779b97f4a7c15ULL ^ (b << 32 | (a & 0xffffffffULL)));
  r.next();
  return r.next() ^ (stream * 0xd1b54a32d192ed03ULL);
}

}  // namespace spectrad::numeric
