// The vectorised colour kernels (color/detail/color_kernels.h): every instruction-set path gives
// the portable path's bits, and the kernels agree with the scalar formulas (the C library's
// elementary functions) to the bounds the header states.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "spectrad/color/batch.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/detail/color_kernels.h"
#include "spectrad/numeric/simd.h"
#include "support/reference_data.h"

using namespace spectrad;

namespace {

/// Random CIELAB pairs of every kind CIEDE2000 branches on: anywhere in the gamut, near-neutral
/// (C* < 1, where hue is ill-conditioned), exactly neutral (a* = b* = 0, h' = 0 by definition),
/// hues either side of 0/360 (the mean-hue wrap), equal pairs, and pairs far apart.
void random_pairs(std::size_t n, std::vector<double>& a, std::vector<double>& b) {
  std::mt19937_64 g(20051);
  std::uniform_real_distribution<double> L(0.0, 100.0), ab(-128.0, 128.0), small(-1.0, 1.0), u(0.0, 1.0);
  std::normal_distribution<double> step(0.0, 1.0);
  a.resize(3 * n);
  b.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    double* p = &a[3 * i];
    double* q = &b[3 * i];
    p[0] = L(g);
    const int kind = static_cast<int>(i % 6);
    if (kind == 1) {
      p[1] = small(g), p[2] = small(g);
    } else if (kind == 2) {
      p[1] = 0.0, p[2] = 0.0;
    } else if (kind == 3) {  // a* > 0, b* near 0: hue near 0 or 360
      p[1] = 20.0 + 50.0 * u(g), p[2] = 2.0 * small(g);
    } else {
      p[1] = ab(g), p[2] = ab(g);
    }
    const double s = kind == 4 ? 0.0 : (kind == 5 ? 40.0 : std::pow(10.0, -3.0 + 3.0 * u(g)));
    for (int c = 0; c < 3; ++c) q[c] = p[c] + s * step(g);
    if (kind == 3) q[2] = -p[2];  // the other side of the a* axis
  }
}

