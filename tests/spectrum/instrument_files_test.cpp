// Instrument and peer files (issue 17): colour-science's CSV layout, two-column .spd, CGATS
// from instruments (380-730 nm at 10 nm), and the opt-in nearest-value extrapolation of
// CIE 15:2004 Sec. 7.2.2.1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/csv.h"

using namespace spectrad;
using Catch::Contains;

namespace {

// A file that removes itself.
struct TempFile {
  std::string path;
  TempFile(std::string p, const std::string& text) : path(std::move(p)) { std::ofstream(path) << text; }
  ~TempFile() { std::remove(path.c_str()); }
};

// An i1Profiler-style CGATS measurement: 380-730 nm at 10 nm, SPECTRAL_NM fields, two patches
// (a grey of 0.5 and a ramp r(l) = (l - 300) / 1000).
std::string instrument_cgats() {
  std::string fields = "SAMPLE_ID SAMPLE_NAME", grey = "1 grey", ramp = "2 ramp";
  for (int l = 380; l <= 730; l += 10) {
    fields += " SPECTRAL_NM" + std::to_string(l);
    grey += " 0.5";
    ramp += " " + std::to_string((l - 300) / 1000.0);
  }
  return "CGATS.17\nORIGINATOR \"test\"\nNUMBER_OF_FIELDS 38\nBEGIN_DATA_FORMAT\n" + fields +
         "\nEND_DATA_FORMAT\nNUMBER_OF_SETS 2\nBEGIN_DATA\n" + grey + "\n" + ramp + "\nEND_DATA\n";
}

}  // namespace

TEST_CASE("colour-science's CSV layout is read (no provenance header; the file is the source)", "[csv][peer]") {
  const auto c =
      parse_spectra_csv("wavelength,sample A,sample B\n380,0.1,0.2\n390,0.3,0.4\n", "cs.csv", Extrapolation::Error);
  REQUIRE(c.spectra.size() == 2);
  CHECK(c.spectra[0].name() == "sample A");
  CHECK(c.spectra[1](385.0) == Approx(0.3));
  CHECK(c.spectra[0].info().source == "cs.csv");
  CHECK(parse_spectra_csv("Wavelength (nm),x\n380,1\n390,2\n", "c2.csv", Extrapolation::Error).spectra.size() == 1);
  // The spectrad format keeps its provenance requirement.
  CHECK_THROWS_WITH(parse_spectra_csv("wavelength_nm,a\n380,1\n390,2\n", "s.csv", Extrapolation::Error),
                    Contains("s.csv:1") && Contains("quantity"));
  CHECK_THROWS_WITH(parse_spectra_csv("lambda,a\n380,1\n390,2\n", "l.csv", Extrapolation::Error),
                    Contains("l.csv:1") && Contains("'wavelength'"));
  // Bad cells still name file, line and column.
  CHECK_THROWS_WITH(parse_spectra_csv("wavelength,a\n380,1\n390,nan\n", "n.csv", Extrapolation::Error),
                    Contains("n.csv:3") && Contains("field 'a'"));
}

TEST_CASE("two-column .spd files: pairs per line, comments, errors with line and field", "[spd][peer]") {
  const Spectrum s = parse_two_column_spd("# a lamp\n380 1.5\n390\t2.5  # tab\n\n400, 3.5\n", "lamp.spd", "lamp",
                                          Extrapolation::Error);
  CHECK(s.name() == "lamp");
  CHECK(s.grid().size() == 3);
  CHECK(s(395.0) == Approx(3.0));
  CHECK(s.info().source == "lamp.spd");
  CHECK_THROWS_WITH(parse_two_column_spd("380 1\n390 1 2\n", "b.spd", "b", Extrapolation::Error),
                    Contains("b.spd:2") && Contains("two numbers"));
  CHECK_THROWS_WITH(parse_two_column_spd("380 1\n370 1\n", "b.spd", "b", Extrapolation::Error),
                    Contains("b.spd:2") && Contains("field 'wavelength'") && Contains("out of order"));
  CHECK_THROWS_WITH(parse_two_column_spd("380 1\n390 inf\n", "b.spd", "b", Extrapolation::Error),
                    Contains("b.spd:2") && Contains("field 'value'"));
  CHECK_THROWS_WITH(parse_two_column_spd("-5 1\n390 1\n", "b.spd", "b", Extrapolation::Error),
                    Contains("b.spd:1") && Contains("> 0 nm"));
  CHECK_THROWS_WITH(parse_two_column_spd("# empty\n380 1\n", "b.spd", "b", Extrapolation::Error),
                    Contains("at least two"));
}

