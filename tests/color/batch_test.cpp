#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "spectrad/color/batch.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/parallel.h"
#include "spectrad/spectrum/catalog.h"
#include "support/reference_data.h"

using namespace spectrad;

namespace {

std::vector<double> random_rows(std::size_t rows, std::size_t cols, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(rows * cols);
  for (auto& x : v) x = u(g);
  return v;
}

// Each row as a Spectrum through the one-spectrum path (TristimulusWeights for that spectrum).
XYZ one_at_a_time(const WavelengthGrid& g, const double* row, const Spectrum* illuminant, const Observer& obs,
                  TristimulusMethod m, Extrapolation e) {
  const Spectrum s(g, std::vector<double>(row, row + g.size()), e, {"row", "", "1", "test"});
  if (illuminant) return TristimulusWeights::reflectance(*illuminant, {&s}, obs, m).apply(s);
  return TristimulusWeights::emission({&s}, obs, m).apply(s);
}

void check_grid(const WavelengthGrid& g, TristimulusMethod m, Extrapolation e) {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum d65 = resolve_spectrum("D65");
  const std::size_t n = 40;
  const auto v = random_rows(n, g.size(), 7);
  for (const Spectrum* il : {static_cast<const Spectrum*>(nullptr), &d65}) {
    const GridTristimulus w =
        il ? GridTristimulus::reflective(g, *il, obs, m, e) : GridTristimulus::emissive(g, obs, m, e);
    std::vector<double> out(3 * n);
    w.apply(v.data(), n, g.size(), out.data(), false, 2);
    for (std::size_t r = 0; r < n; ++r) {
      const XYZ c = one_at_a_time(g, v.data() + r * g.size(), il, obs, m, e);
      INFO(g.describe() << ", row " << r << (il ? " under D65" : " emissive"));
      // The same nodes and weights folded onto the samples: equal to rounding.
      CHECK(out[3 * r] == Approx(c.X).epsilon(1e-12));
      CHECK(out[3 * r + 1] == Approx(c.Y).epsilon(1e-12));
      CHECK(out[3 * r + 2] == Approx(c.Z).epsilon(1e-12));
    }
  }
}

}  // namespace

TEST_CASE("batch XYZ equals each spectrum's own tristimulus values", "[color][batch]") {
  // On the CMF lattice (the CIE 5 nm sum), at 1 nm and 7 nm (the exact piecewise-linear
  // integral), and on an irregular grid.
  check_grid(WavelengthGrid::regular(360, 830, 5), TristimulusMethod::Auto, Extrapolation::Error);
  check_grid(WavelengthGrid::regular(360, 830, 1), TristimulusMethod::Exact, Extrapolation::Error);
  check_grid(WavelengthGrid::regular(360, 829, 7), TristimulusMethod::Auto, Extrapolation::Clamp);
  check_grid(WavelengthGrid::irregular({375, 381, 400, 433, 480, 520, 555, 600, 640, 690, 740, 785}),
             TristimulusMethod::Exact, Extrapolation::Zero);
  check_grid(WavelengthGrid::regular(380, 730, 10), TristimulusMethod::Auto, Extrapolation::Clamp);
}

