// The BRDF jobs and the model request (spectrad/api/brdf_jobs.h, brdf_model.h): Lambert's
// closed form f = rho / pi and albedo rho; Schlick's F0 from an index, ((n - 1) / (n + 1))^2;
// the shorthands against the parameters they stand for; text and numbers give the same model.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "spectrad/api/brdf_jobs.h"
#include "spectrad/api/job.h"
#include "spectrad/error.h"
#include "support/jobs.h"

using namespace spectrad;

namespace {

const double kPi = std::acos(-1.0);
using N = std::vector<double>;

using test::refused_field;
using test::run;

}  // namespace

TEST_CASE("brdf eval: Lambert is rho / pi at every pair of directions", "[api][brdf]") {
  for (double rho : {0.0, 0.25, 0.8})
    for (const auto& [wi, wo] : {std::pair{N{0, 0}, N{0, 0}}, std::pair{N{30, 10}, N{80, 200}}}) {
      const api::Report r =
          run("brdf eval", {{"model", std::string("lambert")}, {"albedo", rho}, {"wi", wi}, {"wo", wo}});
      REQUIRE(r["f"].size() == 16);  // 400-700 nm every 20 nm
      for (const auto& f : r["f"]) CHECK(f.get<double>() == Approx(rho / kPi).epsilon(1e-15));
      CHECK(r["model_parameters"]["albedo"].get<double>() == rho);  // a number stays a number
    }
}

TEST_CASE("brdf albedo: Lambert's albedo is rho, within the reported error", "[api][brdf]") {
  for (const char* method : {"gauss", "adaptive", "mc-cosine", "qmc-sobol"}) {
    INFO(method);
    const api::Report r = run("brdf albedo", {{"model", std::string("lambert")},
                                              {"albedo", 0.5},
                                              {"wavelength_nm", 550.0},
                                              {"theta_o_deg", 40.0},
                                              {"method", std::string(method)}});
    const double a = r["albedo"].get<double>(), e = r["error_estimate"].get<double>();
    CHECK(std::abs(a - 0.5) <= e + 1e-15);
    CHECK(r["closed_form"].get<double>() == Approx(0.5).epsilon(1e-15));
    CHECK(r["counters"]["nan"] == 0);
  }
}

TEST_CASE("the model request: shorthands are the parameters they stand for", "[api][brdf]") {
  const api::Args base{
      {"model", std::string("ggx")}, {"alpha", 0.3}, {"wi", N{30, 0}}, {"wo", N{40, 180}}, {"wavelength_nm", 550.0}};
  auto with = [&](api::Args extra) {
    api::Args a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run("brdf eval", a)["f"];
  };
  // material Au is metal Au (a conductor by Fresnel auto).
  CHECK(with({{"material", std::string("Au")}}) == with({{"metal", std::string("Au")}}));
  // Schlick from an index: F0 = ((1.5 - 1) / (1.5 + 1))^2 = 0.04 (Schlick 1994).
  CHECK(with({{"fresnel", std::string("schlick")}, {"ior", N{1.5}}}).get<double>() ==
        Approx(with({{"f0", 0.04}}).get<double>()).epsilon(1e-15));  // 0.25^2 in floating point
  // A number given as text (the command line) and as a double (Python) build the same model.
  CHECK(with({{"f0", std::string("0.04")}}) == with({{"f0", 0.04}}));
  CHECK(
      run("brdf eval",
          {{"model", std::string("lambert")}, {"albedo", std::string("0.3")}, {"wi", N{0, 0}}, {"wo", N{0, 0}}})["f"] ==
      run("brdf eval", {{"model", std::string("lambert")}, {"albedo", 0.3}, {"wi", N{0, 0}}, {"wo", N{0, 0}}})["f"]);
  // fresnel auto is accepted (and is the default): with nothing given, none.
  CHECK(with({{"fresnel", std::string("auto")}}) == with({{"fresnel", std::string("none")}}));
}

TEST_CASE("the model request refuses what it cannot build, naming the parameter", "[api][brdf]") {
  const api::Args dirs{{"wi", N{30, 0}}, {"wo", N{30, 180}}};
  auto args = [&](api::Args a) {
    a.insert(a.end(), dirs.begin(), dirs.end());
    return a;
  };
  CHECK(refused_field("brdf eval", args({{"model", std::string("lambert")}, {"alpha", 0.2}})) == "alpha");
  CHECK(refused_field("brdf eval", args({{"model", std::string("nope")}})) == "model");
  CHECK(refused_field("brdf eval", args({{"model", std::string("lambert")}, {"albedo", std::nan("")}})) == "albedo");
  CHECK(refused_field(
            "brdf eval",
            args({{"model", std::string("ggx")}, {"alpha", 0.2}, {"material", std::string("Au")}, {"ior", N{1.5}}})) ==
        "material");
  CHECK(refused_field("brdf eval", args({{"model", std::string("ggx")}, {"alpha", 0.2}, {"ior", N{-1}}})) == "ior");
  CHECK(refused_field("brdf eval",
                      {{"model", std::string("lambert")}, {"albedo", 0.5}, {"wi", N{95, 0}}, {"wo", N{0, 0}}}) == "wi");
  CHECK(refused_field("brdf albedo", {{"model", std::string("lambert")}, {"samples", 100.5}}) == "samples");
  CHECK(refused_field("brdf albedo",
                      {{"model", std::string("lambert")}, {"incident", true}, {"hemispherical", true}}) == "incident");
}

TEST_CASE("brdf check: Lambert passes what it claims; the report has no NaN", "[api][brdf]") {
  const api::Report r =
      run("brdf check", {{"model", std::string("lambert")}, {"albedo", 0.8}, {"samples", 20000.0}, {"seed", 7.0}});
  CHECK(r["unexpected_failures"] == false);
  for (const auto& c : r["checks"]) CHECK((c["figure"].is_null() || std::isfinite(c["figure"].get<double>())));
}

TEST_CASE("brdf check: runs with different seeds draw different samples at every angle", "[api][brdf]") {
  // Each viewing angle's chi2 stream is hashed from (seed, angle). With seed + angle, seed s
  // at angle i drew what seed s + 1 draws at angle i - 1, so consecutive runs shared three of
  // their four p-values (for an isotropic model, e.g. Lambert, exactly).
  std::set<std::string> seen;
  std::size_t total = 0;
  for (double seed = 1; seed <= 10; ++seed) {
    const api::Report r =
        run("brdf check", {{"model", std::string("lambert")}, {"albedo", 0.8}, {"samples", 20000.0}, {"seed", seed}});
    const std::string detail = r["checks"][0]["detail"];
    for (std::size_t at = detail.find("p = "); at != std::string::npos; at = detail.find("p = ", at + 1)) {
      seen.insert(detail.substr(at, detail.find(' ', at + 4) - at));
      ++total;
    }
  }
  CHECK(total == 40);
  CHECK(seen.size() == total);
}
