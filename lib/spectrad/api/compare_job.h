#pragma once
// spectrad compare (Python: spectrad.compare(a=..., b=...)): the render's RGB-vs-spectral
// measurement for any two linear EXRs: the CIEDE2000 map against one white, its statistics, a
// per-region table and, given a second independent render of each side, the noise and the
// significance (render/compare.h). Writes <stem>.exr (deltaE2000, and deltaE2000Noise and
// significance with pairs), the PNG maps and <stem>-summary.json, the report.
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/color/types.h"

namespace spectrad::api {

struct CompareRequest {
  std::string a, b;                      ///< linear EXRs (a: the reference)
  std::string layer_a, layer_b;          ///< their layers ("": the only one, render/output.h)
  std::optional<std::string> a2, b2;     ///< independent second renders of each (both or neither)
  std::optional<std::string> white;      ///< the Lab white: an illuminant's name (its chromaticity)
  std::optional<XYZ> white_xyz;          ///< or absolute X, Y, Z (Y > 0)
  std::optional<double> white_y;         ///< the white's luminance (default: the 99th percentile of a's Y)
  int region_cols = 4, region_rows = 4;  ///< the per-region table's grid, each in [1, 64]
  int pool = 2;                          ///< with pairs: the covariance window's half-width [pixels], 1-16
  std::optional<std::string> output;     ///< the EXR (default <a>-vs-<b>.exr)
  bool force = false, png = true;
  double delta_e_scale = 0.0;  ///< the maps' full scale (0: the fixed default, 10)
};

/// Compares, writes the outputs (each atomically; none is replaced without `force`, checked
/// before any work) and returns the report: a, b, layer_a, layer_b, width, height, white {XYZ,
/// source}, delta_e2000, per_region, and with pairs noise_delta_e2000 {a, b, combined, share} and
/// significance (with pooled_window); outputs.
Report compare(const CompareRequest& q);

/// The typed request from bound arguments (InputError naming the parameter).
CompareRequest compare_request(const Bound& b);

}  // namespace spectrad::api