TEST_CASE("CGATS from instruments: SPECTRAL_NM<nm>, NM<nm> and SPEC_<nm> fields", "[cgats][peer]") {
  const auto s = cgats_spectra(parse_cgats(instrument_cgats(), "i1.txt"), Extrapolation::Error, {});
  REQUIRE(s.size() == 2);
  CHECK(s[0].name() == "1");  // SAMPLE_ID comes first
  CHECK(s[1].grid().front() == 380.0);
  CHECK(s[1].grid().back() == 730.0);
  CHECK(s[1].grid().step() == 10.0);
  CHECK(s[1](555.0) == Approx(0.255));
  std::string nm = instrument_cgats();
  for (std::size_t p; (p = nm.find("SPECTRAL_NM")) != std::string::npos;) nm.replace(p, 11, "nm");
  CHECK(cgats_spectra(parse_cgats(nm, "pm.txt"), Extrapolation::Error, {}).at(1)(555.0) == Approx(0.255));
  CHECK_THROWS_WITH(cgats_spectra(parse_cgats("CGATS.17\nBEGIN_DATA_FORMAT\nA B\nEND_DATA_FORMAT\nBEGIN_DATA\n1 2\n"
                                              "END_DATA\n",
                                              "x.txt"),
                                  Extrapolation::Error, {}),
                    Contains("no spectral fields"));
}

TEST_CASE("a 380-730 nm measurement: refused by default naming the option, nearest on request", "[peer][extrapolate]") {
  const TempFile f("spectrad_instrument_test.txt", instrument_cgats());
  const Spectrum D65 = resolve_spectrum("D65");
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum refused = resolve_spectrum(f.path + "#2");
  CHECK(refused.extrapolation() == Extrapolation::Error);
  CHECK_THROWS_WITH(reflectance_xyz(refused, D65, obs),
                    Contains("covers 380-730 nm") && Contains("set extrapolate to nearest") && Contains("7.2.2.1"));
  try {
    (void)reflectance_xyz(refused, D65, obs);
  } catch (const InputError& e) {
    CHECK(e.where().field == "extrapolate");  // the CLI names --extrapolate from this
  }
  // Nearest: the grey is 0.5 everywhere, so Y = 50 and it has the white's chromaticity.
  const Spectrum grey = resolve_spectrum(f.path + "#1", "spectrum", Extrapolation::Clamp);
  const XYZ g = reflectance_xyz(grey, D65, obs), w = white_point(D65, obs);
  CHECK(g.Y == Approx(50.0).epsilon(1e-13));
  CHECK(g.X == Approx(0.5 * w.X).epsilon(1e-13));
  CHECK(g.Z == Approx(0.5 * w.Z).epsilon(1e-13));
  // The ramp with nearest is the ramp tabulated out to 360-830 nm with its end values.
  std::string csv = "# quantity: reflectance\n# unit: 1\n# source: test\nwavelength_nm,r\n";
  for (int l = 360; l <= 830; l += 10) {
    const int c = std::clamp(l, 380, 730);
    csv += std::to_string(l) + "," + std::to_string((c - 300) / 1000.0) + "\n";
  }
  const Spectrum extended = parse_spectra_csv(csv, "ext.csv", Extrapolation::Error).spectra.at(0);
  const Spectrum ramp = resolve_spectrum(f.path + "#2", "spectrum", Extrapolation::Clamp);
  const XYZ a = reflectance_xyz(ramp, D65, obs), b = reflectance_xyz(extended, D65, obs);
  CHECK(a.X == Approx(b.X).epsilon(1e-12));
  CHECK(a.Y == Approx(b.Y).epsilon(1e-12));
  CHECK(a.Z == Approx(b.Z).epsilon(1e-12));
  // The spelling of the option and the scene key.
  CHECK(parse_file_extrapolation("nearest") == Extrapolation::Clamp);
  CHECK(parse_file_extrapolation("error") == Extrapolation::Error);
  CHECK_THROWS_WITH(parse_file_extrapolation("clamp", "extrapolate"), Contains("choose one of error or nearest"));
}

TEST_CASE("scenes: color.extrapolate reads a 380-730 nm material; refused without it", "[scene][extrapolate]") {
  std::string csv = "wavelength,r\n";
  for (int l = 380; l <= 730; l += 10) csv += std::to_string(l) + ",0.5\n";
  const TempFile f("spectrad_instrument_scene.csv", csv);
  const auto scene = [&](const std::string& color) {
    return std::string(R"({)") + color + R"(
  "camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 8, "height": 6},
  "materials": [{"name": "m", "type": "lambert", "albedo": ")" +
           f.path + R"("}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
  "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"spectrum": "D65", "scale": 0.01}}]
})";
  };
  CHECK_THROWS_WITH(scene::parse_scene(scene(""), "s.json"),
                    Contains("s.json") && Contains("materials[0].albedo") && Contains("extrapolate"));
  CHECK_NOTHROW(scene::parse_scene(scene(R"("color": {"extrapolate": "nearest"},)"), "s.json"));
  scene::SceneOverrides ov;
  ov.extrapolate = Extrapolation::Clamp;
  CHECK_NOTHROW(scene::parse_scene(scene(""), "s.json", ".", ov));
  CHECK_THROWS_WITH(scene::parse_scene(scene(R"("color": {"extrapolate": "sideways"},)"), "s.json"),
                    Contains("color.extrapolate"));
}
