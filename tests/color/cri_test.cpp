#include <catch2/catch.hpp>

#include "spectrad/color/cri.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "support/reference_data.h"

using namespace spectrad;

TEST_CASE("CRI of the reference illuminants themselves is 100 for every sample", "[color][cri]") {
  // CIE 13.3: R_i = 100 when the test source is its own reference. The CCT solver's
  // precision (1e-6 relative) bounds the residue.
  for (const Spectrum& s :
       {blackbody_spectrum(2000.0, constants::kC2Cie), blackbody_spectrum(2700.0, constants::kC2Cie),
        blackbody_spectrum(4500.0, constants::kC2Cie)}) {
    const CriResult r = colour_rendering_index(s);
    INFO(s.name());
    CHECK(r.Ra == Approx(100.0).epsilon(0).margin(1e-3));
    for (double R : r.R) CHECK(R == Approx(100.0).epsilon(0).margin(1e-3));
    CHECK(r.dc < 1e-6);
  }
}

TEST_CASE("CRI Ra of F1-F12 matches CIE 15", "[color][cri][validation]") {
  const auto t = test::load_reference("cie15_fluorescent.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const CriResult r = colour_rendering_index(resolve_spectrum(t.str(i, "illuminant")));
    INFO(t.str(i, "illuminant") << ": Ra = " << r.Ra);
    // Published as integers: within half a unit.
    CHECK(r.Ra == Approx(t.num(i, "Ra")).epsilon(0).margin(0.5));
  }
}

TEST_CASE("CRI of CIE daylight is near 100: the daylight locus is not exactly isothermal", "[color][cri]") {
  // D(T) has a CCT T' close to, not equal to, T; its reference is D(T'), so R_i < 100
  // slightly. It must still be the best possible rendering to within 0.1.
  for (double T : {6000.0, 9000.0}) {
    const CriResult r = colour_rendering_index(daylight_spectrum(T, false));
    CHECK(r.daylight_reference);
    for (double R : r.R) CHECK(R > 99.9);
  }
}

TEST_CASE("CRI of illuminant A (a Planckian radiator) is 100 to the table's rounding", "[color][cri][validation]") {
  const CriResult r = colour_rendering_index(resolve_spectrum("A"));
  CHECK(r.Ra == Approx(100.0).epsilon(0).margin(0.01));
  CHECK_FALSE(r.daylight_reference);
  CHECK(colour_rendering_index(resolve_spectrum("D65")).daylight_reference);
}

TEST_CASE("CRI is undefined above 25000 K", "[color][cri][bad-input]") {
  CHECK_THROWS_AS(colour_rendering_index(blackbody_spectrum(40000.0, constants::kC2Cie)), InputError);
}
