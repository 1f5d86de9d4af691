#pragma once
// PNG previews of a comparison: both renders side by side through the OCIO display
// transform, and a false-colour Delta E 2000 map with a legend.
//
// Display path (the same for both renders): XYZ / Y_white, then Bradford adaptation from
// the scene white to D65 (the display's white; Lam 1985, CIE 160:2004), then the OCIO
// config's reference XYZ space -> "srgb" (display-encoded sRGB, IEC 61966-2-1), clipped
// to [0, 1] and quantised to 8 bits.
// Delta E map: viridis (van der Walt & Smith 2015; perceptually uniform, readable in grey
// and by colour-blind viewers) from 0 to a fixed scale (kDefaultDeltaEScale unless given,
// so maps of different runs compare), values above drawn in white; a title and unit line
// above, a bar with round tick labels below; small images enlarged so the text stays
// legible. With a mask, pixels outside it (not significant) are drawn grey.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/types.h"

namespace spectrad::render {

struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 8-bit sRGB, row-major
};

/// The display encoding of an XYZ image (see header comment).
Raster display_image(const std::vector<XYZ>& xyz, int width, int height, const XYZ& white, const OcioPipeline& ocio);
/// Two images of one size side by side with a gap and a caption above each.
Raster side_by_side(const Raster& left, const Raster& right, const char* left_caption, const char* right_caption);
/// The Delta E map's fixed default scale (CIEDE2000): about 4 JNDs of 2.3 (Sharma 2003),
/// above the largest model differences of the default scene (TCS12 under F11, about 7).
inline constexpr double kDefaultDeltaEScale = 10.0;

struct DeltaEMapStyle {
  double scale_max = 0.0;  ///< <= 0: kDefaultDeltaEScale
  std::string title = "CIEDE2000: RGB VS SPECTRAL";
  std::string subtitle = "DELTA E00 PER PIXEL";
  const std::vector<std::uint8_t>* mask = nullptr;  ///< 1 = drawn, 0 = grey (null: all drawn)
};
/// The false-colour map with its title and legend (header comment).
Raster delta_e_map(const std::vector<float>& delta_e, int width, int height, const DeltaEMapStyle& style = {});
/// The ramp colour at t in [0, 1] (the legend's mapping), 8-bit sRGB.
std::array<std::uint8_t, 3> ramp_colour(double t);

}  // namespace spectrad::render
