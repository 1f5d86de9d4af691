#include "spectrad/brdf/merl.h"

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/brdf/rgb_projected.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;
constexpr std::size_t kCount = static_cast<std::size_t>(kMerlThetaH) * kMerlThetaD * kMerlPhiD;

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  // Rodrigues' rotation formula.
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + axis * (axis.dot(v) * (1.0 - c)) + axis.cross(v) * s;
}

int band(double nm) {
  if (nm < 380.0 || nm > 780.0) return -1;
  if (nm < 500.0) return 2;  // blue
  if (nm < 600.0) return 1;  // green
  return 0;                  // red
}

class Merl final : public Brdf {
 public:
  Merl(MerlData d, std::string path) : d_(std::move(d)), path_(std::move(path)) {}
  std::string name() const override { return "merl:" + path_; }
  unsigned flags() const override { return kNone; }  // measured: nothing holds by construction
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    SampledSpectrum v = SampledSpectrum::Zero(l.size());
    if (below_horizon(wi) || below_horizon(wo)) return v;
    const auto a = half_diff_angles(wi, wo);
    const std::size_t idx = merl_index(a[0], a[2], a[3]);
    for (std::size_t i = 0; i < l.size(); ++i) {
      const int b = band(l.nm(i));
      if (b < 0) continue;
      const double s = d_.rgb[b][idx];
      v[static_cast<Eigen::Index>(i)] = s > 0.0 ? s * kMerlScale[b] : 0.0;
    }
    return v;
  }

 private:
  MerlData d_;
  std::string path_;
};
}  // namespace

const char* merl_promotion() {
  return "box bands: blue 380-500 nm, green 500-600 nm, red 600-780 nm; written at 440, 550, 650 nm";
}

std::array<double, 4> half_diff_angles(const Vec3& wi, const Vec3& wo) {
  const Vec3 h = (wi + wo).normalized();
  const double theta_h = std::acos(std::clamp(h.z(), -1.0, 1.0));
  const double phi_h = std::atan2(h.y(), h.x());
  const Vec3 tmp = rotate(wi, Vec3::UnitZ(), -phi_h);
  const Vec3 d = rotate(tmp, Vec3::UnitY(), -theta_h);
  return {theta_h, phi_h, std::acos(std::clamp(d.z(), -1.0, 1.0)), std::atan2(d.y(), d.x())};
}

std::size_t merl_index(double theta_h, double theta_d, double phi_d) {
  int i = 0;
  if (theta_h > 0.0)
    i = std::clamp(static_cast<int>(std::sqrt(theta_h / (0.5 * kPi)) * kMerlThetaH), 0, kMerlThetaH - 1);
  const int j = std::clamp(static_cast<int>(theta_d / (0.5 * kPi) * kMerlThetaD), 0, kMerlThetaD - 1);
  if (phi_d < 0.0) phi_d += kPi;
  const int k = std::clamp(static_cast<int>(phi_d / kPi * kMerlPhiD), 0, kMerlPhiD - 1);
  return static_cast<std::size_t>(k) +
         kMerlPhiD * (static_cast<std::size_t>(j) + kMerlThetaD * static_cast<std::size_t>(i));
}

void merl_cell_directions(int i, int j, int k, Vec3& wi, Vec3& wo) {
  // Cell centres in the index variables, mapped back to angles.
  const double th = std::pow((i + 0.5) / kMerlThetaH, 2) * 0.5 * kPi;
  const double td = (j + 0.5) / kMerlThetaD * 0.5 * kPi;
  const double pd = (k + 0.5) / kMerlPhiD * kPi;
  const Vec3 d = warp::spherical(std::cos(td), pd);
  // Inverse of half_diff_angles with phi_h = 0: wi = rot_y(theta_h) d, wo = reflect about h.
  wi = rotate(d, Vec3::UnitY(), th);
  const Vec3 h = warp::spherical(std::cos(th), 0.0);
  wo = 2.0 * h.dot(wi) * h - wi;
}

MerlData read_merl(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({path, 0, ""}, "no such file");
  const auto size = std::filesystem::file_size(path, ec);
  const std::uintmax_t expect = 12 + 3 * kCount * sizeof(double);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open file");
  std::int32_t dims[3];
  in.read(reinterpret_cast<char*>(dims), sizeof dims);
  if (!in) throw InputError({path, 0, "header"}, "file too short for the MERL header");
  if (dims[0] != kMerlThetaH || dims[1] != kMerlThetaD || dims[2] != kMerlPhiD)
    throw InputError({path, 0, "header"}, "dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                                              " x " + std::to_string(dims[2]) + "; MERL files are 90 x 90 x 180");
  if (size != expect)
    throw InputError({path, 0, "data"},
                     "file is " + std::to_string(size) + " bytes; a MERL file is " + std::to_string(expect));
  MerlData d;
  for (auto& c : d.rgb) {
    c.resize(kCount);
    in.read(reinterpret_cast<char*>(c.data()), static_cast<std::streamsize>(kCount * sizeof(double)));
    if (!in) throw InputError({path, 0, "data"}, "truncated data");
    for (std::size_t i = 0; i < kCount; ++i) {
      if (!std::isfinite(c[i]))
        throw InputError({path, 0, "data"}, "non-finite value at offset " + std::to_string(12 + i * sizeof(double)));
      if (c[i] < 0.0) ++d.unmeasured;
    }
  }
  return d;
}

void write_merl(const Brdf& model, const std::string& path) {
  const SampledWavelengths l = SampledWavelengths::at({kMerlWavelengths[0], kMerlWavelengths[1], kMerlWavelengths[2]});
  std::vector<double> rgb[3];
  for (auto& c : rgb) c.assign(kCount, 0.0);
  for (int i = 0; i < kMerlThetaH; ++i)
    for (int j = 0; j < kMerlThetaD; ++j)
      for (int k = 0; k < kMerlPhiD; ++k) {
        Vec3 wi, wo;
        merl_cell_directions(i, j, k, wi, wo);
        const std::size_t idx = static_cast<std::size_t>(k) +
                                kMerlPhiD * (static_cast<std::size_t>(j) + kMerlThetaD * static_cast<std::size_t>(i));
        if (below_horizon(wi) || below_horizon(wo)) {
          for (auto& c : rgb) c[idx] = -1.0;  // below the horizon: not measurable
          continue;
        }
        const SampledSpectrum f = model.eval(wi, wo, l);
        for (int c = 0; c < 3; ++c) rgb[c][idx] = f[c] / kMerlScale[c];
      }
  io::write_file_atomically(path, [&](std::ostream& out) {
    const std::int32_t dims[3] = {kMerlThetaH, kMerlThetaD, kMerlPhiD};
    out.write(reinterpret_cast<const char*>(dims), sizeof dims);
    for (const auto& c : rgb)
      out.write(reinterpret_cast<const char*>(c.data()), static_cast<std::streamsize>(c.size() * sizeof(double)));
  });
}

BrdfPtr make_merl(const std::string& path) { return std::make_shared<Merl>(read_merl(path), path); }

ModelSpec specs::merl() {
  return measured_model(
      "merl",
      "a measured BRDF in MERL binary format (Matusik et al. 2003); RGB model: projected per evaluation on 10 nm bands",
      make_merl);
}

}  // namespace spectrad::brdf
