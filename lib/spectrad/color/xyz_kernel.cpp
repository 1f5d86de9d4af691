#include "spectrad/color/xyz_kernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad {
namespace {

constexpr double kMinLo = 380.0, kMinHi = 780.0;  // CIE 15:2004 Sec. 7.1

// The rule of `method` (resolved) for the factors over [lo, hi]; the CMFs are one more
// tabulated factor of the product.
WavelengthRule rule_for(TristimulusMethod method, std::span<const Spectrum* const> factors, const Observer& obs,
                        std::pair<double, double> range, double interval_nm) {
  if (method == TristimulusMethod::Cie15Sum) {
    // Data off both lattices (a forced summation) is summed at 5 nm, interpolated.
    const double step = interval_nm > 0.0 ? interval_nm : summation_step(factors, obs);
    return summation_rule(WavelengthGrid::regular(range.first, range.second, step > 0.0 ? step : 5.0));
  }
  std::vector<const Spectrum*> f(factors.begin(), factors.end());
  f.push_back(&obs.y);
  return product_rule(f, range.first, range.second);
}

// Fixed-grid rules: the CIE sum (the grid step, CIE 15 eq. 7.1, uniform grids) or the
// trapezoid (exact for the piecewise-linear product's linear part).
std::vector<double> grid_weights(const WavelengthGrid& g, TristimulusWeights::Rule rule) {
  const std::size_t n = g.size();
  std::vector<double> w(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? g[i] - g[i - 1] : 0.0, right = i + 1 < n ? g[i + 1] - g[i] : 0.0;
    w[i] = rule == TristimulusWeights::Rule::Trapezoid ? 0.5 * (left + right)
                                                       : (n > 1 ? (g[n - 1] - g[0]) / static_cast<double>(n - 1) : 1.0);
  }
  return w;
}

}  // namespace

const Vocabulary<TristimulusMethod>& tristimulus_method_names() {
  static constexpr Entry<TristimulusMethod> kTerms[] = {
      {TristimulusMethod::Auto, {"auto", "cie15-sum on the CMF tables' 5 or 1 nm lattice, else exact", ""}},
      {TristimulusMethod::Exact, {"exact", "the piecewise-linear product integrated exactly", ""}},
      {TristimulusMethod::Cie15Sum,
       {"cie15-sum", "the CIE summation at the data's 5 or 1 nm (CIE 15:2004 Sec. 7.1)", ""}},
      {TristimulusMethod::AstmE308,
       {"astm-e308", "ASTM E308 weights for the data's interval, computed by ASTM E2022", ""}},
  };
  static constexpr Vocabulary<TristimulusMethod> kVocabulary("tristimulus-method", "a tristimulus method",
                                                             "how a spectrum is integrated against the CMFs", kTerms);
  return kVocabulary;
}

TristimulusMethod parse_tristimulus_method(std::string_view text, const std::string& option) {
  return tristimulus_method_names().parse(text, "tristimulus", option);
}

const WavelengthGrid& astm_data_grid(std::span<const Spectrum* const> samples) {
  const WavelengthGrid* g = nullptr;
  for (const Spectrum* s : samples) {
    if (!s->is_tabulated()) continue;
    if (g && !(s->grid() == *g))
      throw InputError({s->info().source, 0, "method"},
                       "astm-e308 weights are for one grid: '" + s->name() + "' is on another");
    g = &s->grid();
  }
  if (!g)
    throw InputError({"tristimulus weights", 0, "method"},
                     "astm-e308 weights are for measured (tabulated) data: none was given");
  return *g;
}

const char* to_string(TristimulusMethod m) { return tristimulus_method_names().name_of(m); }

double summation_step(std::span<const Spectrum* const> spectra, const Observer& obs) {
  const double origin = obs.y.grid().front();
  const auto on_lattice = [&](const Spectrum& s, double step) {
    return std::all_of(s.grid().nm().begin(), s.grid().nm().end(), [&](double x) {
      const double k = (x - origin) / step;
      return std::abs(k - std::round(k)) <= 1e-9;
    });
  };
  double step = 5.0;
  for (const Spectrum* s : spectra) {
    if (!s->is_tabulated()) {
      // Constants (the perfect diffuser) are exact under either rule; other analytic
      // spectra are integrated exactly.
      if (s->domain_min() == -std::numeric_limits<double>::infinity() &&
          s->domain_max() == std::numeric_limits<double>::infinity())
        continue;
      return 0.0;
    }
    if (step == 5.0 && !on_lattice(*s, 5.0)) step = 1.0;
    if (step == 1.0 && !on_lattice(*s, 1.0)) return 0.0;
  }
  return step;
}

