// The colour jobs (spectrad/api/color_jobs.h) through the registry, as both front ends call
// them, against published tables: CIE 15:2004 Table T.3 (whites) and T.7 (F1-F12: x, y, CCT,
// CIE 13.3 Ra), Sharma, Wu & Dalal 2005 Table 1 (CIEDE2000); a file of several spectra against
// the same spectra one by one; and the refusals.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "spectrad/api/color_jobs.h"
#include "spectrad/api/job.h"
#include "spectrad/error.h"
#include "support/jobs.h"
#include "support/reference_data.h"

using namespace spectrad;

namespace {

using test::refusal;
using test::run;

std::string text(const char* s) { return s; }

}  // namespace

TEST_CASE("color xyz: the CIE whites' chromaticities of CIE 15:2004 Table T.3", "[api][color]") {
  const auto t = test::load_reference("cie15_whites.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string il = t.str(i, "illuminant"), obs = t.str(i, "observer");
    INFO(il << " " << obs);
    const api::Report r = run("color xyz", {{"spectrum", il}, {"observer", obs}});
    CHECK(r["mode"] == "emissive");
    CHECK(r["Y"].get<double>() == Approx(100.0).epsilon(1e-12));
    // Published to 5 decimals from the CIE's 5 nm tables.
    CHECK(r["x"].get<double>() == Approx(t.num(i, "x")).epsilon(0).margin(6e-5));
    CHECK(r["y"].get<double>() == Approx(t.num(i, "y")).epsilon(0).margin(6e-5));
  }
}

TEST_CASE("color xyz: a reflectance of 1 under any light is the light's white, L* = 100", "[api][color]") {
  // A flat reflectance written as a file: the perfect diffuser, whose CIELAB is (100, 0, 0) by
  // definition (CIE 15:2004 eq. 8.1) and whose RGB under D65 is the interchange white (1, 1, 1).
  const std::string path = (std::filesystem::temp_directory_path() / "spectrad_white.csv").string();
  {
    std::ofstream f(path);
    f << "# quantity: reflectance\n# unit: 1\n# source: the perfect diffuser (test)\nwavelength_nm,white\n";
    for (int nm = 360; nm <= 830; nm += 5) f << nm << ",1\n";
  }
  for (const char* il : {"D65", "A", "F11"}) {
    INFO(il);
    const api::Report r = run("color xyz", {{"spectrum", path}, {"illuminant", text(il)}, {"double", true}});
    CHECK(r["L"].get<double>() == Approx(100.0).epsilon(1e-12));
    CHECK(r["a"].get<double>() == Approx(0.0).margin(1e-9));
    CHECK(r["b"].get<double>() == Approx(0.0).margin(1e-9));
    CHECK(r["X"].get<double>() == Approx(r["white"][0].get<double>()).epsilon(1e-12));
    // Under D65 the white is Rec. 709's white (1, 1, 1) to the 4 decimals BT.709 gives its
    // chromaticity in (0.3127, 0.3290 against the table's computed 0.31272, 0.32903: 1e-4).
    if (std::string(il) == "D65")
      for (int c = 0; c < 3; ++c) CHECK(r["rgb_linear"][c].get<double>() == Approx(1.0).epsilon(0).margin(2e-4));
  }
  std::filesystem::remove(path);
}

TEST_CASE("color xyz: a file of several spectra gives each one's colour", "[api][color]") {
  // Two reflectances in one CSV: the batch rows equal the spectra asked for one by one
  // (file#NAME) to rounding (the batch applies one weight table, the single path builds it again).
  const std::string path = (std::filesystem::temp_directory_path() / "spectrad_two.csv").string();
  {
    std::ofstream f(path);
    f << "# quantity: reflectance\n# unit: 1\n# source: two test reflectances\nwavelength_nm,ramp,dip\n";
    for (int nm = 380; nm <= 780; nm += 10)
      f << nm << "," << (nm - 380) / 400.0 << "," << (nm > 500 && nm < 600 ? 0.1 : 0.8) << "\n";
  }
  const api::Report batch = run("color xyz", {{"spectrum", path}, {"illuminant", text("D65")}});
  REQUIRE(batch["count"] == 2);
  for (int i = 0; i < 2; ++i) {
    const api::Report& row = batch["spectra"][i];
    const std::string name = row["name"];
    const api::Report one = run("color xyz", {{"spectrum", path + "#" + name}, {"illuminant", text("D65")}});
    for (const char* k : {"X", "Y", "Z", "L", "a", "b"}) {
      INFO(name << " " << k);
      CHECK(row[k].get<double>() == Approx(one[k].get<double>()).epsilon(1e-12).margin(1e-12));
    }
  }
  // Reflectances without a light are refused, naming the parameter that is missing.
  const auto [field, why] = refusal([&] { run("color xyz", {{"spectrum", path}}); });
  CHECK(field == "illuminant");
  CHECK(why.find("reflectance") != std::string::npos);
  std::filesystem::remove(path);
}

TEST_CASE("color xyz refuses what has no meaning", "[api][color]") {
  CHECK(refusal([] { run("color xyz", {{"spectrum", text("TCS01")}}); }).first == "illuminant");
  CHECK(refusal([] { run("color xyz", {{"spectrum", text("D65")}, {"bandpass", true}}); }).first == "bandpass");
  CHECK(refusal([] {
          run("color xyz", {{"spectrum", text("D65")}, {"absolute", true}, {"relative", true}});
        }).first == "absolute");
  CHECK(refusal([] {
          run("color xyz", {{"spectrum", text("TCS01")}, {"illuminant", text("D65")}, {"absolute", true}});
        }).first == "absolute");
  const auto [field, why] = refusal([] {
    run("color xyz", {{"spectrum", text("D65")}, {"observer", text("cie1999")}});
  });
  CHECK(field == "observer");
  for (const char* o : {"cie1931-2", "cie1964-10", "cie2015-2", "cie2015-10"}) CHECK(why.find(o) != std::string::npos);
  // An alias names the same observer as its name: the same report, bit for bit.
  CHECK(run("color xyz", {{"spectrum", text("A")}, {"observer", text("10")}}) ==
        run("color xyz", {{"spectrum", text("A")}, {"observer", text("cie1964-10")}}));
}

