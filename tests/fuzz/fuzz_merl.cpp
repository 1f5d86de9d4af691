// MERL binary BRDFs (brdf/merl.h).
#include "fuzz_common.h"
#include "spectrad/brdf/merl.h"

SPECTRAD_FUZZ_TARGET(merl) {
  const std::string path = spectrad::fuzz::scratch_file(data, size, ".binary");
  (void)spectrad::brdf::read_merl(path);
}
