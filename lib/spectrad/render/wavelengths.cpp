#include "spectrad/render/wavelengths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "spectrad/color/bispectral.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"

namespace spectrad::render {
namespace {

// Shape of the visible-wavelength density (Radziszewski et al. 2009; pbrt-v4).
constexpr double kVisA = 0.0072, kVisC = 538.0;
// The scene density's share of the mixture (options.h).
constexpr double kMix = 0.8;

Eigen::Vector3d km_cmf(const Observer& obs, double nm) {
  const XYZ c = obs.at(nm);
  return constants::kKm * Eigen::Vector3d(c.X, c.Y, c.Z);
}

}  // namespace

// p(lambda) = a / (tanh(a (hi - c)) - tanh(a (lo - c))) sech^2(a (lambda - c)) on [lo, hi].
VisibleDensity::VisibleDensity(double lo_nm, double hi_nm)
    : lo(lo_nm),
      hi(hi_nm),
      ta(std::tanh(kVisA * (lo_nm - kVisC))),
      tb(std::tanh(kVisA * (hi_nm - kVisC))),
      norm(kVisA / (tb - ta)) {}

double VisibleDensity::pdf(double nm) const {
  if (nm < lo || nm > hi) return 0.0;
  const double t = std::tanh(kVisA * (nm - kVisC));
  return norm * (1.0 - t * t);  // sech^2 = 1 - tanh^2
}

double VisibleDensity::sample(double u) const {
  return std::clamp(kVisC + std::atanh(ta + u * (tb - ta)) / kVisA, lo, hi);
}

double VisibleDensity::mass(double a, double b) const {
  return (std::tanh(kVisA * (b - kVisC)) - std::tanh(kVisA * (a - kVisC))) / (tb - ta);
}

double visible_wavelength_pdf(double nm, double lo, double hi) { return VisibleDensity(lo, hi).pdf(nm); }

double sample_visible_wavelength(double u, double lo, double hi) { return VisibleDensity(lo, hi).sample(u); }

WavelengthSampler::WavelengthSampler(const scene::Scene& s, const RenderOptions& o, bool lines,
                                     std::pair<double, double> line_range)
    : o_(o), obs_(observer(s.observer)), vis_(o.lambda_min, o.lambda_max) {
  if (o.model == ColorModel::Spectral && o.density == WavelengthDensity::Scene) build_scene_density(s);
  if (o.model == ColorModel::Bands) {
    // K_m times each band's CMF integrals (exact: color/xyz_kernel.h binned_tristimulus).
    const int n = o.wavelengths;
    const double w = (o.lambda_max - o.lambda_min) / n;
    const std::vector<XYZ> bands = binned_tristimulus(nullptr, obs_, o.lambda_min, o.lambda_max, n);
    for (int j = 0; j < n; ++j) {
      band_nm_.push_back(o.lambda_min + (j + 0.5) * w);
      const XYZ& b = bands[static_cast<std::size_t>(j)];
      band_w_.push_back(constants::kKm * Eigen::Vector3d(b.X, b.Y, b.Z));
    }
  }
  if (lines && o.model != ColorModel::Rgb) {
    // Emission lines inside the range: one exact slot each on every path, weighted K_m
    // cmf(lambda_line) (their values are integrals over the line).
    for (const auto& e : s.emitters())
      for (const auto& [nm, value] : e->emission().lines())
        if (nm >= line_range.first && nm <= line_range.second &&
            std::find(line_nm_.begin(), line_nm_.end(), nm) == line_nm_.end())
          line_nm_.push_back(nm);
    for (double nm : line_nm_) line_w_.push_back(km_cmf(obs_, nm));
  }
  if (o.wavelengths + static_cast<int>(line_nm_.size()) > kMaxWavelengths)
    throw InputError({"render options", 0, "wavelengths"},
                     std::to_string(o.wavelengths) + " sampled wavelengths + " + std::to_string(line_nm_.size()) +
                         " emission lines exceed the " + std::to_string(kMaxWavelengths) + " a path carries");
}

WavelengthSampler::Offsets WavelengthSampler::offsets(numeric::Rng& rng) {
  Offsets o;
  o.rot = rng.uniform();
  o.rot2 = rng.uniform();
  return o;
}

double WavelengthSampler::Offsets::u0(int k) const {
  const double u = rot + 0.6180339887498949 * k;  // 1 / golden ratio
  return u - std::floor(u);
}

double WavelengthSampler::Offsets::lead(int k) const {
  const double u = rot2 + 0.41421356237309503 * k;  // sqrt(2) - 1
  return u - std::floor(u);
}

void WavelengthSampler::draw(const Offsets& off, int k, numeric::Rng& rng, SampledWavelengths& l,
                             std::vector<Eigen::Vector3d>& cmf_km) const {
  const int n = o_.wavelengths;
  cmf_km.clear();
  if (o_.model == ColorModel::Bands) {
    l.clear();
    const int r = static_cast<int>(rng.uniform() * n) % n;  // the leading band, rotated
    const double width = (o_.lambda_max - o_.lambda_min) / n;
    for (int j = 0; j < n; ++j) {
      const auto b = static_cast<std::size_t>((j + r) % n);
      l.add(band_nm_[b], width);
      cmf_km.push_back(band_w_[b] / width);
    }
  } else {
    const double u = off.u0(k), inv_n = 1.0 / n;
    const auto m = static_cast<double>(cells_.size());
    const double w_scale = m * inv_n, inv_step = 1.0 / step_;
    // Signed indices: their conversions from double are single instructions.
    const auto last_cell = static_cast<std::int64_t>(cells_.size()) - 1;
    const auto last_node = static_cast<std::int64_t>(node_cmf_km_.size()) - 2;
    const int lead = std::min(n - 1, static_cast<int>(off.lead(k) * n));
    // Per-thread buffers (an array of kMaxWavelengths zeroed per draw cost more than the draw),
    // through plain pointers (no thread-local lookup per slot).
    thread_local std::vector<double> nm_buf, weight_buf;
    nm_buf.resize(static_cast<std::size_t>(n));
    weight_buf.resize(static_cast<std::size_t>(n));
    cmf_km.resize(static_cast<std::size_t>(n));
    double* const nm = nm_buf.data();
    double* const weight = weight_buf.data();
    Eigen::Vector3d* const cmf = cmf_km.data();
    const double lambda_min = o_.lambda_min, lambda_max = o_.lambda_max;
    // Two passes, each over independent slots (short dependency chains the CPU overlaps): the
    // wavelengths and weights, then their CMFs.
    int j = lead;
    for (int jj = 0; jj < n; ++jj, j = j + 1 == n ? 0 : j + 1) {
      // Stratum j of n, at the sample's offset u within it: over a pixel's samples u runs
      // through a rotated golden-ratio sequence, so each stratum is filled evenly. (Shifting
      // u by j / n instead would place the points at frac(n u) within the strata, which
      // clusters the golden-ratio points for n > 1.)
      const double uj = (static_cast<double>(j) + u) * inv_n;
      if (cells_.empty()) {
        nm[jj] = vis_.sample(uj);
        weight[jj] = inv_n / vis_.pdf(nm[jj]);
        continue;
      }
      // Cell ci of M at position x - ci in it: the wavelength, and the weight 1 / (n p) with
      // p = 1 / (M width).
      const double x = uj * m;
      const std::int64_t ci = std::min(last_cell, static_cast<std::int64_t>(x));
      const Cell& cell = cells_[static_cast<std::size_t>(ci)];
      nm[jj] = std::min(lambda_max, cell.lo + (x - static_cast<double>(ci)) * cell.width);
      weight[jj] = w_scale * cell.width;
    }
    if (node_cmf_km_.empty()) {
      for (int jj = 0; jj < n; ++jj) cmf[jj] = km_cmf(obs_, nm[jj]);
    } else {
      const Eigen::Vector3d* const node = node_cmf_km_.data();
      for (int jj = 0; jj < n; ++jj) {
        const double t = (nm[jj] - lambda_min) * inv_step;
        const std::int64_t b = std::min(last_node, static_cast<std::int64_t>(t));
        const Eigen::Vector3d& a = node[b];
        cmf[jj] = a + (t - static_cast<double>(b)) * (node[b + 1] - a);
      }
    }
    l.assign(nm_buf, weight_buf);
  }
  for (std::size_t q = 0; q < line_nm_.size(); ++q) {
    l.add(line_nm_[q], 1.0, true);
    cmf_km.push_back(line_w_[q]);
  }
}

void WavelengthSampler::build_scene_density(const scene::Scene& s) {
  const int nb = std::max(1, static_cast<int>(std::round(o_.lambda_max - o_.lambda_min)));
  step_ = (o_.lambda_max - o_.lambda_min) / nb;
  std::vector<double> dens(static_cast<std::size_t>(nb), 0.0);
  // What the scene sends: each light's emission, and what each fluorescent material re-emits
  // under each light (color/bispectral.h fluoresced_spectrum: a UV lamp's visible light is
  // all there).
  std::vector<Spectrum> sources;
  for (const auto& e : s.emitters()) {
    if (!e->emission().has_spectrum()) continue;
    sources.push_back(e->emission().continuum());
    for (const auto& m : s.materials)
      if (m.fluorescence && m.fluorescence->fluorescent())
        sources.push_back(fluoresced_spectrum(*m.fluorescence, e->emission().continuum()));
  }
  for (const Spectrum& source : sources) {
    // Luminance-normalised emission x (x-bar + y-bar + z-bar): each bin's exact integral.
    const std::vector<XYZ> bins = binned_tristimulus(&source, obs_, o_.lambda_min, o_.lambda_max, nb);
    double Y = 0.0;
    for (const XYZ& b : bins) Y += b.Y;
    if (!(Y > 0.0) || !std::isfinite(Y)) continue;
    for (int b = 0; b < nb; ++b) {
      const XYZ& c = bins[static_cast<std::size_t>(b)];
      dens[static_cast<std::size_t>(b)] += std::max(0.0, c.X + c.Y + c.Z) / Y;  // a density is >= 0
    }
  }
  double total = 0.0;
  for (double v : dens) total += v;
  if (!(total > 0.0) || !std::isfinite(total)) return;  // no usable emission: the visible density alone
  // One piecewise-constant table holds both parts of the mixture: kMix of the emission
  // table plus (1 - kMix) of the visible density's mass in each bin (exact, from its CDF).
  // Sampling and pdf are then a table lookup each, with no transcendental per wavelength,
  // and the stratified u maps monotonically onto the whole range.
  const auto bins = static_cast<std::size_t>(nb);
  std::vector<double> cdf(bins + 1, 0.0), mass(bins);
  for (std::size_t b = 0; b < bins; ++b) {
    const double x0 = o_.lambda_min + static_cast<double>(b) * step_, x1 = b + 1 == bins ? o_.lambda_max : x0 + step_;
    mass[b] = kMix * dens[b] / total + (1.0 - kMix) * vis_.mass(x0, x1);
    cdf[b + 1] = cdf[b] + mass[b];
  }
  cdf.back() = 1.0;
  // The inverse CDF at the cells' knots u = k / M (8 per bin, so a bin of average mass holds
  // 8 cells and a line's bin many). Every bin has mass (the visible part), so the knots
  // increase strictly and every cell has a width.
  const std::size_t M = 8 * bins;
  std::vector<double> knot(M + 1);
  knot.front() = o_.lambda_min;
  knot.back() = o_.lambda_max;
  std::size_t b = 0;
  for (std::size_t k = 1; k < M; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(M);
    while (b + 1 < bins && cdf[b + 1] <= u) ++b;
    const double f = std::clamp((u - cdf[b]) / mass[b], 0.0, 1.0);
    knot[k] = std::min(o_.lambda_max, o_.lambda_min + (static_cast<double>(b) + f) * step_);
  }
  cells_.resize(M);
  for (std::size_t k = 0; k < M; ++k) {
    cells_[k] = Cell{knot[k], knot[k + 1] - knot[k]};
    if (!(cells_[k].width > 0.0)) throw std::logic_error("WavelengthSampler: a cell of the scene density has no width");
  }
  // The CMFs at the nodes, when interpolating them reproduces the observer's own linear
  // interpolation everywhere in the range: the observer's grid covers the range and each of
  // its knots inside it is a node (its step a multiple of the table's, its start on a node).
  const WavelengthGrid& og = obs_.y.grid();
  auto on_node = [this](double x) {
    const double q = x / step_;
    return std::abs(q - std::round(q)) < 1e-9;
  };
  if (og.size() >= 2 && og.step() > 0.0 && og.front() <= o_.lambda_min && og.back() >= o_.lambda_max &&
      on_node(og.step()) && on_node(og.front() - o_.lambda_min)) {
    node_cmf_km_.resize(bins + 1);
    for (std::size_t q = 0; q <= bins; ++q)
      node_cmf_km_[q] = km_cmf(obs_, q == bins ? o_.lambda_max : o_.lambda_min + static_cast<double>(q) * step_);
  }
}

}  // namespace spectrad::render
