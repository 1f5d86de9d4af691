#include "spectrad/optics/detail/fresnel_kernels.h"

#include <stdexcept>
#include <string>

namespace spectrad {

const FresnelKernels& fresnel_kernels(simd::Isa isa) {
  if (!simd::supported(isa))
    throw std::invalid_argument(std::string("fresnel_kernels: this machine or build has no ") + simd::to_string(isa) +
                                " path");
  switch (isa) {
#if defined(__x86_64__)
    case simd::Isa::Avx2: return kFresnelKernelsAvx2;
    case simd::Isa::Avx512: return kFresnelKernelsAvx512;
#endif
    default: return kFresnelKernelsPortable;
  }
}

const FresnelKernels& fresnel_kernels() {
  // Looked up once: a BRDF evaluation calls this per vertex.
  static const FresnelKernels& k = fresnel_kernels(simd::active_isa());
  return k;
}

}  // namespace spectrad
