#include "spectrad/brdf/table.h"

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/brdf/rgb_projected.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "spectrad/brdf/merl.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/text.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/cgats.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;
constexpr int kRows = 16, kMu = 32, kPhi = 64;
constexpr double kCosineMix = 0.1;

struct Table {
  int n1, n2, n3;
  std::vector<double> nm;
  std::vector<double> v;
  std::string source;
  double at(int i, int j, int k, int w) const {
    return v[((static_cast<std::size_t>(i) * n2 + j) * n3 + k) * nm.size() + w];
  }
};

class Tabulated final : public Brdf {
 public:
  Tabulated(Table t, std::string path) : t_(std::move(t)), path_(std::move(path)) { build_cdfs(); }
  std::string name() const override { return "table:" + path_; }
  unsigned flags() const override { return kReciprocal; }  // the (theta_h, theta_d, phi_d) lookup is symmetric
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    SampledSpectrum out = SampledSpectrum::Zero(l.size());
    if (below_horizon(wi) || below_horizon(wo)) return out;
    const auto a = half_diff_angles(wi, wo);
    double pd = a[3] < 0.0 ? a[3] + kPi : a[3];
    const double x = std::sqrt(std::max(0.0, a[0]) / (0.5 * kPi)) * (t_.n1 - 1);
    const double y = a[2] / (0.5 * kPi) * (t_.n2 - 1);
    const double z = pd / kPi * (t_.n3 - 1);
    for (std::size_t q = 0; q < l.size(); ++q) {
      const double lam = l.nm(q);
      if (lam < t_.nm.front() || lam > t_.nm.back()) continue;
      std::size_t w = 0;
      while (w + 2 < t_.nm.size() && lam > t_.nm[w + 1]) ++w;
      const double tw = t_.nm.size() > 1 ? (lam - t_.nm[w]) / (t_.nm[w + 1] - t_.nm[w]) : 0.0;
      const double v0 = trilinear(x, y, z, static_cast<int>(w));
      const double v1 = t_.nm.size() > 1 ? trilinear(x, y, z, static_cast<int>(w + 1)) : v0;
      out[static_cast<Eigen::Index>(q)] = std::max(0.0, v0 + tw * (v1 - v0));
    }
    return out;
  }
  double pdf(const Vec3& wi, const Vec3& wo) const override {
    if (below_horizon(wi) || below_horizon(wo)) return 0.0;
    const int r = row(wo);
    double dphi = std::atan2(wi.y(), wi.x()) - std::atan2(wo.y(), wo.x());
    dphi -= 2.0 * kPi * std::floor(dphi / (2.0 * kPi));
    const int im = std::min(kMu - 1, static_cast<int>(wi.z() * kMu));
    const int ip = std::min(kPhi - 1, static_cast<int>(dphi / (2.0 * kPi) * kPhi));
    const double cell = pmf_[r][im * kPhi + ip] / ((1.0 / kMu) * (2.0 * kPi / kPhi));
    return kCosineMix * warp::cosine_hemisphere_pdf(wi) + (1.0 - kCosineMix) * cell;
  }
  Sample sample(const Vec3& wo, const Vec2& u_in, const SampledWavelengths& l) const override {
    Sample s;
    if (below_horizon(wo)) return s;
    Vec2 u = u_in;
    if (u[0] < kCosineMix) {
      u[0] /= kCosineMix;
      s.wi = warp::cosine_hemisphere(u);
    } else {
      u[0] = (u[0] - kCosineMix) / (1.0 - kCosineMix);
      const int r = row(wo);
      const auto& cdf = cdf_[r];
      const auto it = std::upper_bound(cdf.begin(), cdf.end(), u[0] * cdf.back());
      const int c = std::min(static_cast<int>(it - cdf.begin()), kMu * kPhi - 1);
      const double lo = c == 0 ? 0.0 : cdf[c - 1], w = cdf[c] - lo;
      const double fr = w > 0.0 ? std::clamp((u[0] * cdf.back() - lo) / w, 0.0, 1.0) : 0.5;
      const int im = c / kPhi, ip = c % kPhi;
      const double mu = (im + fr) / kMu, ph = (ip + u[1]) / kPhi * 2.0 * kPi + std::atan2(wo.y(), wo.x());
      s.wi = warp::spherical(std::clamp(mu, 1e-12, 1.0), ph);
    }
    if (below_horizon(s.wi)) return s;
    s.pdf = pdf(s.wi, wo);
    if (!(s.pdf > 0.0)) return s;
    s.weight = eval(s.wi, wo, l) * s.wi.z() / s.pdf;
    s.valid = s.weight.allFinite();
    return s;
  }

 private:
  double trilinear(double x, double y, double z, int w) const {
    const int i = std::clamp(static_cast<int>(x), 0, t_.n1 - 2), j = std::clamp(static_cast<int>(y), 0, t_.n2 - 2),
              k = std::clamp(static_cast<int>(z), 0, t_.n3 - 2);
    const double fx = std::clamp(x - i, 0.0, 1.0), fy = std::clamp(y - j, 0.0, 1.0), fz = std::clamp(z - k, 0.0, 1.0);
    double r = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c)
          r += (a ? fx : 1 - fx) * (b ? fy : 1 - fy) * (c ? fz : 1 - fz) * t_.at(i + a, j + b, k + c, w);
    return r;
  }
  int row(const Vec3& wo) const {
    return std::clamp(static_cast<int>(std::acos(std::clamp(wo.z(), 0.0, 1.0)) / (0.5 * kPi) * kRows), 0, kRows - 1);
  }
  void build_cdfs() {
    const SampledWavelengths mid = SampledWavelengths::single(t_.nm[t_.nm.size() / 2]);
    for (int r = 0; r < kRows; ++r) {
      const double to = (r + 0.5) / kRows * 0.5 * kPi;
      const Vec3 wo = warp::spherical(std::cos(to), 0.0);
      std::vector<double> p(static_cast<std::size_t>(kMu) * kPhi);
      double sum = 0.0;
      for (int im = 0; im < kMu; ++im)
        for (int ip = 0; ip < kPhi; ++ip) {
          const Vec3 wi = warp::spherical((im + 0.5) / kMu, (ip + 0.5) / kPhi * 2.0 * kPi);
          const double v = eval(wi, wo, mid)[0] * wi.z() + 1e-12;
          p[im * kPhi + ip] = v;
          sum += v;
        }
      std::vector<double> cdf(p.size());
      double acc = 0.0;
      for (std::size_t c = 0; c < p.size(); ++c) {
        p[c] /= sum;
        acc += p[c];
        cdf[c] = acc;
      }
      pmf_[r] = std::move(p);
      cdf_[r] = std::move(cdf);
    }
  }
  Table t_;
  std::string path_;
  std::vector<double> pmf_[kRows], cdf_[kRows];
};

}  // namespace

