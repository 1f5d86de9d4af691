#pragma once
// `spectrad bench`'s kernel rows per instruction-set path (numeric/simd.h): each vectorised
// kernel's rate on each path this machine runs, against the path's arithmetic bound measured
// here and now by the probes of numeric/detail/simd_probe.h (multiply-add, division and
// square-root rates), not taken from a datasheet.
//
// A kernel's bound is the rate at which its busiest resource would finish it alone:
//   bound = 1 / max(flops / F, divisions / D, square_roots / S)   [items per second]
// with F the probed multiply-and-add rate [flops/s], D and S the probed division and square-root
// rates [per s]; its operation counts are counted from the kernel's source
// (color/detail/color_kernels_impl.h) and listed with the row. Loads are left out: on the
// machine of this project (AMD Zen 4: 3 loads per cycle, 2 when 512-bit, against 4
// floating-point pipes) the densest kernel, spectrum -> XYZ with 4 loads per 6 flops, meets
// the flop bound first.
#include <string>
#include <vector>

#include "spectrad/numeric/simd.h"

namespace spectrad::perf {

struct SimdPeak {
  simd::Isa isa = simd::Isa::Portable;
  double flops_per_s = 0, divisions_per_s = 0, square_roots_per_s = 0;
};

struct SimdKernelRow {
  std::string name;  ///< spectrum_to_xyz_471, delta_e2000, lab, luv, fresnel_conductor_8wl
  simd::Isa isa = simd::Isa::Portable;
  double per_s = 0;                                   ///< items (spectra, pairs, rows) per second on one thread
  double flops = 0, divisions = 0, square_roots = 0;  ///< per item
  double bound_per_s = 0, fraction_of_bound = 0;
  std::string limit;  ///< the resource of the bound: "flops", "divisions" or "square roots"
};

struct SimdBench {
  std::vector<SimdPeak> peaks;
  std::vector<SimdKernelRow> rows;
};

/// Every supported path (the SPECTRAD_SIMD cap does not apply: each is called directly), one
/// thread, each measurement repeated until `min_time_s` has passed.
SimdBench run_simd_bench(double min_time_s = 0.2);

}  // namespace spectrad::perf