TristimulusMethod resolve_method(TristimulusMethod m, std::span<const Spectrum* const> spectra, const Observer& obs) {
  if (m != TristimulusMethod::Auto) return m;
  return summation_step(spectra, obs) > 0.0 ? TristimulusMethod::Cie15Sum : TristimulusMethod::Exact;
}

TristimulusMethod resolve_method(TristimulusMethod m, std::initializer_list<const Spectrum*> spectra,
                                 const Observer& obs) {
  return resolve_method(m, std::span<const Spectrum* const>(spectra.begin(), spectra.size()), obs);
}

std::pair<double, double> tristimulus_range(std::span<const Spectrum* const> spectra, const Observer& obs) {
  double lo = obs.min_nm(), hi = obs.max_nm();
  // The CIE 2015 functions start at 390 nm: the minimum range is 380-780 nm within the table.
  const double need_lo = std::max(kMinLo, lo), need_hi = std::min(kMinHi, hi);
  for (const Spectrum* s : spectra)
    if (s->extrapolation() == Extrapolation::Error) {
      lo = std::max(lo, s->domain_min());
      hi = std::min(hi, s->domain_max());
    }
  if (lo > need_lo + 1e-9 || hi < need_hi - 1e-9) {
    for (const Spectrum* s : spectra)
      if (s->extrapolation() == Extrapolation::Error &&
          (s->domain_min() > need_lo + 1e-9 || s->domain_max() < need_hi - 1e-9)) {
        std::ostringstream m;
        m << "spectrum '" << s->name() << "' covers " << s->domain_min() << "-" << s->domain_max()
          << " nm; colorimetry needs at least " << need_lo << "-" << need_hi
          << " nm (CIE 15:2004 Sec. 7.1); to extend a measurement by its end values, as CIE 15:2004 "
             "Sec. 7.2.2.1 allows, set extrapolate to nearest (in Python, extrapolation='clamp')";
        throw InputError({s->info().source, 0, "extrapolate"}, m.str());
      }
  }
  return {lo, hi};
}

std::pair<double, double> tristimulus_range(std::initializer_list<const Spectrum*> spectra, const Observer& obs) {
  return tristimulus_range(std::span<const Spectrum* const>(spectra.begin(), spectra.size()), obs);
}

TristimulusWeights TristimulusWeights::emission(std::initializer_list<const Spectrum*> spectra, const Observer& obs,
                                                TristimulusMethod method, double interval_nm, bool bandpass) {
  const std::span<const Spectrum* const> sp(spectra.begin(), spectra.size());
  if (method == TristimulusMethod::AstmE308) return astm_e308(nullptr, astm_data_grid(sp), obs, bandpass);
  TristimulusWeights t;
  t.scale_ = constants::kKm;
  t.method_ = resolve_method(method, sp, obs);
  const WavelengthRule r = rule_for(t.method_, sp, obs, tristimulus_range(sp, obs), interval_nm);
  t.nodes_ = r.nodes;
  t.W_.resize(3, static_cast<Eigen::Index>(r.nodes.size()));
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const double x = r.nodes[k];
    t.W_.col(static_cast<Eigen::Index>(k)) =
        constants::kKm * r.weights[k] * Eigen::Vector3d(obs.x(x), obs.y(x), obs.z(x));
  }
  return t;
}

TristimulusWeights TristimulusWeights::reflectance(const Spectrum& S, std::initializer_list<const Spectrum*> samples,
                                                   const Observer& obs, TristimulusMethod method, double interval_nm,
                                                   bool bandpass) {
  if (method == TristimulusMethod::AstmE308)
    return astm_e308(&S, astm_data_grid(std::span<const Spectrum* const>(samples.begin(), samples.size())), obs,
                     bandpass);
  std::vector<const Spectrum*> all{&S};
  all.insert(all.end(), samples.begin(), samples.end());
  TristimulusWeights t;
  t.method_ = resolve_method(method, all, obs);
  const WavelengthRule r = rule_for(t.method_, all, obs, tristimulus_range(all, obs), interval_nm);
  t.nodes_ = r.nodes;
  t.W_.resize(3, static_cast<Eigen::Index>(r.nodes.size()));
  double norm = 0.0;
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const double x = r.nodes[k], ws = r.weights[k] * S(x);
    const auto c = static_cast<Eigen::Index>(k);
    t.W_.col(c) = ws * Eigen::Vector3d(obs.x(x), obs.y(x), obs.z(x));
    norm += t.W_(1, c);
  }
  if (!(norm > 0.0)) throw InputError({S.info().source, 0, S.name()}, "illuminant has no luminance (Y <= 0)");
  t.scale_ = 100.0 / norm;
  t.W_ *= t.scale_;
  return t;
}