TEST_CASE("color delta-e: CIEDE2000 of Sharma, Wu & Dalal 2005's 34 pairs", "[api][color]") {
  const auto t = test::load_reference("ciede2000_sharma2005.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    using N = std::vector<double>;
    const api::Report r = run("color delta-e", {{"lab1", N{t.num(i, "L1"), t.num(i, "a1"), t.num(i, "b1")}},
                                                {"lab2", N{t.num(i, "L2"), t.num(i, "a2"), t.num(i, "b2")}}});
    INFO("pair " << i + 1);
    CHECK(r["delta_e"].get<double>() == Approx(t.num(i, "dE00")).epsilon(0).margin(5e-5));
  }
  // The same pairs as a file: one value per row, in order.
  const std::string path = (std::filesystem::temp_directory_path() / "spectrad_pairs.csv").string();
  {
    std::ofstream f(path);
    f << "# Sharma, Wu & Dalal 2005 Table 1\nL1,a1,b1,L2,a2,b2\n";
    f.precision(17);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      for (const char* k : {"L1", "a1", "b1", "L2", "a2"}) f << t.num(i, k) << ",";
      f << t.num(i, "b2") << "\n";
    }
  }
  const api::Report all = run("color delta-e", {{"pairs", path}});
  REQUIRE(all["delta_e"].size() == t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    CHECK(all["delta_e"][i].get<double>() == Approx(t.num(i, "dE00")).epsilon(0).margin(5e-5));
  std::filesystem::remove(path);
}

TEST_CASE("color delta-e: CIE76 is the Euclidean distance; the weights are checked", "[api][color]") {
  using N = std::vector<double>;
  const api::Report r = run("color delta-e", {{"lab1", N{50, 3, 4}}, {"lab2", N{50, 0, 0}}, {"formula", text("76")}});
  CHECK(r["delta_e"].get<double>() == Approx(5.0).epsilon(1e-15));
  CHECK(r["formula"] == "76");
  CHECK(refusal([] {
          run("color delta-e", {{"lab1", N{50, 0, 0}}, {"lab2", N{50, 1, 0}}, {"kl", 0.0}});
        }).first == "kl");
  CHECK(refusal([] { run("color delta-e", {{"lab1", N{50, 0, 0}}}); }).first == "lab2");
  CHECK(refusal([] {
          run("color delta-e", {{"lab1", N{50, std::nan(""), 0}}, {"lab2", N{50, 1, 0}}});
        }).first == "lab1");
  // CIE94 with the textile weights K1 = 0.048, K2 = 0.014 (CIE 116-1995): for a pure lightness
  // difference, S_L = 1 and Delta E = |Delta L| / kL whatever K1, K2.
  const api::Report l = run("color delta-e", {{"lab1", N{60, 20, 10}},
                                              {"lab2", N{57, 20, 10}},
                                              {"formula", text("94")},
                                              {"kl", 2.0},
                                              {"k1", 0.048},
                                              {"k2", 0.014}});
  CHECK(l["delta_e"].get<double>() == Approx(1.5).epsilon(1e-14));
}

TEST_CASE("color cct and cri: F1-F12 against CIE 15:2004 Table T.7", "[api][color]") {
  const auto t = test::load_reference("cie15_fluorescent.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string il = t.str(i, "illuminant");
    INFO(il);
    const api::Report c = run("color cct", {{"spectrum", il}});
    CHECK(c["cct_K"].get<double>() == Approx(t.num(i, "cct_K")).epsilon(0).margin(10.0));  // published to 10 K
    CHECK(c["meaningful"] == true);
    const api::Report r = run("color cri", {{"spectrum", il}});
    CHECK(r["Ra"].get<double>() == Approx(t.num(i, "Ra")).epsilon(0).margin(0.5));  // published as integers
    CHECK(r["R"].size() == 14);
  }
  // Robertson 1968 and Ohno 2013 agree on A (2856 K, CIE 15:2004 Sec. 3.1) within 1 K.
  const double ohno = run("color cct", {{"spectrum", text("A")}})["cct_K"];
  const double rob = run("color cct", {{"spectrum", text("A")}, {"method", text("robertson")}})["cct_K"];
  CHECK(ohno == Approx(2856.0).epsilon(0).margin(1.0));
  CHECK(rob == Approx(ohno).epsilon(0).margin(1.0));
}

TEST_CASE("color upsample: a grey reflectance comes back grey; negative channels are refused", "[api][color]") {
  using N = std::vector<double>;
  for (const char* m : {"smits1999", "jakob-hanika2019"}) {
    INFO(m);
    const api::Report r = run("color upsample", {{"rgb", N{0.5, 0.5, 0.5}}, {"method", text(m)}});
    CHECK(r["method"] == m);
    for (const auto& b : r["bins"]) {
      CHECK(b["reflectance"].get<double>() >= 0.0);
      CHECK(b["reflectance"].get<double>() <= 1.0);
    }
    // The round trip is the reported error: small for a grey (both methods reproduce greys).
    CHECK(r["round_trip"]["max_abs_error"].get<double>() < 1e-2);
  }
  CHECK(refusal([] { run("color upsample", {{"rgb", N{0.5, -0.1, 0.5}}}); }).first == "rgb");
}
