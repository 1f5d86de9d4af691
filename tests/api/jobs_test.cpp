// The request layer (spectrad/api): the conversions and the one validation of parameters, the
// binding of arguments, and the optics and photons jobs against closed forms written out here
// (Snell's law, Born & Wolf's Fresnel amplitudes, E = h c / lambda with the SI's exact h, c, e).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "spectrad/api/blackbody_job.h"
#include "spectrad/api/job.h"
#include "spectrad/api/optics_jobs.h"
#include "spectrad/api/photons_job.h"
#include "spectrad/api/solid_angle_job.h"
#include "spectrad/error.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/spectrum.h"
#include "support/jobs.h"

using namespace spectrad;
using api::Vec3;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kDeg = std::acos(-1.0) / 180.0;

using test::refusal;

// Born & Wolf Sec. 1.5.2: the unpolarised reflectance of a dielectric interface.
double fresnel_R(double n1, double n2, double cos_i, double cos_t) {
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

}  // namespace

TEST_CASE("api params: numbers are finite and in range, with the same words from text and numbers", "[api]") {
  api::ParamSpec p = api::param("ior_in", api::Kind::Number, "1", "an index");
  p.range = api::Range::positive();
  CHECK(api::to_number(p, api::Value(std::string("1.5")), "job") == 1.5);
  CHECK(api::to_number(p, api::Value(1.5), "job") == 1.5);
  // NaN given as text and as a number: parsed, then refused by the one check.
  const double from_text = api::to_number(p, api::Value(std::string("nan")), "job");
  const auto a = refusal([&] { api::check_number(p, from_text, "job"); });
  const auto b = refusal([&] { api::check_number(p, kNaN, "job"); });
  CHECK(a == b);
  CHECK(a.first == "ior_in");
  CHECK(refusal([&] { api::check_number(p, -kInf, "job"); }).second == "-inf is not a finite number");
  CHECK(refusal([&] { api::check_number(p, 0.0, "job"); }).second == "0 is out of range: need > 0");
  CHECK(refusal([&] { api::to_number(p, api::Value(std::string("1.5x")), "job"); }).second == "'1.5x' is not a number");
  api::ParamSpec angle = api::param("angle_deg", api::Kind::Number, "deg", "an angle");
  angle.range = api::Range::closed(0.0, 90.0);
  CHECK(api::check_number(angle, 90.0, "job") == 90.0);
  CHECK(refusal([&] { api::check_number(angle, 90.5, "job"); }).second == "90.5 deg is out of range: need >= 0, <= 90");
}

TEST_CASE("api params: a direction is normalised; zero, non-finite and wrong counts are refused", "[api]") {
  const api::ParamSpec d = api::param("direction", api::Kind::Direction, "1", "a direction");
  const Vec3 u = Vec3(0.6, 0.0, 0.7) / std::sqrt(0.85);
  for (double scale : {1e-300, 1e-3, 1.0, 2.0, 1e300}) {
    const Vec3 n = api::check_direction(d, Vec3(0.6, 0.0, 0.7) * scale, "job");
    CHECK((n - u).norm() < 4e-16);
  }
  CHECK(refusal([&] { api::check_direction(d, Vec3::Zero(), "job"); }).second.find("non-zero") != std::string::npos);
  CHECK(refusal([&] { api::check_direction(d, Vec3(kNaN, 0, 1), "job"); }).first == "direction");
  CHECK(refusal([&] { api::check_direction(d, Vec3(kInf, 0, 1), "job"); }).first == "direction");
  CHECK(refusal([&] { api::to_vector3(d, api::Value(std::string("1,2")), "job"); }).second == "needs 3 numbers, not 2");
  CHECK(api::to_vector3(d, api::Value(std::vector<double>{1, 2, 3}), "job") == Vec3(1, 2, 3));
}

