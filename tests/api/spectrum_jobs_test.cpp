// The spectrum show and diverge jobs (spectrad/api/spectrum_jobs.h): CIE D65 is 100 at 560 nm
// (CIE 15:2004 Table T.1; the relative table is normalised there: 1); Planck's law written out
// with the SI's exact h, c and k; and the RGB model, which is exact for a spectrally flat
// reflectance under any light (its RGB is a multiple of the white's, so the channel-wise product
// is the light's colour times the same factor): Delta E 2000 = 0 to rounding.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "spectrad/api/job.h"
#include "spectrad/spectrum/catalog.h"
#include "support/jobs.h"

using namespace spectrad;

namespace {

using N = std::vector<double>;
using S = std::vector<std::string>;
using test::run;

}  // namespace

TEST_CASE("spectrum show: D65 at 560 nm, a blackbody by Planck's law", "[api][spectrum]") {
  const api::Report d = run("spectrum show", {{"spectra", S{"D65"}}, {"range_nm", N{555, 565}}});
  bool seen = false;
  for (const auto& v : d["spectra"][0]["values"])
    if (v[0].get<double>() == 560.0) {
      CHECK(v[1].get<double>() == Approx(1.0).epsilon(1e-12));
      seen = true;
    }
  CHECK(seen);
  // Planck: L = 2 h c^2 / lambda^5 / (exp(h c / (lambda k T)) - 1), per nm.
  const double h = 6.62607015e-34, c = 299792458.0, k = 1.380649e-23, T = 3000.0;
  const api::Report b = run("spectrum show", {{"spectra", S{"blackbody:3000"}}, {"step_nm", 100.0}});
  const auto& values = b["spectra"][0]["values"];
  REQUIRE(values.size() == 5);  // 360, 460, ..., 760
  for (const auto& v : values) {
    const double l = v[0].get<double>() * 1e-9;
    const double L = 2 * h * c * c / std::pow(l, 5) / (std::exp(h * c / (l * k * T)) - 1) * 1e-9;
    CHECK(v[1].get<double>() == Approx(L).epsilon(1e-9));
  }
  // Normalised: the peak is 1.
  const api::Report n = run("spectrum show", {{"spectra", S{"A", "F11"}}, {"normalise", true}});
  for (const auto& s : n["spectra"]) CHECK(s["max"]["value"].get<double>() == Approx(1.0).epsilon(1e-15));
  CHECK(n["y_label"] == "normalised to peak 1");
  CHECK(test::refused_field("spectrum show", {{"spectra", S{"D65"}}, {"range_nm", N{900, 950}}}) == "range_nm");
  CHECK(test::refused_field("spectrum show", {{"spectra", S{"D65", ""}}}) == "spectra");
}

TEST_CASE("diverge: the RGB model is exact for flat reflectances under any light", "[api][diverge]") {
  const std::string path = (std::filesystem::temp_directory_path() / "spectrad_flat.csv").string();
  {
    std::ofstream f(path);
    f << "# quantity: reflectance\n# unit: 1\n# source: flat test reflectances\nwavelength_nm,grey20,grey70\n";
    for (int nm = 360; nm <= 830; nm += 5) f << nm << ",0.2,0.7\n";
  }
  const api::Report r = run("diverge", {{"illuminant", S{"D65", "A", "F11"}}, {"samples", S{path}}, {"double", true}});
  REQUIRE(r["rows"].size() == 6);
  for (const auto& row : r["rows"]) {
    INFO(row["sample"] << " under " << row["illuminant"]);
    CHECK(row["delta_e2000"].get<double>() < 1e-6);
  }
  // A coloured sample under a line spectrum is where the model fails (TCS12 under F11).
  const api::Report bad = run("diverge", {{"illuminant", S{"F11"}}, {"samples", S{"TCS12"}}, {"double", true}});
  CHECK(bad["rows"][0]["delta_e2000"].get<double>() > 5.0);
  std::filesystem::remove(path);
}

TEST_CASE("diverge: the ColorChecker chart, by name and from a file of its spectra", "[api][diverge][chart]") {
  // --chart colorchecker is the shipped table itself: the same rows as the same spectra given
  // as a file of samples, one row per patch and light; the neutrals are near exact, the
  // saturated patches are not (CIEDE2000 between the models, not a fixed expected table).
  const std::string path = (std::filesystem::temp_directory_path() / "spectrad_cc.csv").string();
  {
    std::ofstream f(path);
    f << "# quantity: reflectance\n# unit: 1\n# source: the ColorChecker, written back by the test\nwavelength_nm";
    for (const Spectrum& s : colorchecker_spectra()) f << "," << s.name();
    f << "\n";
    for (int nm = 380; nm <= 780; nm += 5) {
      f << nm;
      for (const Spectrum& s : colorchecker_spectra()) f << "," << s(nm);
      f << "\n";
    }
  }
  const S lights{"A", "F11", "LED-B3"};
  const api::Report c =
      run("diverge", {{"illuminant", lights}, {"chart", std::string("colorchecker")}, {"double", true}});
  // The built-in table is held beyond 380-780 nm like every built-in spectrum: the file is read so.
  const api::Report f =
      run("diverge",
          {{"illuminant", lights}, {"samples", S{path}}, {"double", true}, {"extrapolate", std::string("nearest")}});
  REQUIRE(c["rows"].size() == 72);
  REQUIRE(f["rows"].size() == 72);
  for (std::size_t i = 0; i < 72; ++i) {
    CHECK(c["rows"][i]["sample"] == f["rows"][i]["sample"]);
    CHECK(c["rows"][i]["delta_e2000"].get<double>() == Approx(f["rows"][i]["delta_e2000"].get<double>()).epsilon(1e-9));
  }
  CHECK(c["rows"][18]["sample"] == "white 9.5 (.05 D)");
  CHECK(test::refused_field("diverge", {{"chart", std::string("colorchecker")}, {"samples", S{"TCS01"}}}) == "chart");
  CHECK(test::refused_field("diverge", {{"chart", std::string("/nonexistent/chart.exr")}}) == "chart");
  std::filesystem::remove(path);
}