TEST_CASE("batch XYZ: the perfect diffuser, relative emission and bad rows", "[color][batch]") {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const WavelengthGrid g = WavelengthGrid::regular(380, 780, 5);
  const GridTristimulus w = GridTristimulus::reflective(g, resolve_spectrum("A"), obs);
  std::vector<double> ones(g.size(), 1.0), out(3);
  w.apply(ones.data(), 1, g.size(), out.data());
  CHECK(out[1] == Approx(100.0).epsilon(0).margin(1e-12));
  CHECK(out[0] == Approx(w.white().X).epsilon(1e-14));
  // Relative emission: Y = 100 per row, chromaticity unchanged by the scale.
  const GridTristimulus e = GridTristimulus::emissive(g, obs);
  std::vector<double> two(2 * g.size(), 3.0), rel(6);
  for (std::size_t i = 0; i < g.size(); ++i) two[g.size() + i] = 7.0 + 0.01 * static_cast<double>(i);
  e.apply(two.data(), 2, g.size(), rel.data(), true);
  CHECK(rel[1] == 100.0);
  CHECK(rel[4] == 100.0);
  const xyY p = to_xyY({rel[0], rel[1], rel[2]}), q = to_xyY(e.apply(std::span<const double>(two.data(), g.size())));
  CHECK(p.x == Approx(q.x).epsilon(1e-14));
  // A NaN names its row and column; a black row has no relative colour; a short grid is refused.
  two[g.size() + 5] = std::nan("");
  CHECK_THROWS_WITH(e.apply(two.data(), 2, g.size(), rel.data()), Catch::Contains("row 1, column 5"));
  std::vector<double> black(g.size(), 0.0);
  CHECK_THROWS_WITH(e.apply(black.data(), 1, g.size(), rel.data(), true), Catch::Contains("no luminance"));
  CHECK_THROWS_AS(GridTristimulus::emissive(WavelengthGrid::regular(400, 700, 10), obs), InputError);
  CHECK_NOTHROW(GridTristimulus::emissive(WavelengthGrid::regular(400, 700, 10), obs, TristimulusMethod::Auto,
                                          Extrapolation::Clamp));
}

TEST_CASE("batch Delta E equals the pairwise formulas and reproduces Sharma 2005", "[color][batch][delta-e]") {
  const auto t = test::load_reference("ciede2000_sharma2005.csv");
  std::vector<double> a, b;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (const char* k : {"L1", "a1", "b1"}) a.push_back(t.num(i, k));
    for (const char* k : {"L2", "a2", "b2"}) b.push_back(t.num(i, k));
  }
  const std::size_t n = t.rows.size();
  std::vector<double> out(n);
  delta_e_batch(a.data(), 3, b.data(), 3, n, out.data());
  for (std::size_t i = 0; i < n; ++i) CHECK(out[i] == Approx(t.num(i, "dE00")).epsilon(0).margin(5e-5));
  // Many pairs on two threads: each equals its own call (CIEDE2000 to the vectorised kernel's
  // 1e-12, color/detail/color_kernels.h); stride 0 repeats one reference.
  const auto x = random_rows(20000, 3, 3), y = random_rows(20000, 3, 4);
  std::vector<double> big(20000), one(20000);
  DeltaEBatchOptions o;
  o.threads = 2;
  delta_e_batch(x.data(), 3, y.data(), 3, 20000, big.data(), o);
  o.formula = DeltaEFormula::Cie76;
  delta_e_batch(x.data(), 3, y.data(), 0, 20000, one.data(), o);
  for (std::size_t i = 0; i < 20000; i += 997) {
    CHECK(std::abs(big[i] - delta_e_2000({x[3 * i], x[3 * i + 1], x[3 * i + 2]},
                                         {y[3 * i], y[3 * i + 1], y[3 * i + 2]})) <= 1e-12);
    CHECK(one[i] == delta_e_76({x[3 * i], x[3 * i + 1], x[3 * i + 2]}, {y[0], y[1], y[2]}));
  }
  std::vector<double> bad = a;
  bad[3 * 4 + 2] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(delta_e_batch(bad.data(), 3, b.data(), 3, n, out.data()), Catch::Contains("row 4"));
}

TEST_CASE("parallel_for covers every index once and rethrows the first failure", "[numeric][parallel]") {
  for (std::size_t n : {0u, 1u, 7u, 1000u, 100001u}) {
    std::vector<std::atomic<int>> hits(n);
    const int used = numeric::parallel_for(
        n, 64,
        [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) ++hits[i];
        },
        4);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(hits[i] == 1);
    CHECK(used <= 4);
    if (n == 0) CHECK(used == 0);
  }
  CHECK_THROWS_WITH(numeric::parallel_for(
                        10000, 10,
                        [](std::size_t b, std::size_t) {
                          if (b >= 5000) throw std::runtime_error("chunk failed");
                        },
                        2),
                    "chunk failed");
}
