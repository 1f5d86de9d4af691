// The irradiance and flux jobs (spectrad/api/flux_jobs.h) against closed forms written out
// here: the inverse-square law, the coaxial disk's E = pi L r^2 / (r^2 + h^2) and the sphere's
// E = pi L R^2 / d^2 (McCluney, Introduction to Radiometry and Photometry, Sec. 2.8), a point's
// flux onto a coaxial disk G = 2 pi (1 - h / sqrt(h^2 + R^2)), Howell's C-41 for coaxial disks,
// and energy conservation for a Lambertian detector (it reflects its albedo's share).
#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/api/flux_jobs.h"
#include "spectrad/api/job.h"
#include "spectrad/error.h"
#include "support/jobs.h"

using namespace spectrad;

namespace {

const double kPi = std::acos(-1.0);
using N = std::vector<double>;

using test::refused_field;
using test::run;

std::string s(const char* t) { return t; }

}  // namespace

TEST_CASE("radiometry irradiance: inverse square, coaxial disk, sphere", "[api][radiometry]") {
  CHECK(run("radiometry irradiance",
            {{"source", s("point")}, {"position", N{0, 0, 2}}, {"intensity", 10.0}})["irradiance_W_m2"]
            .get<double>() == Approx(10.0 / 4.0).epsilon(1e-15));
  // Tilted receiver: cos(60 deg) of the normal-incidence value.
  CHECK(run("radiometry irradiance", {{"source", s("point")},
                                      {"position", N{0, 0, 2}},
                                      {"intensity", 10.0},
                                      {"normal", N{std::sqrt(3.0), 0, 1}}})["irradiance_W_m2"]
            .get<double>() == Approx(2.5 * 0.5).epsilon(1e-14));
  const double L = 100.0, r = 0.5, h = 1.0;
  CHECK(run("radiometry irradiance", {{"source", s("disk")},
                                      {"position", N{0, 0, h}},
                                      {"source_normal", N{0, 0, -1}},
                                      {"radius", r},
                                      {"radiance", L}})["irradiance_W_m2"]
            .get<double>() == Approx(kPi * L * r * r / (r * r + h * h)).epsilon(1e-12));
  CHECK(run("radiometry irradiance",
            {{"source", s("sphere")}, {"position", N{0, 0, 2}}, {"radius", 0.1}, {"radiance", 1.0}})["irradiance_W_m2"]
            .get<double>() == Approx(kPi * 0.01 / 4.0).epsilon(1e-12));
  // A radiance of 0 is a valid request (E = 0), not "behind the surface".
  CHECK(
      run("radiometry irradiance",
          {{"source", s("sphere")}, {"position", N{0, 0, 2}}, {"radius", 0.1}, {"radiance", 0.0}})["irradiance_W_m2"] ==
      0.0);
  CHECK(refused_field("radiometry irradiance",
                      {{"source", s("sphere")}, {"position", N{0, 0, -2}}, {"radius", 0.1}, {"radiance", 1.0}}) ==
        "position");
  CHECK(refused_field("radiometry irradiance", {{"source", s("point")}, {"position", N{0, 0, 2}}}) == "intensity");
  CHECK(refused_field("radiometry irradiance", {{"source", s("laser")}}) == "source");
}

