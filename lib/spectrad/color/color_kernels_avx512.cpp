// The colour kernels compiled for AVX-512 F + DQ (lib/CMakeLists.txt compiles this file with -mavx512f -mavx512dq):
// color/detail/color_kernels.h.
#define SPECTRAD_SIMD_NS avx512
#define SPECTRAD_SIMD_LANES 8
#include "spectrad/color/detail/color_kernels_impl.h"

namespace spectrad {
const ColorKernels kColorKernelsAvx512 = simd::avx512::color_kernel_table();
}  // namespace spectrad
