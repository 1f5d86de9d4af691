// The Fresnel kernels compiled for AVX2 (lib/CMakeLists.txt compiles this file with -mavx2):
// optics/detail/fresnel_kernels.h.
#define SPECTRAD_SIMD_NS avx2
#define SPECTRAD_SIMD_LANES 4
#include "spectrad/optics/detail/fresnel_kernels_impl.h"

namespace spectrad {
const FresnelKernels kFresnelKernelsAvx2 = simd::avx2::fresnel_kernel_table();
}  // namespace spectrad