void write_brdf_table(const Brdf& model, const std::string& path, const TableResolution& r, const std::string& source) {
  if (r.theta_h < 2 || r.theta_d < 2 || r.phi_d < 2 || r.theta_h > 512 || r.theta_d > 512 || r.phi_d > 512)
    throw InputError({"brdf table", 0, "resolution"}, "each angle needs 2 to 512 nodes");
  if (r.wavelengths_nm.empty() || r.wavelengths_nm.size() > 1024)
    throw InputError({"brdf table", 0, "wavelengths"}, "1 to 1024 wavelengths");
  for (std::size_t i = 1; i < r.wavelengths_nm.size(); ++i)
    if (!(r.wavelengths_nm[i] > r.wavelengths_nm[i - 1]))
      throw InputError({"brdf table", 0, "wavelengths"}, "must increase strictly");
  const SampledWavelengths l = SampledWavelengths::at(r.wavelengths_nm);
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(r.theta_h) * r.theta_d * r.phi_d * l.size());
  for (int i = 0; i < r.theta_h; ++i)
    for (int j = 0; j < r.theta_d; ++j)
      for (int k = 0; k < r.phi_d; ++k) {
        // The last theta_h and theta_d nodes lie on the horizon, where f_r of most models
        // diverges as 1 / cos: they are sampled a quarter of a node spacing inside instead.
        const double ih = std::min(static_cast<double>(i), r.theta_h - 1.25);
        const double th = std::pow(ih / (r.theta_h - 1), 2) * 0.5 * kPi;
        const double td = std::min(static_cast<double>(j), r.theta_d - 1.25) / (r.theta_d - 1) * 0.5 * kPi;
        const double pd = static_cast<double>(k) / (r.phi_d - 1) * kPi;
        // Directions with these half/difference angles (phi_h = 0).
        const Vec3 d = warp::spherical(std::cos(td), pd);
        const double c = std::cos(th), s = std::sin(th);
        const Vec3 wi(c * d.x() + s * d.z(), d.y(), -s * d.x() + c * d.z());
        const Vec3 h(s, 0.0, c);
        const Vec3 wo = 2.0 * h.dot(wi) * h - wi;
        SampledSpectrum f =
            (!below_horizon(wi) && !below_horizon(wo)) ? model.eval(wi, wo, l) : SampledSpectrum::Zero(l.size());
        for (Eigen::Index w = 0; w < f.size(); ++w) v.push_back(f[w]);
      }
  io::write_file_atomically(path, [&](std::ostream& out) {
    out << "spectrad-brdf-table 1\ntheta_h " << r.theta_h << "\ntheta_d " << r.theta_d << "\nphi_d " << r.phi_d
        << "\nwavelengths ";
    out.precision(17);
    for (std::size_t i = 0; i < l.size(); ++i) out << (i ? "," : "") << l.nm(i);
    out << "\nsource " << source << "\nend\n";
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  });
}

