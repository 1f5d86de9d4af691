#pragma once
// SVG documents rendered to PNG through librsvg and cairo (Debian librsvg2-dev), for the
// plots the CLI writes: the same SVG, so the two files show the same plot.
#include <string>

namespace spectrad::cli {

/// Renders `svg` at its own size times `scale` and writes it to `path` as an 8-bit RGBA PNG,
/// atomically (write_file_atomically). spectrad::Error if librsvg cannot parse or render it.
void write_svg_as_png(const std::string& path, const std::string& svg, bool force, double scale = 2.0);

}  // namespace spectrad::cli
