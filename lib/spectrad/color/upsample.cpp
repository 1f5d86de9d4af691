#include "spectrad/color/upsample.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/csv.h"
#include "spectrad/spectrum/detail/embedded_tables.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad {
namespace {

// Smits 1999, Sec. 3: 10 equal bins over [380, 720] nm.
constexpr double kLo = 380.0, kHi = 720.0;
constexpr int kBins = 10;
constexpr double kWidth = (kHi - kLo) / kBins;  // 34 nm

enum Basis { White, Cyan, Magenta, Yellow, Red, Green, Blue, kBasisCount };

using BasisTable = std::array<std::array<double, kBins>, kBasisCount>;

const BasisTable& smits_basis() {
  static const BasisTable table = [] {
    const embedded::Table& t = embedded::table("spectrad/smits1999_basis");
    const SpectraCsv csv = parse_spectra_csv(t.text, t.origin, Extrapolation::Clamp);
    static constexpr std::array<const char*, kBasisCount> names{"white", "cyan",  "magenta", "yellow",
                                                                "red",   "green", "blue"};
    BasisTable out{};
    for (int k = 0; k < kBasisCount; ++k) {
      const auto it =
          std::find_if(csv.spectra.begin(), csv.spectra.end(), [&](const Spectrum& s) { return s.name() == names[k]; });
      if (it == csv.spectra.end()) throw InputError({t.origin, 0, names[k]}, "column missing");
      if (it->grid().size() != kBins) throw InputError({t.origin, 0, names[k]}, "expected 10 bins");
      for (int i = 0; i < kBins; ++i) {
        const double centre = kLo + kWidth * (i + 0.5);
        if (std::abs(it->grid()[i] - centre) > 1e-9)
          throw InputError({t.origin, i + 1, "wavelength_nm"}, "expected the bin centre " + std::to_string(centre));
        out[k][i] = it->values()[i];
      }
    }
    return out;
  }();
  return table;
}

Spectrum smits(const Eigen::Vector3d& c) {
  const BasisTable& B = smits_basis();
  std::array<double, kBasisCount> w{};
  const double r = c.x(), g = c.y(), b = c.z();
  // Smits 1999, Sec. 3 (the decomposition by the smallest, then the larger, channel).
  if (r <= g && r <= b) {
    w[White] = r;
    if (g <= b) {
      w[Cyan] = g - r;
      w[Blue] = b - g;
    } else {
      w[Cyan] = b - r;
      w[Green] = g - b;
    }
  } else if (g <= r && g <= b) {
    w[White] = g;
    if (r <= b) {
      w[Magenta] = r - g;
      w[Blue] = b - r;
    } else {
      w[Magenta] = b - g;
      w[Red] = r - b;
    }
  } else {
    w[White] = b;
    if (r <= g) {
      w[Yellow] = r - b;
      w[Green] = g - r;
    } else {
      w[Yellow] = g - b;
      w[Red] = r - g;
    }
  }
  std::array<double, kBins> bins{};
  for (int k = 0; k < kBasisCount; ++k)
    for (int i = 0; i < kBins; ++i) bins[i] += w[k] * B[k][i];
  std::vector<double> knots;
  for (int i = 1; i < kBins; ++i) knots.push_back(kLo + kWidth * i);
  SpectrumInfo info{"smits1999(" + std::to_string(r) + "," + std::to_string(g) + "," + std::to_string(b) + ")",
                    "reflectance", "1", "Smits 1999 RGB-to-spectrum upsampling of linear Rec. 709 RGB"};
  return Spectrum::analytic(
      [bins](double nm) {
        const int i = std::clamp(static_cast<int>(std::floor((nm - kLo) / kWidth)), 0, kBins - 1);
        return bins[static_cast<std::size_t>(i)];
      },
      kLo, kHi, Extrapolation::Clamp, std::move(info), std::move(knots));
}

// c2 with S(c2) = v: the flat spectrum's coefficient (+-inf at 0 and 1).
double flat_coefficient(double v) {
  if (v <= 0.0) return -std::numeric_limits<double>::infinity();
  if (v >= 1.0) return std::numeric_limits<double>::infinity();
  return (v - 0.5) / std::sqrt(v * (1.0 - v));
}

void check_channels(const Eigen::Vector3d& rgb, const std::string& field, double max, const char* method) {
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(rgb[c]) || rgb[c] < 0.0 || rgb[c] > max)
      throw InputError({field, 0, std::string(1, "rgb"[c])}, std::string(method) + " takes RGB reflectance " +
                                                                 (std::isinf(max) ? "finite and >= 0" : "in [0, 1]") +
                                                                 " (got " + std::to_string(rgb[c]) + ")");
  }
}

}  // namespace

