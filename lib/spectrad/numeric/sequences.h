#pragma once
// Low-discrepancy sequences in 1D and 2D with randomisation (so that independent replicas
// give an error estimate): the hemispherical integrators' QMC (integrate/albedo.h) and the
// renderer's Sobol' sampler (numeric/sampler.h).
#include <algorithm>
#include <bit>
#include <cstdint>

#include <Eigen/Core>

namespace spectrad::numeric {

/// Sobol' points, dimensions 0 (van der Corput) and 1 (primitive polynomial x + 1,
/// direction numbers m_k = m_{k-1} xor (m_{k-1} << 1)), with Owen scrambling by the
/// hash-based nested uniform scramble of Burley 2020 ("Practical hash-based Owen
/// scrambling", JCGT 9(4)), index shuffled the same way. `seed` selects the scramble.
Eigen::Vector2d sobol_owen(std::uint32_t index, std::uint32_t seed);
/// Point `index` of the same two dimensions, Owen-scrambled by `seed` but not shuffled (the
/// renderer permutes its indices itself, numeric/sampler.h), and its first coordinate alone.
Eigen::Vector2d sobol_scrambled(std::uint32_t index, std::uint32_t seed);
double sobol_scrambled_1d(std::uint32_t index, std::uint32_t seed);  // inline below
/// Element i of a pseudo-random permutation of [0, n) chosen by `seed`: a bijection of the
/// b-bit integers (2^b >= n; rounds of xor with the seed, multiplication by an odd number
/// and xor-shift, each invertible mod 2^b) applied until the value falls below n ("cycle
/// walking", Black & Rogaway 2002), as Kensler 2013 ("Correlated multi-jittered sampling",
/// Pixar TM 13-01) permutes strata. i < n; `seed` should be a hash (mix32) already.
std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t seed);  // inline below
/// A 32-bit integer mix (C. Wellons' "lowbias32", a bijection), for per-dimension seeds.
std::uint32_t mix32(std::uint32_t x);  // inline below

/// Halton points in bases 2 and 3 with a Cranley-Patterson rotation (shift mod 1) by
/// `shift`.
Eigen::Vector2d halton_rotated(std::uint32_t index, const Eigen::Vector2d& shift);

std::uint32_t reverse_bits(std::uint32_t x);  // inline below
double radical_inverse(std::uint32_t index, std::uint32_t base);

// The per-request pieces of the renderer's sampler, inline (they run several times per
// path vertex): the mix, bit reversal, Burley's Laine-Karras hash and nested uniform
// scramble, the map of 32 bits to [0, 1), then the two declared above.
inline std::uint32_t mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

inline std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  // Burley 2020, listing 2 (constants from that paper).
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

inline std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  x = reverse_bits(x);
  x = laine_karras_permutation(x, seed);
  return reverse_bits(x);
}

inline double to_unit(std::uint32_t x) { return std::min(0x1.fffffffffffffp-1, x * 0x1p-32); }

inline double sobol_scrambled_1d(std::uint32_t index, std::uint32_t seed) {
  return to_unit(nested_uniform_scramble(reverse_bits(index), mix32(seed ^ 0x9e3779b9u)));
}

inline std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t seed) {
  if (n <= 1) return 0;
  std::uint32_t w = n - 1;  // the mask of b bits
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  const int half = (std::bit_width(w) + 1) / 2;
  // Three round keys from the seed, which callers pass hashed (odd multipliers from k | 1).
  const std::uint32_t k0 = seed, k1 = k0 * 0x2c1b3c6du + 0x297a2d39u, k2 = k1 * 0x2c1b3c6du + 0x297a2d39u;
  do {
    i = (i ^ k0) & w;
    i = (i * (k1 | 1u)) & w;
    i ^= i >> half;
    i = (i ^ k2) & w;
    i = (i * (k0 | 1u)) & w;
    i ^= i >> half;
    i = (i * (k2 | 1u)) & w;
    i ^= i >> half;
  } while (i >= n);
  return i;
}

}  // namespace spectrad::numeric