TEST_CASE("api Bound: unknown, repeated, missing and deprecated parameters", "[api]") {
  std::vector<api::ParamSpec> P = {api::param("sigma_deg", api::Kind::Number, "deg", "a slope deviation"),
                                   api::param("albedo", api::Kind::Number, "1", "a reflectance")};
  P[0].deprecated_names = {"sigma"};
  P[1].required = true;
  P[1].default_value = 0.5;  // a required parameter's default is never used: it must be given
  CHECK(refusal([&] {
          api::Bound("j", P, {{"sigma_deg", 1.0}});
        }) == std::pair<std::string, std::string>{"albedo", "required: a reflectance"});
  CHECK(refusal([&] {
          api::Bound("j", P, {{"albedo", 1.0}, {"rho", 2.0}});
        }).second == "not a parameter of j; its parameters: sigma_deg, albedo");
  CHECK(refusal([&] { api::Bound("j", P, {{"albedo", 1.0}, {"albedo", 2.0}}); }).second == "given twice");
  CHECK(refusal([&] {
          api::Bound("j", P, {{"albedo", 1.0}, {"sigma", 2.0}, {"sigma_deg", 3.0}});
        }).second == "given twice");
  const api::Bound b("j", P, {{"albedo", 0.8}, {"sigma", 20.0}});
  CHECK(*b.number("sigma_deg") == 20.0);
  REQUIRE(b.warnings().size() == 1);
  CHECK(b.warnings()[0] ==
        std::string("'sigma' is deprecated: use 'sigma_deg' (removed in ") + api::kDeprecatedRemovedIn + ")");
}

TEST_CASE("api jobs: every registered job's examples run, and their parameters are described", "[api]") {
  REQUIRE(api::jobs().size() >= 4);
  for (const api::Job& j : api::jobs()) {
    INFO(j.name);
    CHECK(&api::job(j.name) == &j);
    CHECK(!j.examples.empty());
    for (const api::ParamSpec& p : j.params) CHECK(!p.help.empty());
    for (const api::Args& ex : j.examples) {
      const test::InFreshFolder folder("spectrad-job-example");  // a job may write files (render)
      test::make_example_inputs(j.name);
      CHECK(j.run(ex).is_object());
    }
  }
  CHECK(refusal([] { api::job("optics refrakt"); }).second.find("optics refract") != std::string::npos);
}

TEST_CASE("optics refract: a non-unit direction obeys Snell's law for its own angle", "[api][optics]") {
  // d = (0.6, 0, -0.7): sin(theta_i) = 0.6 / |d|; air -> n = 1.5.
  api::RefractRequest q;
  q.direction = Vec3(0.6, 0.0, -0.7);
  q.ior_in = 1.0;
  q.ior_out = 1.5;
  const api::RefractReport r = api::refract_vector(q);
  const double sin_i = 0.6 / std::sqrt(0.85), cos_i = 0.7 / std::sqrt(0.85);
  const double sin_t = sin_i / 1.5, cos_t = std::sqrt(1.0 - sin_t * sin_t);
  CHECK(r.angle_in_deg == Approx(std::asin(sin_i) / kDeg).epsilon(1e-13));
  REQUIRE(r.angle_out_deg);
  CHECK(*r.angle_out_deg == Approx(std::asin(sin_t) / kDeg).epsilon(1e-13));
  CHECK(r.fresnel.R == Approx(fresnel_R(1.0, 1.5, cos_i, cos_t)).epsilon(1e-13));
  REQUIRE(r.refracted);
  CHECK((*r.refracted - Vec3(sin_t, 0.0, -cos_t)).norm() < 1e-15);
  // Twice as long, the same answer; given from below, the normal turns to face it.
  q.direction = Vec3(1.2, 0.0, -1.4);
  CHECK(api::refract_vector(q).fresnel.R == r.fresnel.R);
  q.direction = Vec3(0.6, 0.0, 0.7);
  const api::RefractReport below = api::refract_vector(q);
  CHECK(below.normal_flipped);
  CHECK(below.fresnel.R == r.fresnel.R);
  CHECK((*below.refracted - Vec3(sin_t, 0.0, cos_t)).norm() < 1e-15);
}

TEST_CASE("optics refract: total internal reflection beyond asin(n2/n1)", "[api][optics]") {
  api::RefractRequest q;
  q.ior_in = 1.5;
  q.ior_out = 1.0;
  q.angle_deg = 60.0;
  const api::RefractReport r = api::refract_vector(q);
  CHECK(r.tir);
  CHECK(!r.refracted);
  CHECK(*r.critical_angle_deg == Approx(std::asin(1.0 / 1.5) / kDeg).epsilon(1e-14));
  CHECK(r.fresnel.R == 1.0);
  q.angle_deg = 95.0;
  CHECK(refusal([&] { api::refract_vector(q); }).first == "angle_deg");
  q.angle_deg.reset();
  CHECK(refusal([&] { api::refract_vector(q); }).second ==
        "give exactly one of `direction` (with `normal`) and `angle_deg`");
}

