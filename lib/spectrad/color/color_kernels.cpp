#include "spectrad/color/detail/color_kernels.h"

#include "spectrad/numeric/simd.h"

namespace spectrad {
namespace {
#if defined(__x86_64__)
// The AVX-512 path's spectrum -> XYZ is the AVX2 code: rows of spectra stream from memory, and
// there 512-bit loads ran at 3.7e6 spectra/s against 6.5e6 for 256-bit ones (471 values per
// row, this machine; docs/performance.md). The paths give the same bits, so the choice is free.
const ColorKernels& avx512() {
  static const ColorKernels k = {kColorKernelsAvx512.delta_e_2000, kColorKernelsAvx512.lab, kColorKernelsAvx512.luv,
                                 kColorKernelsAvx2.dot3};
  return k;
}
#endif
}  // namespace

const ColorKernels& color_kernels(simd::Isa isa) {
#if defined(__x86_64__)
  return simd::table_for(isa, "color_kernels", kColorKernelsPortable, &kColorKernelsAvx2, &avx512());
#else
  return simd::table_for<ColorKernels>(isa, "color_kernels", kColorKernelsPortable, nullptr, nullptr);
#endif
}

const ColorKernels& color_kernels() { return color_kernels(simd::active_isa()); }

}  // namespace spectrad
