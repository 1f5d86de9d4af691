#pragma once
// The Fresnel kernels for one instruction set (fresnel_kernels.h), included by
// optics/fresnel_kernels_<isa>.cpp after it defines SPECTRAD_SIMD_NS and SPECTRAD_SIMD_LANES.
#include "spectrad/numeric/detail/simd_math.h"
#include "spectrad/optics/detail/fresnel_kernels.h"

namespace spectrad::simd::SPECTRAD_SIMD_NS {

/// Lanes j .. j + kLanes - 1 of p, those past `last` repeating p[last].
inline vd lanes_of(const double* p, std::size_t j, std::size_t last) {
  vd v;
  for (int l = 0; l < kLanes; ++l) {
    const std::size_t i = j + static_cast<std::size_t>(l);
    v[l] = p[i <= last ? i : last];
  }
  return v;
}

/// fresnel_conductor_reflectance (optics/fresnel.h) lane by lane, operation by operation:
/// std::max(0, x) is (0 < x ? x : 0) and std::min(1, x) is (x < 1 ? x : 1), NaN included.
inline void conductor_reflectance(double cos_i, const double* eta, const double* kappa, std::size_t n, double* out) {
  if (n == 0) return;
  const double c2 = cos_i * cos_i, s2 = 1.0 - c2;
  for (std::size_t j = 0; j < n; j += kLanes) {
    const vd e = lanes_of(eta, j, n - 1), k = lanes_of(kappa, j, n - 1);
    const vd t = e * e - k * k - s2;
    const vd A = sqrt(t * t + 4.0 * e * e * k * k);
    const vd h = 0.5 * (A + t);
    const vd a = sqrt(select(lt(vd{}, h), h, vd{}));
    const vd ac2 = 2.0 * a * cos_i;
    const vd ds = A + ac2 + c2;
    const vd rs = (A - ac2 + c2) / ds;
    const vd ps = A * c2 + s2 * s2, pa = ac2 * s2;
    const vd rp = select(gt(ps + pa, vd{}), rs * (ps - pa) / (ps + pa), rs);
    const vd r = 0.5 * (rs + rp);
    const vd clamped = select(lt(r, splat(1.0)), r, splat(1.0));
    const vd res = select(gt(ds, vd{}), clamped, splat(1.0));  // grazing on an index-1 medium: R = 1
    for (int l = 0; l < kLanes && j + static_cast<std::size_t>(l) < n; ++l)
      out[j + static_cast<std::size_t>(l)] = res[l];
  }
}

constexpr FresnelKernels fresnel_kernel_table() { return {&conductor_reflectance}; }

}  // namespace spectrad::simd::SPECTRAD_SIMD_NS
