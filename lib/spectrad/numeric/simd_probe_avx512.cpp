// The peak-rate probes compiled for AVX-512 F + DQ (lib/CMakeLists.txt compiles this file with -mavx512f -mavx512dq):
// numeric/detail/simd_probe.h.
#define SPECTRAD_SIMD_NS avx512
#define SPECTRAD_SIMD_LANES 8
#include "spectrad/numeric/detail/simd_probe_impl.h"

namespace spectrad::simd {
const Probe kProbeAvx512 = avx512::probe_table();
}  // namespace spectrad::simd
