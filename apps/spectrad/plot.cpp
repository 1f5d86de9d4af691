#include "plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "cli_common.h"
#include "spectrad/error.h"
#include "svg_png.h"

namespace spectrad::cli {
namespace {

// A round step: 1, 2 or 5 times a power of ten, about `n` steps over `span`.
double round_step(double span, double n) {
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  return raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2.0 * mag : raw / mag < 7.5 ? 5.0 * mag : 10.0 * mag;
}

// XML text: & < > ' escaped.
std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '\'')
      o += "&apos;";
    else
      o += c;
  }
  return o;
}

}  // namespace

std::string svg_line_plot(const std::vector<PlotSeries>& series, const std::string& x_label, const std::string& y_label,
                          double x_tick, bool y_from_zero) {
  constexpr double W = 720, H = 420, L = 70, R = 20, T = 20, B = 50;
  const double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, xmax = -inf, ymin = y_from_zero ? 0.0 : inf, ymax = y_from_zero ? 0.0 : -inf;
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  if (!std::isfinite(xmin)) xmin = 0.0, xmax = 1.0;
  if (!(xmax > xmin)) xmax = xmin + 1.0;
  if (!std::isfinite(ymin)) ymin = 0.0, ymax = 1.0;
  if (!(ymax > ymin)) ymax = ymin + 1.0;
  const double ytick = round_step(ymax - ymin, 5.0);
  ymax = std::ceil(ymax / ytick) * ytick;
  ymin = std::floor(ymin / ytick) * ytick;
  const double xt = x_tick > 0.0 ? x_tick : round_step(xmax - xmin, 6.0);
  auto px = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (W - L - R); };
  auto py = [&](double v) { return H - B - (v - ymin) / (ymax - ymin) * (H - T - B); };
  std::ostringstream o;
  o.precision(6);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' "
    << "font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<line x1='" << L << "' y1='" << H - B << "' x2='" << W - R << "' y2='" << H - B << "' stroke='black'/>\n";
  o << "<line x1='" << L << "' y1='" << T << "' x2='" << L << "' y2='" << H - B << "' stroke='black'/>\n";
  for (double x = std::ceil(xmin / xt - 1e-9) * xt; x <= xmax + 1e-9 * xt; x += xt)
    o << "<line x1='" << px(x) << "' y1='" << H - B << "' x2='" << px(x) << "' y2='" << H - B + 5
      << "' stroke='black'/><text x='" << px(x) << "' y='" << H - B + 18 << "' text-anchor='middle'>"
      << (std::abs(x) < 1e-12 * xt ? 0.0 : x) << "</text>\n";
  for (double v = ymin; v <= ymax + 1e-9 * ytick; v += ytick)
    o << "<line x1='" << L - 5 << "' y1='" << py(v) << "' x2='" << L << "' y2='" << py(v)
      << "' stroke='black'/><text x='" << L - 8 << "' y='" << py(v) + 4 << "' text-anchor='end'>"
      << (std::abs(v) < 1e-12 * ytick ? 0.0 : v) << "</text>\n";
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 12 << "' text-anchor='middle'>" << xml(x_label) << "</text>\n";
  o << "<text transform='translate(16," << (T + H - B) / 2 << ") rotate(-90)' text-anchor='middle'>" << xml(y_label)
    << "</text>\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = colours[k % 8];
    o << "<polyline fill='none' stroke='" << c << "' stroke-width='1.5' points='";
    for (std::size_t i = 0; i < series[k].x.size(); ++i)
      if (std::isfinite(series[k].x[i]) && std::isfinite(series[k].y[i]))
        o << px(series[k].x[i]) << "," << py(series[k].y[i]) << " ";
    o << "'/>\n<text x='" << W - R - 8 << "' y='" << T + 16.0 * static_cast<double>(k + 1)
      << "' text-anchor='end' fill='" << c << "'>" << xml(series[k].name) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_plot(const std::string& path, const std::string& svg, bool force, const std::string& option) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png") return write_svg_as_png(path, svg, force);
  if (ext == ".svg") return write_file_atomically(path, svg, force);
  throw InputError({option, 0, path}, "the plot is written as SVG or PNG: give a path ending in .svg or .png");
}

}  // namespace spectrad::cli