TEST_CASE("optics reflect: R = 2 (N.V) N - V equals the travel form, whichever way the normal is given",
          "[api][optics]") {
  const Vec3 v = Vec3(0.2, 0.1, 0.97);
  api::ReflectRequest a;
  a.view = v;
  api::ReflectRequest b;
  b.direction = -v;
  b.normal = Vec3(0.0, 0.0, -3.0);
  const auto ra = api::reflect_vector(a), rb = api::reflect_vector(b);
  const Vec3 u = v.normalized();
  CHECK((ra.reflected - Vec3(-u.x(), -u.y(), u.z())).norm() < 1e-15);
  CHECK((ra.reflected - rb.reflected).norm() < 1e-15);  // light travelling along -V leaves along R
  CHECK(rb.normal_flipped);
  a.normal = Vec3::Zero();
  CHECK(refusal([&] { api::reflect_vector(a); }).first == "normal");
  a.normal = Vec3(0, 0, 1);
  a.ior_in = 1.0;
  CHECK(refusal([&] { api::reflect_vector(a); }).second == "give both ior_in and ior_out, or neither");
}

TEST_CASE("radiometry photons: E = h c / lambda with the SI's exact constants", "[api][radiometry]") {
  const double h = 6.62607015e-34, c = 299792458.0, e = 1.602176634e-19;  // SI 2019, exact
  api::PhotonsRequest q;
  q.wavelength_nm = 532.0;
  q.power_W = 0.005;
  const api::PhotonsReport r = api::photons(q);
  CHECK(*r.photon_energy_J == Approx(h * c / 532e-9).epsilon(1e-15));
  CHECK(*r.photon_energy_eV == Approx(h * c / 532e-9 / e).epsilon(1e-15));
  CHECK(*r.photons_per_s == Approx(0.005 * 532e-9 / (h * c)).epsilon(1e-15));
  CHECK(refusal([] { api::photon_energy_J_checked(-550.0); }).first == "wavelength_nm");
  CHECK(refusal([] { api::photon_energy_J_checked(kNaN); }).first == "wavelength_nm");
  q.power_W = -1.0;
  CHECK(refusal([&] { api::photons(q); }).first == "power_W");
}

TEST_CASE("metals: n, k over the whole Lorentz-Drude fit, refused beyond it (never held at 830 nm)",
          "[api][optics][metals]") {
  const LorentzDrudeMetal& au = metal("Au");
  const auto [n, k] = au.index_spectra();
  CHECK(n.domain_min() == 250.0);
  CHECK(n.domain_max() == 6200.0);
  // At 2000 nm, within the 5 nm interpolation's error of the model (not its 830 nm value).
  const auto exact = au.index(2000.0);
  CHECK(n(2000.0) == Approx(exact.real()).epsilon(1e-4));
  CHECK(k(2000.0) == Approx(exact.imag()).epsilon(1e-4));
  CHECK(std::abs(k(2000.0) - k(830.0)) > 1.0);
  // In the visible, the same nodes as the 360-830 nm table it replaces.
  const auto [n0, k0] = au.index_spectra(WavelengthGrid::regular(360.0, 830.0, 5.0));
  for (double nm : {360.0, 432.5, 550.0, 551.3, 829.0}) CHECK(n(nm) == Approx(n0(nm)).epsilon(1e-14));
  CHECK_THROWS_AS(n(7000.0), RangeError);
  api::FresnelRequest f;
  f.material = "Au";
  f.wavelength_nm = 7000.0;
  const auto why = refusal([&] { api::fresnel_at(f); });
  CHECK(why.first == "wavelength_nm");
  CHECK(why.second.find("248-6200 nm") != std::string::npos);
}

