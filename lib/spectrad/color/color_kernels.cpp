#include "spectrad/color/detail/color_kernels.h"

#include <stdexcept>
#include <string>

namespace spectrad {
namespace {
#if defined(__x86_64__)
// The AVX-512 path's spectrum -> XYZ is the AVX2 code: rows of spectra stream from memory, and
// there 512-bit loads ran at 3.7e6 spectra/s against 6.5e6 for 256-bit ones (471 values per
// row, Zen 4; docs/performance.md). The paths give the same bits, so the choice is free.
const ColorKernels& avx512() {
  static const ColorKernels k = {kColorKernelsAvx512.delta_e_2000, kColorKernelsAvx512.lab, kColorKernelsAvx512.luv,
                                 kColorKernelsAvx2.dot3};
  return k;
}
#endif
}  // namespace

const ColorKernels& color_kernels(simd::Isa isa) {
  if (!simd::supported(isa))
    throw std::invalid_argument(std::string("color_kernels: this machine or build has no ") + simd::to_string(isa) +
                                " path");
  switch (isa) {
#if defined(__x86_64__)
    case simd::Isa::Avx2: return kColorKernelsAvx2;
    case simd::Isa::Avx512: return avx512();
#endif
    default: return kColorKernelsPortable;
  }
}

const ColorKernels& color_kernels() { return color_kernels(simd::active_isa()); }

}  // namespace spectrad
