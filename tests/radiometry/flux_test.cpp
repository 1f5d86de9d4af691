#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/config_factors.h"
#include "spectrad/radiometry/flux.h"

using namespace spectrad;
using constants::kPi;
using flux::Detector;
using flux::Source;

namespace {

Detector disk_detector(const Vec3& c, const Vec3& n, double r) {
  Detector d;
  d.kind = Detector::Kind::Disk;
  d.centre = c;
  d.normal = n;
  d.radius = r;
  return d;
}

Detector polygon_detector(std::vector<Vec3> v) {
  Detector d;
  d.kind = Detector::Kind::Polygon;
  d.vertices = std::move(v);
  d.normal = (d.vertices[1] - d.vertices[0]).cross(d.vertices[2] - d.vertices[0]).normalized();
  return d;
}

Source polygon_source(std::vector<Vec3> v) {
  Source s;
  s.kind = Source::Kind::Polygon;
  s.vertices = std::move(v);
  return s;
}

// Both numerical paths against a reference: within their own error estimates, which are small.
void check_numeric(const Source& s, const Detector& d, double reference, double rel, double rel_double) {
  const auto q = flux::irradiance_quadrature(s, d, 1e-11);
  INFO("irradiance-quadrature " << q.value << " +- " << q.error << " vs " << reference);
  CHECK(q.converged);
  CHECK(std::abs(q.value - reference) <= q.error + 1e-13 * reference);
  CHECK(q.error <= rel * reference);
  const double one[] = {1.0};
  const auto w = flux::double_quadrature(
      s, d, [](double, std::span<double> out) { out[0] = 1.0; }, 1, one, rel_double * reference);
  INFO("double-quadrature " << w.value[0] << " +- " << w.error[0] << " (" << w.evaluations << " evaluations)");
  CHECK(std::abs(w.value[0] - reference) <= w.error[0] + 1e-13 * reference);
  CHECK(w.error[0] <= 2 * rel_double * reference);
}

}  // namespace

TEST_CASE("configuration factors: published values and reciprocity", "[radiometry][flux]") {
  // Coaxial disks of equal radius at their radius apart: X = 3, F = (3 - sqrt 5) / 2.
  CHECK(config_factors::coaxial_disks(1.0, 1.0, 1.0) == Approx((3.0 - std::sqrt(5.0)) / 2.0).epsilon(1e-15));
  // Incropera & DeWitt Table 13.2 / Fig. 13.4: aligned parallel squares X = Y = 1: 0.1998;
  // perpendicular squares with a common edge, H = W = 1: 0.2000 (Fig. 13.6: 0.20004).
  CHECK(config_factors::opposed_rectangles(1.0, 1.0, 1.0) == Approx(0.1998).margin(5e-5));
  CHECK(config_factors::perpendicular_rectangles(1.0, 1.0, 1.0) == Approx(0.20004).margin(5e-6));
  // Rohsenow, Handbook of Heat Transfer, p. 7.84: sphere to disk, r = 1, h = 0.5: 0.2764.
  CHECK(config_factors::sphere_to_coaxial_disk(0.5, 1.0) == Approx(0.2764).margin(5e-5));
  // Reciprocity A_1 F_12 = A_2 F_21.
  CHECK(kPi * 0.3 * 0.3 * config_factors::coaxial_disks(0.3, 1.7, 0.9) ==
        Approx(kPi * 1.7 * 1.7 * config_factors::coaxial_disks(1.7, 0.3, 0.9)).epsilon(1e-13));
  CHECK(2.0 * 0.7 * config_factors::perpendicular_rectangles(2.0, 0.7, 1.9) ==
        Approx(2.0 * 1.9 * config_factors::perpendicular_rectangles(2.0, 1.9, 0.7)).epsilon(1e-13));
  // Limits: far apart, F -> A_2 cos cos / (pi h^2).
  CHECK(config_factors::coaxial_disks(0.01, 0.02, 100.0) == Approx(0.02 * 0.02 / (100.0 * 100.0)).epsilon(1e-7));
  CHECK(config_factors::opposed_rectangles(0.01, 0.03, 50.0) == Approx(0.01 * 0.03 / (kPi * 2500.0)).epsilon(1e-6));
  // Either side of the series' switch (X = 0.01) and beyond, against the formula evaluated
  // at 40 digits (mpmath): F / X for Y = 0.005.
  const std::pair<double, double> far[] = {{0.0099999, 0.0015914831214651097},
                                           {0.0100001, 0.0015914831193433250},
                                           {0.02, 0.0015913240151818958},
                                           {0.05, 0.0015902118794498790}};
  for (const auto& [x, f] : far)
    CHECK(config_factors::opposed_rectangles(x, 0.005, 1.0) / x == Approx(f).epsilon(1e-10));
  CHECK_THROWS_AS(config_factors::coaxial_disks(0.0, 1.0, 1.0), InputError);
}

