#pragma once
// spectrad radiometry blackbody (Python: radiometry_blackbody): the exitance of a blackbody,
// sigma T^4 (Stefan-Boltzmann, sigma from h, c, k_B) and by integrating Planck's law (exact tails),
// Wien's peak, the luminous efficacy and the CIE 1931 chromaticity (radiometry/blackbody.h).
#include <optional>

#include "spectrad/api/job.h"

namespace spectrad::api {

struct BlackbodyRequest {
  double temperature_K = 0.0;  ///< required; finite, > 0
};

struct BlackbodyReport {
  double temperature_K = 0.0, exitance_W_m2 = 0.0, peak_nm = 0.0, luminous_efficacy_lm_W = 0.0;
  double in_band = 0.0, tail_below = 0.0, tail_above = 0.0;  ///< W m^-2: 100 nm - 100 um, and the tails
  /// CIE 1931 x, y; none where the visible emission underflows (below about 10 K), so the ratio
  /// is 0/0 in double precision.
  std::optional<double> x, y;
};

BlackbodyReport blackbody(const BlackbodyRequest& r);
Report to_json(const BlackbodyReport& r);

}  // namespace spectrad::api
