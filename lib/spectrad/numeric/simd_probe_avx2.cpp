// The peak-rate probes compiled for AVX2 (lib/CMakeLists.txt compiles this file with -mavx2):
// numeric/detail/simd_probe.h.
#define SPECTRAD_SIMD_NS avx2
#define SPECTRAD_SIMD_LANES 4
#include "spectrad/numeric/detail/simd_probe_impl.h"

namespace spectrad::simd {
const Probe kProbeAvx2 = avx2::probe_table();
}  // namespace spectrad::simd
