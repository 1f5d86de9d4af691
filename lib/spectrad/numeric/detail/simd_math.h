#pragma once
// Vectors of doubles and the elementary functions the kernels need, for one instruction set.
//
// Included only by the kernels' per-instruction-set translation units (numeric/simd.h), each of
// which defines, before including it,
//   SPECTRAD_SIMD_NS     a namespace of its own (portable, avx2, avx512): every inline function
//                        here is then a different function per instruction set, so the linker
//                        can never take the AVX-512 copy of one for the portable path;
//   SPECTRAD_SIMD_LANES  doubles per vector (2, 4, 8).
// Nothing from the C++ standard library is used here (its inline functions would be shared
// between the translation units): GCC/Clang vector extensions, compiler builtins and the
// x86 intrinsics only.
//
// Each lane computes the same IEEE-754 operations in the same order whatever the width (no
// fused multiply-add), so a function gives the same bits on every path. The functions are
// accurate to a few units in the last place (ulp) on the domains stated, derived in the comments
// and checked against the C library's long double functions in tests/numeric/simd_test.cpp:
// exp <= 2 ulp, sin and cos of degrees <= 2, atan2 <= 3, cbrt <= 1.5 (the largest errors seen
// over 2e6 arguments each: 1.20, 1.61, 1.99 and 0.94 ulp).
#if !defined(SPECTRAD_SIMD_NS) || !defined(SPECTRAD_SIMD_LANES)
#error "define SPECTRAD_SIMD_NS and SPECTRAD_SIMD_LANES before including simd_math.h"
#endif

#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace spectrad::simd::SPECTRAD_SIMD_NS {

inline constexpr int kLanes = SPECTRAD_SIMD_LANES;
using i64 = long long;
typedef double vd __attribute__((vector_size(8 * kLanes)));
typedef i64 vi __attribute__((vector_size(8 * kLanes)));

inline constexpr double kPi = 3.14159265358979323846264338327950288;
inline constexpr double kDegree = kPi / 180.0;

// ---- lanes ------------------------------------------------------------------------------
/// x in every lane (x - 0 keeps the sign of -0, where 0 + x would not).
inline vd splat(double x) { return x - vd{}; }
inline vi splat_i(i64 x) { return x - vi{}; }
inline vi bits(vd x) { return __builtin_bit_cast(vi, x); }
inline vd from_bits(vi x) { return __builtin_bit_cast(vd, x); }
/// Masks: all ones in the lanes where the comparison holds.
inline vi lt(vd a, vd b) { return __builtin_bit_cast(vi, a < b); }
inline vi le(vd a, vd b) { return __builtin_bit_cast(vi, a <= b); }
inline vi gt(vd a, vd b) { return __builtin_bit_cast(vi, a > b); }
inline vi eq(vd a, vd b) { return __builtin_bit_cast(vi, a == b); }
inline vi ne(vd a, vd b) { return __builtin_bit_cast(vi, a != b); }
/// m ? a : b lane by lane.
inline vd select(vi m, vd a, vd b) { return from_bits((m & bits(a)) | (~m & bits(b))); }
inline vi select_i(vi m, vi a, vi b) { return (m & a) | (~m & b); }
inline bool any(vi m) {
  i64 r = 0;
  for (int j = 0; j < kLanes; ++j) r |= m[j];
  return r != 0;
}
inline vd abs(vd x) { return from_bits(bits(x) & splat_i(0x7fffffffffffffffLL)); }
/// The sign bit of s on the magnitude of m.
inline vd copysign(vd m, vd s) {
  const vi sign = splat_i(static_cast<i64>(0x8000000000000000ULL));
  return from_bits((bits(m) & ~sign) | (bits(s) & sign));
}
inline vd min(vd a, vd b) { return select(lt(b, a), b, a); }
inline vd max(vd a, vd b) { return select(gt(b, a), b, a); }
/// x rounded to the nearest integer (ties to even), for |x| < 2^51: adding and taking away
/// 1.5 * 2^52 leaves no fraction bits (round-to-nearest mode; no contraction can merge the two).
inline vd round(vd x) {
  const vd magic = splat(6755399441055744.0);  // 1.5 * 2^52
  return (x + magic) - magic;
}
/// The integer value of a lane holding an integer-valued double, |x| < 2^51 (the same trick:
/// the low bits of x + 1.5 * 2^52 are the two's complement of x).
inline vi to_int(vd x) { return bits(x + splat(6755399441055744.0)) - bits(splat(6755399441055744.0)); }
/// 2^k for integer k in [-1022, 1023] (the exponent field written directly).
inline vd pow2(vi k) { return from_bits((k + splat_i(1023)) << 52); }

