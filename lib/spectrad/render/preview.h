#pragma once
// PNG previews of a comparison: both renders side by side through the OCIO display
// transform, and a false-colour Delta E 2000 map with a legend.
//
// Display path (the same for both renders): XYZ / Y_white, then Bradford adaptation from
// the scene white to D65 (the display's white; Lam 1985, CIE 160:2004), then the OCIO
// config's reference XYZ space -> "srgb" (display-encoded sRGB, IEC 61966-2-1), clipped
// to [0, 1] and quantised to 8 bits.
// Delta E colour scale: a perceptually ordered ramp (dark blue -> teal -> yellow -> red)
// from 0 to `scale_max`, values above drawn in white; a bar with tick labels under the map.
#include <array>
#include <cstdint>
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
/// The false-colour map with its legend; `scale_max` <= 0 picks max(5, the 99th percentile).
Raster delta_e_map(const std::vector<float>& delta_e, int width, int height, double scale_max = 0.0);
/// The ramp colour at t in [0, 1] (the legend's mapping), 8-bit sRGB.
std::array<std::uint8_t, 3> ramp_colour(double t);

}  // namespace spectrad::render
