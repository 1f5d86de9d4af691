#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/cubature.h"

using namespace spectrad;
using numeric::adaptive_cubature;

TEST_CASE("adaptive cubature: exact for polynomials, converges on smooth and kinked integrands",
          "[numeric][cubature]") {
  const double w1[] = {1.0};
  numeric::CubatureOptions o;
  SECTION("a degree-15 polynomial in each variable is integrated exactly by one pass") {
    o.tolerance = 1e-300;
    o.max_evaluations = 1;  // no refinement: the initial cells alone
    const auto r = adaptive_cubature(
        [](double u, double v, std::span<double> out) { out[0] = std::pow(u, 15) * std::pow(v, 14); }, 1, w1, o);
    CHECK(r.value[0] == Approx(1.0 / (16.0 * 15.0)).epsilon(1e-14));
  }
  SECTION("a peaked smooth integrand: the estimate covers the true error, which meets the tolerance") {
    // integral of 1 / (1e-2 + (u - 0.3)^2 + (v - 0.6)^2) has no elementary closed form in a
    // square; use the separable Gaussian product instead: exp(-((u - 0.3)/s)^2) exp(-((v-0.6)/s)^2)
    const double s = 0.02;
    const double exact = [&] {
      const double a = std::sqrt(constants::kPi) * s / 2.0;
      return a * (std::erf(0.7 / s) + std::erf(0.3 / s)) * a * (std::erf(0.4 / s) + std::erf(0.6 / s));
    }();
    o.tolerance = 1e-12;
    const auto r = adaptive_cubature(
        [&](double u, double v, std::span<double> out) {
          out[0] = std::exp(-std::pow((u - 0.3) / s, 2)) * std::exp(-std::pow((v - 0.6) / s, 2));
        },
        1, w1, o);
    CHECK(r.converged);
    CHECK(std::abs(r.value[0] - exact) <= r.error[0]);
    CHECK(std::abs(r.value[0] - exact) <= 1e-12);
  }
  SECTION("a kink (max(0, u + v - 1)) and two components with their own errors") {
    const double w2[] = {1.0, 1.0};
    o.tolerance = 1e-6;
    const auto r = adaptive_cubature(
        [](double u, double v, std::span<double> out) {
          out[0] = std::max(0.0, u + v - 1.0);  // integral 1/6
          out[1] = u * v;                       // 1/4
        },
        2, w2, o);
    CHECK(r.converged);
    CHECK(std::abs(r.value[0] - 1.0 / 6.0) <= r.error[0]);
    CHECK(r.value[1] == Approx(0.25).epsilon(1e-14));
  }
  SECTION("the budget stops refinement and says so") {
    o.tolerance = 1e-15;
    o.max_evaluations = 2000;
    const auto r = adaptive_cubature(
        [](double u, double v, std::span<double> out) { out[0] = std::sqrt(std::abs(u - v)); }, 1, w1, o);
    CHECK_FALSE(r.converged);
    CHECK(r.evaluations <= 2000);
  }
}
