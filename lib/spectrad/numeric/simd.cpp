#include "spectrad/numeric/simd.h"

#include <cstdlib>

#include <stdexcept>

#include "spectrad/error.h"
#include "spectrad/numeric/detail/simd_probe.h"

namespace spectrad::simd {

const Vocabulary<Isa>& isa_names() {
  static constexpr Entry<Isa> kTerms[] = {
      {Isa::Portable,
       {"portable", "the build's baseline instruction set (SSE2 on x86-64): 2 doubles per vector", "sse2"}},
      {Isa::Avx2, {"avx2", "AVX2: 4 doubles per vector", ""}},
      {Isa::Avx512, {"avx512", "AVX-512 F and DQ: 8 doubles per vector", "avx-512"}},
  };
  static constexpr Vocabulary<Isa> kVocabulary("simd", "an instruction-set path",
                                               "the vector instruction sets the hot kernels are compiled for", kTerms);
  return kVocabulary;
}

const char* to_string(Isa isa) { return isa_names().name_of(isa); }

Isa parse_isa(std::string_view text, const std::string& field) { return isa_names().parse(text, "simd", field); }

int lanes(Isa isa) {
  switch (isa) {
    case Isa::Portable: return 2;
    case Isa::Avx2: return 4;
    case Isa::Avx512: return 8;
  }
  return 2;
}

bool supported(Isa isa) {
  switch (isa) {
    case Isa::Portable: return true;
#if defined(__x86_64__)
    case Isa::Avx2: return __builtin_cpu_supports("avx2");
    case Isa::Avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
    case Isa::Avx2:
    case Isa::Avx512: return false;
#endif
  }
  return false;
}

std::vector<Isa> supported_isas() {
  std::vector<Isa> out;
  for (const auto& e : isa_names().entries())
    if (supported(e.value)) out.push_back(e.value);
  return out;
}

namespace {
struct Choice {
  Isa isa = Isa::Portable;
  std::string error;  ///< why SPECTRAD_SIMD was refused ("" when it was not)
};

Choice choose() {
  Choice c;
  for (Isa i : supported_isas()) c.isa = i;
  const char* cap = std::getenv("SPECTRAD_SIMD");  // NOLINT(concurrency-mt-unsafe): read once, below
  if (cap == nullptr || *cap == '\0') return c;
  const auto* e = isa_names().find(cap);
  if (e == nullptr) {
    c.error = isa_names().refusal(cap);
    return c;
  }
  if (static_cast<int>(e->value) < static_cast<int>(c.isa)) c.isa = e->value;
  return c;
}
}  // namespace

void require(Isa isa, const char* family) {
  if (!supported(isa))
    throw std::invalid_argument(std::string(family) + ": this machine or build has no " + to_string(isa) + " path");
}

const Probe& probe(Isa isa) {
#if defined(__x86_64__)
  return table_for(isa, "simd::probe", kProbePortable, &kProbeAvx2, &kProbeAvx512);
#else
  return table_for<Probe>(isa, "simd::probe", kProbePortable, nullptr, nullptr);
#endif
}

Isa active_isa() {
  static const Choice c = choose();
  if (!c.error.empty()) throw InputError({"SPECTRAD_SIMD", 0, "SPECTRAD_SIMD"}, c.error);
  return c.isa;
}

}  // namespace spectrad::simd
