#include "spectrad/validate/simd_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "spectrad/color/detail/color_kernels.h"
#include "spectrad/numeric/detail/simd_probe.h"
#include "spectrad/optics/detail/fresnel_kernels.h"
#include "spectrad/optics/metals.h"

namespace spectrad::perf {
namespace {

using Clock = std::chrono::steady_clock;
volatile double g_keep = 0.0;  // where results go, so the work is not optimised away

/// Calls of f per second, in rounds of doubling length until min_time has passed.
template <class F>
double calls_per_second(F&& f, double min_time) {
  long n = 1;
  for (;;) {
    const auto t0 = Clock::now();
    for (long i = 0; i < n; ++i) f();
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (t >= min_time) return static_cast<double>(n) / t;
    n *= 2;
  }
}

// Operation counts per item, counted from color/detail/color_kernels_impl.h and the elementary
// functions of numeric/detail/simd_math.h (atan2 28 flops and 2 divisions, sin/cos of degrees
// 43 flops, exp 35 flops, the cube root 34 flops and 3 divisions).
struct Counts {
  double flops, divisions, square_roots;
};
constexpr Counts kDeltaE2000{336, 13, 9};
constexpr Counts kLab{111, 15, 0};
constexpr Counts kLuv{49, 7, 0};
constexpr std::size_t kSpectrum = 471;  // 360-830 nm at 1 nm
constexpr Counts kXyz{6.0 * kSpectrum, 0, 0};
// The conductor Fresnel of 8 wavelengths (optics/detail/fresnel_kernels_impl.h): 27 flops, 2
// divisions and 2 square roots per wavelength.
constexpr Counts kFresnel8{8 * 27, 8 * 2, 8 * 2};

SimdKernelRow row(const char* name, simd::Isa isa, double per_s, Counts c, const SimdPeak& p) {
  SimdKernelRow r{name, isa, per_s, c.flops, c.divisions, c.square_roots, 0, 0, "flops"};
  double t = c.flops / p.flops_per_s;  // seconds per item on the busiest resource
  if (c.divisions / p.divisions_per_s > t) t = c.divisions / p.divisions_per_s, r.limit = "divisions";
  if (c.square_roots / p.square_roots_per_s > t) t = c.square_roots / p.square_roots_per_s, r.limit = "square roots";
  r.bound_per_s = 1.0 / t;
  r.fraction_of_bound = per_s / r.bound_per_s;
  return r;
}

}  // namespace

SimdBench run_simd_bench(double min_time_s) {
  SimdBench out;
  // In-cache inputs: the bound is about arithmetic (256 spectra of 471 values: 0.96 MB, the L2
  // of a Zen 4 core; 4096 colours).
  constexpr std::size_t kPairs = 4096, kSpectra = 256;
  std::mt19937_64 g(32);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> lab1(3 * kPairs), lab2(3 * kPairs), xyz(3 * kPairs), res(3 * kPairs);
  for (std::size_t i = 0; i < kPairs; ++i) {
    lab1[3 * i] = 100.0 * u(g), lab1[3 * i + 1] = 256.0 * u(g) - 128.0, lab1[3 * i + 2] = 256.0 * u(g) - 128.0;
    for (int c = 0; c < 3; ++c) lab2[3 * i + c] = lab1[3 * i + c] + 2.0 * u(g) - 1.0;
    for (int c = 0; c < 3; ++c) xyz[3 * i + c] = 100.0 * u(g);
  }
  std::vector<double> w(3 * kSpectrum), spectra(kSpectra * kSpectrum);
  for (auto& x : w) x = u(g);
  for (auto& x : spectra) x = u(g);
  const double k[3] = {1.0, 1.0, 1.0}, white[3] = {95.047, 100.0, 108.883};
  // Gold's complex index at 8 wavelengths from 400 to 700 nm (the project's Rakic 1998 table).
  double eta8[8], kap8[8];
  const auto [n_au, k_au] = metal("Au").index_spectra();
  for (int j = 0; j < 8; ++j) eta8[j] = n_au(400.0 + 300.0 * j / 7.0), kap8[j] = k_au(400.0 + 300.0 * j / 7.0);
  constexpr long kProbeIterations = 4096;
  for (simd::Isa isa : simd::supported_isas()) {
    const simd::Probe& pr = simd::probe(isa);
    const double lanes = simd::lanes(isa), per_call = 8.0 * lanes * kProbeIterations;
    SimdPeak p{isa};
    p.flops_per_s =
        2.0 * per_call * calls_per_second([&] { g_keep = g_keep + pr.mul_add(kProbeIterations); }, min_time_s);
    p.divisions_per_s = per_call * calls_per_second([&] { g_keep = g_keep + pr.divide(kProbeIterations); }, min_time_s);
    p.square_roots_per_s =
        per_call * calls_per_second([&] { g_keep = g_keep + pr.square_root(kProbeIterations); }, min_time_s);
    out.peaks.push_back(p);
    const ColorKernels& kk = color_kernels(isa);
    // Items per second of `call`, which computes `items` results into res.
    auto measure = [&](const char* name, double items, Counts c, auto call) {
      const double per_s = items * calls_per_second(
                                       [&] {
                                         call();
                                         g_keep = g_keep + res[0];
                                       },
                                       min_time_s);
      out.rows.push_back(row(name, isa, per_s, c, p));
    };
    measure("spectrum_to_xyz_471", kSpectra, kXyz, [&] {
      for (std::size_t r = 0; r < kSpectra; ++r) kk.dot3(w.data(), kSpectrum, spectra.data() + r * kSpectrum, &res[0]);
    });
    measure("delta_e2000", kPairs, kDeltaE2000,
            [&] { kk.delta_e_2000(lab1.data(), 3, lab2.data(), 3, kPairs, res.data(), k); });
    measure("lab", kPairs, kLab, [&] { kk.lab(xyz.data(), kPairs, white, res.data()); });
    measure("luv", kPairs, kLuv, [&] { kk.luv(xyz.data(), kPairs, white, res.data()); });
    const FresnelKernels& fk = fresnel_kernels(isa);
    double c = 0.1;
    measure("fresnel_conductor_8wl", 1, kFresnel8, [&] {
      c = c > 0.9 ? 0.1 : c + 0.01;
      fk.conductor_reflectance(c, eta8, kap8, 8, res.data());
    });
  }
  return out;
}

}  // namespace spectrad::perf