TristimulusWeights TristimulusWeights::emissive(std::vector<double> nodes, const std::vector<double>& weights,
                                                const Observer& obs) {
  if (nodes.size() != weights.size())
    throw InputError({"tristimulus weights", 0, "weights"}, "one weight per node is needed");
  TristimulusWeights t;
  t.scale_ = constants::kKm;
  t.W_.resize(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double x = nodes[k];
    t.W_.col(static_cast<Eigen::Index>(k)) =
        constants::kKm * weights[k] * Eigen::Vector3d(obs.x(x), obs.y(x), obs.z(x));
  }
  t.nodes_ = std::move(nodes);
  return t;
}

TristimulusWeights TristimulusWeights::emissive(const WavelengthGrid& g, const Observer& obs, Rule rule) {
  TristimulusWeights t = emissive(std::vector<double>(g.nm().begin(), g.nm().end()), grid_weights(g, rule), obs);
  t.method_ = rule == Rule::Cie15Sum ? TristimulusMethod::Cie15Sum : TristimulusMethod::Exact;
  return t;
}

TristimulusWeights TristimulusWeights::reflective(const WavelengthGrid& g, const Spectrum& S, const Observer& obs,
                                                  Rule rule) {
  TristimulusWeights t;
  t.method_ = rule == Rule::Cie15Sum ? TristimulusMethod::Cie15Sum : TristimulusMethod::Exact;
  const std::vector<double> w = grid_weights(g, rule);
  t.nodes_.assign(g.nm().begin(), g.nm().end());
  t.W_.resize(3, static_cast<Eigen::Index>(g.size()));
  double norm = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    t.W_.col(k) = w[i] * S(g[i]) * Eigen::Vector3d(obs.x(g[i]), obs.y(g[i]), obs.z(g[i]));
    norm += t.W_(1, k);
  }
  if (!(norm > 0.0)) throw InputError({S.info().source, 0, S.name()}, "illuminant has no luminance (Y <= 0)");
  t.scale_ = 100.0 / norm;
  t.W_ *= t.scale_;
  return t;
}

std::vector<XYZ> binned_tristimulus(const Spectrum* e, const Observer& obs, double lo, double hi, int bins) {
  if (bins < 1 || !(hi > lo)) throw InputError({"binned tristimulus", 0, "bins"}, "need bins >= 1 and hi > lo");
  const double width = (hi - lo) / bins;
  std::vector<double> edges;
  for (int b = 1; b < bins; ++b) edges.push_back(lo + b * width);
  const Spectrum* f[] = {e, &obs.y};
  const WavelengthRule r = product_rule(f, lo, hi, edges);
  std::vector<XYZ> out(static_cast<std::size_t>(bins));
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const double x = r.nodes[k];
    // Nodes lie strictly between breakpoints, which include the edges: compare, not divide.
    const auto b = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin());
    const double w = r.weights[k] * (e ? (*e)(x) : 1.0);
    const XYZ c = obs.at(x);
    out[b].X += w * c.X;
    out[b].Y += w * c.Y;
    out[b].Z += w * c.Z;
  }
  return out;
}

XYZ TristimulusWeights::apply(std::span<const double> v) const {
  if (v.size() != size())
    throw InputError({"tristimulus weights", 0, "values"},
                     std::to_string(v.size()) + " values for " + std::to_string(size()) + " wavelength nodes");
  const Eigen::Map<const Eigen::RowVectorXd> s(v.data(), static_cast<Eigen::Index>(v.size()));
  return {W_.row(0).dot(s), W_.row(1).dot(s), W_.row(2).dot(s)};
}

XYZ TristimulusWeights::apply(const Spectrum& s) const {
  std::vector<double> v(nodes_.size());
  for (std::size_t k = 0; k < nodes_.size(); ++k) v[k] = s(nodes_[k]);
  return apply(v);
}

XYZ TristimulusWeights::white() const {
  const Eigen::Vector3d w = W_.rowwise().sum();
  return {w[0], w[1], w[2]};
}

}  // namespace spectrad
