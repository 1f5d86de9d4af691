// spectrad shade: the library's shade job (api/shade_job.h), the lecture's per-vertex Phong job,
// as a subcommand, and its report as text.
#include <iostream>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

double num(const Json& j) { return j.get<double>(); }

void print_shade(const Json& r) {
  const std::string wrote = r.contains("output") ? r["output"].get<std::string>() : std::string();
  if (r.contains("mode") && r["mode"] == "spectral") {
    std::cout << "spectral shade of " << r["vertices"] << " vertices: dE2000 vs the RGB model mean "
              << fmt(num(r["delta_e2000"]["mean"]), 4) << ", max " << fmt(num(r["delta_e2000"]["max"]), 4)
              << (wrote.empty() ? "" : "; wrote " + wrote) << "\n";
    return;
  }
  const auto& mats = r["parameters"]["materials"];
  std::cout << "shaded " << r["vertices"] << " vertices";
  if (r["faces"].get<long long>() > 0) std::cout << " (" << r["faces"] << " faces)";
  std::cout << " with " << r["lights"] << " lights and " << mats.size() << " material" << (mats.size() > 1 ? "s" : "")
            << " (" << r["renormalised_normals"] << " normals renormalised, " << r["clamped_channels"]
            << " channels clamped)" << (wrote.empty() ? "" : ": wrote " + wrote) << "\n";
  for (const auto& m : mats)
    std::cout << "  material " << m["name"].get<std::string>() << ": ka " << m["ambient"].dump() << ", kd "
              << m["diffuse"].dump() << ", ks " << m["specular"].dump() << ", n " << num(m["shininess"])
              << ", highlight " << m["highlight"].get<std::string>() << "\n";
  if (!wrote.empty()) return;
  std::size_t shown = 0;
  for (const auto& c : r["colours"]) {
    if (shown++ == 20) break;
    std::cout << "  " << fmt(num(c[0])) << "," << fmt(num(c[1])) << "," << fmt(num(c[2])) << " -> " << fmt(num(c[3]))
              << "," << fmt(num(c[4])) << "," << fmt(num(c[5])) << "\n";
  }
}

}  // namespace

void register_shade(CLI::App& app) { add_job_command(app, api::job("shade"), print_shade); }

}  // namespace spectrad::cli
