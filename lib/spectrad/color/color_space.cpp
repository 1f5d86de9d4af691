#include "spectrad/color/color_space.h"

#include <cmath>

#include <Eigen/LU>

#include "spectrad/color/adaptation.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/error.h"

namespace spectrad {
namespace {

const RgbSpaceInfo kSpaces[] = {
    {RgbSpace::LinRec709,
     "lin_rec709",
     {{{0.640, 0.330}, {0.300, 0.600}, {0.150, 0.060}}},
     {0.3127, 0.3290},
     "ITU-R BT.709-6 (2015) Table 1, items 1.3-1.4"},
    {RgbSpace::AcesCg,
     "acescg",
     {{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}}},
     {0.32168, 0.33767},
     "Academy S-2014-004 (ACEScg) Sec. 4.1; ACES white from SMPTE ST 2065-1:2012"},
    {RgbSpace::LinRec2020,
     "lin_rec2020",
     {{{0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}}},
     {0.3127, 0.3290},
     "ITU-R BT.2020-2 (2015) Table 3"},
    {RgbSpace::LinP3D65,
     "lin_p3d65",
     {{{0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}}},
     {0.3127, 0.3290},
     "SMPTE EG 432-1:2010 (P3 primaries) with the D65 white of Display P3"},
};

XYZ white_xyz(Chromaticity w) { return to_XYZ(xyY{w.x, w.y, 1.0}); }

}  // namespace

const RgbSpaceInfo& rgb_space_info(RgbSpace s) {
  for (const auto& i : kSpaces)
    if (i.id == s) return i;
  throw Error("unknown RgbSpace");
}

const Vocabulary<RgbSpace>& rgb_space_names() {
  static const std::vector<Entry<RgbSpace>> terms = [] {
    std::vector<Entry<RgbSpace>> t;
    for (const auto& i : kSpaces) t.push_back({i.id, {i.name, i.reference, ""}});
    return t;
  }();
  static const Vocabulary<RgbSpace> vocabulary("rgb-space", "an RGB space",
                                               "scene-linear RGB spaces (primaries and white)", terms);
  return vocabulary;
}

RgbSpace parse_rgb_space(std::string_view name, const std::string& option) {
  return rgb_space_names().parse(name, "colour space", option);
}
const char* to_string(RgbSpace s) { return rgb_space_info(s).name; }

XYZ interchange_white() { return white_xyz(rgb_space_info(RgbSpace::LinRec709).white); }

Eigen::Matrix3d rgb_to_xyz_matrix(const std::array<Chromaticity, 3>& primaries, Chromaticity white) {
  // SMPTE RP 177: columns are the primaries' XYZ (Y = 1) scaled so RGB = 1 gives white.
  // Only y > 0 is required: some primaries lie outside the spectral locus (ACES AP1's red
  // has x + y = 1.006, AP0's blue a negative y, which this refuses).
  for (const Chromaticity& c : {primaries[0], primaries[1], primaries[2], white})
    if (!(c.y > 0.0) || !std::isfinite(c.x) || !std::isfinite(c.y))
      throw InputError({"rgb space", 0, "chromaticities"}, "each chromaticity needs a finite x and y > 0 (got " +
                                                               std::to_string(c.x) + ", " + std::to_string(c.y) + ")");
  Eigen::Matrix3d P;
  for (int c = 0; c < 3; ++c) {
    const XYZ p = to_XYZ(xyY{primaries[static_cast<std::size_t>(c)].x, primaries[static_cast<std::size_t>(c)].y, 1.0});
    P.col(c) << p.X, p.Y, p.Z;
  }
  if (!(std::abs(P.determinant()) > 1e-9))
    throw InputError({"rgb space", 0, "chromaticities"}, "the primaries are collinear");
  const Eigen::Vector3d S = P.inverse() * as_vector(white_xyz(white));
  if (!(S.minCoeff() > 0.0))
    throw InputError({"rgb space", 0, "chromaticities"}, "the white lies outside the primaries' triangle");
  return P * S.asDiagonal();
}

Eigen::Matrix3d rgb_to_native_xyz_matrix(RgbSpace s) {
  const RgbSpaceInfo& i = rgb_space_info(s);
  return rgb_to_xyz_matrix(i.primaries, i.white);
}

Eigen::Matrix3d rgb_to_xyz_matrix(RgbSpace s) {
  Eigen::Matrix3d M = rgb_to_native_xyz_matrix(s);
  const XYZ native = white_xyz(rgb_space_info(s).white);
  const XYZ d65 = interchange_white();
  if (std::abs(native.X - d65.X) < 1e-12 && std::abs(native.Z - d65.Z) < 1e-12) return M;
  return adaptation_matrix(AdaptationMethod::Bradford, native, d65) * M;
}

Eigen::Matrix3d xyz_to_rgb_matrix(RgbSpace s) { return rgb_to_xyz_matrix(s).inverse(); }

RGB xyz_to_rgb(const XYZ& c, RgbSpace s) {
  const Eigen::Vector3d v = xyz_to_rgb_matrix(s) * as_vector(c);
  return {v[0], v[1], v[2], s};
}

XYZ rgb_to_xyz(const RGB& c) { return as_xyz(rgb_to_xyz_matrix(c.space) * Eigen::Vector3d(c.r, c.g, c.b)); }

double srgb_encode(double v) {
  if (std::isnan(v)) return v;
  if (v <= 0.0031308) return 12.92 * v;  // includes negatives (linear extension)
  return 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double e) {
  if (std::isnan(e)) return e;
  if (e <= 0.04045) return e / 12.92;
  return std::pow((e + 0.055) / 1.055, 2.4);
}

}  // namespace spectrad
