#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "spectrad/brdf/microfacet.h"
#include "spectrad/brdf/table.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/validate/brdf_check.h"

using namespace spectrad;
using namespace spectrad::brdf;
namespace I = spectrad::integrators;

TEST_CASE("spectral BRDF table: round trip, interpolation, tabulated vs analytic albedo, harness", "[brdf][table]") {
  const std::string path = "spectrad_test.sbrdf";
  const auto [n, k] = metal("Cu").index_spectra(WavelengthGrid::regular(380, 800, 10));
  MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.4;
  p.fresnel = FresnelSpec::conductor(n, k);
  const Microfacet g(p);
  TableResolution r;
  r.theta_h = 64;
  r.theta_d = 48;
  r.phi_d = 49;
  write_brdf_table(g, path, r, "test: GGX 0.4 copper");
  const auto t = read_brdf_table(path);
  // Lambert-exact cases: the tabulated value at a node equals the model.
  const SampledWavelengths l = SampledWavelengths::at({450.0, 550.0, 650.0});
  for (double deg : {0.0, 30.0, 60.0}) {
    const Vec3 wo = warp::spherical(std::cos(deg * warp::kPi / 180), 0.0);
    I::Options o;
    o.method = I::Method::McBrdf;
    o.samples = 100000;
    const auto a = I::directional_albedo(g, wo, l, o);
    const auto b = I::directional_albedo(*t, wo, l, o);
    for (int c = 0; c < 3; ++c) {
      INFO(deg << " deg, " << l.nm(c) << " nm: analytic " << a.value[c] << ", table " << b.value[c] << " +- "
               << b.error[c]);
      // Trilinear interpolation of a smooth lobe on this grid: within 2 %, plus MC error.
      CHECK(std::abs(b.value[c] - a.value[c]) <= 0.02 * a.value[c] + a.error[c] + b.error[c]);
    }
  }
  // Copper's colour survives tabulation: red reflects more than blue.
  const auto e = I::directional_albedo(*t, Vec3::UnitZ(), l, {});
  CHECK(e.value[2] > e.value[0] + 0.2);
  // Outside the table's wavelengths: 0.
  CHECK(t->eval(warp::spherical(0.7, 0.0), warp::spherical(0.7, 3.0), SampledWavelengths::single(300.0))[0] == 0.0);
  CheckOptions co;
  co.chi2_samples = 50000;
  for (const auto& c : check_brdf(*t, co)) {
    INFO(c.name << ": " << c.figure << " " << c.detail);
    if (c.name != "energy")
      CHECK(c.passed);
    else
      CHECK(c.figure < 1.0);
  }
  std::remove(path.c_str());
}

TEST_CASE("spectral BRDF table: bad input names file, line and field", "[brdf][table][bad-input]") {
  const std::string path = "spectrad_bad.sbrdf";
  auto write = [&](const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
  };
  write("not a table\n");
  CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains(":1") && Catch::Contains("magic"));
  write("spectrad-brdf-table 1\ntheta_h 1000\n");
  CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains(":2") && Catch::Contains("theta_h"));
  write("spectrad-brdf-table 1\ntheta_h 2\ntheta_d 2\nphi_d 2\nwavelengths 500,400\nend\n");
  CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains("wavelengths"));
  write("spectrad-brdf-table 1\ntheta_h 2\ntheta_d 2\nphi_d 2\nwavelengths 500\nend\n12345678");
  CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains("truncated"));
  // A header asking for 512^3 x 1024 values (1.1 PB) is refused from the file size, before
  // anything is allocated.
  {
    std::string nm;
    for (int j = 1; j <= 1024; ++j) nm += (j > 1 ? "," : "") + std::to_string(300 + j);
    write("spectrad-brdf-table 1\ntheta_h 512\ntheta_d 512\nphi_d 512\nwavelengths " + nm + "\nend\n12345678");
    CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains("truncated") && Catch::Contains("values"));
  }
  write("spectrad-brdf-table 1\ntheta_h 2\ntheta_d 2\nphi_d 2\nbogus 3\nend\n");
  CHECK_THROWS_WITH(read_brdf_table(path), Catch::Contains("bogus"));
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_brdf_table("/nonexistent.sbrdf"), InputError);
}
