#pragma once
// Loops that run one kind of vector arithmetic at full rate, per instruction-set path
// (numeric/simd.h): `spectrad bench` times them to measure this machine's peak rates, the
// arithmetic bound its kernels are reported against. Each runs `iterations` rounds of eight
// independent chains (enough to hide the latency of every unit here) and returns a value the
// caller must use, so the work cannot be dropped.

// The instruction-set enum of numeric/simd.h, declared only: the per-path translation units that
// include this header see no standard-library code (numeric/detail/simd_math.h).
namespace spectrad::simd {
enum class Isa;
}

namespace spectrad::simd {

struct Probe {
  /// 8 x lanes multiplies and 8 x lanes adds per iteration (x <- x * a + b, not fused).
  double (*mul_add)(long iterations);
  /// 8 x lanes divisions per iteration.
  double (*divide)(long iterations);
  /// 8 x lanes square roots per iteration.
  double (*square_root)(long iterations);
};

/// The probe of one path (std::invalid_argument when this machine or build lacks it).
const Probe& probe(Isa isa);

extern const Probe kProbePortable;
#if defined(__x86_64__)
extern const Probe kProbeAvx2;
extern const Probe kProbeAvx512;
#endif

}  // namespace spectrad::simd
