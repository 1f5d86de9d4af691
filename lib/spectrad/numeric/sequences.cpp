#include "spectrad/numeric/sequences.h"

#include <array>
#include <bit>
#include <cmath>

namespace spectrad::numeric {
namespace {

std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  // Burley 2020, listing 2 (constants from that paper).
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  x = reverse_bits(x);
  x = laine_karras_permutation(x, seed);
  return reverse_bits(x);
}

// Dimension 1's generator applied a byte at a time: entry [q][b] is the xor of the direction
// numbers of the set bits of byte value b at byte q of the index (the matrix is linear over
// GF(2)), so a point costs four lookups instead of a 32-step loop.
using ByteTables = std::array<std::array<std::uint32_t, 256>, 4>;
const ByteTables& dim1_tables() {
  static const ByteTables t = [] {
    std::array<std::uint32_t, 32> d{};
    std::uint64_t m = 1;
    for (int k = 1; k <= 32; ++k) {
      d[k - 1] = static_cast<std::uint32_t>(m << (32 - k));
      m = m ^ (m << 1);
    }
    ByteTables out{};
    for (int q = 0; q < 4; ++q)
      for (int v = 0; v < 256; ++v)
        for (int k = 0; k < 8; ++k)
          if (v & (1 << k)) out[q][v] ^= d[8 * q + k];
    return out;
  }();
  return t;
}

std::uint32_t sobol_dim1(std::uint32_t i) {
  const ByteTables& t = dim1_tables();
  return t[0][i & 0xffu] ^ t[1][(i >> 8) & 0xffu] ^ t[2][(i >> 16) & 0xffu] ^ t[3][i >> 24];
}

double to_unit(std::uint32_t x) { return std::min(0x1.fffffffffffffp-1, x * 0x1p-32); }

}  // namespace

std::uint32_t mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

double sobol_scrambled_1d(std::uint32_t index, std::uint32_t seed) {
  return to_unit(nested_uniform_scramble(reverse_bits(index), mix32(seed ^ 0x9e3779b9u)));
}

Eigen::Vector2d sobol_scrambled(std::uint32_t index, std::uint32_t seed) {
  return {sobol_scrambled_1d(index, seed),
          to_unit(nested_uniform_scramble(sobol_dim1(index), mix32(seed ^ 0x85ebca6bu)))};
}

std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t seed) {
  if (n <= 1) return 0;
  std::uint32_t w = n - 1;  // the mask of b bits
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  const int half = (std::popcount(w) + 1) / 2;
  const std::uint32_t k0 = mix32(seed), k1 = mix32(k0), k2 = mix32(k1);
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

std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

double radical_inverse(std::uint32_t i, std::uint32_t base) {
  double inv = 1.0 / base, f = inv, r = 0.0;
  while (i > 0) {
    r += f * (i % base);
    i /= base;
    f *= inv;
  }
  return r;
}

Eigen::Vector2d sobol_owen(std::uint32_t index, std::uint32_t seed) {
  return sobol_scrambled(nested_uniform_scramble(index, seed), seed);
}

Eigen::Vector2d halton_rotated(std::uint32_t index, const Eigen::Vector2d& shift) {
  double a = radical_inverse(index, 2) + shift[0], b = radical_inverse(index, 3) + shift[1];
  a -= std::floor(a);
  b -= std::floor(b);
  return {std::min(a, 0x1.fffffffffffffp-1), std::min(b, 0x1.fffffffffffffp-1)};
}

}  // namespace spectrad::numeric