bool same_bits(const std::vector<double>& x, const std::vector<double>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("CIEDE2000 kernel: every path the same bits, within 1e-12 of delta_e_2000 on 1e6 pairs",
          "[color][simd][delta-e]") {
  const std::size_t n = 1000000;
  std::vector<double> a, b;
  random_pairs(n, a, b);
  std::vector<double> ref(n);
  for (std::size_t i = 0; i < n; ++i)
    ref[i] = delta_e_2000({a[3 * i], a[3 * i + 1], a[3 * i + 2]}, {b[3 * i], b[3 * i + 1], b[3 * i + 2]});
  const double k[3] = {1.0, 1.0, 1.0};
  std::vector<double> portable(n);
  REQUIRE(color_kernels(simd::Isa::Portable).delta_e_2000(a.data(), 3, b.data(), 3, n, portable.data(), k) == n);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(portable[i] - ref[i]));
  INFO("largest |kernel - delta_e_2000| = " << worst);
  CHECK(worst <= 1e-12);
  for (simd::Isa isa : simd::supported_isas()) {
    INFO("path " << simd::to_string(isa));
    std::vector<double> out(n, -1.0);
    CHECK(color_kernels(isa).delta_e_2000(a.data(), 3, b.data(), 3, n, out.data(), k) == n);
    CHECK(same_bits(out, portable));
    // Lengths that leave every remainder of a vector, and one reference against many (stride 0).
    for (std::size_t m : {1u, 2u, 3u, 5u, 7u, 9u, 15u}) {
      std::vector<double> part(m, -1.0), one(m), one_ref(m);
      color_kernels(isa).delta_e_2000(a.data(), 3, b.data(), 3, m, part.data(), k);
      CHECK(std::equal(part.begin(), part.end(), portable.begin()));
      color_kernels(isa).delta_e_2000(a.data(), 0, b.data(), 3, m, one.data(), k);
      for (std::size_t i = 0; i < m; ++i)
        CHECK(std::abs(one[i] - delta_e_2000({a[0], a[1], a[2]}, {b[3 * i], b[3 * i + 1], b[3 * i + 2]})) <= 1e-12);
    }
  }
  // Parametric factors reach the kernel (textiles' kL = 2).
  const double k2[3] = {2.0, 1.0, 1.0};
  double d = 0.0;
  color_kernels().delta_e_2000(a.data(), 3, b.data(), 3, 1, &d, k2);
  CHECK(std::abs(d - delta_e_2000({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {2.0, 1.0, 1.0})) <= 1e-12);
}

TEST_CASE("CIEDE2000 kernel: Sharma 2005's 34 pairs to their printed digits on every path, non-finite rows named",
          "[color][simd][delta-e]") {
  const auto t = test::load_reference("ciede2000_sharma2005.csv");
  std::vector<double> a, b;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (const char* key : {"L1", "a1", "b1"}) a.push_back(t.num(i, key));
    for (const char* key : {"L2", "a2", "b2"}) b.push_back(t.num(i, key));
  }
  const std::size_t n = t.rows.size();
  REQUIRE(n == 34);
  const double k[3] = {1.0, 1.0, 1.0};
  for (simd::Isa isa : simd::supported_isas()) {
    INFO("path " << simd::to_string(isa));
    std::vector<double> out(n);
    color_kernels(isa).delta_e_2000(a.data(), 3, b.data(), 3, n, out.data(), k);
    for (std::size_t i = 0; i < n; ++i) CHECK(out[i] == Approx(t.num(i, "dE00")).epsilon(0).margin(5e-5));
    // Symmetric in its arguments (Sharma et al. note it), to the same bound.
    std::vector<double> rev(n);
    color_kernels(isa).delta_e_2000(b.data(), 3, a.data(), 3, n, rev.data(), k);
    for (std::size_t i = 0; i < n; ++i) CHECK(std::abs(rev[i] - out[i]) <= 1e-12);
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      std::vector<double> c = b;
      c[3 * 13 + 1] = bad;
      CHECK(color_kernels(isa).delta_e_2000(a.data(), 3, c.data(), 3, n, out.data(), k) == 13);
    }
  }
}