BrdfPtr read_brdf_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "no such file or cannot open it");
  std::string line;
  int lineno = 0;
  Table t{0, 0, 0, {}, {}, ""};
  auto need_int = [&](const std::string& key, const std::string& val) {
    auto x = parse_finite_double(val);
    if (!x || *x != std::floor(*x) || *x < 2 || *x > 512)
      throw InputError({path, lineno, key}, "must be an integer in [2, 512]");
    return static_cast<int>(*x);
  };
  bool ended = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno > 64) break;
    if (lineno == 1) {
      if (line != "spectrad-brdf-table 1") throw InputError({path, 1, "magic"}, "not a spectrad-brdf-table 1 file");
      continue;
    }
    if (line == "end") {
      ended = true;
      break;
    }
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), val = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "theta_h")
      t.n1 = need_int(key, val);
    else if (key == "theta_d")
      t.n2 = need_int(key, val);
    else if (key == "phi_d")
      t.n3 = need_int(key, val);
    else if (key == "source")
      t.source = val;
    else if (key == "wavelengths") {
      for (const auto& c : text::split_cells(val)) {
        auto x = parse_finite_double(c);
        if (!x || *x <= 0.0) throw InputError({path, lineno, "wavelengths"}, "'" + c + "' is not a wavelength in nm");
        if (!t.nm.empty() && !(*x > t.nm.back()))
          throw InputError({path, lineno, "wavelengths"}, "must increase strictly");
        t.nm.push_back(*x);
      }
      if (t.nm.empty() || t.nm.size() > 1024) throw InputError({path, lineno, "wavelengths"}, "1 to 1024 wavelengths");
    } else {
      throw InputError({path, lineno, key}, "unknown header key");
    }
  }
  if (!ended) throw InputError({path, lineno, "end"}, "header has no 'end' line");
  if (!t.n1 || !t.n2 || !t.n3 || t.nm.empty())
    throw InputError({path, lineno, "header"}, "needs theta_h, theta_d, phi_d and wavelengths");
  const std::size_t n = static_cast<std::size_t>(t.n1) * t.n2 * t.n3 * t.nm.size();
  const auto offset = static_cast<long long>(in.tellg());
  // The data's size is checked against the file before anything is allocated (a header
  // can ask for 512^3 x 1024 values).
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec || offset < 0) throw InputError({path, 0, "data"}, "cannot determine the file size");
  const auto have = static_cast<std::uintmax_t>(file_size) - static_cast<std::uintmax_t>(offset);
  if (have != n * sizeof(double))
    throw InputError({path, 0, "data"}, std::string(have < n * sizeof(double) ? "truncated" : "trailing bytes") +
                                            ": the header asks for " + std::to_string(n) + " values (" +
                                            std::to_string(n * sizeof(double)) + " bytes) after byte " +
                                            std::to_string(offset) + "; the file has " + std::to_string(have));
  t.v.resize(n);
  in.read(reinterpret_cast<char*>(t.v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!in)
    throw InputError({path, 0, "data"},
                     "truncated: expected " + std::to_string(n) + " values after byte " + std::to_string(offset));
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(t.v[i]) || t.v[i] < 0.0)
      throw InputError({path, 0, "data"}, "value at byte " +
                                              std::to_string(offset + static_cast<long long>(i * sizeof(double))) +
                                              " is negative or not finite");
  char extra;
  if (in.read(&extra, 1)) throw InputError({path, 0, "data"}, "trailing bytes after the data");
  return std::make_shared<Tabulated>(std::move(t), path);
}

ModelSpec specs::table() {
  return measured_model("table", "spectrad's spectral BRDF table; RGB model: projected per evaluation on 10 nm bands",
                        read_brdf_table);
}

}  // namespace spectrad::brdf
