// The noise of a colour estimate in CIEDE2000 units (color/difference.h) against a Monte Carlo
// of its definition, and its independence of the eigensolver's choices.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/difference.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"

using namespace spectrad;

namespace {
const XYZ kWhite{95.047, 100.0, 108.883};  // D65, Y = 100

// Mean of dE00(Lab, Lab + d)^2 over d ~ N(0, C_lab) (`n` antithetic pairs: d and -d), with
// its standard error.
std::pair<double, double> monte_carlo_de2(const Lab& c, const Eigen::Matrix3d& C_lab, int n, std::uint64_t seed) {
  const Eigen::Matrix3d L = C_lab.llt().matrixL();
  numeric::Rng rng(seed);
  double s = 0.0, s2 = 0.0;
  auto normal = [&rng] {  // Box-Muller
    const double u = 1.0 - rng.uniform(), v = rng.uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * constants::kPi * v);
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z(normal(), normal(), normal());
    const Eigen::Vector3d d = L * z;
    const double a = delta_e_2000(c, Lab{c.L + d[0], c.a + d[1], c.b + d[2]});
    const double b = delta_e_2000(c, Lab{c.L - d[0], c.a - d[1], c.b - d[2]});
    const double v = 0.5 * (a * a + b * b);
    s += v;
    s2 += v * v;
  }
  const double mean = s / n;
  return {mean, std::sqrt(std::max(0.0, s2 / n - mean * mean) / (n - 1))};
}
}  // namespace

TEST_CASE("delta E noise: the RMS CIEDE2000 of small Gaussian noise, as a Monte Carlo of it finds",
          "[color][difference]") {
  // In the locally quadratic regime (noise 0.05 dE and less) the principal-axes sum is
  // E[dE00^2] of the perturbation exactly; the Monte Carlo's 4 standard errors bound it.
  const std::vector<Lab> colours = {{50, 0.02, -0.01}, {50, 30, 10}, {70, -40, 50}, {30, 5, -45}, {90, 2, 3}};
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 1.0, 0.3, -0.2, 0.3, 0.8, 0.1, -0.2, 0.1, 0.5).finished();
  for (const Lab& c : colours)
    for (const double scale : {1e-3, 1e-2}) {
      const Eigen::Matrix3d C_lab = scale * scale * A;
      const XYZ m = Lab_to_XYZ(c, kWhite);
      const double noise = delta_e_noise(m, C_lab, kWhite);
      const auto [mc, se] = monte_carlo_de2(c, C_lab, 40000, 17);
      CAPTURE(c.L, c.a, c.b, scale, noise * noise, mc, se);
      CHECK(std::abs(noise * noise - mc) <= 4.0 * se + 1e-12 * mc);
    }
}

TEST_CASE("delta E noise: the same for a covariance and its last-bit perturbations", "[color][difference]") {
  // A diagonal covariance with off-diagonal entries of +-1e-15 of its scale: the eigenvectors
  // are the axes, each with a sign the solver takes from those entries. CIEDE2000 over a
  // finite step is not symmetric (most of all near the grey axis, where a step of the noise's
  // size turns the hue), so the noise must take both ends of every axis. (Found: one pixel of
  // a sharded render whose merged noise differed from the one-process render's by 0.5 %.)
  const std::vector<Lab> colours = {{50, 0.05, -0.02}, {40, -0.1, 0.08}, {60, 0.3, 0.2}, {55, 20, -5}};
  for (const Lab& c : colours)
    for (const double sigma : {0.05, 0.3, 1.0}) {
      const XYZ m = Lab_to_XYZ(c, kWhite);
      const Eigen::Matrix3d D = Eigen::Vector3d(sigma * sigma, 0.6 * sigma * sigma, 0.3 * sigma * sigma).asDiagonal();
      const double base = delta_e_noise(m, D, kWhite);
      CHECK(base > 0.0);
      for (int pattern = 0; pattern < 8; ++pattern) {
        Eigen::Matrix3d C = D;
        const double e = 1e-15 * sigma * sigma;
        C(0, 1) = C(1, 0) = (pattern & 1) ? e : -e;
        C(0, 2) = C(2, 0) = (pattern & 2) ? e : -e;
        C(1, 2) = C(2, 1) = (pattern & 4) ? e : -e;
        CAPTURE(c.L, c.a, c.b, sigma, pattern);
        CHECK(delta_e_noise(m, C, kWhite) == Approx(base).epsilon(1e-9));
      }
    }
}