TEST_CASE("radiometry solid-angle: the check samples a cone about the shape, so it resolves a small one",
          "[api][radiometry]") {
  // The case: a disk of 1 cm diameter at 1 m, facing the point: Omega = 2 pi (1 - d /
  // sqrt(d^2 + r^2)) exactly (on the axis). Sampling the whole sphere gave 5.4e-5 +- 3.5e-5.
  api::SolidAngleRequest q;
  q.disk = std::vector<double>{0, 0, 1, 0, 0, -1, 0.005};
  q.check = true;
  q.grid = 100;
  const api::SolidAngleReport r = api::solid_angle(q);
  const double exact = 2.0 * std::acos(-1.0) * (1.0 - 1.0 / std::sqrt(1.0 + 0.005 * 0.005));
  CHECK(r.solid_angle_sr == Approx(exact).epsilon(1e-12));
  REQUIRE(r.numeric_sr);
  CHECK(*r.numeric_error < 1e-3 * exact);
  CHECK(std::abs(*r.numeric_sr - exact) <= *r.numeric_error);
  // Its 95 % interval covers the closed form for shapes near and far, large and small.
  int covered = 0, cases = 0;
  for (double d : {0.3, 1.0, 3.0, 10.0, 100.0}) {
    for (int shape = 0; shape < 4; ++shape) {
      api::SolidAngleRequest s;
      s.check = true;
      s.grid = 48;
      s.point = {0.1, -0.05, 0.0};
      if (shape == 0) s.disk = std::vector<double>{0, 0, d, 0.2, 0, -1, 0.25};
      if (shape == 1) s.sphere = std::vector<double>{0.3, 0, d, 0.2};
      if (shape == 2) s.triangle = std::vector<double>{0, 0, d, 0.4, 0, d, 0, 0.3, d + 0.1};
      if (shape == 3) s.rectangle = std::vector<double>{-0.2, -0.1, d, 0.4, 0, 0, 0, 0.2, 0.05};
      const auto e = api::solid_angle(s);
      ++cases;
      covered += std::abs(*e.numeric_sr - e.solid_angle_sr) <= *e.numeric_error;
      CHECK(*e.numeric_error < 0.02 * e.solid_angle_sr);  // resolved, far or near
    }
  }
  CHECK(covered >= cases - 2);  // 95 % intervals: at most 2 of 20 may miss
}

TEST_CASE("radiometry solid-angle: one shape, positive radii, a whole-number grid", "[api][radiometry]") {
  api::SolidAngleRequest q;
  CHECK(refusal([&] { api::solid_angle(q); }).second.find("exactly one of") != std::string::npos);
  q.disk = std::vector<double>{0, 0, 1, 0, 0, -1, -1};
  CHECK(refusal([&] { api::solid_angle(q); }) ==
        std::pair<std::string, std::string>{"disk", "the radius (the last number) must be > 0"});
  q.disk = std::vector<double>{0, 0, 1, 0, 0, 0, 1};
  CHECK(refusal([&] { api::solid_angle(q); }).second == "the disk's normal must be non-zero");
  q.disk = std::vector<double>{0, 0, 1, 0, 0, -1, 1};
  q.check = true;
  q.grid = 10.5;
  CHECK(refusal([&] { api::solid_angle(q); }).second == "must be a whole number");
  q.grid = 5000;
  CHECK(refusal([&] { api::solid_angle(q); }).first == "grid");
}

TEST_CASE("radiometry blackbody: sigma T^4 from the SI's h, c, k_B; no NaN chromaticity at 0.5 K",
          "[api][radiometry]") {
  const double h = 6.62607015e-34, c = 299792458.0, k = 1.380649e-23, pi = std::acos(-1.0);  // SI 2019, exact
  const double sigma = 2.0 * std::pow(pi, 5) * std::pow(k, 4) / (15.0 * h * h * h * c * c);
  const api::BlackbodyReport r = api::blackbody({5772.0});
  CHECK(r.exitance_W_m2 == Approx(sigma * std::pow(5772.0, 4)).epsilon(1e-13));
  CHECK(r.in_band + r.tail_below + r.tail_above == Approx(r.exitance_W_m2).epsilon(1e-9));
  // Wien: lambda_max = h c / (x k T), x the root of (x - 5) e^x + 5 = 0 (x = 4.965114231744276).
  CHECK(r.peak_nm == Approx(h * c / (4.965114231744276 * k * 5772.0) * 1e9).epsilon(1e-12));
  REQUIRE(r.x);
  const api::BlackbodyReport cold = api::blackbody({0.5});
  CHECK(!cold.x);
  CHECK(!cold.y);
  CHECK(api::to_json(cold)["x"].is_null());
  CHECK(refusal([] { api::blackbody({0.0}); }) ==
        std::pair<std::string, std::string>{"temperature_K", "0 K is out of range: need > 0"});
  CHECK(refusal([] { api::blackbody({kNaN}); }).first == "temperature_K");
}
