// The colour kernels compiled for AVX2 (lib/CMakeLists.txt compiles this file with -mavx2):
// color/detail/color_kernels.h.
#define SPECTRAD_SIMD_NS avx2
#define SPECTRAD_SIMD_LANES 4
#include "spectrad/color/detail/color_kernels_impl.h"

namespace spectrad {
const ColorKernels kColorKernelsAvx2 = simd::avx2::color_kernel_table();
}  // namespace spectrad
