// The vector elementary functions of numeric/detail/simd_math.h against the C library's long
// double functions (a reference about 2^11 times finer than double), in ulp of the double
// result, over each function's domain in the kernels; and the run-time choice of path.
#define SPECTRAD_SIMD_NS test_portable
#define SPECTRAD_SIMD_LANES 2
#include "spectrad/numeric/detail/simd_math.h"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <random>

#include "spectrad/numeric/simd.h"

namespace v = spectrad::simd::test_portable;

namespace {

/// |got - want| in units of the last place of the double nearest to want.
double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  if (w == 0.0) return got == 0.0 ? 0.0 : HUGE_VAL;
  const double ulp = std::nextafter(std::abs(w), HUGE_VAL) - std::abs(w);
  return static_cast<double>(std::abs(static_cast<long double>(got) - want) / ulp);
}

/// The largest ulp error of f_vec against f_ref over `n` arguments drawn by `draw`.
template <class Draw, class FV, class FR>
double max_ulps(int n, Draw draw, FV f_vec, FR f_ref) {
  std::mt19937_64 g(20261224);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = draw(g);
    const double got = f_vec(v::splat(x))[1];  // lane 1: a lane other than the first
    worst = std::max(worst, ulps(got, f_ref(static_cast<long double>(x))));
  }
  return worst;
}

constexpr long double kDegL = 3.14159265358979323846264338327950288L / 180.0L;

}  // namespace

TEST_CASE("vector exp, sin/cos in degrees, atan2 and cbrt are within their stated ulp", "[numeric][simd]") {
  const int n = 200000;
  std::uniform_real_distribution<double> expo(-130.0, 0.0), deg(-360.0, 720.0), cube(-40.0, 40.0);
  // exp: CIEDE2000's exponent -((h - 275)/25)^2 lies in [-121, 0]; the reduction's bound covers
  // [-708, 709] (numeric/detail/simd_math.h).
  CHECK(max_ulps(
            n, [&](auto& g) { return expo(g); }, [](v::vd x) { return v::exp(x); },
            [](long double x) { return std::exp(x); }) <= 2.0);
  std::uniform_real_distribution<double> wide(-700.0, 700.0);
  CHECK(max_ulps(
            n, [&](auto& g) { return wide(g); }, [](v::vd x) { return v::exp(x); },
            [](long double x) { return std::exp(x); }) <= 2.0);
  // sin and cos of degrees: against sinl of the exact degree value (the kernels' arguments are
  // mean hues in [0, 360) and angles in [-90, 90]); near a zero of the function the error is
  // measured against the value's own ulp, so the bound is stated in absolute terms there too.
  double ws = 0.0, wc = 0.0, abs_err = 0.0;
  std::mt19937_64 rng(7);
  for (int i = 0; i < n; ++i) {
    const double d = deg(rng);
    const v::SinCos sc = v::sincos_deg(v::splat(d));
    const long double s = std::sin(d * kDegL), c = std::cos(d * kDegL);
    abs_err = std::max(abs_err, static_cast<double>(std::max(std::abs(sc.sin[0] - s), std::abs(sc.cos[0] - c))));
    if (std::abs(s) > 0.01L) ws = std::max(ws, ulps(sc.sin[0], s));
    if (std::abs(c) > 0.01L) wc = std::max(wc, ulps(sc.cos[0], c));
  }
  CHECK(ws <= 2.0);
  CHECK(wc <= 2.0);
  CHECK(abs_err <= 2.0 * DBL_EPSILON);
  // Exact quadrants: sin 180 = 0 and cos 90 = 0 come out as zeros, sin 90 = 1.
  CHECK(v::sincos_deg(v::splat(180.0)).sin[0] == 0.0);
  CHECK(v::sincos_deg(v::splat(90.0)).cos[0] == 0.0);
  CHECK(v::sincos_deg(v::splat(90.0)).sin[0] == 1.0);
  CHECK(v::sincos_deg(v::splat(-270.0)).sin[0] == 1.0);

  // atan2 over all four quadrants, magnitudes from 1e-6 to 1e3 (CIELAB's a', b').
  double wa = 0.0;
  std::uniform_real_distribution<double> u(-1.0, 1.0), e10(-6.0, 3.0);
  for (int i = 0; i < n; ++i) {
    const double y = u(rng) * std::pow(10.0, e10(rng)), x = u(rng) * std::pow(10.0, e10(rng));
    wa = std::max(wa, ulps(v::atan2(v::splat(y), v::splat(x))[1],
                           std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  CHECK(wa <= 3.0);
  // C's signs of zero and the axes (C 7.12.4.4).
  for (double y : {0.0, -0.0, 1.0, -1.0})
    for (double x : {0.0, -0.0, 2.0, -2.0}) CHECK(v::atan2(v::splat(y), v::splat(x))[0] == std::atan2(y, x));

  // cbrt over 2^-40 .. 2^40 (every remainder of the binary exponent mod 3; CIELAB's t = X / Xn
  // is above (6/29)^3 = 2^-6.8 where the root is taken).
  CHECK(max_ulps(
            n, [&](auto& g) { return std::pow(2.0, cube(g)); }, [](v::vd x) { return v::cbrt(x); },
            [](long double x) { return std::cbrt(x); }) <= 1.5);
  CHECK(v::cbrt(v::splat(8.0))[0] == 2.0);
  CHECK(v::cbrt(v::splat(HUGE_VAL))[0] == HUGE_VAL);
  CHECK(v::cbrt(v::splat(DBL_MAX))[0] == Approx(std::cbrt(DBL_MAX)).epsilon(1e-15));
}

TEST_CASE("the vector helpers: rounding, integer conversion and powers of two", "[numeric][simd]") {
  for (double x : {0.5, 1.5, 2.5, -0.5, -1.5, 3.4999, -7.6, 1e15 + 0.5})
    CHECK(v::round(v::splat(x))[0] == std::nearbyint(x));  // ties to even, as the FPU's default mode
  for (long long k : {-1022LL, -1LL, 0LL, 1LL, 1023LL}) {
    CHECK(v::pow2(v::splat_i(k))[1] == std::ldexp(1.0, static_cast<int>(k)));
    CHECK(v::to_int(v::splat(static_cast<double>(k)))[1] == k);
    CHECK(v::to_double(v::splat_i(k))[1] == static_cast<double>(k));
  }
  CHECK(std::signbit(v::splat(-0.0)[1]));
  CHECK(v::copysign(v::splat(2.0), v::splat(-0.0))[0] == -2.0);
}

TEST_CASE("the instruction-set paths: the portable one always, the active one supported", "[numeric][simd]") {
  using namespace spectrad::simd;
  const auto isas = supported_isas();
  REQUIRE_FALSE(isas.empty());
  CHECK(isas.front() == Isa::Portable);
  CHECK(supported(active_isa()));
  for (Isa i : isas) CHECK(parse_isa(to_string(i)) == i);
  CHECK(lanes(Isa::Portable) == 2);
  CHECK(lanes(Isa::Avx512) == 8);
  CHECK_THROWS_WITH(parse_isa("avx1024"), Catch::Contains("choose one of portable, avx2 or avx512"));
}
