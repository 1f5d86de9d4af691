// CSV spectra (spectrum/csv.h): parse, then evaluate every spectrum across its range.
#include <cmath>
#include <cstdlib>

#include "fuzz_common.h"
#include "spectrad/spectrum/csv.h"

SPECTRAD_FUZZ_TARGET(csv) {
  const auto t =
      spectrad::parse_spectra_csv(spectrad::fuzz::as_text(data, size), "fuzz.csv", spectrad::Extrapolation::Zero);
  for (const auto& s : t.spectra)
    for (double nm = 300.0; nm <= 900.0; nm += 7.0)
      if (!std::isfinite(s(nm))) std::abort();  // a parsed spectrum must be finite everywhere
}
