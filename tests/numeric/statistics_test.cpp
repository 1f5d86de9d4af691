// The significance tests' distributions against closed forms and published tables.
#include <catch2/catch.hpp>
#include <cmath>

#include "spectrad/numeric/statistics.h"

using namespace spectrad::numeric;

TEST_CASE("incomplete beta: closed forms I_x(a, 1) = x^a, I_x(1, b) = 1 - (1 - x)^b, binomial sums") {
  for (double x : {0.01, 0.2, 0.5, 0.77, 0.999}) {
    for (double a : {0.5, 1.0, 3.0, 17.5}) CHECK(beta_i(a, 1.0, x) == Approx(std::pow(x, a)).epsilon(1e-12));
    for (double b : {0.5, 2.0, 9.0}) CHECK(beta_i(1.0, b, x) == Approx(1.0 - std::pow(1.0 - x, b)).epsilon(1e-12));
    // I_x(2, 3) = P(Binomial(4, x) >= 2) (A&S 26.5.24).
    const double q = 1.0 - x;
    CHECK(beta_i(2.0, 3.0, x) == Approx(6 * x * x * q * q + 4 * x * x * x * q + x * x * x * x).epsilon(1e-12));
  }
  CHECK(beta_i(2.0, 3.0, 0.0) == 0.0);
  CHECK(beta_i(2.0, 3.0, 1.0) == 1.0);
  CHECK_THROWS(beta_i(0.0, 1.0, 0.5));
}

TEST_CASE("F distribution: the d1 = 2 closed form and the A&S Table 26.9 critical values") {
  // P(F > f) for d1 = 2 is (1 + 2 f / d2)^(-d2 / 2).
  for (double d2 : {1.0, 5.0, 40.0})
    for (double f : {0.1, 1.0, 4.0, 30.0}) CHECK(f_p_value(f, 2.0, d2) == Approx(std::pow(1 + 2 * f / d2, -d2 / 2)));
  // Upper 5 % points (A&S Table 26.9): F(3, 10) = 3.71, F(3, 60) = 2.76, F(1, 20) = 4.35.
  CHECK(f_p_value(3.71, 3.0, 10.0) == Approx(0.05).margin(2e-4));
  CHECK(f_p_value(2.76, 3.0, 60.0) == Approx(0.05).margin(3e-4));
  CHECK(f_p_value(4.35, 1.0, 20.0) == Approx(0.05).margin(2e-4));
  CHECK(f_p_value(0.0, 3.0, 10.0) == 1.0);
}

TEST_CASE("normal quantile: A&S Table 26.5 values and the inverse of erfc") {
  CHECK(normal_upper_quantile(0.025) == Approx(1.959963984540054).epsilon(1e-12));
  CHECK(normal_upper_quantile(0.001) == Approx(3.090232306167813).epsilon(1e-12));
  CHECK(normal_upper_quantile(0.5) == Approx(0.0).margin(1e-12));
  CHECK(normal_upper_quantile(0.975) == Approx(-1.959963984540054).epsilon(1e-12));
  for (double p : {1e-300, 1e-20, 1e-6, 0.3})
    CHECK(0.5 * std::erfc(normal_upper_quantile(p) / std::sqrt(2.0)) == Approx(p).epsilon(1e-10));
  CHECK_THROWS(normal_upper_quantile(0.0));
}

TEST_CASE("Benjamini-Hochberg: the step-up threshold of the 1995 paper's rule") {
  // m = 5, q = 0.05: thresholds k q / m = 0.01, 0.02, 0.03, 0.04, 0.05. The largest k with
  // p_(k) <= k q / m is k = 3 (0.025 <= 0.03), though p_(2) = 0.021 > 0.02 (step-up).
  CHECK(benjamini_hochberg({0.5, 0.025, 0.001, 0.021, 0.2}, 0.05) == 0.025);
  CHECK(benjamini_hochberg({0.5, 0.3, 0.2}, 0.05) == 0.0);
  CHECK(benjamini_hochberg({}, 0.05) == 0.0);
}

TEST_CASE("chi-square quantiles: A&S Table 26.8") {
  // Lower 10 % points: chi2(15) = 8.547, chi2(1) = 0.01579; upper 5 % of chi2(3) = 7.815.
  CHECK(chi2_lower_quantile(0.10, 15.0) == Approx(8.547).margin(5e-4));
  CHECK(chi2_lower_quantile(0.10, 1.0) == Approx(0.01579).margin(1e-5));
  CHECK(chi2_lower_quantile(0.95, 3.0) == Approx(7.815).margin(5e-4));
  CHECK_THROWS(chi2_lower_quantile(1.0, 3.0));
}
