// CGATS tables (spectrum/cgats.h): parse, then read the spectral fields (SPEC_, SPECTRAL_NM,
// NM naming) into spectra and evaluate them across their range.
#include <cmath>
#include <cstdlib>

#include "fuzz_common.h"
#include "spectrad/spectrum/cgats.h"

SPECTRAD_FUZZ_TARGET(cgats) {
  const auto t = spectrad::parse_cgats(spectrad::fuzz::as_text(data, size), "fuzz.cgats");
  for (const auto& s : spectrad::cgats_spectra(t, spectrad::Extrapolation::Clamp, {}))
    for (double nm = 300.0; nm <= 900.0; nm += 7.0)
      if (!std::isfinite(s(nm))) std::abort();  // a parsed spectrum must be finite everywhere
}
