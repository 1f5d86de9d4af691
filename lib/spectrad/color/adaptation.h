#pragma once
// Chromatic adaptation transforms (von Kries-type: scale cone-like responses by the
// ratio of the destination to the source white).
//
//   M_adapt = M^-1 diag(rho_d / rho_s) M,  rho = M XYZ_white
//
// with the published sensor matrices M:
//   VonKries - Hunt-Pointer-Estevez, normalised to D65 (Fairchild, Color Appearance
//              Models, 3rd ed., eq. 9.x; as used in CIECAM97s);
//   Bradford - Lam 1985 (linearised form; Luo and Rigg 2000);
//   CAT02    - CIE 159:2004 (CIECAM02), full adaptation (D = 1).
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

enum class AdaptationMethod { None, VonKries, Bradford, Cat02 };

/// The sensor matrix M of a method (identity for None).
Eigen::Matrix3d adaptation_sensor_matrix(AdaptationMethod m);

/// The 3x3 matrix taking XYZ seen under `source_white` to the corresponding colour under
/// `destination_white` (column vectors: XYZ_d = M * XYZ_s).
Eigen::Matrix3d adaptation_matrix(AdaptationMethod m, const XYZ& source_white, const XYZ& destination_white);

XYZ adapt(const XYZ& c, AdaptationMethod m, const XYZ& source_white, const XYZ& destination_white);

/// The vocabulary "adaptation".
const Vocabulary<AdaptationMethod>& adaptation_names();
/// "none" | "von-kries" | "bradford" | "cat02"; InputError otherwise.
AdaptationMethod parse_adaptation(std::string_view name, const std::string& option = "adapt");
const char* to_string(AdaptationMethod m);

inline Eigen::Vector3d as_vector(const XYZ& c) { return {c.X, c.Y, c.Z}; }
inline XYZ as_xyz(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace spectrad
