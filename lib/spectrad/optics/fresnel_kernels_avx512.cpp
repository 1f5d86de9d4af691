// The Fresnel kernels compiled for AVX-512 F + DQ (lib/CMakeLists.txt compiles this file with -mavx512f -mavx512dq):
// optics/detail/fresnel_kernels.h.
#define SPECTRAD_SIMD_NS avx512
#define SPECTRAD_SIMD_LANES 8
#include "spectrad/optics/detail/fresnel_kernels_impl.h"

namespace spectrad {
const FresnelKernels kFresnelKernelsAvx512 = simd::avx512::fresnel_kernel_table();
}  // namespace spectrad
