// spectrad spectrum show: a spectrum's values, quantity, unit, sampling and provenance, and an
// SVG plot of one or several.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "plot.h"
#include "spectrad/error.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::cli {
namespace {

struct ShowOptions {
  CommonOptions common;
  std::vector<std::string> spectra;
  std::string plot, range;
  double step = 5.0;
  bool normalise = false, force = false;
};

struct Shown {
  Spectrum s;
  std::vector<double> nm, v;  ///< the values shown: the table's inside the range, or every --step-nm
};

void run_show(const ShowOptions& o) {
  if (o.spectra.empty()) throw InputError({"spectrum", 0, ""}, "give one or more spectra (names or files)");
  if (!(o.step > 0.0) || !std::isfinite(o.step))
    throw InputError({"--step-nm", 0, std::to_string(o.step)}, "must be > 0");
  const std::string plot_ext = o.plot.empty() ? "" : std::filesystem::path(o.plot).extension().string();
  if (!o.plot.empty() && plot_ext != ".svg" && plot_ext != ".png")
    throw InputError({"--plot", 0, o.plot}, "the plot is written as SVG or PNG: give a path ending in .svg or .png");
  std::vector<Shown> shown;
  double lo = 1e300, hi = -1e300;
  bool fixed = false;
  if (!o.range.empty()) {
    const auto r = parse_numbers(o.range, 2, "range-nm");
    if (!(r[1] > r[0] && r[0] > 0.0)) throw InputError({"--range-nm", 0, o.range}, "need 0 < lo < hi [nm]");
    lo = r[0];
    hi = r[1];
    fixed = true;
  }
  for (const std::string& name : o.spectra) {
    Shown sh{spectrum_by_name(name, "spectrum"), {}, {}};
    const Spectrum& s = sh.s;
    double a = fixed ? lo : s.domain_min(), b = fixed ? hi : s.domain_max();
    if (!s.is_tabulated() && !fixed) {
      a = std::max(a, kVisibleMinNm);  // an analytic spectrum's domain is unbounded: the visible range
      b = std::min(b, kVisibleMaxNm);
    }
    if (s.is_tabulated()) {
      for (double nm : s.grid().nm())
        if (nm >= a && nm <= b) sh.nm.push_back(nm);
    } else {
      if ((b - a) / o.step > 1e5) throw InputError({"--step-nm", 0, std::to_string(o.step)}, "more than 1e5 values");
      for (double nm = a; nm <= b + 1e-9 * o.step; nm += o.step) sh.nm.push_back(std::min(nm, b));
    }
    if (sh.nm.empty()) throw InputError({"--range-nm", 0, o.range}, "'" + name + "' has no sample inside the range");
    for (double nm : sh.nm) sh.v.push_back(s(nm));
    if (o.normalise) {
      const double peak =
          *std::max_element(sh.v.begin(), sh.v.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
      if (peak != 0.0)
        for (double& v : sh.v) v /= std::abs(peak);
    }
    if (!fixed) {
      lo = std::min(lo, sh.nm.front());
      hi = std::max(hi, sh.nm.back());
    }
    shown.push_back(std::move(sh));
  }
  // The y axis names the quantity when all share it.
  std::string y_label = o.normalise ? "normalised to peak 1" : "";
  if (!o.normalise) {
    const SpectrumInfo& i0 = shown.front().s.info();
    const bool same = std::all_of(shown.begin(), shown.end(), [&](const Shown& s) {
      return s.s.info().quantity == i0.quantity && s.s.info().unit == i0.unit;
    });
    y_label = same ? (i0.quantity.empty() ? "value" : i0.quantity) + (i0.unit.empty() ? "" : " [" + i0.unit + "]")
                   : "value (the spectra's own units)";
  }
  if (!o.plot.empty()) {
    std::vector<PlotSeries> series;
    series.reserve(shown.size());
    for (const Shown& sh : shown) series.push_back({sh.s.name(), sh.nm, sh.v});
    write_plot(o.plot, svg_line_plot(series, "wavelength [nm]", y_label, 50.0), o.force, "--plot");
  }
  Json j, arr = Json::array();
  for (const Shown& sh : shown) {
    const Spectrum& s = sh.s;
    const auto [mn, mx] = std::minmax_element(sh.v.begin(), sh.v.end());
    Json values = Json::array();
    for (std::size_t i = 0; i < sh.nm.size(); ++i) values.push_back({sh.nm[i], sh.v[i]});
    arr.push_back(
        {{"name", s.name()},
         {"quantity", s.info().quantity},
         {"unit", o.normalise ? std::string("1 (normalised to peak 1)") : s.info().unit},
         {"source", s.info().source},
         {"domain_nm", {s.domain_min(), s.domain_max()}},
         {"tabulated", s.is_tabulated()},
         {"sampling", s.is_tabulated() ? s.grid().describe() : "analytic; shown every " + fmt(o.step) + " nm"},
         {"extrapolation", to_string(s.extrapolation())},
         {"min", {{"wavelength_nm", sh.nm[static_cast<std::size_t>(mn - sh.v.begin())]}, {"value", *mn}}},
         {"max", {{"wavelength_nm", sh.nm[static_cast<std::size_t>(mx - sh.v.begin())]}, {"value", *mx}}},
         {"values", values}});
  }
  j["spectra"] = arr;
  if (!o.plot.empty()) j["plot"] = o.plot;
  if (o.common.json) return print_json(j);
  for (const Shown& sh : shown) {
    const Spectrum& s = sh.s;
    std::cout << s.name() << ": " << (s.info().quantity.empty() ? "(quantity not stated)" : s.info().quantity)
              << (s.info().unit.empty() ? "" : " [" + s.info().unit + "]")
              << (o.normalise ? ", normalised to peak 1" : "")
              << "\n  source: " << (s.info().source.empty() ? "(not stated)" : s.info().source) << "\n  domain "
              << fmt(s.domain_min()) << "-" << fmt(s.domain_max()) << " nm, "
              << (s.is_tabulated() ? s.grid().describe() : "analytic") << ", outside: " << to_string(s.extrapolation())
              << "\n  nm, value\n";
    for (std::size_t i = 0; i < sh.nm.size(); ++i)
      std::cout << "  " << fmt(sh.nm[i], 8) << ", " << fmt(sh.v[i], 8) << "\n";
  }
  if (!o.plot.empty()) std::cout << "plot: " << o.plot << "\n";
}

}  // namespace

void register_spectrum(CLI::App& app) {
  auto* sp = app.add_subcommand("spectrum", "Look at spectra: values, quantity, unit, sampling, provenance, plots");
  sp->require_subcommand(1);
  auto so = std::make_shared<ShowOptions>();
  auto* sh = sp->add_subcommand("show", "A spectrum's values and provenance (names of the catalogue or files); --plot");
  sh->add_option("spectra", so->spectra, "Spectra: catalogue names (D65, F11, TCS09, blackbody:3000, ...) or files")
      ->required();
  sh->add_option("--plot", so->plot, "Write a plot of all of them: .svg, or .png (the same plot rendered by librsvg)");
  sh->add_option("--range-nm", so->range,
                 "lo,hi: the wavelengths to show (default: each table's own; 360-830 nm for "
                 "analytic spectra)");
  sh->add_option("--step-nm", so->step, "Step for analytic spectra [nm]")->capture_default_str();
  sh->add_flag("--normalise", so->normalise, "Divide each spectrum by its peak (to compare shapes)");
  sh->add_flag("--force", so->force, "Replace an existing plot");
  add_json_flag(*sh, so->common);
  sh->callback([so] { run_show(*so); });
}

}  // namespace spectrad::cli
