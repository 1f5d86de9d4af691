#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/error.h"
#include "spectrad/integrate/incident_albedo.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/analytic.h"

using namespace spectrad;
using namespace spectrad::integrators;

TEST_CASE("incident albedo table: closed forms, interpolation within its bound, isotropy", "[integrate][flux]") {
  const SampledWavelengths l = SampledWavelengths::at({450.0, 600.0});
  Options o;
  o.method = Method::Nested;
  std::vector<double> out(2);
  SECTION("Lambert: the constant albedo at every angle, grazing included") {
    const IncidentAlbedoTable t(*brdf::make_lambert(constant_spectrum(0.37)), l, o);
    for (double mu : {0.0, 1e-4, 0.3, 0.77, 1.0}) {
      t.eval(mu, out);
      CHECK(out[0] == Approx(0.37).epsilon(1e-10));
    }
    CHECK(t.error()[0] < 1e-8);
  }
  SECTION("the lecture's Phong (not reciprocal): at normal incidence k_s 2 / (n + 2) + k_d") {
    // At theta_i = 0 the mirror direction is the normal: k_s / pi integral cos^n cos d w = 2 k_s / (n + 2).
    const double n = 12.0;
    const IncidentAlbedoTable t(*brdf::make_phong_classic(constant_spectrum(0.2), constant_spectrum(0.5), n), l, o);
    t.eval(1.0, out);
    CHECK(std::abs(out[0] - (0.2 + 2.0 * 0.5 / (n + 2.0))) <= t.error()[0] + 1e-9);
    // Its reflected fraction grows as 1 / cos(theta_i) towards grazing (the model is not
    // energy-conserving), which no polynomial follows: the bound must say so.
    CHECK(t.error()[0] > 1e-2);
  }
  SECTION("GGX between its nodes: the table against the albedo computed there, within the table's bound") {
    brdf::MicrofacetParams p;
    p.alpha_x = p.alpha_y = 0.25;
    const auto f = brdf::make_microfacet(p);
    const IncidentAlbedoTable t(*f, l, o);
    for (double mu : {0.05, 0.31, 0.5, 0.93}) {
      const auto direct = directional_albedo(*f, warp::spherical(mu, 0.0), l, o);
      t.eval(mu, out);
      INFO("mu " << mu << ": table " << out[0] << " direct " << direct.value[0] << " bound " << t.error()[0]);
      CHECK(std::abs(out[0] - direct.value[0]) <= t.error()[0] + direct.error[0]);
    }
    CHECK(t.error()[0] < 1e-3);
  }
  SECTION("an anisotropic model is refused") {
    const auto ward = brdf::make_ward(constant_spectrum(0.1), constant_spectrum(0.3), 0.1, 0.4);
    CHECK_THROWS_WITH(IncidentAlbedoTable(*ward, l, o), Catch::Contains("isotropic"));
  }
}
