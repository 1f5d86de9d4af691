// RGB -> spectrum upsampling (Smits 1999). Truths used: the published basis values
// (Smits 1999, Table 1), the algebraic properties the construction guarantees
// (non-negative coefficients summing to max(r, g, b); homogeneity; grey offsets), and
// the round trip measured through an independent path (CIE summation here, the RGB
// model's quadrature in the library).
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "spectrad/color/color_space.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad;

namespace {
Eigen::Vector3d v(double r, double g, double b) { return {r, g, b}; }
}  // namespace

TEST_CASE("Smits 1999: the primaries reproduce Table 1 bin by bin", "[upsample]") {
  // Smits 1999, Table 1 (bins of 34 nm from 380 nm; centres 397, 431, ..., 703 nm).
  const Spectrum red = upsample_rgb(v(1, 0, 0));
  const Spectrum green = upsample_rgb(v(0, 1, 0));
  const Spectrum blue = upsample_rgb(v(0, 0, 1));
  const Spectrum white = upsample_rgb(v(1, 1, 1));
  CHECK(red(397) == Approx(0.1012).epsilon(0).margin(1e-12));
  CHECK(red(650) == Approx(1.0149).epsilon(0).margin(1e-12));  // bin 618-652
  CHECK(red(653) == Approx(1.0149).epsilon(0).margin(1e-12));  // bin 652-686
  CHECK(green(540) == Approx(1.0000).epsilon(0).margin(1e-12));
  CHECK(green(500) == Approx(0.7937).epsilon(0).margin(1e-12));  // bin 482-516
  CHECK(blue(470) == Approx(0.8916).epsilon(0).margin(1e-12));   // bin 448-482
  CHECK(white(530) == Approx(0.9992).epsilon(0).margin(1e-12));  // bin 516-550
  // Bins are constant: both ends of the 584-618 bin give the same value.
  CHECK(red(584.5) == red(617.5));
  CHECK(red(601) == Approx(0.8325).epsilon(0).margin(1e-12));
  // Held beyond the table's range.
  CHECK(red(800) == Approx(1.0149).epsilon(0).margin(1e-12));
  CHECK(blue(360) == Approx(1.0).epsilon(0).margin(1e-12));
}

TEST_CASE("Smits 1999: secondaries are their own basis spectra", "[upsample]") {
  // (0,1,1) = cyan, (1,0,1) = magenta, (1,1,0) = yellow (Table 1 values).
  CHECK(upsample_rgb(v(0, 1, 1))(610) == Approx(0.1564).epsilon(0).margin(1e-12));
  CHECK(upsample_rgb(v(1, 0, 1))(500) == Approx(0.2229).epsilon(0).margin(1e-12));
  CHECK(upsample_rgb(v(1, 1, 0))(470) == Approx(0.1088).epsilon(0).margin(1e-12));
}

TEST_CASE("Smits 1999: construction properties over random inputs", "[upsample]") {
  std::mt19937_64 rng(19990401);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d c = v(u(rng), u(rng), u(rng));
    const Spectrum s = upsample_rgb(c);
    const double mx = c.maxCoeff();
    const double k = 0.25 + 2.0 * u(rng), grey = 0.5 * u(rng);
    const Spectrum scaled = upsample_rgb(k * c);
    const Spectrum offset = upsample_rgb(c + Eigen::Vector3d::Constant(grey));
    const Spectrum white = upsample_rgb(Eigen::Vector3d::Ones());
    for (double nm = 381; nm < 720; nm += 17) {
      // Coefficients are >= 0 and sum to max(r,g,b); Table 1 lies in [0, 1.0149].
      CHECK(s(nm) >= 0.0);
      CHECK(s(nm) <= 1.0149 * mx + 1e-12);
      // Positive homogeneity and grey offsets (the decomposition is by differences).
      CHECK(scaled(nm) == Approx(k * s(nm)).epsilon(0).margin(1e-12));
      CHECK(offset(nm) == Approx(s(nm) + grey * white(nm)).epsilon(0).margin(1e-12));
    }
  }
}

