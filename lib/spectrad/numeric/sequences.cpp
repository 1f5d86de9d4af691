#include "spectrad/numeric/sequences.h"

#include <array>
#include <bit>
#include <cmath>

namespace spectrad::numeric {
namespace {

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

}  // namespace

Eigen::Vector2d sobol_scrambled(std::uint32_t index, std::uint32_t seed) {
  return {sobol_scrambled_1d(index, seed),
          to_unit(nested_uniform_scramble(sobol_dim1(index), mix32(seed ^ 0x85ebca6bu)))};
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
