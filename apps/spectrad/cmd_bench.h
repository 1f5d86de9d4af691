#pragma once
// spectrad bench's renderer sections (cmd_bench_render.cpp), each a JSON object whose keys
// docs/performance.md lists; `quick` is the --quick subset.
#include "cli_common.h"

namespace spectrad::cli {

Json bvh_bench(bool quick);
Json render_bench(bool quick);
Json sampler_bench(bool quick);
/// spectrad's rules against scipy's nquad on the albedo cases (all, or `cases`); {"skipped": why}
/// without a Python that has scipy.
Json scipy_bench(const std::vector<std::string>& cases);

}  // namespace spectrad::cli