TEST_CASE("Smits 1999: continuous across the channel-order boundaries", "[upsample]") {
  // On r = g the two branches of the decomposition must agree.
  const double eps = 1e-9;
  for (const Eigen::Vector3d& c : {v(0.4, 0.4, 0.9), v(0.7, 0.7, 0.2), v(0.3, 0.8, 0.8), v(0.6, 0.1, 0.6)}) {
    const Spectrum a = upsample_rgb(c + v(eps, 0, 0)), b = upsample_rgb(c - v(eps, 0, 0));
    const Spectrum d = upsample_rgb(c + v(0, 0, eps)), e = upsample_rgb(c - v(0, 0, eps));
    for (double nm = 381; nm < 720; nm += 17) {
      CHECK(a(nm) == Approx(b(nm)).epsilon(0).margin(1e-8));
      CHECK(d(nm) == Approx(e(nm)).epsilon(0).margin(1e-8));
    }
  }
}

TEST_CASE("Smits 1999: round trip through the RGB model", "[upsample]") {
  // Greys: the white basis departs from 1 by at most 8e-4 (Table 1), so the round trip of
  // (c,c,c) is c to that bound, whatever the illuminant.
  for (double c : {0.05, 0.18, 0.5, 1.0}) {
    const UpsampleRoundTrip rt = upsample_round_trip(v(c, c, c));
    CHECK(rt.max_abs_error <= 8e-4 * c + 1e-12);
    CHECK(rt.delta_e2000 < 0.1);
  }
  // The reported output equals an independent evaluation: the step spectrum resampled on
  // a 0.05 nm grid (tabulated, piecewise linear: each jump becomes a 0.05 nm ramp, a
  // relative change below 0.05/34 per bin edge) and integrated by the tabulated path, not
  // the analytic one with bin-edge knots the library uses.
  const Spectrum d65 = resolve_spectrum("D65");
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(RgbSpace::LinRec709).inverse();
  auto rgb_of = [&](const Spectrum& s) {
    const XYZ x =
        reflectance_xyz(s.sampled(WavelengthGrid::regular(360, 830, 0.05)), d65, obs, {TristimulusMethod::Exact});
    return Eigen::Vector3d(Ninv * Eigen::Vector3d(x.X, x.Y, x.Z));
  };
  const Eigen::Vector3d w = rgb_of(Spectrum::analytic([](double) { return 1.0; }, 300, 900, Extrapolation::Clamp));
  for (const Eigen::Vector3d& c : {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0.8, 0.4, 0.1), v(0.2, 0.5, 0.7)}) {
    const UpsampleRoundTrip rt = upsample_round_trip(c);
    const Eigen::Vector3d ref = rgb_of(upsample_rgb(c)).cwiseQuotient(w);
    INFO("rgb " << c.transpose() << " -> " << rt.output.transpose() << " (sum: " << ref.transpose() << ")");
    CHECK((rt.output - ref).cwiseAbs().maxCoeff() < 2e-3);
    CHECK(rt.max_abs_error == Approx((rt.output - c).cwiseAbs().maxCoeff()).epsilon(0).margin(1e-15));
    // The dominant channel survives: the method is a plausible, not an exact, inverse.
    Eigen::Index in_max, out_max;
    c.maxCoeff(&in_max);
    rt.output.maxCoeff(&out_max);
    CHECK(in_max == out_max);
  }
}

TEST_CASE("upsample_rgb refuses negative and non-finite channels", "[upsample]") {
  CHECK_THROWS_AS(upsample_rgb(v(-0.1, 0.5, 0.5)), InputError);
  CHECK_THROWS_AS(upsample_rgb(v(0.1, std::nan(""), 0.5)), InputError);
  CHECK_THROWS_WITH(upsample_rgb(v(0.1, 0.2, -1), UpsampleMethod::Smits1999, "materials[0].rgb"),
                    Catch::Contains("materials[0].rgb") && Catch::Contains("b"));
  CHECK_THROWS_AS(parse_upsample_method("jakob2019x"), InputError);
  CHECK_THROWS_WITH(parse_upsample_method("x"), Catch::Contains("jakob-hanika2019"));
  CHECK(parse_upsample_method("smits1999") == UpsampleMethod::Smits1999);
}

