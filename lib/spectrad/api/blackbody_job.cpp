#include "spectrad/api/blackbody_job.h"

#include <cmath>

#include "spectrad/radiometry/blackbody.h"

namespace spectrad::api {
namespace {

constexpr const char* kJob = "radiometry blackbody";

const std::vector<ParamSpec>& blackbody_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec t = param("temperature_K", Kind::Number, "K", "temperature");
    t.range = Range::positive();
    t.required = true;
    return std::vector<ParamSpec>{t};
  }();
  return p;
}

}  // namespace

BlackbodyReport blackbody(const BlackbodyRequest& q) {
  BlackbodyReport r;
  r.temperature_K = check_number(blackbody_params()[0], q.temperature_K, kJob);
  const BlackbodyIntegral I = blackbody_exitance_by_integration(r.temperature_K);
  r.exitance_W_m2 = blackbody_exitance(r.temperature_K);
  r.in_band = I.in_band;
  r.tail_below = I.tail_below;
  r.tail_above = I.tail_above;
  r.peak_nm = blackbody_peak_nm(r.temperature_K);
  r.luminous_efficacy_lm_W = blackbody_luminous_efficacy(r.temperature_K);
  const xyY c = blackbody_chromaticity(r.temperature_K);
  if (std::isfinite(c.x) && std::isfinite(c.y)) {
    r.x = c.x;
    r.y = c.y;
  }
  return r;
}

Report to_json(const BlackbodyReport& r) {
  Report j;
  j["temperature_K"] = r.temperature_K;
  j["exitance_W_m2"] = r.exitance_W_m2;
  j["exitance_integrated_W_m2"] = r.in_band + r.tail_below + r.tail_above;
  j["integration"] = {
      {"band_nm", {100.0, 1e5}}, {"in_band", r.in_band}, {"tail_below", r.tail_below}, {"tail_above", r.tail_above}};
  j["peak_nm"] = r.peak_nm;
  j["luminous_efficacy_lm_W"] = r.luminous_efficacy_lm_W;
  j["x"] = r.x ? Report(*r.x) : Report(nullptr);
  j["y"] = r.y ? Report(*r.y) : Report(nullptr);
  if (!r.x) j["chromaticity_note"] = "no visible emission at this temperature in double precision: x, y undefined";
  return j;
}

Job make_radiometry_blackbody_job() {
  return {
      kJob,
      "Exitance, peak, luminous efficacy and chromaticity of a blackbody",
      blackbody_params(),
      [](const Bound& b) { return to_json(blackbody({*b.number("temperature_K")})); },
      {{{"temperature_K", 5772.0}}, {{"temperature_K", 2856.0}}, {{"temperature_K", 300.0}}, {{"temperature_K", 0.5}}}};
}

}  // namespace spectrad::api