TEST_CASE("radiometry flux: a point onto a coaxial disk and Howell C-41, by every method", "[api][radiometry]") {
  const double h = 1.0, R = 0.5;
  const api::Report p = run(
      "radiometry flux",
      {{"source", s("point")}, {"position", N{0, 0, h}}, {"intensity", 2.0}, {"detector_radius", R}, {"check", true}});
  const double omega = 2 * kPi * (1 - h / std::sqrt(h * h + R * R));
  CHECK(p["geometric_factor"].get<double>() == Approx(omega).epsilon(1e-13));
  CHECK(p["flux_W"].get<double>() == Approx(2.0 * omega).epsilon(1e-13));
  for (const auto& c : p["checks"]) {
    INFO(c["method"]);
    CHECK(c["agrees"] == true);
    CHECK(std::abs(c["flux_W"].get<double>() - 2.0 * omega) <= c["error_estimate_W"].get<double>() + 1e-14);
  }
  const double r1 = 0.7, r2 = 1.2, d = 0.9, R1 = r1 / d, R2 = r2 / d;
  const double X = 1 + (1 + R2 * R2) / (R1 * R1);
  const double F = 0.5 * (X - std::sqrt(X * X - 4 * (R2 / R1) * (R2 / R1)));  // Howell C-41
  for (const char* method : {"closed-form", "irradiance-quadrature", "double-quadrature"}) {
    INFO(method);
    const api::Report r = run("radiometry flux", {{"source", s("disk")},
                                                  {"position", N{0, 0, d}},
                                                  {"source_normal", N{0, 0, -1}},
                                                  {"radius", r1},
                                                  {"radiance", 1.0},
                                                  {"detector_radius", r2},
                                                  {"method", s(method)}});
    const double G = kPi * kPi * r1 * r1 * F;  // pi A_s F
    CHECK(std::abs(r["geometric_factor"].get<double>() - G) <= r["geometric_factor_error"].get<double>() + 1e-14);
    CHECK(r["geometric_factor"].get<double>() == Approx(G).epsilon(1e-8));
  }
}

TEST_CASE("radiometry flux: a spectrum scaled to a radiance carries that radiance's flux", "[api][radiometry]") {
  const api::Args base{{"source", s("sphere")},
                       {"position", N{0, 0, 2}},
                       {"radius", 0.1},
                       {"detector", s("rectangle")},
                       {"detector_size", N{0.5, 0.5}}};
  api::Args plain = base, spectral = base;
  plain.push_back({"radiance", 3.0});
  spectral.push_back({"radiance", 3.0});
  spectral.push_back({"spectrum", s("D65")});
  spectral.push_back({"range_nm", N{380, 780}});
  const api::Report a = run("radiometry flux", plain), b = run("radiometry flux", spectral);
  CHECK(b["flux_W"].get<double>() == Approx(a["flux_W"].get<double>()).epsilon(1e-12));
  CHECK(b["flux_lm"].get<double>() > 0.0);
}

TEST_CASE("radiometry flux: a Lambertian detector reflects its albedo's share", "[api][radiometry]") {
  // Every arriving ray is reflected with probability rho whatever its angle (rho_i = rho):
  // reflected / incident = rho, to the reported error.
  for (double rho : {0.2, 0.9}) {
    const api::Report r = run("radiometry flux", {{"source", s("point")},
                                                  {"position", N{0.2, 0, 1}},
                                                  {"intensity", 1.0},
                                                  {"detector_radius", 0.5},
                                                  {"detector_brdf", s("lambert")},
                                                  {"albedo", rho}});
    const double in = r["flux_W"], out = r["reflected"]["flux_W"], err = r["reflected"]["error_estimate_W"];
    CHECK(std::abs(out - rho * in) <= err + 1e-12 * in);
    CHECK(r["reflected"]["brdf_parameters"]["albedo"].get<double>() == rho);
  }
  CHECK(refused_field("radiometry flux", {{"source", s("point")},
                                          {"position", N{0, 0, 1}},
                                          {"intensity", 1.0},
                                          {"detector_radius", 0.5},
                                          {"albedo", 0.5}}) == "detector_brdf");
  CHECK(refused_field("radiometry flux", {{"source", s("point")},
                                          {"position", N{0, 0, 1}},
                                          {"intensity", 1.0},
                                          {"detector_radius", 0.5},
                                          {"detector_brdf", s("nope")}}) == "detector_brdf");
  CHECK(
      refused_field("radiometry flux",
                    {{"source", s("point")}, {"position", N{0, 0, 1}}, {"radiance", 1.0}, {"detector_radius", 0.5}}) ==
      "radiance");
  CHECK(refused_field("radiometry flux", {{"source", s("point")}, {"position", N{0, 0, 1}}, {"intensity", 1.0}}) ==
        "detector_radius");
}
