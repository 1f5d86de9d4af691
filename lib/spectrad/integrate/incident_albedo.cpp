#include "spectrad/integrate/incident_albedo.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"

namespace spectrad::integrators {
namespace {
using constants::kPi;

brdf::Vec3 direction(double mu, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  return {s * std::cos(phi), s * std::sin(phi), mu};
}
}  // namespace

IncidentAlbedoTable::IncidentAlbedoTable(const brdf::Brdf& model, const SampledWavelengths& l, const Options& o)
    : m_(l.size()) {
  if (model.flags() & brdf::kTransmits)
    throw InputError({"brdf", 0, "model"}, "a detector's BRDF must not transmit (reflected flux of an opaque surface)");
  // Non-reciprocal models: the transposed model's albedo is the incident one (brdf.h).
  brdf::BrdfPtr transposed;
  if (!(model.flags() & brdf::kReciprocal) && !(model.flags() & brdf::kDelta))
    transposed = brdf::make_transposed(std::shared_ptr<const brdf::Brdf>(&model, [](const brdf::Brdf*) {}));
  const brdf::Brdf& f = transposed ? *transposed : model;
  constexpr int N = kNodes;
  std::vector<double> values(static_cast<std::size_t>(N) * m_);
  std::vector<double> node_error(m_, 0.0);
  for (int k = 0; k < N; ++k) {
    const double mu = 0.5 * (1.0 - std::cos((2.0 * k + 1.0) * kPi / (2.0 * N)));
    const Estimate e = directional_albedo(f, direction(mu, 0.0), l, o);
    evaluations_ += e.evaluations;
    if (method_.empty()) method_ = e.method;
    for (std::size_t c = 0; c < m_; ++c) {
      values[k * m_ + c] = e.value[static_cast<Eigen::Index>(c)];
      node_error[c] = std::max(node_error[c], e.error[static_cast<Eigen::Index>(c)]);
    }
  }
  // Isotropy: rho_i at mu = 0.5 for three more azimuths must match phi = 0 within the errors.
  const Estimate e0 = directional_albedo(f, direction(0.5, 0.0), l, o);
  for (double phi : {0.25 * kPi, 0.5 * kPi, 0.7 * kPi}) {
    const Estimate e = directional_albedo(f, direction(0.5, phi), l, o);
    evaluations_ += e.evaluations;
    for (std::size_t c = 0; c < m_; ++c) {
      const auto i = static_cast<Eigen::Index>(c);
      if (std::abs(e.value[i] - e0.value[i]) > 3.0 * (e.error[i] + e0.error[i]) + 1e-12)
        throw InputError({"brdf", 0, "model"},
                         "the reflected flux needs an isotropic BRDF: this one's albedo depends on the azimuth");
    }
  }
  evaluations_ += e0.evaluations;
  // The Chebyshev coefficients (DCT-II). x_k = cos(t_k) = 1 - 2 mu_k.
  coef_.assign(static_cast<std::size_t>(N) * m_, 0.0);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < N; ++k) {
      const double cj = std::cos(j * (2.0 * k + 1.0) * kPi / (2.0 * N)) * (j == 0 ? 1.0 : 2.0) / N;
      for (std::size_t c = 0; c < m_; ++c) coef_[j * m_ + c] += cj * values[k * m_ + c];
    }
  error_.assign(m_, 0.0);
  const double lebesgue = 2.0 / kPi * std::log(static_cast<double>(N)) + 1.0;
  for (std::size_t c = 0; c < m_; ++c) {
    double tail = 0.0;
    for (int j = N - 3; j < N; ++j) tail += std::abs(coef_[j * m_ + c]);
    error_[c] = 2.0 * tail + lebesgue * node_error[c];
  }
}

void IncidentAlbedoTable::eval(double mu, std::span<double> out) const {
  double t[kNodes];
  basis(mu, t);
  std::fill(out.begin(), out.end(), 0.0);
  for (int j = 0; j < kNodes; ++j)
    for (std::size_t c = 0; c < m_; ++c) out[c] += t[j] * coef_[j * m_ + c];
}

void IncidentAlbedoTable::basis(double mu, std::span<double> out) const {
  const double x = 1.0 - 2.0 * std::clamp(mu, 0.0, 1.0);
  out[0] = 1.0;
  out[1] = x;
  for (int j = 2; j < kNodes; ++j) out[j] = 2.0 * x * out[j - 1] - out[j - 2];
}

}  // namespace spectrad::integrators
