// spectrad diverge: RGB (3-sample) model vs spectral truth for samples x illuminants: the library's
// job (spectrad/api/spectrum_jobs.h) with its text output.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

std::string hex(const std::array<double, 3>& srgb) {
  char buf[8];
  int v[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::min(1.0, std::max(0.0, srgb[i]));
    v[i] = static_cast<int>(std::lround(c * 255.0));
  }
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", v[0], v[1], v[2]);
  return buf;
}

// diverge --image: the Delta E map's statistics per illuminant (api/diverge_image.h).
void print_diverge_image(const Json& j) {
  std::cout << "RGB vs spectral per pixel of " << j["image"].get<std::string>() << " (" << j["width"] << " x "
            << j["height"] << ", " << j["wavelengths_nm"][2] << " wavelengths " << j["wavelengths_nm"][0] << "-"
            << j["wavelengths_nm"][1] << " nm; RGB model: " << j["rgb"].get<std::string>() << ")\n"
            << j["rgb_model"].get<std::string>() << "\n\n  illuminant    mean     p50     p95     max  worst pixel\n";
  for (auto it = j["by_illuminant"].begin(); it != j["by_illuminant"].end(); ++it) {
    const Json& st = it.value();
    char line[192];
    std::snprintf(line, sizeof line, "  %-10s %7.3f %7.3f %7.3f %7.3f  (%d, %d)\n", it.key().c_str(),
                  st["mean"].get<double>(), st["p50"].get<double>(), st["p95"].get<double>(), st["max"].get<double>(),
                  st["worst_pixel"][0].get<int>(), st["worst_pixel"][1].get<int>());
    std::cout << line;
  }
  if (!j["output"].is_null()) std::cout << "\nwrote " << j["output"].get<std::string>() << "\n";
}

// The diverge job's text output (spectrad/api/spectrum_jobs.h).
void print_diverge(const Json& j) {
  if (j.contains("image")) {
    print_diverge_image(j);
    return;
  }
  const auto srgb = [](const Json& a) { return hex({a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}); };
  std::cout << "RGB vs spectral: CIEDE2000 between the 3-sample model and the spectral truth\n"
            << j["rgb_model"].get<std::string>() << "\n"
            << "Display colours: " << j["display_transform"].get<std::string>() << ", adaptation "
            << j["display_adaptation"].get<std::string>() << "\n\n";
  // The sample column as wide as the longest name (the ColorChecker's run to 20 characters).
  int width = 7;
  for (const Json& row : j["rows"]) width = std::max(width, static_cast<int>(row["sample"].get<std::string>().size()));
  std::string current;
  for (const Json& row : j["rows"]) {
    if (row["illuminant"] != current) {
      current = row["illuminant"];
      std::cout << "Illuminant " << current << "\n  " << std::left << std::setw(width) << "sample"
                << "  dE2000   spectral  rgb-model\n";
    }
    char line[192];
    std::snprintf(line, sizeof line, "  %-*s %7.3f   %s   %s\n", width, row["sample"].get<std::string>().c_str(),
                  row["delta_e2000"].get<double>(), srgb(row["srgb_spectral"]).c_str(), srgb(row["srgb_rgb"]).c_str());
    std::cout << line;
  }
  std::cout << "\nSummary (dE2000)\n  illuminant    mean     max  worst\n";
  const auto summary = [](const std::string& name, const Json& st) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-10s %7.3f %7.3f  %s\n", name.c_str(), st["mean"].get<double>(),
                  st["max"].get<double>(), st["worst"].get<std::string>().c_str());
    std::cout << line;
  };
  for (auto it = j["by_illuminant"].begin(); it != j["by_illuminant"].end(); ++it) summary(it.key(), it.value());
  summary("all", j["overall"]);
}

}  // namespace

void register_diverge(CLI::App& app) {
  add_job_command(app, api::job("diverge"), print_diverge, {ocio_from_environment("ocio_config"), {}, {}});
}

}  // namespace spectrad::cli
