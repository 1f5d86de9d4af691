#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"

using namespace spectrad;

namespace {
double normal_R(std::complex<double> n) {
  return ((n.real() - 1) * (n.real() - 1) + n.imag() * n.imag()) /
         ((n.real() + 1) * (n.real() + 1) + n.imag() * n.imag());
}
}  // namespace

TEST_CASE("photon energy: hc/e = 1239.841984 eV nm (CODATA 2018)", "[optics][metals]") {
  CHECK(photon_energy_eV(1239.841984) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("Lorentz-Drude metals: absorbing (k > 0), metallic (Re eps < 0) across the visible", "[optics][metals]") {
  for (const char* m : {"Au", "Ag", "Cu", "Al"})
    for (double nm = 400; nm <= 800; nm += 10) {
      const auto e = metal(m).permittivity(nm);
      const auto n = metal(m).index(nm);
      INFO(m << " " << nm << " nm: eps " << e << ", n " << n);
      CHECK(e.imag() > 0.0);
      CHECK(n.imag() > 0.0);
      CHECK(n.real() > 0.0);
      CHECK(std::norm(n * n - e) < 1e-20 * std::norm(e));
      if (std::string(m) != "Au" || nm > 500) CHECK(e.real() < 0.0);  // gold's interband region is below 500 nm
    }
  CHECK_THROWS_AS(metal("Au").index(100.0), InputError);
  CHECK_THROWS_AS(metal("Fe"), InputError);
}

TEST_CASE("metal colours: gold and copper reflect red more than blue; silver and aluminium are flat",
          "[optics][metals]") {
  CHECK(normal_R(metal("Au").index(650)) - normal_R(metal("Au").index(450)) > 0.4);
  CHECK(normal_R(metal("Cu").index(650)) - normal_R(metal("Cu").index(450)) > 0.3);
  CHECK(std::abs(normal_R(metal("Ag").index(650)) - normal_R(metal("Ag").index(500))) < 0.05);
  CHECK(std::abs(normal_R(metal("Al").index(650)) - normal_R(metal("Al").index(450))) < 0.05);
  // Spectra for spectral Fresnel.
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(400, 700, 10));
  CHECK(n(555) == Approx(metal("Au").index(555).real()).epsilon(0.02));
  CHECK(fresnel_conductor(1.0, 1.0, {n(600), k(600)}).R == Approx(normal_R(metal("Au").index(600))).epsilon(1e-12));
  const Spectrum R = fresnel_reflectance_spectrum(1.0, 1.0, n, k, n.grid());
  CHECK(R(600) == Approx(normal_R({n(600), k(600)})).epsilon(1e-12));
}

TEST_CASE("the model agrees with an independent measurement (Hagemann et al. 1974)", "[optics][metals][validation]") {
  // H.-J. Hagemann, W. Gudat, C. Kunz, "Optical constants from the far infrared to the
  // x-ray region: Mg, Al, Cu, Ag, Au, Bi, C, and Al2O3", DESY SR-74/7 (1974), Tables 3 and 5
  // (n, k at photon energies converted to wavelength). Different samples and methods from the
  // data Rakic fitted: compared on normal-incidence reflectance, where the published
  // measurements of these metals spread by a few percent: 0.05.
  struct Point {
    const char* metal;
    double nm, n, k;
  };
  const Point pts[] = {{"Au", 413.2, 1.950, 1.86}, {"Au", 619.9, 0.487, 3.31}, {"Au", 826.5, 0.418, 5.13},
                       {"Ag", 413.3, 0.226, 2.28}, {"Ag", 619.9, 0.269, 4.18}, {"Ag", 826.6, 0.271, 5.80},
                       {"Cu", 413.3, 1.184, 2.21}, {"Cu", 619.9, 0.272, 3.24}};
  for (const Point& p : pts) {
    const double ref = normal_R({p.n, p.k}), model = normal_R(metal(p.metal).index(p.nm));
    INFO(p.metal << " " << p.nm << " nm: model R " << model << ", Hagemann R " << ref);
    CHECK(model == Approx(ref).epsilon(0).margin(0.05));
  }
}
