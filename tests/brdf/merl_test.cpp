#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "spectrad/brdf/merl.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/validate/brdf_check.h"

using namespace spectrad;
using namespace spectrad::brdf;
namespace I = spectrad::integrators;

TEST_CASE("MERL indexing: cell centres map back to their own cell", "[brdf][merl]") {
  for (int i = 0; i < kMerlThetaH; i += 7)
    for (int j = 0; j < kMerlThetaD; j += 11)
      for (int k = 0; k < kMerlPhiD; k += 13) {
        Vec3 wi, wo;
        merl_cell_directions(i, j, k, wi, wo);
        const auto a = half_diff_angles(wi, wo);
        INFO(i << " " << j << " " << k);
        CHECK(merl_index(a[0], a[2], a[3]) ==
              static_cast<std::size_t>(k) +
                  kMerlPhiD * (static_cast<std::size_t>(j) + kMerlThetaD * static_cast<std::size_t>(i)));
      }
  // theta_h = 0 is the first row; phi_d folds into [0, pi).
  CHECK(merl_index(0.0, 0.0, -0.1) == merl_index(0.0, 0.0, warp::kPi - 0.1));
}

TEST_CASE("MERL write/read round trip and tabulated-vs-analytic albedo", "[brdf][merl]") {
  const std::string path = "spectrad_test.binary";
  const auto lam = make_lambert(constant_spectrum(0.7));
  write_merl(*lam, path);
  const auto t = make_merl(path);
  const SampledWavelengths rgb = SampledWavelengths::at({650.0, 550.0, 440.0});
  const Vec3 wi = warp::spherical(0.8, 0.3), wo = warp::spherical(0.6, 2.0);
  const SampledSpectrum f = t->eval(wi, wo, rgb);
  for (int c = 0; c < 3; ++c) CHECK(f[c] == Approx(0.7 / warp::kPi).epsilon(1e-12));
  CHECK(t->eval(wi, wo, SampledWavelengths::single(300.0))[0] == 0.0);  // outside the promoted bands

  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.3;
  const Microfacet g(p);
  write_merl(g, path);
  const auto tg = make_merl(path);
  for (double deg : {0.0, 45.0}) {
    const Vec3 v = warp::spherical(std::cos(deg * warp::kPi / 180), 0.0);
    I::Options o;
    o.method = I::Method::McCosine;
    o.samples = 200000;
    const auto a = I::directional_albedo(g, v, SampledWavelengths::single(550.0), o);
    const auto b = I::directional_albedo(*tg, v, SampledWavelengths::single(550.0), o);
    INFO(deg << " deg: analytic " << a.value[0] << ", MERL " << b.value[0]);
    // Nearest-cell lookup quantises the lobe: agreement to a few percent.
    CHECK(b.value[0] == Approx(a.value[0]).epsilon(0.05));
  }
  std::remove(path.c_str());
}

TEST_CASE("MERL bad input: wrong dimensions, truncated file, missing file", "[brdf][merl][bad-input]") {
  const std::string path = "spectrad_bad.binary";
  {
    std::ofstream f(path, std::ios::binary);
    const std::int32_t dims[3] = {90, 90, 360};
    f.write(reinterpret_cast<const char*>(dims), sizeof dims);
  }
  CHECK_THROWS_WITH(read_merl(path), Catch::Contains("90 x 90 x 180"));
  {
    std::ofstream f(path, std::ios::binary);
    const std::int32_t dims[3] = {90, 90, 180};
    f.write(reinterpret_cast<const char*>(dims), sizeof dims);
    const double x = 1.0;
    f.write(reinterpret_cast<const char*>(&x), sizeof x);
  }
  CHECK_THROWS_WITH(read_merl(path), Catch::Contains("bytes"));
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_merl("/nonexistent.binary"), InputError);
}

TEST_CASE("the harness runs on a tabulated MERL model", "[brdf][merl][check]") {
  const std::string path = "spectrad_check.binary";
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.4;
  write_merl(Microfacet(p), path);
  const auto t = make_merl(path);
  CheckOptions o;
  o.chi2_samples = 50000;
  const auto r = check_brdf(*t, o);
  for (const auto& c : r) {
    INFO(c.name << ": " << c.figure << " " << c.detail);
    if (c.name == "chi2" || c.name == "weight_identity") CHECK(c.passed);
    if (c.name == "energy") CHECK(c.figure < 1.0);  // tabulated from an energy-conserving model
    // (theta_h, theta_d, phi_d mod pi) is symmetric in wi and wo: the lookup is reciprocal.
    if (c.name == "reciprocity") CHECK(c.figure < 1e-12);
  }
  std::remove(path.c_str());
}