inline vd sqrt(vd x) {
#if defined(__AVX512F__) && SPECTRAD_SIMD_LANES == 8
  // The masked form with every lane selected: GCC 12 reports _mm512_sqrt_pd's undefined
  // pass-through operand as uninitialized wherever it is inlined.
  return _mm512_mask_sqrt_pd(x, static_cast<__mmask8>(0xff), x);
#elif defined(__AVX__) && SPECTRAD_SIMD_LANES == 4
  return _mm256_sqrt_pd(x);
#elif defined(__SSE2__) && SPECTRAD_SIMD_LANES == 2
  return _mm_sqrt_pd(x);
#else
  vd r;
  for (int j = 0; j < kLanes; ++j) r[j] = __builtin_sqrt(x[j]);
  return r;
#endif
}

inline vd load(const double* p) {
  vd v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, vd v) { __builtin_memcpy(p, &v, sizeof v); }

// ---- polynomials ---------------------------------------------------------------------------
/// c[0] + c[1] x + ... + c[N-1] x^(N-1), by Horner's rule.
template <int N>
inline vd horner(vd x, const double (&c)[N]) {
  vd p = splat(c[N - 1]);
  for (int k = N - 2; k >= 0; --k) p = p * x + c[k];
  return p;
}

/// Taylor coefficients as doubles: 1/k!, (-1)^k/(2k+1)!, ... (each rounded once from the
/// exact rational; constexpr, so no library call).
struct Coefficients {
  double exp[14];   ///< 1/k!, k = 0..13
  double sin[8];    ///< (-1)^k / (2k+1)!, k = 1..8 (x^3 .. x^17; the x term is added apart)
  double cos[10];   ///< (-1)^k / (2k)!, k = 0..9   (x^0 .. x^18)
  double atan[10];  ///< (-1)^k / (2k+1), k = 1..10 (x^3 .. x^21; the x term is added apart)
};
inline constexpr Coefficients make_coefficients() {
  Coefficients c{};
  long double f = 1.0L;  // k!, exact up to 20! in a 64-bit mantissa
  for (int k = 0; k < 20; ++k) {
    if (k > 0) f *= k;
    const long double inv = 1.0L / f;
    const long double s = (k / 2) % 2 == 0 ? inv : -inv;
    if (k < 14) c.exp[k] = static_cast<double>(inv);
    if (k % 2 == 1 && k > 1 && k <= 17) c.sin[k / 2 - 1] = static_cast<double>(s);
    if (k % 2 == 0 && k / 2 < 10) c.cos[k / 2] = static_cast<double>(s);
  }
  for (int k = 1; k <= 10; ++k) c.atan[k - 1] = (k % 2 == 0 ? 1.0 : -1.0) / (2.0 * k + 1.0);
  return c;
}
inline constexpr Coefficients kCoef = make_coefficients();

// ---- elementary functions ------------------------------------------------------------------
/// e^x for x in [-708, 709] (outside: not a number the kernels feed it).
/// x = k ln 2 + r with k = round(x / ln 2) and |r| <= ln 2 / 2 (Cody & Waite 1980: ln 2 split
/// into a 32-bit head, so k * head is exact for |k| < 2^21, and a tail), then e^r by its Taylor
/// series to r^13 (truncation < |r|^14 / 14! = 4.1e-18 relative) and 2^k written into the
/// exponent. Error: about 2 ulp (the series' rounding and the reduction's).
inline vd exp(vd x) {
  constexpr long double kLn2 = 0.693147180559945309417232121458176568L;  // ln 2 (the long double's 64 bits)
  constexpr double kLn2Hi = static_cast<double>(static_cast<i64>(kLn2 * 4294967296.0L)) / 4294967296.0;
  constexpr double kLn2Lo = static_cast<double>(kLn2 - static_cast<long double>(kLn2Hi));
  constexpr double kInvLn2 = static_cast<double>(1.0L / kLn2);
  const vd k = round(x * kInvLn2);
  const vd r = (x - k * kLn2Hi) - k * kLn2Lo;
  return horner(r, kCoef.exp) * pow2(to_int(k));
}

/// sin and cos of d degrees, |d| < 2^40: d = 90 q + e with q = round(d / 90), so |e| <= 45
/// (the subtraction's error is at most half an ulp of d), then x = e pi/180 (|x| <= pi/4) in
/// the Taylor series of sin to x^17 and of cos to x^18 (truncation < 0.79^19/19! = 1e-19 and
/// 0.79^20/20! = 4e-21), and the quadrant q mod 4 swaps and negates them. Error: about 1 ulp
/// of the result plus the reduction's half ulp of d (in degrees).
struct SinCos {
  vd sin, cos;
};
inline SinCos sincos_deg(vd d) {
  const vd q = round(d * (1.0 / 90.0));
  const vd x = (d - q * 90.0) * kDegree;
  const vd x2 = x * x;
  const vd s = x + x * (x2 * horner(x2, kCoef.sin));
  const vd c = horner(x2, kCoef.cos);
  const vi n = to_int(q) & splat_i(3);
  const vi swap = ~((n & splat_i(1)) - splat_i(1));                         // q odd
  const vi neg_s = ~(((n >> 1) & splat_i(1)) - splat_i(1));                 // q = 2, 3
  const vi neg_c = ~((((n + splat_i(1)) >> 1) & splat_i(1)) - splat_i(1));  // q = 1, 2
  const vd ss = select(swap, c, s), cc = select(swap, s, c);
  return {select(neg_s, -ss, ss), select(neg_c, -cc, cc)};
}
inline vd sin_deg(vd d) { return sincos_deg(d).sin; }

