#pragma once
// The colour kernels for one instruction set (color_kernels.h): included by
// color/color_kernels_<isa>.cpp after it defines SPECTRAD_SIMD_NS and SPECTRAD_SIMD_LANES
// (numeric/detail/simd_math.h). Lanes run across pairs (or rows): vector j holds pairs
// i .. i + lanes - 1, the last vector of a batch is filled up with copies of its last pair
// and only the real ones are stored.
#include "spectrad/color/detail/color_kernels.h"
#include "spectrad/numeric/detail/simd_math.h"

namespace spectrad::simd::SPECTRAD_SIMD_NS {

/// Component c of rows i .. i + kLanes - 1 (stride s), rows past `last` repeating row `last`.
inline vd gather(const double* p, std::size_t s, std::size_t i, std::size_t last, int c) {
  vd v;
  for (int j = 0; j < kLanes; ++j) {
    const std::size_t r = i + static_cast<std::size_t>(j) <= last ? i + static_cast<std::size_t>(j) : last;
    v[j] = p[r * s + static_cast<std::size_t>(c)];
  }
  return v;
}
inline void scatter(double* p, std::size_t s, std::size_t i, std::size_t n, int c, vd v) {
  for (int j = 0; j < kLanes && i + static_cast<std::size_t>(j) < n; ++j)
    p[(i + static_cast<std::size_t>(j)) * s + static_cast<std::size_t>(c)] = v[j];
}
inline vi finite(vd x) { return eq(x - x, vd{}); }

inline vd pow7(vd x) {
  const vd x2 = x * x, x4 = x2 * x2;
  return x4 * x2 * x;
}

/// The hue angle h' of (a', b') in degrees, [0, 360); 0 for a' = b' = 0 (Sharma et al. eq. 7).
inline vd hue_deg(vd b, vd a) {
  const vd h = atan2(b, a) / kDegree;
  const vd h360 = select(lt(h, vd{}), h + 360.0, h);
  return select(eq(a, vd{}) & eq(b, vd{}), vd{}, h360);
}

/// One vector of CIEDE2000 differences; the operations and their order are delta_e_2000's
/// (color/delta_e.cpp), with this header's elementary functions for the C library's.
inline vd ciede2000(vd L1, vd A1, vd B1, vd L2, vd A2, vd B2, const double* k) {
  constexpr double k25_7 = 6103515625.0;  // 25^7
  const double cos30 = __builtin_cos(30.0 * kDegree), sin30 = __builtin_sin(30.0 * kDegree);
  const double cos6 = __builtin_cos(6.0 * kDegree), sin6 = __builtin_sin(6.0 * kDegree);
  const double cos63 = __builtin_cos(63.0 * kDegree), sin63 = __builtin_sin(63.0 * kDegree);
  const vd C1ab = sqrt(A1 * A1 + B1 * B1), C2ab = sqrt(A2 * A2 + B2 * B2);
  const vd Cbar = 0.5 * (C1ab + C2ab);
  const vd Cbar7 = pow7(Cbar);
  const vd G = 0.5 * (1.0 - sqrt(Cbar7 / (Cbar7 + k25_7)));
  const vd a1 = (1.0 + G) * A1, a2 = (1.0 + G) * A2;
  const vd C1 = sqrt(a1 * a1 + B1 * B1), C2 = sqrt(a2 * a2 + B2 * B2);
  const vd h1 = hue_deg(B1, a1), h2 = hue_deg(B2, a2);

  const vd dL = L2 - L1, dC = C2 - C1;
  const vd prod = C1 * C2;
  const vi chromatic = ne(prod, vd{});
  const vd d = h2 - h1, cross = a1 * B2 - a2 * B1;
  // |h2' - h1'| <= 180, with the tie decided by the cross product's sign (delta_e.cpp's
  // hues_within_180).
  const vi near_tie = lt(abs(abs(d) - 180.0), splat(1e-9));
  const vi by_cross = select_i(le(vd{}, d), le(vd{}, cross), le(cross, vd{}));
  const vi within = select_i(near_tie, by_cross, le(abs(d), splat(180.0)));
  vd dh = select(within, d, select(gt(d, vd{}), d - 360.0, d + 360.0));
  dh = select(chromatic, dh, vd{});
  const vd dH = 2.0 * sqrt(prod) * sin_deg(0.5 * dh);

  const vd Lbar = 0.5 * (L1 + L2), Cb = 0.5 * (C1 + C2);
  const vd hsum = h1 + h2;
  const vd hwrap = select(lt(hsum, splat(360.0)), 0.5 * (hsum + 360.0), 0.5 * (hsum - 360.0));
  const vd hmean = select(within, hsum * 0.5, hwrap);
  const vd hbar = select(chromatic, hmean, hsum);

  const SinCos cs = sincos_deg(hbar);
  const vd c = cs.cos, s = cs.sin;
  const vd c2h = 2.0 * c * c - 1.0, s2h = 2.0 * s * c;
  const vd c3h = c * (4.0 * c * c - 3.0), s3h = s * (3.0 - 4.0 * s * s);
  const vd c4h = 2.0 * c2h * c2h - 1.0, s4h = 2.0 * s2h * c2h;
  const vd T = 1.0 - 0.17 * (c * cos30 + s * sin30) + 0.24 * c2h + 0.32 * (c3h * cos6 - s3h * sin6) -
               0.20 * (c4h * cos63 + s4h * sin63);
  const vd dtheta = 30.0 * exp(-((hbar - 275.0) / 25.0) * ((hbar - 275.0) / 25.0));
  const vd Cb7 = pow7(Cb);
  const vd RC = 2.0 * sqrt(Cb7 / (Cb7 + k25_7));
  const vd L50 = (Lbar - 50.0) * (Lbar - 50.0);
  const vd SL = 1.0 + 0.015 * L50 / sqrt(20.0 + L50);
  const vd SC = 1.0 + 0.045 * Cb, SH = 1.0 + 0.015 * Cb * T;
  const vd RT = -sin_deg(2.0 * dtheta) * RC;
  const vd tL = dL / (k[0] * SL), tC = dC / (k[1] * SC), tH = dH / (k[2] * SH);
  return sqrt(tL * tL + tC * tC + tH * tH + RT * tC * tH);
}

inline std::size_t delta_e_2000(const double* lab1, std::size_t s1, const double* lab2, std::size_t s2, std::size_t n,
                                double* out, const double* k) {
  if (n == 0) return 0;
  const std::size_t last = n - 1;
  for (std::size_t i = 0; i < n; i += kLanes) {
    const vd L1 = gather(lab1, s1, i, last, 0), A1 = gather(lab1, s1, i, last, 1), B1 = gather(lab1, s1, i, last, 2);
    const vd L2 = gather(lab2, s2, i, last, 0), A2 = gather(lab2, s2, i, last, 1), B2 = gather(lab2, s2, i, last, 2);
    const vi ok = finite(L1 + A1 + B1 + L2 + A2 + B2);
    if (any(~ok))
      for (int j = 0; j < kLanes; ++j)
        if (ok[j] == 0) return i + static_cast<std::size_t>(j);
    scatter(out, 1, i, n, 0, ciede2000(L1, A1, B1, L2, A2, B2, k));
  }
  return n;
}

/// CIELAB's f(t) (CIE 15:2004 eq. 8.4), as coordinates.cpp's lab_f.
inline vd lab_f(vd t) {
  constexpr double kDelta = 6.0 / 29.0;
  return select(gt(t, splat(kDelta * kDelta * kDelta)), cbrt(t), t / (3.0 * kDelta * kDelta) + 4.0 / 29.0);
}

inline void lab(const double* xyz, std::size_t n, const double* w, double* out) {
  if (n == 0) return;
  for (std::size_t i = 0; i < n; i += kLanes) {
    const vd fx = lab_f(gather(xyz, 3, i, n - 1, 0) / w[0]);
    const vd fy = lab_f(gather(xyz, 3, i, n - 1, 1) / w[1]);
    const vd fz = lab_f(gather(xyz, 3, i, n - 1, 2) / w[2]);
    scatter(out, 3, i, n, 0, 116.0 * fy - 16.0);
    scatter(out, 3, i, n, 1, 500.0 * (fx - fy));
    scatter(out, 3, i, n, 2, 200.0 * (fy - fz));
  }
}

inline void luv(const double* xyz, std::size_t n, const double* w, double* out) {
  if (n == 0) return;
  const double dw = w[0] + 15.0 * w[1] + 3.0 * w[2];
  const double uw = 4.0 * w[0] / dw, vw = 9.0 * w[1] / dw;  // to_uv1976 of the white
  for (std::size_t i = 0; i < n; i += kLanes) {
    const vd X = gather(xyz, 3, i, n - 1, 0), Y = gather(xyz, 3, i, n - 1, 1), Z = gather(xyz, 3, i, n - 1, 2);
    const vd L = 116.0 * lab_f(Y / w[1]) - 16.0;
    const vd d = X + 15.0 * Y + 3.0 * Z;
    const vi black = eq(d, vd{});  // u* = v* = 0 (to_Luv)
    const vd u = 13.0 * L * (4.0 * X / d - uw), v = 13.0 * L * (9.0 * Y / d - vw);
    scatter(out, 3, i, n, 0, L);
    scatter(out, 3, i, n, 1, select(black, vd{}, u));
    scatter(out, 3, i, n, 2, select(black, vd{}, v));
  }
}

inline void dot3(const double* w, std::size_t L, const double* v, double* out) {
  constexpr int kSums = 8;  // partial sums per row, whatever the width
  constexpr int kVectors = kSums / kLanes;
  const double* wr[3] = {w, w + L, w + 2 * L};
  vd acc[3][kVectors] = {};
  std::size_t k = 0;
  for (; k + kSums <= L; k += kSums) {
    // Unrolled, so the accumulators stay in registers.
#pragma GCC unroll 8
    for (int j = 0; j < kVectors; ++j) {
      const vd x = load(v + k + static_cast<std::size_t>(j * kLanes));
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) acc[c][j] += x * load(wr[c] + k + static_cast<std::size_t>(j * kLanes));
    }
  }
  for (int c = 0; c < 3; ++c) {
    double s[kSums];
    for (int j = 0; j < kVectors; ++j) store(s + static_cast<std::size_t>(j * kLanes), acc[c][j]);
    for (int h = kSums / 2; h >= 1; h /= 2)  // pairwise: s[j] += s[j + h]
      for (int j = 0; j < h; ++j) s[j] += s[j + h];
    double sum = s[0];
    for (std::size_t t = k; t < L; ++t) sum += v[t] * wr[c][t];
    out[c] = sum;
  }
}

/// The table of this instruction set's kernels.
constexpr ColorKernels color_kernel_table() { return {&delta_e_2000, &lab, &luv, &dot3}; }

}  // namespace spectrad::simd::SPECTRAD_SIMD_NS
