#include "spectrad/color/sigmoid.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/detail/sigmoid_tables.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/numeric/parallel.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/spectrum/wavelength_grid.h"

namespace spectrad {

static_assert(std::endian::native == std::endian::little, "the table files are little-endian float32");

namespace {
constexpr double kLo = kVisibleMinNm, kSpan = kVisibleMaxNm - kVisibleMinNm;  // t in [0, 1] over 360-830 nm

// CIELAB's f and its derivative (CIE 15:2004 eqs. 8.1-8.6: the cube root above (6/29)^3, the
// linear segment t / (3 (6/29)^2) + 4/29 below).
constexpr double kDelta = 6.0 / 29.0;
double lab_f_prime(double t) {
  return t > kDelta * kDelta * kDelta ? 1.0 / (3.0 * std::cbrt(t * t)) : 1.0 / (3.0 * kDelta * kDelta);
}
}  // namespace

double sigmoid(double x) {
  // Beyond |x| = 1e150, x^2 overflows (x / sqrt(inf) would give 1/2): the limits, as for +-inf.
  if (!(std::abs(x) < 1e150)) return x > 0 ? 1.0 : 0.0;
  return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x));
}

SigmoidPolynomial SigmoidPolynomial::constant(double v) {
  SigmoidPolynomial s;
  s.flat = true;
  s.flat_value = v;
  s.tail_cap = v;
  return s;
}

double SigmoidPolynomial::operator()(double nm) const {
  if (flat) return flat_value;
  const double t = std::clamp((nm - kLo) / kSpan, 0.0, 1.0);
  const double r = sigmoid((c.x() * t + c.y()) * t + c.z());
  return nm > kSigmoidTailNm ? std::min(r, tail_cap) : r;
}

Spectrum SigmoidPolynomial::spectrum(std::string name) const {
  SpectrumInfo info{std::move(name), "reflectance", "1",
                    "Jakob & Hanika 2019 sigmoid polynomial (t = (nm - 360) / 470), R <= max(r, g, b) above 760 nm"};
  const SigmoidPolynomial s = *this;
  return Spectrum::analytic([s](double nm) { return s(nm); }, kLo, kLo + kSpan, Extrapolation::Clamp, std::move(info));
}

// ---- the model ------------------------------------------------------------------------------

SigmoidModel::SigmoidModel(RgbSpace space) : space_(space) {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum white = rgb_model_reference_white(space);
  N_ = rgb_to_native_xyz_matrix(space);
  const Eigen::Matrix3d Ninv = N_.inverse();
  // Two Gauss-Legendre nodes in each 1 nm interval, (i + 1/2 -+ 1/(2 sqrt 3)) nm, weight 1/2:
  // the CMFs and the white are linear within an interval (1 nm tables), their product
  // quadratic, so the rule is exact for R linear there and its error is O(h^4 R''); this is
  // the library's exact integration (color/xyz_kernel.h) to < 1e-7 in RGB, where a 1 nm
  // trapezoid rule differed by a few 1e-5 (a Delta E2000 of up to 4e-3 for steep sigmoids).
  const double d = 0.5 / std::sqrt(3.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const int interval = k / 2;  // two nodes per 1 nm interval
    const double nm = kLo + static_cast<double>(interval) + 0.5 + (k % 2 == 0 ? -d : d);
    const XYZ c = obs.at(nm);
    const double s = 0.5 * white(nm);
    w_[static_cast<std::size_t>(k)] = Ninv * Eigen::Vector3d(c.X * s, c.Y * s, c.Z * s);
    t_[static_cast<std::size_t>(k)] = (nm - kLo) / kSpan;
    sum += w_[static_cast<std::size_t>(k)];
  }
  for (auto& wi : w_) wi = wi.cwiseQuotient(sum);  // R = 1 gives (1, 1, 1) exactly
  white_ = N_ * Eigen::Vector3d::Ones();
}

const SigmoidModel& SigmoidModel::of(RgbSpace space) {
  static std::mutex mu;
  static std::map<RgbSpace, std::unique_ptr<SigmoidModel>> models;
  std::lock_guard<std::mutex> g(mu);
  auto& m = models[space];
  if (!m) m.reset(new SigmoidModel(space));
  return *m;
}

