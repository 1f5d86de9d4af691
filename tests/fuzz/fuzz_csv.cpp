// Spectrum text files: the spectrad / colour-science CSV (spectrum/csv.h) and the two-column
// .spd; parse the same bytes as each, then evaluate every spectrum across its range.
#include <cmath>
#include <cstdlib>

#include "fuzz_common.h"
#include "spectrad/spectrum/csv.h"

namespace {
void check(const spectrad::Spectrum& s) {
  for (double nm = 300.0; nm <= 900.0; nm += 7.0)
    if (!std::isfinite(s(nm))) std::abort();  // a parsed spectrum must be finite everywhere
}
}  // namespace

SPECTRAD_FUZZ_TARGET(csv) {
  const auto text = spectrad::fuzz::as_text(data, size);
  try {
    for (const auto& s : spectrad::parse_spectra_csv(text, "fuzz.csv", spectrad::Extrapolation::Zero).spectra) check(s);
  } catch (const spectrad::InputError&) {
  }
  check(spectrad::parse_two_column_spd(text, "fuzz.spd", "fuzz", spectrad::Extrapolation::Clamp));
}
