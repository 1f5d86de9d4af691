#include <catch2/catch.hpp>

#include "spectrad/spectrum/csv.h"

using namespace spectrad;
using Catch::Contains;

namespace {
const std::string kHeader = "# spectrad-spectra 1\n# quantity: reflectance\n# unit: 1\n# source: test\n";
SpectraCsv parse(const std::string& body) { return parse_spectra_csv(kHeader + body, "t.csv", Extrapolation::Error); }
}  // namespace

TEST_CASE("CSV spectra: provenance header, named columns", "[csv]") {
  const auto c = parse("wavelength_nm,a,b\n400,0.1,0.2\n\n500,0.3,0.4\n");
  REQUIRE(c.spectra.size() == 2);
  CHECK(c.header.at("source") == "test");
  CHECK(c.spectra[1].name() == "b");
  CHECK(c.spectra[1](450) == Approx(0.3));
  CHECK(c.spectra[0].info().quantity == "reflectance");
  CHECK_THROWS_AS(c.spectra[0](399), RangeError);
}

TEST_CASE("CSV spectra round-trip through the writer", "[csv]") {
  const auto c = parse("wavelength_nm,a\n400,0.123456789012345\n410,1e-30\n");
  const std::string text = format_spectra_csv(c.spectra, {{"quantity", "reflectance"}, {"unit", "1"}, {"source", "x"}});
  const auto d = parse_spectra_csv(text, "rt.csv", Extrapolation::Zero);
  CHECK(d.spectra[0].values()[0] == c.spectra[0].values()[0]);
  CHECK(d.spectra[0].values()[1] == c.spectra[0].values()[1]);
}

TEST_CASE("CSV spectra: bad input names file, line and field", "[csv][bad-input]") {
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n400,0.1\n390,0.2\n"),
                    Contains("t.csv:7") && Contains("wavelength_nm") && Contains("out of order"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n400,0.1\n410,NaN\n"), Contains("t.csv:7") && Contains("field 'a'"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n400,0.1\n410,x\n"), Contains("not a finite number"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n400,0.1\n410\n"), Contains("t.csv:7") && Contains("expected 2 cells"));
  CHECK_THROWS_WITH(parse("nm,a\n400,0.1\n"), Contains("wavelength_nm"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a,a\n400,0.1,1\n"), Contains("duplicate"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n400,0.1\n"), Contains("at least two rows"));
  CHECK_THROWS_WITH(parse(""), Contains("column header"));
  CHECK_THROWS_WITH(parse_spectra_csv("wavelength_nm,a\n400,1\n500,1\n", "np.csv", Extrapolation::Zero),
                    Contains("np.csv:1") && Contains("quantity"));
  CHECK_THROWS_WITH(parse("wavelength_nm,a\n-5,0.1\n10,1\n"), Contains("> 0 nm"));
}
