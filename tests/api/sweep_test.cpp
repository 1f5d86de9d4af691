// The library's sweep (spectrad/api/sweep.h): a job over a grid of its numeric parameters, values
// travelling as doubles. Checked: the axes' spellings and their refusals, the grid's order (the
// first axis slowest), Fresnel's equations and the inverse-square law at every point, a {NAME}
// mark taking the same double as the value given directly, and a failing point named.
#include <catch2/catch.hpp>

#include <cmath>

#include "spectrad/api/sweep.h"
#include "spectrad/numeric/constants.h"
#include "support/jobs.h"

using namespace spectrad;

TEST_CASE("sweep: the axes' two spellings and their refusals", "[api][sweep]") {
  const api::SweepAxis a = api::parse_sweep_axis("angle-deg=0:80:5");
  CHECK(a.name == "angle-deg");
  CHECK(a.values == std::vector<double>{0, 20, 40, 60, 80});
  CHECK(api::parse_sweep_axis("d=0.1,0.5,2").values == std::vector<double>{0.1, 0.5, 2});
  CHECK(api::parse_sweep_axis("x=3:9:1").values == std::vector<double>{3});
  for (const char* bad : {"angle-deg=0:80", "=1,2", "d=0.1,x", "d=1:2:0", "d=1:2:2.5", "d=nan,1", "d", "d=1:2:200000"})
    CHECK(test::refusal([&] { api::parse_sweep_axis(bad); }).first == "axis");
}

TEST_CASE("sweep: Fresnel and the inverse-square law at every point, in grid order", "[api][sweep]") {
  // optics refract's angle is its direction's: {sa} and {ca} marks in its text, and ior-out in
  // the command line's spelling of the parameter ior_out.
  const api::SweepRequest q{"optics refract",
                            {{"sa", {0.0, 0.5}}, {"ca", {1.0}}, api::parse_sweep_axis("ior-out=1.33,1.5")},
                            {{"ior_in", 1.0}, {"direction", std::string("{sa},0,-{ca}")}}};
  const api::Report r = api::sweep(q);
  REQUIRE(r["rows"].size() == 4);
  const double want_order[4][2] = {{0.0, 1.33}, {0.0, 1.5}, {0.5, 1.33}, {0.5, 1.5}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& row = r["rows"][i];
    CHECK(row["sa"].get<double>() == want_order[i][0]);
    CHECK(row["ior-out"].get<double>() == want_order[i][1]);
    // Snell for the direction (sa, 0, -1): sin(theta_i) = sa / sqrt(1 + sa^2).
    const double sin_i = want_order[i][0] / std::hypot(want_order[i][0], 1.0);
    const double theta_t = std::asin(sin_i / want_order[i][1]) / constants::kDegree;
    CHECK(row["angle_out_deg"].get<double>() == Approx(theta_t).epsilon(1e-12));
  }
  // The inverse-square law, and a mark taking the same double as the value given directly.
  api::SweepRequest s{"radiometry irradiance",
                      {{"d", {0.1, 0.5, 2, 10}}},
                      {{"source", std::string("point")}, {"position", std::string("0,0,{d}")}, {"intensity", 3.0}}};
  const api::Report e = api::sweep(s);
  for (const auto& row : e["rows"]) {
    const double d = row["d"].get<double>();
    CHECK(row["irradiance_W_m2"].get<double>() == Approx(3.0 / (d * d)).epsilon(1e-13));
  }
  const api::Report direct =
      test::run("radiometry irradiance",
                {{"source", std::string("point")}, {"position", std::vector<double>{0, 0, 0.1}}, {"intensity", 3.0}});
  CHECK(e["rows"][0]["irradiance_W_m2"] == direct["irradiance_W_m2"]);
  CHECK(e["fields"] == api::Report::array({"source", "irradiance_W_m2"}));
}

TEST_CASE("sweep: a failing point ends it, named; an axis must set something", "[api][sweep]") {
  api::SweepRequest q{"optics fresnel", {api::parse_sweep_axis("angle-deg=0:120:3")}, {{"ior", 1.5}}};
  const auto [field, reason] = test::refusal([&] { api::sweep(q); });
  CHECK(field == "angle_deg");
  CHECK(reason.rfind("at angle-deg=120: ", 0) == 0);
  q.axes = {{"frobnicate", {1.0}}};
  CHECK(test::refusal([&] { api::sweep(q); }).first == "axis");
  q.axes = {};
  CHECK(test::refusal([&] { api::sweep(q); }).first == "axis");
  // The axis overrides the same parameter given among the arguments.
  api::SweepRequest o{"optics fresnel", {{"ior", {1.5, 2.0}}}, {{"ior", 1.33}, {"angle_deg", 0.0}}};
  const api::Report r = api::sweep(o);
  CHECK(r["rows"][1]["R"].get<double>() == Approx(1.0 / 9.0).epsilon(1e-14));  // ((n - 1) / (n + 1))^2, n = 2
}

TEST_CASE("sweep: shards of the grid join to the whole sweep; another sweep's, a repeated or a missing one is named",
          "[api][sweep][shard]") {
  // 3 x 5 = 15 points in 4 shards (uneven: 3, 4, 4, 4), joined in any order.
  api::SweepRequest q{"optics fresnel",
                      {api::parse_sweep_axis("angle-deg=0:80:5"), api::parse_sweep_axis("outside-ior=1,1.2,1.33")},
                      {{"ior", std::vector<double>{1.5}}}};
  const api::Report whole = api::sweep(q);
  std::vector<std::pair<std::string, api::Report>> parts;
  for (int k : {3, 1, 0, 2}) {
    q.shard = render::Shard{k, 4};
    parts.emplace_back("s" + std::to_string(k), api::sweep(q));
    const auto [lo, hi] = render::shard_range(15, q.shard);
    CHECK(parts.back().second.at("rows").size() == static_cast<std::size_t>(hi - lo));
    CHECK(parts.back().second.at("rows")[0].at("point") == lo);
  }
  CHECK(api::merge_sweeps(parts) == whole);
  // a shard missing, repeated, of another count, of another sweep (another argument)
  auto refused = [](std::vector<std::pair<std::string, api::Report>> ps) {
    try {
      api::merge_sweeps(ps);
    } catch (const InputError& e) {
      return e.where().source + ":" + e.where().field;
    }
    return std::string("accepted");
  };
  CHECK(refused({parts[0], parts[1], parts[2]}) == "sweep:parts");
  CHECK(refused({parts[0], parts[1], parts[2], parts[3], {"again", parts[1].second}}) == "again:shard");
  q.shard = render::Shard{0, 3};
  CHECK(refused({parts[0], parts[1], parts[2], {"of3", api::sweep(q)}}) == "of3:shard");
  q.shard = render::Shard{2, 4};
  q.args = {{"ior", std::vector<double>{1.6}}};
  std::vector<std::pair<std::string, api::Report>> other = {parts[0], parts[1], parts[3], {"other", api::sweep(q)}};
  CHECK(refused(other) == "other:identity");
  api::Report cut = parts[0].second;
  cut["rows"].erase(0);
  CHECK(refused({{"cut", cut}, parts[1], parts[2], parts[3]}) == "cut:rows");
  CHECK(refused({{"whole", whole}}) == "whole:shard");
}
