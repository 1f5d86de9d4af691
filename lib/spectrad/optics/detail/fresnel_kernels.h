#pragma once
// Fresnel factors of a whole set of wavelengths at once, one table per instruction set
// (numeric/simd.h): the conductor Fresnel of a BRDF evaluation (brdf/fresnel.cpp) with lanes
// across the wavelengths, so that 8 hero wavelengths are one AVX-512 vector. Each lane performs
// fresnel_conductor_reflectance's operations in its order (optics/fresnel.h), so every path
// gives that function's bits (tests/optics/fresnel_kernels_test.cpp).
#include <cstddef>

// The instruction-set enum of numeric/simd.h, declared only: the per-path translation units that
// include this header see no standard-library code (numeric/detail/simd_math.h).
namespace spectrad::simd {
enum class Isa;
}

namespace spectrad {

struct FresnelKernels {
  /// out[j] = fresnel_conductor_reflectance(cos_i, eta[j], kappa[j]) for j < n.
  void (*conductor_reflectance)(double cos_i, const double* eta, const double* kappa, std::size_t n, double* out);
};

/// The kernels of one path (std::invalid_argument when this machine or build lacks it).
const FresnelKernels& fresnel_kernels(simd::Isa isa);
/// The kernels of simd::active_isa().
const FresnelKernels& fresnel_kernels();

extern const FresnelKernels kFresnelKernelsPortable;
#if defined(__x86_64__)
extern const FresnelKernels kFresnelKernelsAvx2;
extern const FresnelKernels kFresnelKernelsAvx512;
#endif

}  // namespace spectrad
