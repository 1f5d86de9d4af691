// The colour kernels compiled for the build's baseline (SSE2 on x86-64): color/detail/color_kernels.h.
#define SPECTRAD_SIMD_NS portable
#define SPECTRAD_SIMD_LANES 2
#include "spectrad/color/detail/color_kernels_impl.h"

namespace spectrad {
const ColorKernels kColorKernelsPortable = simd::portable::color_kernel_table();
}  // namespace spectrad