Eigen::Vector3d SigmoidModel::rgb(const SigmoidPolynomial& s) const {
  if (s.flat) return Eigen::Vector3d::Constant(s.flat_value);
  Eigen::Vector3d rho = Eigen::Vector3d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const double t = t_[static_cast<std::size_t>(i)];
    double r = sigmoid((s.c.x() * t + s.c.y()) * t + s.c.z());
    if (i >= kTailStart) r = std::min(r, s.tail_cap);
    rho += w_[static_cast<std::size_t>(i)] * r;
  }
  return rho;
}

Eigen::Vector3d SigmoidModel::lab(const Eigen::Vector3d& rgb) const {
  const Eigen::Vector3d x = N_ * rgb;
  const Lab l = to_Lab({x.x(), x.y(), x.z()}, {white_.x(), white_.y(), white_.z()});
  return {l.L, l.a, l.b};
}

SigmoidModel::Fit SigmoidModel::solve(const Eigen::Vector3d& rgb, const Eigen::Vector3d& start,
                                      int max_iterations) const {
  const Eigen::Vector3d target = lab(rgb);
  const double cap = rgb.maxCoeff();
  // rho(c) and d rho / d c, with the tail clamp (whose derivative is 0 where it holds).
  auto eval = [&](const Eigen::Vector3d& c, Eigen::Matrix3d* J) {
    Eigen::Vector3d rho = Eigen::Vector3d::Zero();
    if (J) J->setZero();
    for (int i = 0; i < kSamples; ++i) {
      const double t = t_[static_cast<std::size_t>(i)];
      const double x = (c.x() * t + c.y()) * t + c.z();
      const double q = 1.0 + x * x;
      double r = 0.5 + x / (2.0 * std::sqrt(q));
      double dr = 0.5 / (q * std::sqrt(q));  // S'(x) = 1 / (2 (1 + x^2)^(3/2))
      if (i >= kTailStart && r > cap) {
        r = cap;
        dr = 0.0;
      }
      const Eigen::Vector3d& w = w_[static_cast<std::size_t>(i)];
      rho += w * r;
      if (J && dr != 0.0) {
        const Eigen::Vector3d g = w * dr;
        J->col(0) += g * (t * t);
        J->col(1) += g * t;
        J->col(2) += g;
      }
    }
    return rho;
  };
  // d Lab / d rho = d Lab / d XYZ  N.
  auto lab_jacobian = [&](const Eigen::Vector3d& rho) {
    const Eigen::Vector3d X = N_ * rho;
    const double fx = lab_f_prime(X.x() / white_.x()) / white_.x();
    const double fy = lab_f_prime(X.y() / white_.y()) / white_.y();
    const double fz = lab_f_prime(X.z() / white_.z()) / white_.z();
    Eigen::Matrix3d D;
    D << 0.0, 116.0 * fy, 0.0, 500.0 * fx, -500.0 * fy, 0.0, 0.0, 200.0 * fy, -200.0 * fz;
    return Eigen::Matrix3d(D * N_);
  };
  Fit fit;
  Eigen::Vector3d c = start;
  Eigen::Matrix3d Jr;
  Eigen::Vector3d rho = eval(c, &Jr);
  Eigen::Vector3d r = lab(rho) - target;
  double mu = 1e-4;
  int stalled = 0;  // accepted steps in a row that gained < 0.1 %: a colour out of reach
  for (; fit.iterations < max_iterations && r.norm() > 1e-7 && stalled < 4; ++fit.iterations) {
    const Eigen::Matrix3d J = lab_jacobian(rho) * Jr;
    const Eigen::Matrix3d JtJ = J.transpose() * J;
    const Eigen::Vector3d g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 24 && !improved; ++tries) {
      Eigen::Matrix3d A = JtJ;
      A.diagonal() += mu * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::Vector3d cn = c - A.ldlt().solve(g);
      if (!cn.allFinite()) {
        mu *= 10.0;
        continue;
      }
      Eigen::Matrix3d Jn;
      const Eigen::Vector3d rhon = eval(cn, &Jn);
      const Eigen::Vector3d rn = lab(rhon) - target;
      if (rn.norm() < r.norm()) {
        stalled = rn.norm() > 0.999 * r.norm() ? stalled + 1 : 0;
        c = cn;
        rho = rhon;
        Jr = Jn;
        r = rn;
        mu = std::max(mu * 0.1, 1e-12);
        improved = true;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved) break;  // at the sigmoid's limit (a channel at 0 or 1): best effort
  }
  fit.spectrum.c = c;
  fit.spectrum.tail_cap = cap;
  fit.delta_e76 = r.norm();
  return fit;
}

