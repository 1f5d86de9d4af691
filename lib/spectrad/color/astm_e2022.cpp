#include "spectrad/color/astm_e2022.h"

#include <cmath>
#include <string>

#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"

namespace spectrad {

std::array<double, 4> astm_e2022_inner_coefficients(double r) {
  // Cubic Lagrange basis through -1, 0, 1, 2 at r.
  return {-r * (r - 1.0) * (r - 2.0) / 6.0, (r + 1.0) * (r - 1.0) * (r - 2.0) / 2.0, -(r + 1.0) * r * (r - 2.0) / 2.0,
          (r + 1.0) * r * (r - 1.0) / 6.0};
}

std::array<double, 3> astm_e2022_boundary_coefficients(double r) {
  // Quadratic Lagrange basis through 0, 1, 2 at r.
  return {(r - 1.0) * (r - 2.0) / 2.0, -r * (r - 2.0), r * (r - 1.0) / 2.0};
}

TristimulusWeights TristimulusWeights::astm_e308(const Spectrum* S, const WavelengthGrid& data, const Observer& obs,
                                                 bool bandpass) {
  const InputLocation where{"tristimulus weights", 0, "method"};
  const std::size_t n = data.size();
  const double step = data.step();
  if (n < 3 || !data.is_regular() || std::abs(step - std::round(step)) > 1e-9 || step < 2.0)
    throw InputError(where,
                     "astm-e308 needs data on a regular grid of at least 3 wavelengths with an integer "
                     "interval >= 2 nm (got " +
                         data.describe() + ")");
  if (std::abs(data.front() - std::round(data.front())) > 1e-9)
    throw InputError(where, "astm-e308 needs data at whole nanometres (got " + data.describe() + ")");
  const double lo = std::max(obs.min_nm(), std::ceil(obs.min_nm())), hi = obs.max_nm();
  if (data.front() >= hi || data.back() <= lo)
    throw InputError(where, "the data (" + data.describe() + ") lie outside the observer's table");
  const auto d = static_cast<long>(std::lround(step));
  const auto first = static_cast<long>(std::lround(data.front()));
  const auto last = first + d * static_cast<long>(n - 1);
  Eigen::Matrix<double, 3, Eigen::Dynamic> W =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(n));
  double norm = 0.0;
  for (auto l = static_cast<long>(std::ceil(lo)); l <= static_cast<long>(std::floor(hi)); ++l) {
    const double nm = static_cast<double>(l);
    const double s = S ? (*S)(nm) : 1.0;
    const Eigen::Vector3d y = s * Eigen::Vector3d(obs.x(nm), obs.y(nm), obs.z(nm));
    norm += y[1];
    auto add = [&](long j, double c) { W.col(static_cast<Eigen::Index>(j)) += c * y; };
    if (l <= first) {
      add(0, 1.0);  // at or below the first wavelength: E308 Sec. 7.3
    } else if (l >= last) {
      add(static_cast<long>(n) - 1, 1.0);
    } else {
      const long j = (l - first) / d, i = (l - first) % d;
      if (i == 0) {
        add(j, 1.0);
        continue;
      }
      const double r = static_cast<double>(i) / static_cast<double>(d);
      if (j == 0) {
        const auto c = astm_e2022_boundary_coefficients(r);
        for (int k = 0; k < 3; ++k) add(k, c[k]);
      } else if (j == static_cast<long>(n) - 2) {
        // The last interval: the quadratic through n-3, n-2, n-1, seen from the right end.
        const auto c = astm_e2022_boundary_coefficients(1.0 - r);
        for (int k = 0; k < 3; ++k) add(static_cast<long>(n) - 1 - k, c[k]);
      } else {
        const auto c = astm_e2022_inner_coefficients(r);
        for (int k = 0; k < 4; ++k) add(j - 1 + k, c[k]);
      }
    }
  }
  TristimulusWeights t;
  t.method_ = TristimulusMethod::AstmE308;
  if (S) {
    if (!(norm > 0.0)) throw InputError({S->info().source, 0, S->name()}, "illuminant has no luminance (Y <= 0)");
    t.scale_ = 100.0 / norm;
  } else {
    t.scale_ = constants::kKm;  // each 1 nm value weighs 1 nm
  }
  W *= t.scale_;
  if (bandpass) {
    // W' = C^T W with C the correction of the header comment (rows sum to 1).
    const double a = kAstmBandpassA;
    Eigen::Matrix<double, 3, Eigen::Dynamic> B = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, W.cols());
    for (Eigen::Index j = 0; j < W.cols(); ++j) {
      const bool end = j == 0 || j + 1 == W.cols();
      B.col(j) += (end ? 1.0 + a : 1.0 + 2.0 * a) * W.col(j);
      if (j > 0) B.col(j - 1) -= a * W.col(j);
      if (j + 1 < W.cols()) B.col(j + 1) -= a * W.col(j);
    }
    W = B;
  }
  t.nodes_.assign(data.nm().begin(), data.nm().end());
  t.W_ = W;
  return t;
}

}  // namespace spectrad
