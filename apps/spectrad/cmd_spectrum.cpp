// spectrad spectrum show: the library's job (spectrad/api/spectrum_jobs.h) with its text output,
// and the command line's own --plot (an SVG or PNG of all the spectra shown).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "job_command.h"
#include "plot.h"

namespace spectrad::cli {
namespace {

struct PlotOptions {
  std::string plot;
  bool force = false;
};

void print_show(const Json& j) {
  const bool normalised = j["y_label"] == "normalised to peak 1";
  for (const Json& s : j["spectra"]) {
    const std::string q = s["quantity"], unit = s["unit"], source = s["source"];
    std::cout << s["name"].get<std::string>() << ": " << (q.empty() ? "(quantity not stated)" : q)
              << (normalised ? ", normalised to peak 1" : (unit.empty() ? "" : " [" + unit + "]"))
              << "\n  source: " << (source.empty() ? "(not stated)" : source) << "\n  domain "
              << fmt(s["domain_nm"][0].get<double>()) << "-" << fmt(s["domain_nm"][1].get<double>()) << " nm, "
              << (s["tabulated"].get<bool>() ? s["sampling"].get<std::string>() : std::string("analytic"))
              << ", outside: " << s["extrapolation"].get<std::string>() << "\n  nm, value\n";
    for (const Json& v : s["values"])
      std::cout << "  " << fmt(v[0].get<double>(), 8) << ", " << fmt(v[1].get<double>(), 8) << "\n";
  }
  if (j.contains("plot")) std::cout << "plot: " << j["plot"].get<std::string>() << "\n";
}

// --plot: the spectra shown, as one SVG or PNG (recorded in the report as "plot").
void write_spectra_plot(const PlotOptions& o, Json& j) {
  if (o.plot.empty()) return;
  const std::string ext = std::filesystem::path(o.plot).extension().string();
  if (ext != ".svg" && ext != ".png")
    throw InputError({"--plot", 0, o.plot}, "the plot is written as SVG or PNG: give a path ending in .svg or .png");
  std::vector<PlotSeries> series;
  for (const Json& s : j["spectra"]) {
    PlotSeries p{s["name"], {}, {}};
    for (const Json& v : s["values"]) {
      p.x.push_back(v[0].get<double>());
      p.y.push_back(v[1].get<double>());
    }
    series.push_back(std::move(p));
  }
  write_plot(o.plot, svg_line_plot(series, "wavelength [nm]", j["y_label"], 50.0), o.force, "--plot");
  j["plot"] = o.plot;
}

}  // namespace

void register_spectrum(CLI::App& app) {
  auto* sp = app.add_subcommand("spectrum", "Look at spectra: values, quantity, unit, sampling, provenance, plots");
  sp->require_subcommand(1);
  auto po = std::make_shared<PlotOptions>();
  JobHooks hooks;
  hooks.amend = [po](Json& j) { write_spectra_plot(*po, j); };
  CLI::App* sh = add_job_command(*sp, api::job("spectrum show"), print_show, hooks);
  sh->add_option("--plot", po->plot, "Write a plot of all of them: .svg, or .png (the same plot rendered by librsvg)");
  sh->add_flag("--force", po->force, "Replace an existing plot");
}

}  // namespace spectrad::cli
