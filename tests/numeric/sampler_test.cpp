// The renderer's sample streams (numeric/sampler.h) and the scrambled Sobol' points under
// them (numeric/sequences.h): the net property that makes them converge faster than 1/N,
// the independence of dimensions and of seeds, and the unbiasedness of the scrambles.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "spectrad/numeric/random.h"
#include "spectrad/numeric/sampler.h"
#include "spectrad/numeric/sequences.h"
#include "spectrad/numeric/statistics.h"

using namespace spectrad::numeric;

namespace {

// True when the points are a (0, m, 2)-net in base 2: for every split m = a + b, each of the
// 2^m elementary boxes [i / 2^a, (i + 1) / 2^a) x [k / 2^b, (k + 1) / 2^b) holds exactly one
// point (Niederreiter 1992, Def. 4.1; Owen 1995 shows scrambling keeps the property).
bool is_net(const std::vector<Eigen::Vector2d>& pts, int m) {
  for (int a = 0; a <= m; ++a) {
    const int b = m - a;
    std::vector<int> count(std::size_t{1} << m, 0);
    for (const auto& p : pts) {
      const auto i = static_cast<std::size_t>(p[0] * std::ldexp(1.0, a));
      const auto k = static_cast<std::size_t>(p[1] * std::ldexp(1.0, b));
      ++count[(i << b) | k];
    }
    for (int c : count)
      if (c != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("sobol: every power-of-two prefix of a scrambled sequence is a (0, m, 2)-net", "[numeric][sampler]") {
  for (std::uint32_t seed : {0u, 1u, 0xdeadbeefu, 123456789u}) {
    std::vector<Eigen::Vector2d> pts, unshuffled;
    for (std::uint32_t i = 0; i < 4096; ++i) {
      const Eigen::Vector2d p = sobol_owen(i, seed);
      REQUIRE(p.minCoeff() >= 0.0);
      REQUIRE(p.maxCoeff() < 1.0);
      pts.push_back(p);
      CHECK(sobol_scrambled_1d(i, seed) == sobol_scrambled(i, seed)[0]);
      unshuffled.push_back(sobol_scrambled(i, seed));
      const auto n = pts.size();
      if ((n & (n - 1)) == 0) {
        INFO("seed " << seed << ", first " << n << " points");
        CHECK(is_net(pts, static_cast<int>(std::log2(static_cast<double>(n)))));
        CHECK(is_net(unshuffled, static_cast<int>(std::log2(static_cast<double>(n)))));
      }
    }
    // So is every aligned block of 2^m points (the second 256 here).
    const std::vector<Eigen::Vector2d> block(pts.begin() + 256, pts.begin() + 512);
    CHECK(is_net(block, 8));
  }
  // Independent uniform points are not (the test can fail).
  Rng rng(3);
  std::vector<Eigen::Vector2d> iid;
  for (int i = 0; i < 64; ++i) iid.push_back(rng.uv());
  CHECK_FALSE(is_net(iid, 6));
}

TEST_CASE("sobol: the index permutations are bijections of 0 .. n - 1", "[numeric][sampler]") {
  for (std::uint32_t n : {1u, 2u, 3u, 7u, 8u, 13u, 64u, 100u, 257u, 1000u})
    for (std::uint32_t seed : {0u, 5u, 0xffffffffu}) {
      std::vector<int> hit(n, 0);
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t p = permutation_element(i, n, mix32(seed));
        REQUIRE(p < n);
        ++hit[p];
      }
      for (int h : hit) CHECK(h == 1);
    }
  // Not the identity, and different per seed.
  int fixed = 0, same = 0;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    fixed += permutation_element(i, 1000, mix32(1)) == i ? 1 : 0;
    same += permutation_element(i, 1000, mix32(1)) == permutation_element(i, 1000, mix32(2)) ? 1 : 0;
  }
  CHECK(fixed < 10);
  CHECK(same < 10);
}

TEST_CASE("sobol: the scrambles make each point uniform, and the estimate of an integral unbiased",
          "[numeric][sampler][statistics]") {
  // Over 4000 seeds: point 5's coordinates are uniform (chi-square on 16 x 16 cells), and
  // the 16-point estimate of the integral of f(u, v) = exp(u v) over the unit square
  // (1.3179021514544038, by the series sum 1 / (k! (k + 1)^2)) has mean error within 4
  // standard errors; its variance is far below the i.i.d. estimate's.
  double exact = 0, fact = 1;
  for (int k = 0; k < 30; ++k) {
    if (k > 0) fact *= k;
    exact += 1.0 / (fact * (k + 1) * (k + 1));
  }
  std::vector<double> cells(256, 0.0);
  std::vector<double> est, est_iid;
  Rng rng(17);
  constexpr int kSeeds = 4000;
  for (std::uint32_t s = 0; s < kSeeds; ++s) {
    const std::uint32_t seed = mix32(s + 1000);
    const Eigen::Vector2d p = sobol_owen(5, seed);
    cells[static_cast<std::size_t>(p[0] * 16) * 16 + static_cast<std::size_t>(p[1] * 16)] += 1.0;
    double sum = 0, sum_iid = 0;
    for (std::uint32_t i = 0; i < 16; ++i) {
      const Eigen::Vector2d q = sobol_owen(i, seed);
      sum += std::exp(q[0] * q[1]);
      const Eigen::Vector2d r = rng.uv();
      sum_iid += std::exp(r[0] * r[1]);
    }
    est.push_back(sum / 16);
    est_iid.push_back(sum_iid / 16);
  }
  double chi2 = 0;
  for (double c : cells) chi2 += (c - kSeeds / 256.0) * (c - kSeeds / 256.0) / (kSeeds / 256.0);
  INFO("chi2 " << chi2 << " on 255 dof");
  CHECK(chi2_p_value(chi2, 255) > 1e-3);
  auto mean_var = [](const std::vector<double>& v) {
    double m = 0, q = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return std::pair{m, q / static_cast<double>(v.size() - 1)};
  };
  const auto [m, var] = mean_var(est);
  const auto [mi, var_iid] = mean_var(est_iid);
  INFO("sobol " << m << " var " << var << "; iid " << mi << " var " << var_iid << "; exact " << exact);
  CHECK(std::abs(m - exact) < 4.0 * std::sqrt(var / kSeeds));
  CHECK(std::abs(mi - exact) < 4.0 * std::sqrt(var_iid / kSeeds));
  CHECK(var < 0.1 * var_iid);
}

TEST_CASE("sampler: the independent kind is a generator per sample; Sobol' dimensions are decisions",
          "[numeric][sampler][statistics]") {
  // Independent: within sample k the requests draw the SplitMix64 stream seeded by
  // make_seed(seed, k, 0, 0x51a7) in order, whatever the dimension; sample k does not depend
  // on the samples before it (a shard starts at its own k, render/shard.h).
  {
    PathSampler ps(SamplerKind::Independent, 42, 2);
    Rng r(make_seed(42, 0, 0, 0x51a7));
    ps.start(0);
    CHECK(ps.get1d(7) == r.uniform());
    const Eigen::Vector2d a = ps.get2d(3), b = r.uv();
    CHECK(a == b);
    ps.start(1);
    Rng r1(make_seed(42, 1, 0, 0x51a7));
    const double first_of_1 = r1.uniform();
    CHECK(ps.get1d(7) == first_of_1);
    PathSampler fresh(SamplerKind::Independent, 42, 2);
    fresh.start(1);
    CHECK(fresh.get1d(0) == first_of_1);
  }
  // Sobol': a value depends on (seed, index, dimension) only, not on the call order.
  {
    PathSampler a(SamplerKind::Sobol, 9, 16), b(SamplerKind::Sobol, 9, 16);
    a.start(3);
    b.start(3);
    const double x = a.get1d(5);
    (void)b.get2d(1);
    (void)b.get1d(2);
    CHECK(b.get1d(5) == x);
    PathSampler c(SamplerKind::Sobol, 10, 16);
    c.start(3);
    CHECK(c.get1d(5) != x);
  }
  // Each dimension is stratified over a stream's first 2^m samples (one value per interval
  // of 1 / 2^m), and two dimensions are uncorrelated: the 2D histogram of (dim 4, dim 9)
  // over 1024 samples passes a chi-square test, as 1024 i.i.d. pairs would, while a
  // dimension against itself would not.
  for (std::uint64_t seed : {1ull, 77ull, 0x123456789abcdefull}) {
    PathSampler ps(SamplerKind::Sobol, seed, 1024);
    std::vector<int> strata(1024, 0), grid(64, 0), self(64, 0);
    for (std::uint32_t k = 0; k < 1024; ++k) {
      ps.start(k);
      const double u = ps.get1d(4), v = ps.get1d(9);
      ++strata[static_cast<std::size_t>(u * 1024)];
      ++grid[static_cast<std::size_t>(u * 8) * 8 + static_cast<std::size_t>(v * 8)];
      ++self[static_cast<std::size_t>(u * 8) * 9];
      const Eigen::Vector2d w = ps.get2d(4);
      CHECK(w[0] == u);  // a 2D request's first coordinate is the 1D request's value
    }
    for (int c : strata) CHECK(c == 1);
    double chi2 = 0, chi2_self = 0;
    for (std::size_t c = 0; c < 64; ++c) {
      chi2 += (grid[c] - 16.0) * (grid[c] - 16.0) / 16.0;
      chi2_self += (self[c] - 16.0) * (self[c] - 16.0) / 16.0;
    }
    INFO("seed " << seed << ": chi2 " << chi2 << " on 63 dof (a dimension against itself: " << chi2_self << ")");
    CHECK(chi2_p_value(chi2, 63) > 1e-3);
    CHECK(chi2_p_value(chi2_self, 63) < 1e-6);
  }
}

TEST_CASE("zsobol: Morton codes, one sequence over the image, nets per pixel", "[numeric][sampler]") {
  // Morton codes interleave the bits, x in the even positions.
  CHECK(morton2d(0, 0) == 0);
  CHECK(morton2d(1, 0) == 1);
  CHECK(morton2d(0, 1) == 2);
  CHECK(morton2d(2, 1) == 6);
  CHECK(morton2d(3, 3) == 15);
  CHECK(morton2d(0xffff, 0) == 0x55555555u);
  // An 8 x 8 image at 16 samples per pixel, per dimension: each pixel's 16 points are a
  // (0, 4, 2)-net (an aligned block of the scrambled sequence), and the 1024 points of all
  // pixels and samples hold exactly one of each interval [i / 1024, (i + 1) / 1024): the
  // digit-permuted indices are a bijection onto one aligned block of 1024 indices, whose
  // 1D Sobol' points (scrambled) are a (0, 10, 1)-net.
  for (std::uint32_t dim : {0u, 3u, 17u}) {
    std::vector<int> seen(1024, 0);
    for (std::uint32_t y = 0; y < 8; ++y)
      for (std::uint32_t x = 0; x < 8; ++x) {
        PathSampler ps(SamplerKind::ZSobol, 77, 16, morton2d(x, y));
        std::vector<Eigen::Vector2d> pts;
        for (std::uint32_t k = 0; k < 16; ++k) {
          ps.start(k);
          pts.push_back(ps.get2d(dim));
          seen[static_cast<std::size_t>(ps.get1d(dim) * 1024)] += 1;
        }
        INFO("pixel " << x << "," << y << " dimension " << dim);
        CHECK(is_net(pts, 4));
      }
    int ones = 0;
    for (int c : seen) ones += c == 1;
    INFO("dimension " << dim << ": " << ones << " of 1024 intervals hold one point");
    CHECK(ones == 1024);
  }
  // The per-pixel kind gives each pixel its own scramble: its image-wide points are not a net.
  std::vector<int> seen(1024, 0);
  for (std::uint32_t p = 0; p < 64; ++p) {
    PathSampler ps(SamplerKind::Sobol, 1000 + p, 16);
    for (std::uint32_t k = 0; k < 16; ++k) {
      ps.start(k);
      seen[static_cast<std::size_t>(ps.get1d(0) * 1024)] += 1;
    }
  }
  int ones = 0;
  for (int c : seen) ones += c == 1;
  CHECK(ones < 1024);
}

TEST_CASE("zsobol: errors cancel between neighbouring pixels (blue noise), each pixel unbiased",
          "[numeric][sampler][statistics]") {
  // A 32 x 32 "image" whose pixel estimates the integral of exp(u v) over the unit square
  // (1.3179021514544038) from 4 samples of one dimension pair; e = estimate - exact. Over 40
  // image seeds: the mean error over all pixels is within 4 standard errors of 0 for both
  // kinds (unbiased), and the RMS of e averaged over 4 x 4 blocks, relative to the per-pixel
  // RMS / 4 (1 for errors independent between pixels), is near 1 for the per-pixel kind and
  // far below it for zsobol.
  const double exact = 1.3179021514544038;
  constexpr int kSize = 32, kSpp = 4, kSeeds = 40;
  for (const SamplerKind kind : {SamplerKind::Sobol, SamplerKind::ZSobol}) {
    double ratio_sum = 0.0;
    std::vector<double> means;
    for (int seed = 0; seed < kSeeds; ++seed) {
      std::vector<double> e(kSize * kSize);
      for (std::uint32_t y = 0; y < kSize; ++y)
        for (std::uint32_t x = 0; x < kSize; ++x) {
          const std::uint64_t image_seed = 500 + static_cast<std::uint64_t>(seed);
          PathSampler ps = kind == SamplerKind::ZSobol ? PathSampler(kind, image_seed, kSpp, morton2d(x, y))
                                                       : PathSampler(kind, image_seed * 100003 + y * kSize + x, kSpp);
          double sum = 0.0;
          for (std::uint32_t k = 0; k < kSpp; ++k) {
            ps.start(k);
            const Eigen::Vector2d u = ps.get2d(2);
            sum += std::exp(u[0] * u[1]);
          }
          e[y * kSize + x] = sum / kSpp - exact;
        }
      double e2 = 0.0, b2 = 0.0, m = 0.0;
      for (double v : e) {
        e2 += v * v;
        m += v;
      }
      for (int by = 0; by < kSize; by += 4)
        for (int bx = 0; bx < kSize; bx += 4) {
          double b = 0.0;
          for (int dy = 0; dy < 4; ++dy)
            for (int dx = 0; dx < 4; ++dx) b += e[static_cast<std::size_t>((by + dy) * kSize + bx + dx)] / 16.0;
          b2 += b * b;
        }
      const double rms = std::sqrt(e2 / (kSize * kSize)), rms4 = std::sqrt(b2 / (kSize * kSize / 16.0));
      ratio_sum += rms4 / (rms / 4.0);
      means.push_back(m / (kSize * kSize));
    }
    double mm = 0.0, q = 0.0;
    for (double v : means) mm += v / kSeeds;
    for (double v : means) q += (v - mm) * (v - mm) / (kSeeds - 1);
    const double ratio = ratio_sum / kSeeds;
    INFO((kind == SamplerKind::ZSobol ? "zsobol" : "sobol")
         << ": low-frequency ratio " << ratio << ", mean error " << mm << " +- " << std::sqrt(q / kSeeds));
    CHECK(std::abs(mm) < 4.0 * std::sqrt(q / kSeeds) + 1e-12);
    if (kind == SamplerKind::ZSobol)
      CHECK(ratio < 0.5);
    else
      CHECK((ratio > 0.8 && ratio < 1.25));
  }
}
