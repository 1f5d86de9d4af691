// spectrad diverge: RGB (3-sample) model vs spectral truth for samples x illuminants.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/diverge.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::cli {
namespace {

struct Options {
  CommonOptions common;
  std::vector<std::string> illuminants, samples;
  std::string space = "lin_rec709", observer = "cie1931-2", adapt = "none";
  bool double_precision = false;
};

std::vector<Spectrum> load(const std::vector<std::string>& names, const std::string& option, Extrapolation files) {
  std::vector<Spectrum> out;
  for (const auto& n : names) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(n, ec)) {
      for (auto& s : read_spectra_file(n, files)) out.push_back(std::move(s));
    } else {
      out.push_back(spectrum_by_name(n, option, files));
    }
  }
  return out;
}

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

void run(const Options& o) {
  DivergeOptions d;
  d.space = parse_rgb_space(o.space);
  d.observer = parse_observer(o.observer);
  d.display_adaptation = parse_adaptation(o.adapt);
  d.illuminants = o.illuminants.empty() ? default_diverge_illuminants()
                                        : load(o.illuminants, "illuminant", o.common.file_extrapolation());
  d.samples = o.samples.empty() ? default_diverge_samples() : load(o.samples, "samples", o.common.file_extrapolation());
  std::unique_ptr<OcioPipeline> pipe;
  if (!o.double_precision) {
    pipe = std::make_unique<OcioPipeline>(pipeline_from_environment());
    d.display = pipe.get();
  }
  const DivergeReport r = diverge(d);

  if (o.common.json) {
    Json j;
    j["rgb_model"] = rgb_model_definition(d.space);
    j["space"] = to_string(d.space);
    j["observer"] = o.observer;
    j["reference_white"] = r.reference_white;
    j["lab_white"] = "each illuminant's own white";
    j["display_adaptation"] = to_string(d.display_adaptation);
    j["display_transform"] = r.display_transform;
    Json rows = Json::array();
    for (const auto& row : r.rows) {
      Json x;
      x["sample"] = row.sample;
      x["illuminant"] = row.illuminant;
      x["delta_e2000"] = row.delta_e2000;
      x["srgb_spectral"] = row.srgb_spectral;
      x["srgb_rgb"] = row.srgb_rgb;
      x["lab_spectral"] = {row.lab_spectral.L, row.lab_spectral.a, row.lab_spectral.b};
      x["lab_rgb"] = {row.lab_rgb.L, row.lab_rgb.a, row.lab_rgb.b};
      x["rgb_linear_spectral"] = {row.rgb_spectral.r, row.rgb_spectral.g, row.rgb_spectral.b};
      x["rgb_linear_rgb"] = {row.rgb_model.r, row.rgb_model.g, row.rgb_model.b};
      rows.push_back(std::move(x));
    }
    j["rows"] = std::move(rows);
    Json by = Json::object();
    for (const auto& [name, st] : r.by_illuminant) by[name] = {{"mean", st.mean}, {"max", st.max}, {"worst", st.worst}};
    j["by_illuminant"] = std::move(by);
    j["overall"] = {{"mean", r.overall.mean}, {"max", r.overall.max}, {"worst", r.overall.worst}};
    return print_json(j);
  }
  std::cout << "RGB vs spectral: CIEDE2000 between the 3-sample model and the spectral truth\n"
            << rgb_model_definition(d.space) << "\n"
            << "Display colours: " << r.display_transform << ", adaptation " << to_string(d.display_adaptation)
            << "\n\n";
  std::string current;
  for (const auto& row : r.rows) {
    if (row.illuminant != current) {
      current = row.illuminant;
      std::cout << "Illuminant " << current << "\n  sample   dE2000   spectral  rgb-model\n";
    }
    char line[128];
    std::snprintf(line, sizeof line, "  %-7s %7.3f   %s   %s\n", row.sample.c_str(), row.delta_e2000,
                  hex(row.srgb_spectral).c_str(), hex(row.srgb_rgb).c_str());
    std::cout << line;
  }
  std::cout << "\nSummary (dE2000)\n  illuminant    mean     max  worst\n";
  for (const auto& [name, st] : r.by_illuminant) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-10s %7.3f %7.3f  %s\n", name.c_str(), st.mean, st.max, st.worst.c_str());
    std::cout << line;
  }
  char line[160];
  std::snprintf(line, sizeof line, "  %-10s %7.3f %7.3f  %s\n", "all", r.overall.mean, r.overall.max,
                r.overall.worst.c_str());
  std::cout << line;
}

}  // namespace

void register_diverge(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("diverge", "RGB vs spectral: Delta E 2000 for samples x illuminants");
  cmd->add_option("--illuminant", o->illuminants, "Illuminants (names or files); default D65 A F2 F7 F11");
  cmd->add_option("--samples", o->samples,
                  "Reflectances (names or files, all spectra of a file); default TCS01..TCS14");
  cmd->add_option("--space", o->space, "RGB working space: lin_rec709 | acescg | lin_rec2020 | lin_p3d65")
      ->capture_default_str();
  cmd->add_option("--observer", o->observer, "cie1931-2 | cie1964-10 | cie2015-2 | cie2015-10")->capture_default_str();
  cmd->add_option("--adapt", o->adapt, "Display adaptation to D65: none | von-kries | bradford | cat02")
      ->capture_default_str();
  cmd->add_flag("--double", o->double_precision, "Display colours through the double path instead of OCIO");
  add_extrapolate_option(*cmd, o->common);
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
