#pragma once
// The report pieces of a Delta E 2000 comparison that the render and compare jobs share
// (api/render_job.h, api/compare_job.h): statistics, the per-group table, the noise and the
// significance blocks, so that the two reports name and compute them alike.
#include <string>

#include "spectrad/api/job.h"
#include "spectrad/render/compare.h"

namespace spectrad::api::detail {

/// {mean, p95, max, frac_gt_1, frac_gt_2_3}.
Report stats_json(const render::DeltaEStats& s);

/// One row per group: {<key>: its name, pixels, the statistics, delta_e2000_of_mean, and with
/// noise delta_e2000_of_mean_se, delta_e2000_of_mean_ci95, delta_e2000_of_mean_z, noise_share}.
Report group_rows(const render::Comparison& c, const char* key);

/// {<a>: the first image's noise, <b>: the second's, combined, share} (comparison with noise).
Report noise_json(const render::Comparison& c, const char* a, const char* b);

/// {alpha, frac_pixels_at_alpha, fdr_q, p_threshold, significant_pixels, frac_significant}.
Report significance_json(const render::Significance& g);

/// Error naming the JSON path of a number in `j` that is not finite (no report holds a NaN).
void require_finite(const Report& j, const std::string& what);

/// A number with 9 significant digits (the EXR's attributes).
std::string digits9(double v);

}  // namespace spectrad::api::detail
