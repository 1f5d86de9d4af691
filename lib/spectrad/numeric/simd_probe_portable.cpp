// The peak-rate probes compiled for the build's baseline (SSE2 on x86-64): numeric/detail/simd_probe.h.
#define SPECTRAD_SIMD_NS portable
#define SPECTRAD_SIMD_LANES 2
#include "spectrad/numeric/detail/simd_probe_impl.h"

namespace spectrad::simd {
const Probe kProbePortable = portable::probe_table();
}  // namespace spectrad::simd