TEST_CASE("flux: the closed forms and both numerical paths agree", "[radiometry][flux]") {
  SECTION("point onto a tilted, offset disk: G = its solid angle") {
    Source s;
    s.position = {0.2, -0.1, 1.5};
    const Detector d = disk_detector({0.3, 0.4, 0.0}, Vec3(0.2, 0.1, 1.0).normalized(), 0.6);
    const auto c = flux::closed_form(s, d);
    REQUIRE(c);
    CHECK(c->value == Approx(solid_angle_disk(d.centre, d.normal, d.radius, s.position)).epsilon(1e-15));
    check_numeric(s, d, c->value, 1e-9, 1e-7);
  }
  SECTION("sphere onto a rectangle at its corner: Tripp et al. 1962 in Howell, F = 1/24") {
    Source s;
    s.kind = Source::Kind::Sphere;
    s.position = {0.0, 0.0, 0.5};
    s.radius = 0.1;
    const Detector d = polygon_detector({{0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}});
    const auto c = flux::closed_form(s, d);
    REQUIRE(c);
    CHECK(c->value / flux::source_total(s) == Approx(1.0 / 24.0).epsilon(1e-13));
    check_numeric(s, d, c->value, 1e-8, 1e-6);
  }
  SECTION("coaxial disks: Howell C-41") {
    Source s;
    s.kind = Source::Kind::Disk;
    s.position = {1, 2, 3};
    s.normal = Vec3(1, 1, 0).normalized();
    s.radius = 0.4;
    const Detector d = disk_detector(s.position + 0.7 * s.normal, -s.normal, 0.9);
    const auto c = flux::closed_form(s, d);
    REQUIRE(c);
    CHECK(c->value == Approx(kPi * kPi * 0.16 * config_factors::coaxial_disks(0.4, 0.9, 0.7)).epsilon(1e-15));
    check_numeric(s, d, c->value, 1e-8, 1e-6);
  }
  SECTION("opposed rectangles (C-11) and perpendicular rectangles with a common edge (C-14)") {
    const Source s = polygon_source({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}});  // emits along +z
    const Detector opposite = polygon_detector({{0, 0, 0.8}, {0, 1, 0.8}, {2, 1, 0.8}, {2, 0, 0.8}});
    auto c = flux::closed_form(s, opposite);
    REQUIRE(c);
    CHECK(c->value == Approx(kPi * 2.0 * config_factors::opposed_rectangles(2.0, 1.0, 0.8)).epsilon(1e-15));
    check_numeric(s, opposite, c->value, 1e-8, 1e-6);
    // The wall x in [0, 2], y = 1, z in [0, 0.6] facing -y: common edge l = 2, w = 1, h = 0.6.
    const Detector wall = polygon_detector({{0, 1, 0}, {2, 1, 0}, {2, 1, 0.6}, {0, 1, 0.6}});
    REQUIRE(wall.normal.y() == Approx(-1.0));
    c = flux::closed_form(s, wall);
    REQUIRE(c);
    CHECK(c->value == Approx(kPi * 2.0 * config_factors::perpendicular_rectangles(2.0, 1.0, 0.6)).epsilon(1e-15));
    // The kernel 1/r^2 is singular along the common edge: the irradiance path (its inner integral
    // exact) still converges; the double quadrature's inner rule cannot, and its estimate says so.
    check_numeric(s, wall, c->value, 1e-8, 0.5);
  }
}