SigmoidModel::Fit SigmoidModel::fit(const Eigen::Vector3d& rgb) const {
  if (rgb.x() == rgb.y() && rgb.y() == rgb.z()) return {SigmoidPolynomial::constant(rgb.x()), 0.0, 0};
  // Continuation: targets move from grey to rgb in steps, each solved from the last.
  constexpr int kSteps = 8;
  const Eigen::Vector3d grey = Eigen::Vector3d::Constant(0.5);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();  // R = 1/2
  Fit f;
  int iterations = 0;
  for (int step = 1; step <= kSteps; ++step) {
    const double a = static_cast<double>(step) / kSteps;
    const Eigen::Vector3d target = step == kSteps ? rgb : Eigen::Vector3d(grey + a * (rgb - grey));
    f = solve(target, c);
    c = f.spectrum.c;
    iterations += f.iterations;
  }
  f.iterations = iterations;
  return f;
}

SigmoidModel::Fit SigmoidModel::refine(const Eigen::Vector3d& rgb, const SigmoidPolynomial& start) const {
  if (start.flat || (rgb.x() == rgb.y() && rgb.y() == rgb.z())) return {SigmoidPolynomial::constant(rgb.x()), 0.0, 0};
  Fit f = solve(rgb, start.c, 12);
  if (f.delta_e76 > 1e-5) {
    Fit g = fit(rgb);
    g.iterations += f.iterations;
    if (g.delta_e76 < f.delta_e76) f = g;
  }
  return f;
}

// ---- the table ------------------------------------------------------------------------------

double sigmoid_table_z(double x) {
  auto smoothstep = [](double v) { return v * v * (3.0 - 2.0 * v); };
  return smoothstep(smoothstep(x));
}

namespace {
Eigen::Vector3d node_rgb(int l, double z, double x, double y) {
  Eigen::Vector3d rgb;
  rgb[l] = z;
  rgb[(l + 1) % 3] = x * z;
  rgb[(l + 2) % 3] = y * z;
  return rgb;
}
}  // namespace

std::vector<std::array<float, 3>> SigmoidTable::fit_chain(RgbSpace space, int res, int l, int yi, int xi) {
  const SigmoidModel& m = SigmoidModel::of(space);
  std::vector<std::array<float, 3>> out(static_cast<std::size_t>(res));
  const double x = static_cast<double>(xi) / (res - 1), y = static_cast<double>(yi) / (res - 1);
  const int start = res / 5;
  auto fit_at = [&](int k, const Eigen::Vector3d& from) {
    const Eigen::Vector3d rgb = node_rgb(l, sigmoid_table_z(static_cast<double>(k) / (res - 1)), x, y);
    SigmoidModel::Fit f = m.solve(rgb, from, 30);
    // The chain's first node starts from grey's coefficients, a poor start for a saturated
    // colour: there the per-colour fit's continuation is tried too. Further along a chain the
    // neighbour's coefficients are the better start, and a residual left is a colour the
    // family cannot reach (the wide gamuts' corners).
    if (k == start && f.delta_e76 > 1e-4) {
      const SigmoidModel::Fit g = m.fit(rgb);
      if (!g.spectrum.flat && g.delta_e76 < f.delta_e76) f = g;
    }
    out[static_cast<std::size_t>(k)] = {static_cast<float>(f.spectrum.c.x()), static_cast<float>(f.spectrum.c.y()),
                                        static_cast<float>(f.spectrum.c.z())};
    return f.spectrum.c;
  };
  Eigen::Vector3d c = fit_at(start, Eigen::Vector3d::Zero());
  const Eigen::Vector3d at_start = c;
  for (int k = start + 1; k < res; ++k) c = fit_at(k, c);
  c = at_start;
  for (int k = start - 1; k >= 0; --k) c = fit_at(k, c);
  return out;
}

