// The computed Gauss-Kronrod rules against QUADPACK's published tables and their degree of
// exactness.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "spectrad/numeric/quadrature.h"

using namespace spectrad::numeric;

namespace {
// The positive half of a symmetric rule, largest node first (QUADPACK's order): entry j is
// node index size - 1 - j.
void check_half(const std::vector<double>& computed, const std::vector<double>& published, double tol) {
  const std::size_t size = computed.size();
  REQUIRE(published.size() == size / 2 + 1);
  for (std::size_t j = 0; j < published.size(); ++j) {
    CAPTURE(j);
    CHECK(std::abs(computed[size - 1 - j] - published[j]) <= tol);
    CHECK(std::abs(computed[j] + published[j]) <= tol);
  }
}
}  // namespace

TEST_CASE("Gauss-Kronrod G7-K15 and G10-K21 match QUADPACK's tables (Piessens et al. 1983, dqk15, dqk21)") {
  // Fullerton's 80-digit values as QUADPACK lists them (positive abscissae, largest first; the
  // Gauss abscissae at even positions 2, 4, ... counting from 1).
  const GaussKronrodRule& k15 = gauss_kronrod(7);
  REQUIRE(k15.nodes.size() == 15);
  check_half(
      k15.nodes,
      {0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
       0.741531185599394439863864773280788, 0.58608723546769113029414483825873, 0.405845151377397166906606412076961,
       0.207784955007898467600689403773245, 0.0},
      2e-15);
  const std::vector<double> wgk15{0.02293532201052922496373200805897,  0.063092092629978553290700663189204,
                                  0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                  0.16900472663926790282658342659855,  0.190350578064785409913256402421014,
                                  0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  for (std::size_t j = 0; j < wgk15.size(); ++j) {
    CHECK(std::abs(k15.kronrod_weights[14 - j] - wgk15[j]) <= 2e-15);
    CHECK(std::abs(k15.kronrod_weights[j] - wgk15[j]) <= 2e-15);
  }
  // The embedded Gauss weights at the odd indices, 0 at the Kronrod nodes.
  const std::vector<double> wg7{0.129484966168869693270611432679082, 0.27970539148927666790146777142378,
                                0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  for (std::size_t j = 0; j < 4; ++j) CHECK(std::abs(k15.gauss_weights[13 - 2 * j] - wg7[j]) <= 2e-15);
  for (std::size_t i = 0; i < 15; i += 2) CHECK(k15.gauss_weights[i] == 0.0);

  const GaussKronrodRule& k21 = gauss_kronrod(10);
  REQUIRE(k21.nodes.size() == 21);
  check_half(
      k21.nodes,
      {0.995657163025808080735527280689003, 0.973906528517171720077964012084452, 0.930157491355708226001207180059508,
       0.865063366688984510732096688423493, 0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
       0.562757134668604683339000099272694, 0.433395394129247190799265943165784, 0.294392862701460198131126603103866,
       0.14887433898163121088482600112972, 0.0},
      2e-15);
  const std::vector<double> wgk21{
      0.011694638867371874278064396062192, 0.03255816230796472747881897245939,  0.05475589657435199603138130024458,
      0.07503967481091995276704314091619,  0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
      0.123491976262065851077958109831074, 0.134709217311473325928054001771707, 0.142775938577060080797094273138717,
      0.147739104901338491374841515972068, 0.149445554002916905664936468389821};
  for (std::size_t j = 0; j < wgk21.size(); ++j) CHECK(std::abs(k21.kronrod_weights[20 - j] - wgk21[j]) <= 2e-15);
}

TEST_CASE("Gauss-Kronrod rules are exact to degree 3n + 1 and not beyond 3n + 2") {
  for (int n : {1, 2, 3, 5, 7, 10, 15, 20}) {
    CAPTURE(n);
    const GaussKronrodRule& r = gauss_kronrod(n);
    REQUIRE(r.nodes.size() == static_cast<std::size_t>(2 * n + 1));
    for (std::size_t i = 1; i < r.nodes.size(); ++i) CHECK(r.nodes[i] > r.nodes[i - 1]);
    CHECK(r.nodes.front() > -1.0);
    CHECK(r.nodes.back() < 1.0);
    // Integral of x^p over [-1, 1]: 2 / (p + 1) for even p, 0 for odd p.
    auto rule = [&](const std::vector<double>& w, int p) {
      double s = 0.0;
      for (std::size_t i = 0; i < r.nodes.size(); ++i) s += w[i] * std::pow(r.nodes[i], p);
      return s;
    };
    for (int p = 0; p <= 3 * n + 1; ++p) {
      CAPTURE(p);
      CHECK(rule(r.kronrod_weights, p) == Approx(p % 2 ? 0.0 : 2.0 / (p + 1)).margin(1e-13));
      if (p <= 2 * n - 1) CHECK(rule(r.gauss_weights, p) == Approx(p % 2 ? 0.0 : 2.0 / (p + 1)).margin(1e-13));
    }
    // The first even degree past the exactness (3n + 2 for even n, 3n + 3 for odd n): the
    // rule is not exact there.
    // P_p, whose integral is 0 (a monomial's error there is tiny: 2^-p of its leading term).
    const int p = n % 2 ? 3 * n + 3 : 3 * n + 2;
    double legendre_sum = 0.0;
    for (std::size_t i = 0; i < r.nodes.size(); ++i) {
      double p0 = 1.0, p1 = r.nodes[i];
      for (int k = 2; k <= p; ++k) {
        const double p2 = ((2.0 * k - 1.0) * r.nodes[i] * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      legendre_sum += r.kronrod_weights[i] * p1;
    }
    CHECK(std::abs(legendre_sum) > 1e-5);
  }
  CHECK_THROWS(gauss_kronrod(0));
  CHECK_THROWS(gauss_kronrod(21));
}