Spectrum sigmoid_polynomial_spectrum(const Eigen::Vector3d& c) {
  SigmoidPolynomial s;
  s.c = c;
  return s.spectrum();
}

namespace {
// The fits of the colours seen so far: the library's one cache of results (bounded).
constexpr std::size_t kJhCacheSize = 1 << 16;  // about 8 MB of fits
struct JhCache {
  std::mutex mu;
  std::map<std::pair<RgbSpace, std::array<double, 3>>, SigmoidFit> fits;
};
JhCache& jh_cache() {
  static JhCache c;
  return c;
}
}  // namespace

SigmoidFit fit_jakob_hanika(const Eigen::Vector3d& rgb, const std::string& field, RgbSpace space) {
  check_channels(rgb, field, 1.0, "jakob-hanika2019");
  // The fits are cached for the process, keyed by the exact input (a scene's RGB parameters
  // are constants, so the colours a run needs are few), at most kJhCacheSize of them
  // (emptied when full); clear_jakob_hanika_cache() empties it.
  auto& [mu, cache] = jh_cache();
  const std::pair<RgbSpace, std::array<double, 3>> key{space, {rgb[0], rgb[1], rgb[2]}};
  {
    std::lock_guard<std::mutex> g(mu);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const SigmoidModel::Fit f = SigmoidModel::of(space).fit(rgb);
  SigmoidFit fit;
  fit.spectrum = f.spectrum;
  fit.coefficients =
      f.spectrum.flat ? Eigen::Vector3d(0.0, 0.0, flat_coefficient(f.spectrum.flat_value)) : f.spectrum.c;
  fit.delta_e76 = f.delta_e76;
  fit.iterations = f.iterations;
  std::lock_guard<std::mutex> g(mu);
  if (cache.size() >= kJhCacheSize) cache.clear();
  cache.emplace(key, fit);
  return fit;
}

void clear_jakob_hanika_cache() {
  auto& [mu, cache] = jh_cache();
  std::lock_guard<std::mutex> g(mu);
  cache.clear();
}

const Vocabulary<UpsampleMethod>& upsample_method_names() {
  static constexpr Entry<UpsampleMethod> kTerms[] = {
      {UpsampleMethod::Smits1999,
       {"smits1999", "Smits 1999: sums of white, CMY and RGB spectra, constant on 10 bins (JGT 4(4))", "smits"}},
      {UpsampleMethod::JakobHanika2019,
       {"jakob-hanika2019", "Jakob & Hanika 2019: a smooth sigmoid of a quadratic, fitted per colour (CGF 38(2))",
        "jakob2019"}},
  };
  static constexpr Vocabulary<UpsampleMethod> kVocabulary("upsample-method", "an upsampling method",
                                                          "RGB reflectance to a reflectance spectrum", kTerms);
  return kVocabulary;
}

UpsampleMethod parse_upsample_method(std::string_view name, const std::string& option) {
  return upsample_method_names().parse(name, "upsampling", option);
}

const char* to_string(UpsampleMethod m) { return upsample_method_names().name_of(m); }

Spectrum upsample_rgb(const Eigen::Vector3d& rgb, UpsampleMethod method, const std::string& field, RgbSpace space) {
  switch (method) {
    case UpsampleMethod::Smits1999:
      if (space != RgbSpace::LinRec709)
        throw InputError({field, 0, "upsampling"}, std::string("smits1999 is defined for linear Rec. 709 RGB only (its "
                                                               "basis was fitted to those primaries); ") +
                                                       to_string(space) + " takes jakob-hanika2019");
      check_channels(rgb, field, std::numeric_limits<double>::infinity(), "smits1999");
      return smits(rgb);
    case UpsampleMethod::JakobHanika2019: return fit_jakob_hanika(rgb, field, space).spectrum.spectrum();
  }
  throw Error("upsample_rgb: unknown method");
}

UpsampleRoundTrip upsample_round_trip(const Eigen::Vector3d& rgb, UpsampleMethod method, ObserverId obs,
                                      RgbSpace space) {
  return round_trip(rgb, upsample_rgb(rgb, method, "rgb", space), obs, space);
}

UpsampleRoundTrip round_trip(const Eigen::Vector3d& rgb, const Spectrum& spectrum, ObserverId obs, RgbSpace space) {
  UpsampleRoundTrip rt;
  rt.input = rgb;
  rt.output = rgb_model_reflectance(spectrum, space, obs);
  rt.max_abs_error = (rt.output - rt.input).cwiseAbs().maxCoeff();
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(space);
  auto xyz = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d x = N * v;
    return XYZ{x.x(), x.y(), x.z()};
  };
  const XYZ white = xyz(Eigen::Vector3d::Ones());
  rt.delta_e2000 = delta_e_2000(to_Lab(xyz(rt.input), white), to_Lab(xyz(rt.output), white));
  return rt;
}

}  // namespace spectrad
