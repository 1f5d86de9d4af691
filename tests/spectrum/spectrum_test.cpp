#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "spectrad/spectrum/integrate.h"
#include "spectrad/spectrum/spectrum.h"

using namespace spectrad;

namespace {
Spectrum ramp(Extrapolation e) {  // 1 at 400 nm rising to 3 at 500 nm
  return Spectrum(WavelengthGrid::irregular({400, 450, 500}), {1.0, 2.0, 3.0}, e, {"ramp", "", "", ""});
}
}  // namespace

TEST_CASE("linear interpolation between samples", "[spectrum]") {
  const Spectrum s = ramp(Extrapolation::Error);
  CHECK(s(400) == 1.0);
  CHECK(s(425) == Approx(1.5).epsilon(1e-15));
  CHECK(s(487.5) == Approx(2.75).epsilon(1e-15));
  CHECK(s(500) == 3.0);
}

TEST_CASE("extrapolation follows the chosen policy, never silently", "[spectrum]") {
  CHECK(ramp(Extrapolation::Zero)(399.0) == 0.0);
  CHECK(ramp(Extrapolation::Zero)(600.0) == 0.0);
  CHECK(ramp(Extrapolation::Clamp)(300.0) == 1.0);
  CHECK(ramp(Extrapolation::Clamp)(900.0) == 3.0);
  CHECK_THROWS_AS(ramp(Extrapolation::Error)(399.0), RangeError);
  CHECK_THROWS_WITH(ramp(Extrapolation::Error)(650.0), Catch::Contains("ramp") && Catch::Contains("650"));
  CHECK(std::isnan(ramp(Extrapolation::Zero)(std::nan(""))));
}

TEST_CASE("tabulated spectra reject non-finite values and size mismatches", "[spectrum][bad-input]") {
  const auto g = WavelengthGrid::irregular({400, 500});
  CHECK_THROWS_AS(Spectrum(g, {1.0, std::nan("")}, Extrapolation::Zero), spectrad::InputError);
  CHECK_THROWS_AS(Spectrum(g, {1.0, HUGE_VAL}, Extrapolation::Zero), spectrad::InputError);
  CHECK_THROWS_AS(Spectrum(g, {1.0}, Extrapolation::Zero), spectrad::InputError);
}

TEST_CASE("resampling averages when it coarsens and interpolates when it refines", "[spectrum][resample]") {
  // A triangle wave with 1 nm period: its mean over any whole number of periods is 0.5.
  std::vector<double> nm, v;
  for (int i = 0; i <= 400; ++i) {
    nm.push_back(400.0 + 0.5 * i);
    v.push_back(i % 2 == 0 ? 0.0 : 1.0);
  }
  const Spectrum fine(WavelengthGrid::irregular(nm), v, Extrapolation::Clamp);
  const Spectrum coarse = fine.resampled(WavelengthGrid::regular(410, 590, 10));
  for (double x : coarse.values()) CHECK(x == Approx(0.5).epsilon(0).margin(1e-12));

  // Refining a linear ramp reproduces it exactly.
  const Spectrum r = ramp(Extrapolation::Clamp).resampled(WavelengthGrid::regular(400, 500, 1));
  for (std::size_t i = 0; i < r.grid().size(); ++i)
    CHECK(r.values()[i] == Approx(1.0 + (r.grid()[i] - 400.0) / 50.0).epsilon(1e-14));

  // Averaging preserves the integral over interior cells (end half-cells excepted).
  const Spectrum s = fine.resampled(WavelengthGrid::regular(400, 600, 5));
  CHECK(integrate(s, 402.5, 597.5) == Approx(integrate(fine, 402.5, 597.5)).epsilon(1e-3));
}

TEST_CASE("scaled, with_extrapolation and with_info make new values", "[spectrum]") {
  const Spectrum s = ramp(Extrapolation::Zero);
  CHECK(s.scaled(2.0)(450) == 4.0);
  CHECK(s(450) == 2.0);
  CHECK(s.with_extrapolation(Extrapolation::Clamp)(300) == 1.0);
  CHECK(s.with_info({"other", "", "", ""}).name() == "other");
  CHECK(s.name() == "ramp");
}

TEST_CASE("evaluate over a set of wavelengths equals the lookup at each, on and off a regular grid") {
  // Linear interpolation's values at hand-computed points (the knots, midpoints, the ends),
  // then evaluate() against operator() over a sweep that leaves the domain on both sides: the
  // same bits (the renderer's batches and single lookups must agree exactly), in chunks wholly
  // inside the domain and in chunks that straddle its ends.
  const Spectrum reg(
      WavelengthGrid::regular(400.0, 700.0, 10.0),
      [] {
        std::vector<double> v;
        for (int i = 0; i <= 30; ++i) v.push_back(0.1 + 0.02 * i + 0.3 * (i % 3));
        return v;
      }(),
      Extrapolation::Zero);
  const Spectrum irr(WavelengthGrid::irregular({400.0, 410.0, 455.0, 700.0}), {1.0, 3.0, 2.0, 5.0},
                     Extrapolation::Clamp);
  const Spectrum ana =
      Spectrum::analytic([](double nm) { return std::sin(nm / 50.0); }, 380.0, 720.0, Extrapolation::Zero);
  const std::vector<double> at{400.0, 405.0, 410.0, 432.5, 455.0, 700.0};
  std::vector<double> out(at.size());
  irr.evaluate(at, out.data());
  const std::vector<double> want{1.0, 2.0, 3.0, 2.5, 2.0, 5.0};
  for (std::size_t i = 0; i < at.size(); ++i) CHECK(out[i] == Approx(want[i]).epsilon(1e-15));
  std::vector<double> sweep;
  for (double nm = 350.0; nm <= 750.0; nm += 0.37) sweep.push_back(nm);
  for (const Spectrum* s : {&reg, &irr, &ana}) {
    std::vector<double> got(sweep.size());
    s->evaluate(sweep, got.data());
    for (std::size_t i = 0; i < sweep.size(); ++i) {
      CAPTURE(sweep[i]);
      CHECK(got[i] == (*s)(sweep[i]));
    }
  }
  // Between knots 400 and 410 of the regular table: v0 = 0.1, v1 = 0.42.
  double mid = 0.0;
  const std::vector<double> one{405.0};
  reg.evaluate(one, &mid);
  CHECK(mid == Approx(0.26).epsilon(1e-15));
}
