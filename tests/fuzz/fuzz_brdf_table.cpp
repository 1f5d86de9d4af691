// The spectral BRDF table (brdf/table.h): read, then evaluate once.
#include <cmath>
#include <cstdlib>

#include "fuzz_common.h"
#include "spectrad/brdf/table.h"

SPECTRAD_FUZZ_TARGET(brdf_table) {
  const std::string path = spectrad::fuzz::scratch_file(data, size, ".sbrdf");
  const auto f = spectrad::brdf::read_brdf_table(path);
  const spectrad::brdf::Vec3 wi(0.3, 0.1, 0.9), wo(-0.2, 0.4, 0.8);
  const auto v = f->eval(wi.normalized(), wo.normalized(), spectrad::SampledWavelengths::single(550.0));
  if (!std::isfinite(v[0]) || v[0] < 0.0) std::abort();
}
