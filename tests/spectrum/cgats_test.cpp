#include <catch2/catch.hpp>

#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"

using namespace spectrad;
using Catch::Contains;

namespace {
const char* kGood = R"(SPECT
DISPLAY	"two samples"
SPECTRAL_START_NM	400
SPECTRAL_END_NM	420
SPECTRAL_BANDS	3
NUMBER_OF_FIELDS	4
NUMBER_OF_SETS	2
# a comment
BEGIN_DATA_FORMAT
SAMPLE_ID	SPEC_400	SPEC_410
SPEC_420
END_DATA_FORMAT
BEGIN_DATA
red 0.1 0.2 0.3
blue 0.5 0.4
0.3
END_DATA
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}
}  // namespace

TEST_CASE("CGATS: keywords, fields over several lines, sets that wrap", "[cgats]") {
  const CgatsTable t = parse_cgats(kGood, "good.sp");
  CHECK(t.file_type == "SPECT");
  CHECK(t.keyword("DISPLAY") == "two samples");
  CHECK(t.fields.size() == 4);
  REQUIRE(t.rows.size() == 2);
  const auto s = cgats_spectra(t, Extrapolation::Zero);
  REQUIRE(s.size() == 2);
  CHECK(s[0].name() == "red");
  CHECK(s[1].name() == "blue");
  CHECK(s[1](405) == Approx(0.45));
  CHECK(s[0].grid().size() == 3);
}

std::vector<Spectrum> load(const std::string& text) {
  return cgats_spectra(parse_cgats(text, "f.sp"), Extrapolation::Zero);
}

TEST_CASE("CGATS: malformed files name file, line and field", "[cgats][bad-input]") {
  CHECK_THROWS_WITH(load(replace(kGood, "0.2", "abc")), Contains("f.sp:14") && Contains("SPEC_410") && Contains("abc"));
  CHECK_THROWS_WITH(load(replace(kGood, "0.2", "nan")), Contains("f.sp:14") && Contains("SPEC_410"));
  CHECK_THROWS_WITH(load(replace(kGood, "0.2", "inf")), Contains("not a finite number"));
  CHECK_THROWS_WITH(load(replace(kGood, "SPEC_410", "SPEC_390")), Contains("out of order") && Contains("SPEC_390"));
  CHECK_THROWS_WITH(load(replace(kGood, "NUMBER_OF_SETS	2", "NUMBER_OF_SETS	3")), Contains("NUMBER_OF_SETS"));
  CHECK_THROWS_WITH(load(replace(kGood, "NUMBER_OF_FIELDS	4", "NUMBER_OF_FIELDS	5")),
                    Contains("NUMBER_OF_FIELDS"));
  CHECK_THROWS_WITH(load(replace(kGood, "SPECTRAL_END_NM	420", "SPECTRAL_END_NM	430")),
                    Contains("SPECTRAL_END_NM"));
  CHECK_THROWS_WITH(load(replace(kGood, "blue 0.5 0.4\n0.3\n", "blue 0.5 0.4\n")), Contains("middle of a set"));
  CHECK_THROWS_WITH(load(replace(kGood, "END_DATA\n", "")), Contains("END_DATA missing"));
  CHECK_THROWS_WITH(load(replace(kGood, "END_DATA_FORMAT", "XX")), Contains("END_DATA_FORMAT missing"));
  CHECK_THROWS_WITH(load(replace(kGood, "\"two samples\"", "\"two samples")),
                    Contains("f.sp:2") && Contains("unterminated"));
  CHECK_THROWS_WITH(load(std::string(kGood) + "stray\n"), Contains("after END_DATA"));
  CHECK_THROWS_WITH(load(""), Contains("empty file"));
  CHECK_THROWS_WITH(load(std::string("SPECT\nBEGIN_DATA\n1\nEND_DATA\n")), Contains("BEGIN_DATA_FORMAT"));
  CHECK_THROWS_WITH(load(replace(replace(replace(kGood, "SPEC_400", "X"), "SPEC_410", "Y"), "SPEC_420", "Z")),
                    Contains("no spectral fields"));
  std::string nul = kGood;
  nul[20] = '\0';
  CHECK_THROWS_WITH(load(nul), Contains("NUL"));
  CHECK_THROWS_AS(read_cgats_file("/nonexistent/file.sp"), InputError);
}

TEST_CASE("CGATS: every embedded colord table parses with the expected shape", "[cgats][data]") {
  CHECK(cgats_spectra(embedded_table("cmf/CIE1931-2deg-XYZ"), Extrapolation::Zero).size() == 3);
  CHECK(cgats_spectra(embedded_table("cmf/CIE1964-10deg-XYZ"), Extrapolation::Zero).size() == 3);
  CHECK(cie_test_colour_samples().size() == 15);
  CHECK(cie_test_colour_samples()[0].name() == "TCS01");
  CHECK(daylight_basis()[0](560) == Approx(100.0));
  // colord's 1 nm A table names its fields SPEC_300000..: read as 300..830 nm.
  const Spectrum a = resolve_spectrum("A");
  CHECK(a.grid().front() == Approx(300.0));
  CHECK(a.grid().back() == Approx(830.0));
  CHECK(a.grid().size() == 531);
  CHECK(a(560) == Approx(1.0));
}
