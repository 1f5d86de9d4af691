#pragma once
// The instruction sets the hot kernels are compiled for, chosen at run time.
//
// One build runs on any x86-64 CPU: each kernel (color/detail/color_kernels.h) is compiled
// once per instruction set, in a translation unit of its own, and the path for the CPU it runs
// on is picked when the kernel is called (a table of function pointers per instruction set:
// the ABI and the public types do not change with it). The paths are
//   portable  the build's baseline (SSE2 on x86-64: 2 doubles per vector),
//   avx2      AVX2 (4 doubles per vector; Intel Haswell and AMD Zen onwards),
//   avx512    AVX-512 F + DQ (8 doubles per vector; Intel Skylake-SP, AMD Zen 4 onwards).
// Every path of a kernel computes the same IEEE-754 operations in the same order in each lane
// (no fused multiply-add: the build's -ffp-contract=off and none written), so the paths give
// the same bits: a result does not depend on the machine that computed it (the kernels' tests
// check it bit for bit).
//
// The environment variable SPECTRAD_SIMD (portable | avx2 | avx512) caps the path, as
// MKL_ENABLE_INSTRUCTIONS does for Intel's MKL: to reproduce a slower machine, or to measure
// one path against another. It is read once; a value that names no path is an InputError at
// the first kernel call, a path the CPU lacks falls back to the widest it has.
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/vocabulary.h"

namespace spectrad::simd {

enum class Isa { Portable, Avx2, Avx512 };

/// The vocabulary "simd": portable | avx2 | avx512.
const Vocabulary<Isa>& isa_names();
const char* to_string(Isa isa);
Isa parse_isa(std::string_view text, const std::string& field = "simd");

/// Doubles per vector register on the path.
int lanes(Isa isa);
/// True when this CPU and its operating system run the path (CPUID and the OS's saved
/// register state, as the compiler's __builtin_cpu_supports reads them) and the build has it.
bool supported(Isa isa);
/// The paths supported here, narrowest first (portable is always one).
std::vector<Isa> supported_isas();
/// The path the kernels take: the widest supported, capped by SPECTRAD_SIMD.
Isa active_isa();

/// std::invalid_argument naming `family` and the path when supported(isa) is false.
void require(Isa isa, const char* family);
/// A kernel family's table for `isa` among its per-path tables (avx2, avx512: null in a build
/// without them); require()s the path first.
template <class Table>
const Table& table_for(Isa isa, const char* family, const Table& portable, const Table* avx2, const Table* avx512) {
  require(isa, family);
  if (isa == Isa::Avx512 && avx512 != nullptr) return *avx512;
  if (isa == Isa::Avx2 && avx2 != nullptr) return *avx2;
  return portable;
}

}  // namespace spectrad::simd
