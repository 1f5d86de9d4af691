#pragma once
// The colour kernels, one table per instruction set (numeric/simd.h): the batch paths of
// color/batch.h call them through color_kernels(), tests and `spectrad bench` call each path.
//
// Data layout: colours are rows of 3 doubles (XYZ or L*a*b*), a row stride of 3 walks them, a
// stride of 0 repeats one colour. Every path gives the same bits (numeric/simd.h); against the
// scalar functions of color/delta_e.h and color/coordinates.h (the C library's elementary
// functions) the kernels agree to the bounds tests/color/color_kernels_test.cpp checks: 1e-12
// in CIEDE2000, a few ulp of the cube roots in CIELAB and CIELUV.
#include <cstddef>

// The instruction-set enum of numeric/simd.h, declared only: the per-path translation units that
// include this header see no standard-library code (numeric/detail/simd_math.h).
namespace spectrad::simd {
enum class Isa;
}

namespace spectrad {

struct ColorKernels {
  /// CIEDE2000 of n pairs (Sharma, Wu & Dalal 2005 eqs. 2-22, as delta_e_2000 computes it),
  /// parametric factors k = {kL, kC, kH}. Returns the index of the first pair holding a value
  /// that is not finite (nothing is written from that vector of pairs on), or n.
  std::size_t (*delta_e_2000)(const double* lab1, std::size_t stride1, const double* lab2, std::size_t stride2,
                              std::size_t n, double* out, const double* k);
  /// CIELAB of n XYZ rows relative to `white` (CIE 15:2004 eqs. 8.1-8.6; as to_Lab). NaN in, NaN out.
  void (*lab)(const double* xyz, std::size_t n, const double* white, double* out);
  /// CIELUV of n XYZ rows relative to `white` (CIE 15:2004 eqs. 8.9-8.11; as to_Luv).
  void (*luv)(const double* xyz, std::size_t n, const double* white, double* out);
  /// out[c] = sum_k w[c L + k] v[k], c = 0, 1, 2: a spectrum's XYZ from a 3 x L row-major weight
  /// matrix (xyz_kernel.h). Eight partial sums per row, k mod 8, added in a fixed order, then
  /// the last L mod 8 terms in order: the same bits on every path.
  void (*dot3)(const double* w, std::size_t L, const double* v, double* out);
};

/// The kernels of one path (std::invalid_argument when this machine or build lacks it).
const ColorKernels& color_kernels(simd::Isa isa);
/// The kernels of simd::active_isa().
const ColorKernels& color_kernels();

extern const ColorKernels kColorKernelsPortable;
#if defined(__x86_64__)
extern const ColorKernels kColorKernelsAvx2;
extern const ColorKernels kColorKernelsAvx512;
#endif

}  // namespace spectrad
