#pragma once
// SVG line plots of the command line (spectrum show --plot, sweep --plot): axes with round
// ticks (1, 2 or 5 times a power of ten, about five per axis, or a given x step), one polyline
// and a legend entry per series. svg_png.h renders the same SVG as a PNG.
#include <string>
#include <vector>

namespace spectrad::cli {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  ///< the same length; non-finite points are left out
};

/// The plot of `series` as an SVG document. `x_tick` > 0 fixes the x ticks' step (e.g. 50 nm);
/// 0 chooses a round one. The y axis always includes 0 when `y_from_zero`.
std::string svg_line_plot(const std::vector<PlotSeries>& series, const std::string& x_label, const std::string& y_label,
                          double x_tick = 0.0, bool y_from_zero = true);

/// Writes `svg` to `path` (.svg as it is, .png rendered by librsvg), atomically; InputError
/// naming `option` for another extension, and for an existing file unless `force`.
void write_plot(const std::string& path, const std::string& svg, bool force, const std::string& option);

}  // namespace spectrad::cli
