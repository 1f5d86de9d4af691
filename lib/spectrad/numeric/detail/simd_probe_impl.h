#pragma once
// The probe loops for one instruction set (simd_probe.h), included by
// numeric/simd_probe_<isa>.cpp after it defines SPECTRAD_SIMD_NS and SPECTRAD_SIMD_LANES.
#include "spectrad/numeric/detail/simd_math.h"
#include "spectrad/numeric/detail/simd_probe.h"

namespace spectrad::simd::SPECTRAD_SIMD_NS {

/// Eight chains x_j <- op(x_j); the sum of every lane at the end.
template <class Op>
inline double chains(long iterations, double start, Op op) {
  vd x[8];
#pragma GCC unroll 8
  for (int j = 0; j < 8; ++j) x[j] = splat(start + 0.125 * j);
  for (long i = 0; i < iterations; ++i) {
#pragma GCC unroll 8
    for (int j = 0; j < 8; ++j) x[j] = op(x[j]);
  }
  double s = 0.0;
  for (int j = 0; j < 8; ++j)
    for (int l = 0; l < kLanes; ++l) s += x[j][l];
  return s;
}

// Fixed points keep the values normal whatever the count: x * 0.5 + 0.5 -> 1, 1 / x -> 1
// (alternating about it), sqrt x -> 1.
inline double mul_add(long n) {
  return chains(n, 1.5, [](vd x) { return x * 0.5 + 0.5; });
}
inline double divide(long n) {
  return chains(n, 1.5, [](vd x) { return 1.0 / x; });
}
inline double square_root(long n) {
  return chains(n, 1.5, [](vd x) { return sqrt(x); });
}

constexpr Probe probe_table() { return {&mul_add, &divide, &square_root}; }

}  // namespace spectrad::simd::SPECTRAD_SIMD_NS
