#include "spectrad/color/adaptation.h"

#include <Eigen/LU>

#include "spectrad/error.h"

namespace spectrad {

Eigen::Matrix3d adaptation_sensor_matrix(AdaptationMethod m) {
  Eigen::Matrix3d M;
  switch (m) {
    case AdaptationMethod::None: return Eigen::Matrix3d::Identity();
    case AdaptationMethod::VonKries:  // Hunt-Pointer-Estevez, D65-normalised
      M << 0.40024, 0.70760, -0.08081, -0.22630, 1.16532, 0.04570, 0.00000, 0.00000, 0.91822;
      return M;
    case AdaptationMethod::Bradford:  // Lam 1985
      M << 0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296;
      return M;
    case AdaptationMethod::Cat02:  // CIE 159:2004
      M << 0.7328, 0.4296, -0.1624, -0.7036, 1.6975, 0.0061, 0.0030, 0.0136, 0.9834;
      return M;
  }
  return Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d adaptation_matrix(AdaptationMethod m, const XYZ& ws, const XYZ& wd) {
  if (m == AdaptationMethod::None) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d M = adaptation_sensor_matrix(m);
  const Eigen::Vector3d rs = M * as_vector(ws), rd = M * as_vector(wd);
  return M.inverse() * rd.cwiseQuotient(rs).asDiagonal() * M;
}

XYZ adapt(const XYZ& c, AdaptationMethod m, const XYZ& ws, const XYZ& wd) {
  return as_xyz(adaptation_matrix(m, ws, wd) * as_vector(c));
}

const Vocabulary<AdaptationMethod>& adaptation_names() {
  static constexpr Entry<AdaptationMethod> kTerms[] = {
      {AdaptationMethod::None, {"none", "no adaptation: XYZ used as they are", ""}},
      {AdaptationMethod::VonKries,
       {"von-kries", "von Kries scaling of the Hunt-Pointer-Estevez cone responses", "vonkries"}},
      {AdaptationMethod::Bradford, {"bradford", "the linearised Bradford transform (Lam 1985)", ""}},
      {AdaptationMethod::Cat02, {"cat02", "CIECAM02's CAT02, complete adaptation (CIE 159:2004)", ""}},
  };
  static constexpr Vocabulary<AdaptationMethod> kVocabulary("adaptation", "an adaptation",
                                                            "chromatic adaptation transforms", kTerms);
  return kVocabulary;
}

AdaptationMethod parse_adaptation(std::string_view name, const std::string& option) {
  return adaptation_names().parse(name, "adaptation", option);
}

const char* to_string(AdaptationMethod m) { return adaptation_names().name_of(m); }

}  // namespace spectrad
