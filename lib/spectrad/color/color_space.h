#pragma once
// RGB working spaces, in double precision.
//
// Each space is defined by its primaries' and white's CIE 1931 xy chromaticities as
// published; the RGB <-> XYZ matrices are derived from them (SMPTE RP 177-1993), not
// pasted. The interchange XYZ is relative to D65 (x, y = 0.3127, 0.3290 as Rec. 709
// specifies) with Y = 1 for the white. Spaces whose white is not D65 (ACEScg) are reached
// through a Bradford adaptation from D65 to their white, the same composite matrix the
// project's OCIO config carries (ocio_pipeline.h).
//
//   lin_rec709  - ITU-R BT.709-6 primaries, D65 (linear sRGB, IEC 61966-2-1)
//   acescg      - ACES AP1 primaries, ACES white (SMPTE ST 2065-1; Academy S-2014-004)
//   lin_rec2020 - ITU-R BT.2020-2 primaries, D65
//   lin_p3d65   - SMPTE EG 432-1 Display P3 primaries, D65
#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

struct Chromaticity {
  double x, y;
};

struct RgbSpaceInfo {
  RgbSpace id;
  const char* name;  ///< CLI and OCIO colour-space name, e.g. "lin_rec709"
  std::array<Chromaticity, 3> primaries;
  Chromaticity white;
  const char* reference;
};

const RgbSpaceInfo& rgb_space_info(RgbSpace s);
/// The vocabulary "rgb-space" (the scene-linear spaces; each entry's description is its source).
const Vocabulary<RgbSpace>& rgb_space_names();
RgbSpace parse_rgb_space(std::string_view name, const std::string& option = "space");
const char* to_string(RgbSpace s);

/// The D65 white of the interchange space, from Rec. 709's (0.3127, 0.3290), Y = 1.
XYZ interchange_white();

/// Linear RGB -> XYZ in the space's own white (RGB (1,1,1) -> white with Y = 1).
Eigen::Matrix3d rgb_to_native_xyz_matrix(RgbSpace s);
/// The same for any primaries and white (SMPTE RP 177-1993); InputError (field
/// "chromaticities") for a y <= 0, collinear primaries or a white outside their triangle.
Eigen::Matrix3d rgb_to_xyz_matrix(const std::array<Chromaticity, 3>& primaries, Chromaticity white);
/// Interchange XYZ (D65-relative, Y_white = 1) -> linear RGB of `s`.
Eigen::Matrix3d xyz_to_rgb_matrix(RgbSpace s);
/// Linear RGB of `s` -> interchange XYZ.
Eigen::Matrix3d rgb_to_xyz_matrix(RgbSpace s);

RGB xyz_to_rgb(const XYZ& xyz, RgbSpace s);
XYZ rgb_to_xyz(const RGB& rgb);

/// sRGB transfer function (IEC 61966-2-1:1999 Sec. 5.2), extended to negative values by
/// its linear segment (as OCIO's ExponentWithLinearTransform NEGATIVE_LINEAR style).
double srgb_encode(double linear);
double srgb_decode(double encoded);

}  // namespace spectrad
