#include "spectrad/color/xyz_kernel.h"

#include <stdexcept>

#include "spectrad/numeric/constants.h"

namespace spectrad {

namespace {
// Quadrature weights on the grid: the CIE sum (the grid step, CIE 15 eq. 7.1, uniform grids)
// or the trapezoid (exact for the piecewise-linear product's linear part).
Eigen::VectorXd weights(const WavelengthGrid& g, TristimulusWeights::Rule rule) {
  const std::size_t n = g.size();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? g[i] - g[i - 1] : 0.0, right = i + 1 < n ? g[i + 1] - g[i] : 0.0;
    w[static_cast<Eigen::Index>(i)] = rule == TristimulusWeights::Rule::Trapezoid
                                          ? 0.5 * (left + right)
                                          : (n > 1 ? (g[n - 1] - g[0]) / static_cast<double>(n - 1) : 1.0);
  }
  return w;
}
}  // namespace

TristimulusWeights TristimulusWeights::emissive(const WavelengthGrid& g, const Observer& obs, Rule rule) {
  TristimulusWeights t;
  const Eigen::VectorXd w = weights(g, rule);
  t.W_.resize(3, static_cast<Eigen::Index>(g.size()));
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    t.W_.col(k) = constants::kKm * w[k] * Eigen::Vector3d(obs.x(g[i]), obs.y(g[i]), obs.z(g[i]));
  }
  return t;
}

TristimulusWeights TristimulusWeights::reflective(const WavelengthGrid& g, const Spectrum& S, const Observer& obs,
                                                  Rule rule) {
  TristimulusWeights t;
  const Eigen::VectorXd w = weights(g, rule);
  t.W_.resize(3, static_cast<Eigen::Index>(g.size()));
  double norm = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    t.W_.col(k) = w[k] * S(g[i]) * Eigen::Vector3d(obs.x(g[i]), obs.y(g[i]), obs.z(g[i]));
    norm += t.W_(1, k);
  }
  t.W_ *= 100.0 / norm;
  return t;
}

XYZ TristimulusWeights::apply(std::span<const double> v) const {
  if (v.size() != size()) throw std::invalid_argument("TristimulusWeights::apply: size mismatch");
  const Eigen::Map<const Eigen::RowVectorXd> s(v.data(), static_cast<Eigen::Index>(v.size()));
  return {W_.row(0).dot(s), W_.row(1).dot(s), W_.row(2).dot(s)};
}

}  // namespace spectrad
