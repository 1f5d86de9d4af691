#include "spectrad/api/detail/comparison_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "spectrad/error.h"

namespace spectrad::api::detail {
namespace {

void check_finite(const Report& j, const std::string& path, const std::string& what) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw Error(what + " holds a non-finite number at " + path);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) check_finite(it.value(), path + "." + it.key(), what);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], path + "[" + std::to_string(i) + "]", what);
}

}  // namespace

Report stats_json(const render::DeltaEStats& s) {
  return {{"mean", s.mean}, {"p95", s.p95}, {"max", s.max}, {"frac_gt_1", s.frac_gt_1}, {"frac_gt_2_3", s.frac_gt_2_3}};
}

Report group_rows(const render::Comparison& c, const char* key) {
  Report rows = Report::array();
  for (const auto& r : c.per_material) {
    Report x = stats_json(r.stats);
    x[key] = r.material;
    x["pixels"] = r.stats.pixels;
    x["delta_e2000_of_mean"] = r.delta_e2000_of_mean;
    if (c.noise) {
      x["delta_e2000_of_mean_se"] = r.se;
      x["delta_e2000_of_mean_ci95"] = Report::array({r.ci_low, r.ci_high});
      x["delta_e2000_of_mean_z"] = r.z;
      x["noise_share"] = r.noise_share;
    }
    rows.push_back(x);
  }
  return rows;
}

Report noise_json(const render::Comparison& c, const char* a, const char* b) {
  return {{a, stats_json(c.noise->spectral)},
          {b, stats_json(c.noise->rgb)},
          {"combined", stats_json(c.noise->combined)},
          {"share", c.noise->share}};
}

Report significance_json(const render::Significance& g) {
  return {{"alpha", g.alpha},
          {"frac_pixels_at_alpha", g.frac_at_alpha},
          {"fdr_q", g.fdr_q},
          {"p_threshold", g.p_threshold},
          {"significant_pixels", g.significant},
          {"frac_significant",
           static_cast<double>(g.significant) / static_cast<double>(std::max<std::size_t>(1, g.map.size()))}};
}

void require_finite(const Report& j, const std::string& what) { check_finite(j, "$", what); }

std::string digits9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace spectrad::api::detail
