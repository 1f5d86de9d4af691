// The spectrum show and diverge jobs (spectrad/api/spectrum_jobs.h): CIE D65 is 100 at 560 nm
// (CIE 15:2004 Table T.1; the relative table is normalised there: 1); Planck's law written out
// with the SI's exact h, c and k; and the RGB model, which is exact for a spectrally flat
// reflectance under any light (its RGB is a multiple of the white's, so the channel-wise product
// is the light's colour times the same factor): Delta E 2000 = 0 to rounding.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "spectrad/api/diverge_image.h"
#include "spectrad/api/job.h"
#include "spectrad/color/diverge.h"
#include "spectrad/io/exr.h"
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

TEST_CASE("diverge --image: every pixel as the samples' table has it, the maps written as EXR",
          "[api][diverge][image]") {
  // A 4 x 3 spectral image of CIE test colours sampled every 10 nm on 380-780 nm: each pixel's
  // Delta E must be what diverge gives the same piecewise-linear spectrum as a sample (the
  // table's own exact path, one spectrum at a time; the image's is one matrix for all pixels).
  std::vector<double> nm;
  for (int l = 380; l <= 780; l += 10) nm.push_back(l);
  const auto& tcs = cie_test_colour_samples();
  const int w = 4, h = 3;
  texture::Image im;
  im.path = "<test cube>";
  im.width = w;
  im.height = h;
  im.channels = static_cast<int>(nm.size());
  for (const double l : nm) im.channel_names.push_back("T." + std::to_string(static_cast<int>(l)) + "nm");
  std::vector<Spectrum> pixels;
  for (int i = 0; i < w * h; ++i) {
    std::vector<double> v;
    for (const double l : nm) v.push_back(tcs[static_cast<std::size_t>(i % 14)](l));
    for (const double x : v) im.pixels.push_back(static_cast<float>(x));
    std::vector<double> vf(v.begin(), v.end());
    for (double& x : vf) x = static_cast<double>(static_cast<float>(x));  // the image holds floats
    pixels.emplace_back(WavelengthGrid::irregular(nm), vf, Extrapolation::Clamp,
                        SpectrumInfo{"px" + std::to_string(i), "reflectance", "1", ""});
  }
  api::DivergeImageRequest q;
  q.image = im;
  for (const char* n : {"A", "F11"}) q.illuminants.push_back(resolve_spectrum(n));
  q.space = RgbSpace::AcesCg;
  const std::string out = (std::filesystem::temp_directory_path() / "spectrad_diverge_image.exr").string();
  std::filesystem::remove(out);
  q.output = out;
  const api::DivergeImageResult r = api::diverge_image(q);
  DivergeOptions d;
  d.samples = pixels;
  d.illuminants = q.illuminants;
  d.space = q.space;
  const DivergeReport table = diverge(d);
  REQUIRE(table.rows.size() == 2u * w * h);
  double worst = 0.0;
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < static_cast<std::size_t>(w * h); ++i) {
      const DivergeRow& row = table.rows[k * w * h + i];
      CHECK(r.maps[k].delta_e2000[i] == Approx(row.delta_e2000).epsilon(1e-6).margin(1e-9));
      CHECK(r.maps[k].spectral[i].Y == Approx(row.xyz_spectral.Y).epsilon(1e-9));
      CHECK(r.maps[k].rgb[i].Y == Approx(row.xyz_rgb.Y).epsilon(1e-9));
      worst = std::max(worst, row.delta_e2000);
    }
  CHECK(r.report["by_illuminant"]["A"]["max"].get<double>() ==
        Approx(std::max_element(r.maps[0].delta_e2000.begin(), r.maps[0].delta_e2000.end())[0]));
  CHECK(worst > 1.0);  // the test colours do diverge under A and F11
  // The EXR holds the maps.
  const io::ExrImage e = io::read_exr(out);
  CHECK(e.width == w);
  REQUIRE(e.channels.count("F11.deltaE2000") == 1);
  CHECK(e.channels.at("F11.deltaE2000")[5] == Approx(r.maps[1].delta_e2000[5]).epsilon(1e-6));
  CHECK(e.channels.at("A.spectral.XYZ.Y")[2] == Approx(r.maps[0].spectral[2].Y).epsilon(1e-6));
  // Refusals: the output exists, an image without spectral channels, image beside samples.
  CHECK_THROWS_WITH(api::diverge_image(q), Catch::Contains("output") && Catch::Contains("exists"));
  api::DivergeImageRequest flat = q;
  flat.output.reset();
  flat.image->channel_names.assign(static_cast<std::size_t>(flat.image->channels), "Y");
  CHECK_THROWS_WITH(api::diverge_image(flat), Catch::Contains("no spectral reflectance channels"));
  CHECK(test::refused_field("diverge", {{"image", std::string("x.exr")}, {"samples", S{"TCS01"}}}) == "image");
  CHECK(test::refused_field("diverge", {{"output", std::string("x.exr")}}) == "output");
  CHECK(test::refused_field("diverge", {{"image", std::string("/nonexistent/cube.exr")}}) == "image");
  std::filesystem::remove(out);
}
