#include "spectrad/optics/detail/fresnel_kernels.h"

#include "spectrad/numeric/simd.h"

namespace spectrad {

const FresnelKernels& fresnel_kernels(simd::Isa isa) {
#if defined(__x86_64__)
  return simd::table_for(isa, "fresnel_kernels", kFresnelKernelsPortable, &kFresnelKernelsAvx2, &kFresnelKernelsAvx512);
#else
  return simd::table_for<FresnelKernels>(isa, "fresnel_kernels", kFresnelKernelsPortable, nullptr, nullptr);
#endif
}

const FresnelKernels& fresnel_kernels() {
  // Looked up once: a BRDF evaluation calls this per vertex.
  static const FresnelKernels& k = fresnel_kernels(simd::active_isa());
  return k;
}

}  // namespace spectrad
