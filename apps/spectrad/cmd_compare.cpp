// spectrad compare: the library's compare job (api/compare_job.h) as a subcommand, and its report
// as text.
#include <iostream>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

double num(const Json& j) { return j.get<double>(); }

void print_compare(const Json& r) {
  const Json& s = r["delta_e2000"];
  std::cout << "A vs B, CIEDE2000 (white: " << r["white"]["source"].get<std::string>() << ")\n"
            << "  per pixel: mean " << fmt(num(s["mean"]), 4) << "  p95 " << fmt(num(s["p95"]), 4) << "  max "
            << fmt(num(s["max"]), 4) << "  >1: " << fmt(100 * num(s["frac_gt_1"]), 3)
            << " %  >2.3: " << fmt(100 * num(s["frac_gt_2_3"]), 3) << " %\n";
  if (r.contains("noise_delta_e2000"))
    std::cout << "  noise (from the pairs): mean " << fmt(num(r["noise_delta_e2000"]["combined"]["mean"]), 4)
              << "  p95 " << fmt(num(r["noise_delta_e2000"]["combined"]["p95"]), 4)
              << "; significant pixels (FDR 5 %): " << r["significance"]["significant_pixels"] << " of "
              << r["width"].get<long long>() * r["height"].get<long long>() << "\n";
  std::cout << "  per region (Delta E of the mean colours):\n";
  for (const auto& g : r["per_region"])
    std::cout << "    " << g["region"].get<std::string>() << "  " << fmt(num(g["delta_e2000_of_mean"]), 4)
              << "  (per pixel mean " << fmt(num(g["mean"]), 4) << ")\n";
  std::cout << "wrote:";
  for (const auto& p : r["outputs"]) std::cout << " " << p.get<std::string>();
  std::cout << "\n";
}

}  // namespace

void register_compare(CLI::App& app) { add_job_command(app, api::job("compare"), print_compare); }

}  // namespace spectrad::cli