SigmoidTable SigmoidTable::generate(RgbSpace space, int res, int threads) {
  if (res < 2 || res > 256) throw InputError({"sigmoid table", 0, "resolution"}, "must be in [2, 256]");
  SigmoidTable t;
  t.space_ = space;
  t.res_ = res;
  t.z_.resize(static_cast<std::size_t>(res));
  for (int k = 0; k < res; ++k)
    t.z_[static_cast<std::size_t>(k)] = static_cast<float>(sigmoid_table_z(k / (res - 1.0)));
  t.data_.assign(static_cast<std::size_t>(3) * res * res * res * 3, 0.0f);
  SigmoidModel::of(space);  // built once, before the threads
  const std::size_t chains = std::size_t{3} * static_cast<std::size_t>(res) * static_cast<std::size_t>(res);
  numeric::parallel_for(
      chains, 1,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t n = b; n < e; ++n) {
          const int l = static_cast<int>(n) / (res * res), j = static_cast<int>(n) / res % res,
                    i = static_cast<int>(n) % res;
          const auto chain = fit_chain(space, res, l, j, i);
          for (int k = 0; k < res; ++k)
            std::memcpy(&t.data_[t.index(l, k, j, i)], chain[static_cast<std::size_t>(k)].data(), 3 * sizeof(float));
        }
      },
      threads);
  return t;
}

std::array<float, 3> SigmoidTable::at(int l, int k, int j, int i) const {
  const float* p = &data_[index(l, k, j, i)];
  return {p[0], p[1], p[2]};
}

SigmoidPolynomial SigmoidTable::lookup(const Eigen::Vector3d& in) const {
  if (!in.allFinite()) return SigmoidPolynomial::constant(0.0);  // callers check; never an index from NaN
  const Eigen::Vector3d rgb = in.cwiseMax(0.0).cwiseMin(1.0);
  if (rgb.x() == rgb.y() && rgb.y() == rgb.z()) return SigmoidPolynomial::constant(rgb.x());
  // The largest channel (pbrt-v4's tie rule).
  const int l = rgb.x() > rgb.y() ? (rgb.x() > rgb.z() ? 0 : 2) : (rgb.y() > rgb.z() ? 1 : 2);
  const double z = rgb[l];
  const double scale = (res_ - 1) / z;
  const double x = rgb[(l + 1) % 3] * scale, y = rgb[(l + 2) % 3] * scale;
  const int xi = std::min(static_cast<int>(x), res_ - 2), yi = std::min(static_cast<int>(y), res_ - 2);
  const auto it = std::upper_bound(z_.begin(), z_.end(), static_cast<float>(z));
  const int zi = std::clamp(static_cast<int>(it - z_.begin()) - 1, 0, res_ - 2);
  const double dx = x - xi, dy = y - yi;
  const double z0 = z_[static_cast<std::size_t>(zi)], z1 = z_[static_cast<std::size_t>(zi) + 1];
  const double dz = std::clamp((z - z0) / (z1 - z0), 0.0, 1.0);
  SigmoidPolynomial s;
  for (int c = 0; c < 3; ++c) {
    auto v = [&](int dk, int dj, int di) {
      return static_cast<double>(data_[index(l, zi + dk, yi + dj, xi + di) + static_cast<std::size_t>(c)]);
    };
    const double c00 = (1 - dx) * v(0, 0, 0) + dx * v(0, 0, 1), c01 = (1 - dx) * v(0, 1, 0) + dx * v(0, 1, 1);
    const double c10 = (1 - dx) * v(1, 0, 0) + dx * v(1, 0, 1), c11 = (1 - dx) * v(1, 1, 0) + dx * v(1, 1, 1);
    s.c[c] = (1 - dz) * ((1 - dy) * c00 + dy * c01) + dz * ((1 - dy) * c10 + dy * c11);
  }
  s.tail_cap = z;
  return s;
}