TEST_CASE("Jakob-Hanika 2019: greys have the closed-form coefficient", "[upsample]") {
  // A flat R = g needs c0 = c1 = 0 and S(c2) = g, i.e. c2 = u / sqrt(1 - u^2), u = 2g - 1.
  for (double g : {0.01, 0.18, 0.5, 0.73, 0.99}) {
    const SigmoidFit f = fit_jakob_hanika(v(g, g, g));
    const double u = 2 * g - 1;
    INFO("g = " << g << " c = " << f.coefficients.transpose());
    CHECK(f.coefficients.z() == Approx(u / std::sqrt(1 - u * u)).epsilon(1e-6).margin(1e-9));
    CHECK(std::abs(f.coefficients.x()) < 1e-6);
    CHECK(std::abs(f.coefficients.y()) < 1e-6);
    const UpsampleRoundTrip rt = upsample_round_trip(v(g, g, g), UpsampleMethod::JakobHanika2019);
    CHECK(rt.max_abs_error < 1e-8);
  }
}

TEST_CASE("Jakob-Hanika 2019: in-gamut colours round-trip and stay in (0, 1)", "[upsample]") {
  std::mt19937_64 rng(20190507);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  double worst_jh = 0, worst_smits = 0;
  for (int n = 0; n < 40; ++n) {
    const Eigen::Vector3d c = v(u(rng), u(rng), u(rng));
    const SigmoidFit f = fit_jakob_hanika(c);
    INFO("rgb " << c.transpose() << " c = " << f.coefficients.transpose());
    CHECK(f.delta_e76 < 1e-6);  // the solver's own model (1 nm trapezoid)
    const UpsampleRoundTrip rt = upsample_round_trip(c, UpsampleMethod::JakobHanika2019);
    // The library's exact quadrature differs from the solver's 1 nm trapezoid rule by
    // O(h^2 R'') - for the steepest sigmoids here, a few 1e-5.
    CHECK(rt.max_abs_error < 1e-4);
    CHECK(rt.delta_e2000 < 0.01);
    const Spectrum s = upsample_rgb(c, UpsampleMethod::JakobHanika2019);
    for (double nm = 360; nm <= 830; nm += 5) {
      CHECK(s(nm) > 0.0);
      CHECK(s(nm) < 1.0);
    }
    worst_jh = std::max(worst_jh, rt.delta_e2000);
    worst_smits = std::max(worst_smits, upsample_round_trip(c).delta_e2000);
  }
  // The point of the method: a round trip far below Smits' (about 1 Delta E).
  CHECK(worst_jh * 50 < worst_smits);
}

TEST_CASE("Jakob-Hanika 2019: the primaries are reached to the sigmoid's limit", "[upsample]") {
  for (const Eigen::Vector3d& c : {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1)}) {
    const UpsampleRoundTrip rt = upsample_round_trip(c, UpsampleMethod::JakobHanika2019);
    INFO("rgb " << c.transpose() << " -> " << rt.output.transpose());
    CHECK(rt.max_abs_error < 1e-4);
    CHECK(rt.delta_e2000 < 0.01);
  }
}

TEST_CASE("Jakob-Hanika 2019 refuses reflectances outside [0, 1]", "[upsample]") {
  CHECK_THROWS_AS(upsample_rgb(v(1.2, 0.5, 0.5), UpsampleMethod::JakobHanika2019), InputError);
  CHECK_THROWS_AS(upsample_rgb(v(-0.2, 0.5, 0.5), UpsampleMethod::JakobHanika2019), InputError);
  CHECK(parse_upsample_method("jakob-hanika2019") == UpsampleMethod::JakobHanika2019);
}

TEST_CASE("Jakob-Hanika: the fit cache changes no result, and clears", "[color][upsample]") {
  const Eigen::Vector3d rgb(0.8, 0.3, 0.1);
  const SigmoidFit a = fit_jakob_hanika(rgb);
  const SigmoidFit b = fit_jakob_hanika(rgb);  // from the cache
  clear_jakob_hanika_cache();
  const SigmoidFit c = fit_jakob_hanika(rgb);  // solved again
  CHECK(a.coefficients == b.coefficients);
  CHECK(a.coefficients == c.coefficients);
  CHECK(a.delta_e76 == c.delta_e76);
}
