#pragma once
// The fuzz targets (issue 7). Each target is a function of the input bytes that must
// either accept them or throw spectrad::InputError; anything else -- a crash, a sanitizer
// report, a different exception, a hang -- is a finding.
//
// Built two ways from the same sources:
//   SPECTRAD_LIBFUZZER defined (cmake -DSPECTRAD_FUZZ=ON, clang): one libFuzzer binary per
//     target (fuzz_<name>), run by `make fuzz`.
//   otherwise: the corpus replay (fuzz_replay <name> <folder>), a ctest per target in every
//     build, so each input in tests/fuzz/corpus/<name>/ -- seeds and past crashes -- is
//     a regression test.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "spectrad/error.h"

namespace spectrad::fuzz {

using Body = void (*)(const std::uint8_t* data, std::size_t size);
bool register_target(const char* name, Body body);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The bytes in a scratch file of this process (for the readers that take a path).
inline std::string scratch_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("spectrad-fuzz-" + std::to_string(::getpid()) + ext)).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace spectrad::fuzz

#ifdef SPECTRAD_LIBFUZZER
#define SPECTRAD_FUZZ_EXPORT(name)                                                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    fuzz_body_##name(data, size);                                                     \
    return 0;                                                                         \
  }
#else
#define SPECTRAD_FUZZ_EXPORT(name) \
  [[maybe_unused]] static const bool fuzz_registered_##name = spectrad::fuzz::register_target(#name, fuzz_body_##name);
#endif

// Defines target `name`: the body runs the reader; InputError is the accepted rejection.
#define SPECTRAD_FUZZ_TARGET(name)                                           \
  static void fuzz_run_##name(const std::uint8_t* data, std::size_t size);   \
  static void fuzz_body_##name(const std::uint8_t* data, std::size_t size) { \
    try {                                                                    \
      fuzz_run_##name(data, size);                                           \
    } catch (const spectrad::InputError&) {                                  \
    }                                                                        \
  }                                                                          \
  SPECTRAD_FUZZ_EXPORT(name)                                                 \
  static void fuzz_run_##name(const std::uint8_t* data, std::size_t size)
