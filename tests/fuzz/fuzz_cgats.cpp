// CGATS tables (spectrum/cgats.h).
#include "fuzz_common.h"
#include "spectrad/spectrum/cgats.h"

SPECTRAD_FUZZ_TARGET(cgats) { (void)spectrad::parse_cgats(spectrad::fuzz::as_text(data, size), "fuzz.cgats"); }