TEST_CASE("flux: conservation, geometry without a closed form, weights, bad input", "[radiometry][flux]") {
  SECTION("a point source inside a closed box sends all 4 pi into its six faces") {
    Source s;
    s.position = {0.1, -0.2, 0.3};
    double total = 0.0, err = 0.0;
    const double h = 1.0;
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0}) {
        Detector d;
        d.kind = Detector::Kind::Rectangle;
        d.centre = Vec3::Zero();
        d.centre[axis] = side * h;
        d.normal = -d.centre.normalized();
        d.edge = Vec3::Unit((axis + 1) % 3);
        d.width = d.height = 2 * h;
        const auto q = flux::irradiance_quadrature(s, d, 1e-12);
        total += q.value;
        err += q.error;
        REQUIRE_FALSE(!flux::closed_form(s, d));
      }
    CHECK(std::abs(total - 4 * kPi) <= err + 1e-13);
    CHECK(err < 1e-9);
  }
  SECTION("a Lambertian disk under a box: the walls and lid take all pi A") {
    Source s;
    s.kind = Source::Kind::Disk;
    s.position = {0.1, 0.0, 0.0};
    s.normal = Vec3::UnitZ();
    s.radius = 0.3;
    double total = 0.0, err = 0.0;
    std::vector<std::vector<Vec3>> faces = {{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}},     // lid, facing down
                                            {{1, -1, 0}, {1, -1, 1}, {1, 1, 1}, {1, 1, 0}},       // x = 1, facing -x
                                            {{-1, -1, 0}, {-1, 1, 0}, {-1, 1, 1}, {-1, -1, 1}},   // x = -1
                                            {{-1, 1, 0}, {1, 1, 0}, {1, 1, 1}, {-1, 1, 1}},       // y = 1
                                            {{-1, -1, 0}, {-1, -1, 1}, {1, -1, 1}, {1, -1, 0}}};  // y = -1
    for (const auto& f : faces) {
      const Detector d = polygon_detector(f);
      REQUIRE(d.normal.dot(Vec3(0, 0, 0.5) - f[0]) > 0.0);
      const auto q = flux::irradiance_quadrature(s, d, 1e-10);
      total += q.value;
      err += q.error;
    }
    CHECK(std::abs(total - flux::source_total(s)) <= err + 1e-12);
    CHECK(err < 1e-7 * total);
  }
  SECTION("a tilted disk onto a tilted rectangle partly behind its horizon: the paths agree") {
    Source s;
    s.kind = Source::Kind::Disk;
    s.position = {0, 0, 0};
    s.normal = Vec3(0.3, 0, 1).normalized();
    s.radius = 0.5;
    Detector d;
    d.kind = Detector::Kind::Rectangle;
    d.centre = {0.8, 0.1, 0.6};
    d.normal = Vec3(-0.6, 0.1, -0.5).normalized();
    d.edge = {0, 1, 0};
    d.width = 0.7;
    d.height = 1.4;
    CHECK_FALSE(flux::closed_form(s, d));
    const auto q = flux::irradiance_quadrature(s, d, 1e-10);
    const double one[] = {1.0};
    const auto w = flux::double_quadrature(
        s, d, [](double, std::span<double> out) { out[0] = 1.0; }, 1, one, 1e-7 * q.value);
    CHECK(q.value > 0.0);
    CHECK(std::abs(q.value - w.value[0]) <= q.error + w.error[0]);
    CHECK(w.error[0] <= 2e-7 * q.value);
  }
  SECTION("a weight multiplies: w = (0.5, cos) and the directional beam") {
    Source s;
    s.position = {0, 0, 2};
    const Detector d = disk_detector({0, 0, 0}, Vec3::UnitZ(), 1.0);
    const double ew[] = {1.0, 1.0};
    const auto w = flux::double_quadrature(
        s, d,
        [](double c, std::span<double> out) {
          out[0] = 0.5;
          out[1] = c;
        },
        2, ew, 1e-12);
    const double omega = 2 * kPi * (1 - 2 / std::sqrt(5.0));
    CHECK(w.value[0] == Approx(0.5 * omega).epsilon(1e-11));
    // integral over the disk of cos^2 / r^2 dA with cos = h / r: 2 pi h^2 int rho / (h^2+rho^2)^2
    // = pi h^2 (1/h^2 - 1/(h^2 + R^2)).
    CHECK(w.value[1] == Approx(kPi * 4.0 * (0.25 - 0.2)).epsilon(1e-11));
    Source beam;
    beam.kind = Source::Kind::Directional;
    beam.to_source = Vec3(0, 1, 1);
    const auto b = flux::closed_form(beam, d);
    REQUIRE(b);
    CHECK(b->value == Approx(kPi * std::sqrt(0.5)).epsilon(1e-15));
  }
  SECTION("bad input names the field") {
    Source s;
    s.kind = Source::Kind::Sphere;
    s.radius = 0.0;
    const Detector d = disk_detector({0, 0, 0}, Vec3::UnitZ(), 1.0);
    CHECK_THROWS_WITH(flux::closed_form(s, d), Catch::Contains("radius"));
    s.radius = 0.5;
    s.position = {0, 0, 0.2};  // the detector cuts the sphere
    CHECK_THROWS_WITH(flux::irradiance_quadrature(s, d), Catch::Contains("passes through the sphere"));
    const Source bent = polygon_source({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}});
    CHECK_THROWS_WITH(flux::closed_form(bent, d), Catch::Contains("not planar"));
    Detector zero = d;
    zero.normal = Vec3::Zero();
    CHECK_THROWS_WITH(flux::closed_form(Source{}, zero), Catch::Contains("non-zero"));
  }
}
