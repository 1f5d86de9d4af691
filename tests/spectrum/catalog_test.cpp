#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "spectrad/spectrum/catalog.h"

using namespace spectrad;
using Catch::Contains;

TEST_CASE("catalogue names resolve", "[catalog]") {
  for (const char* n :
       {"A", "C", "D50", "D55", "D65", "D75", "E", "F1", "F7", "F12", "TCS01", "TCS14", "D5000", "blackbody:3000"})
    CHECK(resolve_spectrum(n).name().size() > 0);
  CHECK(resolve_spectrum("F11").name() == "F11");
  CHECK(resolve_spectrum("D75").name() == "D75");
  CHECK(resolve_spectrum("blackbody:3000").info().unit == "W m^-2 sr^-1 nm^-1");
}

TEST_CASE("catalogue errors are input errors naming the field, not a command-line flag", "[catalog][bad-input]") {
  CHECK_THROWS_WITH(resolve_spectrum("F13", "illuminant"),
                    Contains("field 'illuminant'") && Contains("unknown spectrum 'F13'") && !Contains("--"));
  try {
    (void)resolve_spectrum("F13", "illuminant");
  } catch (const InputError& e) {
    CHECK(e.where().field == "illuminant");
  }
  CHECK_THROWS_AS(resolve_spectrum("D3000"), InputError);
  CHECK_THROWS_AS(resolve_spectrum("D30000"), InputError);
  CHECK_THROWS_AS(resolve_spectrum("blackbody:-5"), InputError);
  CHECK_THROWS_AS(resolve_spectrum("blackbody:x"), InputError);
  CHECK_THROWS_AS(resolve_spectrum(""), InputError);
}

TEST_CASE("files resolve by path, and FILE#NAME picks one of several", "[catalog]") {
  const std::string path = "catalog_test_spectra.csv";
  {
    std::ofstream f(path);
    f << "# quantity: reflectance\n# unit: 1\n# source: test\nwavelength_nm,a,b\n380,0.1,0.2\n780,0.3,0.4\n";
  }
  CHECK(resolve_spectrum(path + "#b")(780) == Approx(0.4));
  CHECK_THROWS_WITH(resolve_spectrum(path), Contains("holds 2 spectra"));
  CHECK_THROWS_WITH(resolve_spectrum(path + "#c"), Contains("no spectrum named 'c'"));
  std::remove(path.c_str());
}
