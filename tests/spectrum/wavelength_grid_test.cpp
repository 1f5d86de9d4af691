#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "spectrad/error.h"
#include "spectrad/spectrum/wavelength_grid.h"

using spectrad::WavelengthGrid;

TEST_CASE("regular grid includes both ends and knows its step", "[spectrum][grid]") {
  const auto g = WavelengthGrid::regular(360, 830, 5);
  CHECK(g.size() == 95);
  CHECK(g.front() == 360.0);
  CHECK(g.back() == 830.0);
  CHECK(g.is_regular());
  CHECK(g.step() == 5.0);
  CHECK(g.segment(362.0) == 0);
  CHECK(g.segment(830.0) == 93);
  CHECK(g.segment(100.0) == 0);
  CHECK(g.segment(1000.0) == 93);
  CHECK(g.segment(555.0) == 39);
}

TEST_CASE("irregular grid: strictly increasing, finite, located by bisection", "[spectrum][grid]") {
  const auto g = WavelengthGrid::irregular({400, 410, 450, 700});
  CHECK_FALSE(g.is_regular());
  CHECK(g.segment(405) == 0);
  CHECK(g.segment(449.9) == 1);
  CHECK(g.segment(450.0) == 2);
  CHECK(WavelengthGrid::irregular({400, 500, 600}).is_regular());
}

TEST_CASE("grids reject bad input", "[spectrum][grid][bad-input]") {
  CHECK_THROWS_AS(WavelengthGrid::irregular({}), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::irregular({400, 400}), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::irregular({500, 400}), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::irregular({400, std::nan("")}), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::irregular({400, std::numeric_limits<double>::infinity()}), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::regular(400, 700, 0), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::regular(400, 700, -5), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::regular(700, 400, 5), spectrad::InputError);
  CHECK_THROWS_AS(WavelengthGrid::regular(400, std::nan(""), 5), spectrad::InputError);
  CHECK_THROWS_WITH(WavelengthGrid::irregular({400, 450, 420}), Catch::Contains("#3"));
}

TEST_CASE("merge is the sorted union", "[spectrum][grid]") {
  const auto m =
      WavelengthGrid::merge(WavelengthGrid::regular(400, 420, 10), WavelengthGrid::irregular({405, 410, 430}));
  REQUIRE(m.size() == 5);
  CHECK(m[0] == 400);
  CHECK(m[1] == 405);
  CHECK(m[2] == 410);
  CHECK(m[3] == 420);
  CHECK(m[4] == 430);
}
