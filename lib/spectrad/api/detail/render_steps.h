#pragma once
// The render job's steps, shared by the one-process render (render_job.cpp) and the sharded one
// and its merge (shard_jobs.cpp), so that a merged render's report is made by the same code.
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/render_job.h"

namespace spectrad::api::detail {

struct RenderSteps {
  const std::atomic<bool>* cancel = nullptr;  ///< set by the caller: the options' (the wavelength choice's too)
  std::chrono::steady_clock::time_point start;
  double load_s = 0;
  std::optional<render::WavelengthChoice> choice;
};

/// The request checked and resolved: the scene, the options (the wavelength count chosen for
/// target_delta_e), the adaptive options; the probes checked against the image.
RenderResult prepare_render(const RenderRequest& q, RenderSteps& steps);
/// Each rendered model's options: the spectral side then RGB (mode both), or the one model.
std::vector<render::RenderOptions> model_options(const RenderRequest& q, const RenderResult& r);
/// The progress stage's name ("spectral+rgb") and a callback reporting to the context.
std::string stage_name(const RenderRequest& q);
std::function<void(int, int)> stage_progress(const RunContext& context, const std::string& stage);
/// The comparison, the probes and the report of r's images (pair: the cross-covariance and the
/// adaptive figures, when both models were sampled together).
void analyze_render(RenderResult& r, const RenderRequest& q, const render::PairResult* pair, const RenderSteps& steps);

}  // namespace spectrad::api::detail
