#pragma once
// What the importers of scene/import share (internal): the report of skipped and noted items, and
// the geometry and colour helpers both formats need.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "spectrad/color/color_space.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/scene/import.h"

namespace spectrad::scene::import_detail {

using json = nlohmann::json;
using Mat4 = Eigen::Matrix4d;
using Vec3 = Eigen::Vector3d;

/// Thrown (lenient only) to leave one item out; the walk records it and goes on.
struct SkipItem {};

/// The report of an import: a refusal is an InputError, or (lenient) recorded and skipped.
class Reporter {
 public:
  Reporter(ImportedScene& out, bool lenient) : out_(out), lenient_(lenient) {}
  /// An item outside the subset: InputError, or (lenient) SkipItem after recording it.
  [[noreturn]] void skip(const InputLocation& at, const std::string& reason) const {
    if (!lenient_) throw InputError(at, reason);
    out_.report.skipped.push_back({at.source, at.line, at.field, reason});
    throw SkipItem{};
  }
  /// A parameter outside the subset: InputError, or (lenient) recorded and ignored.
  void ignore(const InputLocation& at, const std::string& reason) const {
    if (!lenient_) throw InputError(at, reason);
    out_.report.skipped.push_back({at.source, at.line, at.field, reason + " (ignored)"});
  }
  /// A mapping with an assumption worth stating (once per kind).
  void note(const InputLocation& at, const std::string& text) const {
    for (const ImportItem& n : out_.report.notes)
      if (n.item == at.field && n.reason == text) return;
    out_.report.notes.push_back({at.source, at.line, at.field, text});
  }
  bool lenient() const { return lenient_; }

 private:
  ImportedScene& out_;
  bool lenient_;
};

/// Starts the report of importing `path` in `format`; returns the folder its relative file names
/// resolve against ("." for a bare file name), which is also the imported scene's base_dir.
inline std::string begin_import(ImportedScene& out, const std::string& path, const char* format) {
  const std::string d = std::filesystem::path(path).parent_path().string();
  out.base_dir = d.empty() ? "." : d;
  out.report.format = format;
  out.report.source = path;
  return out.base_dir;
}

/// sin and cos of an angle in degrees, exact at multiples of 90 degrees (so that a rotation by 90
/// keeps integer coordinates integer, as a hand-written scene has them).
inline std::pair<double, double> sin_cos_deg(double deg) {
  const double q = deg / 90.0;
  if (q == std::round(q) && std::abs(q) < 1e9) {
    const long k = ((static_cast<long>(q) % 4) + 4) % 4;
    static constexpr double s[4] = {0, 1, 0, -1}, c[4] = {1, 0, -1, 0};
    return {s[k], c[k]};
  }
  return {std::sin(deg * constants::kDegree), std::cos(deg * constants::kDegree)};
}

/// The rotation by `deg` about `axis` (normalised; Rodrigues: cos I + sin [a]x + (1 - cos) a a^T).
inline Eigen::Matrix3d rotation(double deg, Vec3 axis) {
  axis.normalize();
  const auto [s, c] = sin_cos_deg(deg);
  Eigen::Matrix3d k;
  k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  return c * Eigen::Matrix3d::Identity() + s * k + (1.0 - c) * axis * axis.transpose();
}

/// v when it is a whole number in [lo, hi] (checked before any conversion to int), else none.
inline std::optional<int> whole_in(double v, int lo, int hi) {
  if (!(v >= lo && v <= hi) || v != std::floor(v)) return std::nullopt;
  return static_cast<int>(v);
}

inline json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
inline Vec3 apply_point(const Mat4& m, const Vec3& p) { return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>(); }
inline bool is_identity(const Mat4& m) { return m == Mat4::Identity(); }
inline json row_major(const Mat4& m) {
  json a = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(m(r, c));
  return a;
}

/// The uniform scale s of a similarity (a rotation times s, possibly mirrored), or none.
inline std::optional<double> similarity_scale(const Eigen::Matrix3d& l) {
  const double s = l.col(0).norm();
  if (!(s > 0.0)) return std::nullopt;
  const Eigen::Matrix3d g = l.transpose() * l / (s * s);
  if ((g - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9) return std::nullopt;
  return s;
}

/// Whether a JSON material has a texture (an image or a checkerboard): checked once, as it is made.
inline bool has_texture(const json& material) {
  const std::string text = material.dump();
  return text.find("\"texture\"") != std::string::npos || text.find("\"checkerboard\"") != std::string::npos;
}

/// The uniform scale of the placement `l` of a sphere or disk (`what`), or (second) why it cannot
/// be one: a non-uniform scale or shear, or a rotation of a textured one, whose (u, v) spectrad
/// takes about the world axes where `format` takes them about the object's.
inline std::pair<double, std::string> placed_scale(const Eigen::Matrix3d& l, bool textured, const std::string& what,
                                                   const std::string& format) {
  const std::optional<double> k = similarity_scale(l);
  if (!k) return {0.0, "a " + what + " under a non-uniform scale or shear is not supported"};
  if (textured && (l / *k - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-12)
    return {0.0, "a textured " + what + " under a rotation: spectrad's (u, v) on it are about the world axes, " +
                     format + " about the object's"};
  return {*k, ""};
}

/// The luminance of linear RGB relative to the space's white (the Y row of RGB -> XYZ over its sum).
inline double relative_luminance(const Eigen::Vector3d& rgb, RgbSpace space) {
  const Eigen::RowVector3d y = rgb_to_native_xyz_matrix(space).row(1);
  return y.dot(rgb) / y.sum();
}

}  // namespace spectrad::scene::import_detail