/// atan2(y, x) in radians, (-pi, pi], with atan2's signs of zero (C 7.12.4.4); atan2(0, 0) is
/// 0 or +-pi by the signs, as C's. t = min(|x|, |y|) / max(|x|, |y|) in [0, 1] is moved to
/// |u| <= tan(pi/16) = 0.199 by atan t = atan c + atan((t - c) / (1 + t c)) with c = 0,
/// tan(pi/8) or 1 (the subtractions are exact where they cancel, by Sterbenz's lemma), and
/// atan u is its series to u^21 (truncation < 0.199^23/23 = 3e-18, relative < 1.6e-17).
/// Error: about 2 ulp of the result (atan c is the library's value, computed by the compiler).
inline vd atan2(vd y, vd x) {
  const double kT1 = __builtin_tan(kPi / 16.0), kT3 = __builtin_tan(3.0 * kPi / 16.0);
  const double kC = __builtin_tan(kPi / 8.0), kAtanC = __builtin_atan(kC);
  const vd ax = abs(x), ay = abs(y);
  const vi steep = gt(ay, ax);
  const vd num = select(steep, ax, ay), den = select(steep, ay, ax);
  const vd t = select(eq(den, vd{}), vd{}, num / den);
  const vi mid = gt(t, splat(kT1)), high = gt(t, splat(kT3));
  const vd c = select(high, splat(1.0), select(mid, splat(kC), vd{}));
  const vd base = select(high, splat(kPi / 4.0), select(mid, splat(kAtanC), vd{}));
  const vd u = select(mid, (t - c) / (1.0 + t * c), t);
  const vd u2 = u * u;
  vd a = base + (u + u * (u2 * horner(u2, kCoef.atan)));
  a = select(steep, kPi / 2.0 - a, a);
  a = select(bits(x) >> 63, kPi - a, a);  // x negative (its sign bit, set for -0 too)
  return copysign(a, y);
}

/// An integer lane as a double, |k| < 2^51 (to_int's inverse).
inline vd to_double(vi k) { return from_bits(k + bits(splat(6755399441055744.0))) - 6755399441055744.0; }

/// The cube root of x for finite normal x > 0 (+inf gives +inf; other lanes get a value the
/// caller must select away: CIELAB's f takes the root only above (6/29)^3). x = m 2^(3q + r)
/// with m in [1, 2) and r in {-1, 0, 1}; y0 = p(m) 2^(r/3) with p the quadratic through
/// (1, 1), (1.5, cbrt 1.5), (2, cbrt 2) (relative error < (10/27)/6 * 0.048 = 3e-3, from its
/// third derivative), then three Newton steps y <- y - (y^3 - a) / (3 y^2) on a = m 2^r (the
/// error about squares at each: 1e-5, 1e-10, then the rounding's), times 2^q. Error: about
/// 1 ulp.
inline vd cbrt(vd x) {
  const double k15 = __builtin_cbrt(1.5), k2 = __builtin_cbrt(2.0);
  // The quadratic through the three points in Newton's form: 1 + (m - 1) (d1 + (m - 1.5) d2).
  const double d1 = (k15 - 1.0) / 0.5, d2 = ((k2 - k15) / 0.5 - d1) / 1.0;
  const vi b = bits(x);
  const vd e = to_double(((b >> 52) & splat_i(0x7ff)) - splat_i(1023));
  const vd q = round(e * (1.0 / 3.0));
  const vd r = e - 3.0 * q;  // -1, 0 or 1
  const vd m = from_bits((b & splat_i(0x000fffffffffffffLL)) | splat_i(0x3ff0000000000000LL));
  const vd a = select(lt(r, vd{}), m * 0.5, select(gt(r, vd{}), m * 2.0, m));
  const vd mm = m - 1.0;
  vd y = (1.0 + mm * (d1 + (m - 1.5) * d2)) *
         select(lt(r, vd{}), splat(1.0 / k2), select(gt(r, vd{}), splat(k2), splat(1.0)));
  for (int i = 0; i < 3; ++i) y = y - (y * y * y - a) / (3.0 * (y * y));
  const vd out = y * pow2(to_int(q));
  return select(eq(x, splat(__builtin_inf())), x, out);
}

}  // namespace spectrad::simd::SPECTRAD_SIMD_NS