TEST_CASE(
    "CIELAB and CIELUV kernels: every path the same bits, within a few ulp of the cube roots of the "
    "scalar functions",
    "[color][simd][coordinates]") {
  const std::size_t n = 300000;
  std::mt19937_64 g(1976);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i) {
    const int kind = static_cast<int>((i / 3) % 4);  // bright, dark (the linear segment), straddling, wide
    const double r = u(g);
    xyz[i] = kind == 0 ? 100.0 * r : kind == 1 ? 0.9 * r : kind == 2 ? 0.5 + 0.8 * r : std::pow(10.0, 6.0 * r - 3.0);
  }
  // Rows the scalar functions single out: black, the threshold (6/29)^3 itself, NaN, infinities,
  // negative values.
  const double t0 = 6.0 / 29.0 * (6.0 / 29.0) * (6.0 / 29.0) * 100.0;
  const double specials[][3] = {{0, 0, 0}, {t0, t0, t0}, {NAN, 1, 1}, {1, HUGE_VAL, 1}, {-1, -5, 2}, {1, 0, -HUGE_VAL}};
  for (std::size_t s = 0; s < 6; ++s)
    for (int c = 0; c < 3; ++c) xyz[3 * s + static_cast<std::size_t>(c)] = specials[s][c];
  const XYZ white{95.04, 100.0, 108.88};
  const double w[3] = {white.X, white.Y, white.Z};
  for (int which = 0; which < 2; ++which) {
    INFO((which == 0 ? "CIELAB" : "CIELUV"));
    std::vector<double> portable(3 * n);
    auto run = [&](const ColorKernels& kk, std::vector<double>& out) {
      (which == 0 ? kk.lab : kk.luv)(xyz.data(), n, w, out.data());
    };
    run(color_kernels(simd::Isa::Portable), portable);
    for (simd::Isa isa : simd::supported_isas()) {
      INFO("path " << simd::to_string(isa));
      std::vector<double> out(3 * n, -1.0);
      run(color_kernels(isa), out);
      CHECK(same_bits(out, portable));
    }
    // Against the scalar function: each cube root within 2 ulp (the kernel's 1 ulp and the C
    // library's), so L* within 116 * 2 eps fy, a* within 500 * 2 eps (|fx| + |fy|), and so on;
    // CIELUV's u*, v* scale L*'s error by 13 |u' - u'n| and add the divisions' rounding.
    double worst = 0.0;
    int mismatched_specials = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const XYZ c{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      double want[3];
      if (which == 0) {
        const Lab l = to_Lab(c, white);
        want[0] = l.L, want[1] = l.a, want[2] = l.b;
      } else {
        const Luv l = to_Luv(c, white);
        want[0] = l.L, want[1] = l.u, want[2] = l.v;
      }
      for (int k = 0; k < 3; ++k) {
        const double got = portable[3 * i + static_cast<std::size_t>(k)];
        if (!std::isfinite(want[k]) || !std::isfinite(got)) {
          const bool same = (std::isnan(want[k]) && std::isnan(got)) || want[k] == got;
          if (!same) ++mismatched_specials;
          continue;
        }
        // The scale of the terms that cancel in this component.
        const double fy = (want[0] + 16.0) / 116.0;
        const double scale = k == 0 ? 116.0 * std::abs(fy)
                                    : (which == 0 ? 700.0 * (std::abs(fy) + std::abs(want[k]) / 100.0)
                                                  : 116.0 * 13.0 * std::abs(fy) + std::abs(want[k]));
        worst = std::max(worst, std::abs(got - want[k]) / (scale * DBL_EPSILON));
      }
    }
    CHECK(mismatched_specials == 0);
    INFO("largest error in eps of the cancelling terms: " << worst);
    CHECK(worst <= 4.0);
  }
  // The threaded batch: the kernel's values in every chunk.
  std::vector<double> batch(3 * n), one(3 * n);
  lab_batch(xyz.data(), n, white, batch.data(), 2);
  color_kernels().lab(xyz.data(), n, w, one.data());
  CHECK(same_bits(batch, one));
}

TEST_CASE("spectrum -> XYZ kernel: every path the same bits, within the sum's rounding bound",
          "[color][simd][tristimulus]") {
  std::mt19937_64 g(471);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t L : {1u, 7u, 8u, 9u, 81u, 471u, 4001u}) {
    std::vector<double> w(3 * L), s(L);
    for (auto& x : w) x = u(g);
    for (auto& x : s) x = u(g);
    double portable[3];
    color_kernels(simd::Isa::Portable).dot3(w.data(), L, s.data(), portable);
    for (int c = 0; c < 3; ++c) {
      long double exact = 0.0L, mag = 0.0L;
      for (std::size_t k = 0; k < L; ++k) {
        exact += static_cast<long double>(w[c * L + k]) * s[k];
        mag += std::abs(static_cast<long double>(w[c * L + k]) * s[k]);
      }
      // A sum of L products in any order: |error| <= (L + 1) eps sum |w s| (Higham 2002 eq. 3.5).
      CHECK(std::abs(static_cast<long double>(portable[c]) - exact) <=
            static_cast<long double>(L + 1) * DBL_EPSILON * mag);
    }
    for (simd::Isa isa : simd::supported_isas()) {
      INFO("path " << simd::to_string(isa) << ", " << L << " values");
      double out[3];
      color_kernels(isa).dot3(w.data(), L, s.data(), out);
      CHECK(std::memcmp(out, portable, sizeof out) == 0);
    }
  }
}
