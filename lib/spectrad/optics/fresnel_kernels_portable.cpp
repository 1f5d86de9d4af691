// The Fresnel kernels compiled for the build's baseline (SSE2 on x86-64): optics/detail/fresnel_kernels.h.
#define SPECTRAD_SIMD_NS portable
#define SPECTRAD_SIMD_LANES 2
#include "spectrad/optics/detail/fresnel_kernels_impl.h"

namespace spectrad {
const FresnelKernels kFresnelKernelsPortable = simd::portable::fresnel_kernel_table();
}  // namespace spectrad