SigmoidModel::Fit SigmoidTable::upsample(const Eigen::Vector3d& rgb) const {
  const Eigen::Vector3d c = rgb.cwiseMax(0.0).cwiseMin(1.0);
  return SigmoidModel::of(space_).refine(c, lookup(c));
}

// ---- the binary form ------------------------------------------------------------------------

namespace {
constexpr char kMagic[16] = {'S', 'P', 'E', 'C', 'T', 'R', 'A', 'D', '-', 'S', 'I', 'G', 'M', 'O', 'I', 'D'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeader = 64;
}  // namespace

std::string SigmoidTable::serialize() const {
  std::string out(kHeader, '\0');
  std::memcpy(out.data(), kMagic, 16);
  const auto res = static_cast<std::uint32_t>(res_);
  std::memcpy(out.data() + 16, &kVersion, 4);
  std::memcpy(out.data() + 20, &res, 4);
  const std::string name = to_string(space_);
  std::memcpy(out.data() + 24, name.data(), std::min<std::size_t>(name.size(), 39));
  out.append(reinterpret_cast<const char*>(z_.data()), z_.size() * sizeof(float));
  out.append(reinterpret_cast<const char*>(data_.data()), data_.size() * sizeof(float));
  return out;
}

SigmoidTable SigmoidTable::parse(std::string_view bytes, const std::string& origin) {
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, 16) != 0)
    throw InputError({origin, 0, "header"}, "not a spectrad sigmoid table");
  std::uint32_t version = 0, res = 0;
  std::memcpy(&version, bytes.data() + 16, 4);
  std::memcpy(&res, bytes.data() + 20, 4);
  if (version != kVersion)
    throw InputError({origin, 0, "version"},
                     "version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
  if (res < 2 || res > 256) throw InputError({origin, 0, "resolution"}, "must be in [2, 256]");
  const std::string name(bytes.data() + 24, strnlen(bytes.data() + 24, 40));
  SigmoidTable t;
  t.space_ = parse_rgb_space(name, "space");
  t.res_ = static_cast<int>(res);
  const std::size_t nz = res, nd = static_cast<std::size_t>(3) * res * res * res * 3;
  if (bytes.size() != kHeader + (nz + nd) * sizeof(float))
    throw InputError({origin, 0, "size"}, std::to_string(bytes.size()) + " bytes, expected " +
                                              std::to_string(kHeader + (nz + nd) * sizeof(float)));
  t.z_.resize(nz);
  t.data_.resize(nd);
  std::memcpy(t.z_.data(), bytes.data() + kHeader, nz * sizeof(float));
  std::memcpy(t.data_.data(), bytes.data() + kHeader + nz * sizeof(float), nd * sizeof(float));
  for (std::size_t k = 0; k < nz; ++k)
    if (!std::isfinite(t.z_[k]) || (k > 0 && !(t.z_[k] > t.z_[k - 1])))
      throw InputError({origin, 0, "z nodes"}, "must be finite and increasing");
  for (float v : t.data_)
    if (!std::isfinite(v)) throw InputError({origin, 0, "coefficients"}, "must be finite");
  return t;
}

const SigmoidTable& SigmoidTable::builtin(RgbSpace space) {
  static std::mutex mu;
  static std::map<RgbSpace, std::unique_ptr<SigmoidTable>> tables;
  std::lock_guard<std::mutex> g(mu);
  auto& t = tables[space];
  if (!t) {
    const std::string_view bytes = detail::embedded_sigmoid_table(space);
    if (bytes.empty())
      throw Error(std::string("no sigmoid table is built in for ") + to_string(space) +
                  " (this program was linked without them)");
    t = std::make_unique<SigmoidTable>(parse(bytes, std::string("<builtin sigmoid table ") + to_string(space) + ">"));
  }
  return *t;
}

}  // namespace spectrad
