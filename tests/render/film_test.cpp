// The film's replicate covariance (render/film.h) and the pair's cross-covariance
// (render/adaptive.h) against the two-pass formula in long double, where the noise is far
// below the mean: the regime of a pixel whose colour is integrated exactly, in which the raw
// moments sum n_r m_r m_r^T - N m m^T cancel to rounding.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <iomanip>
#include <vector>

#include "spectrad/render/adaptive.h"
#include "spectrad/render/film.h"

using namespace spectrad;
using namespace spectrad::render;

namespace {

// Replicate r's mean: 1e6 (X), 2e6 (Y), 5e5 (Z) plus deviations of order 1e-3 (a fixed
// pattern, different per channel); sizes vary (4, 4, 5, 3, ...).
constexpr int kReps = 8;
constexpr std::array<int, kReps> kSize{4, 4, 5, 3, 4, 6, 2, 4};
Eigen::Vector3d replicate_mean(int r, double sign = 1.0) {
  const double d = 1e-3 * std::sin(1.7 * r + 0.3);
  return {1e6 + sign * d, 2e6 + 0.5 * d + 2e-4 * std::cos(3.1 * r), 5e5 - sign * 0.7 * d};
}

// sum n_r (a_r - a)(b_r - b)^T / ((R - 1) N) in long double, two passes.
long double two_pass(int i, int j, double sign_b) {
  long double n = 0, ma = 0, mb = 0;
  for (int r = 0; r < kReps; ++r) {
    n += kSize[r];
    ma += kSize[r] * static_cast<long double>(replicate_mean(r)[i]);
    mb += kSize[r] * static_cast<long double>(replicate_mean(r, sign_b)[j]);
  }
  ma /= n;
  mb /= n;
  long double s = 0;
  for (int r = 0; r < kReps; ++r) s += kSize[r] * (replicate_mean(r)[i] - ma) * (replicate_mean(r, sign_b)[j] - mb);
  return s / ((kReps - 1) * n);
}

}  // namespace

TEST_CASE("film: the replicate covariance keeps its digits when the noise is 1e-9 of the mean", "[render][film]") {
  RenderOptions o;
  Film f(1, 1, o, Eigen::Matrix3d::Identity());
  Film::Pixel px = f.pixel();
  for (int r = 0; r < kReps; ++r) {
    f.open(px, replicate_mean(r) * kSize[r], kSize[r]);
    f.end_replicate(px);
  }
  f.write(0, 0, px);
  const std::array<float, 6>& c = f.image().xyz_cov[0];
  const std::array<std::pair<int, int>, 6> at{{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};
  for (std::size_t k = 0; k < 6; ++k) {
    const double want = static_cast<double>(two_pass(at[k].first, at[k].second, 1.0));
    INFO(std::setprecision(12) << "covariance (" << at[k].first << ", " << at[k].second << "): " << c[k] << " against "
                               << want);
    // The means themselves carry rounding of eps |m| = 2e-10 against deviations of 5e-4, so
    // 4e-7 relative is the floor of any formula in double (and float storage adds 6e-8); the
    // raw moments' cancellation left errors of eps sum n_r m_r^2 = 3e-2 here, 1e3 times the
    // covariance itself.
    CHECK(c[k] == Approx(want).epsilon(2e-6).margin(2e-6 * std::abs(two_pass(0, 0, 1.0))));
  }
  long double n = 0, y = 0;
  for (int r = 0; r < kReps; ++r) {
    n += kSize[r];
    y += kSize[r] * static_cast<long double>(replicate_mean(r)[1]);
  }
  CHECK(f.image().xyz[0].Y == Approx(static_cast<double>(y / n)).epsilon(1e-15));
}

TEST_CASE("film: the pair's cross-covariance by the same update", "[render][film][adaptive]") {
  RenderOptions o;
  Film fs(1, 1, o, Eigen::Matrix3d::Identity()), fr(1, 1, o, Eigen::Matrix3d::Identity());
  Film::Pixel s = fs.pixel(), r = fr.pixel();
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (int k = 0; k < kReps; ++k) {
    fs.open(s, replicate_mean(k) * kSize[k], kSize[k]);
    fr.open(r, replicate_mean(k, -1.0) * kSize[k], kSize[k]);  // anti-correlated in X and Z
    close_pair_unit(fs, fr, s, r, cross);
  }
  const Eigen::Matrix3d C = cross_covariance(s, r, cross, Eigen::Matrix3d::Identity());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double want = static_cast<double>(two_pass(i, j, -1.0));
      INFO(std::setprecision(12) << "cross (" << i << ", " << j << "): " << C(i, j) << " against " << want);
      CHECK(C(i, j) == Approx(want).epsilon(2e-6).margin(2e-6 * std::abs(two_pass(0, 0, 1.0))));  // as above
    }
  CHECK(C(0, 0) < 0.0);  // the sign survives
}
