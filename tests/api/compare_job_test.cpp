// The compare job (spectrad/api/compare_job.h) and the paired-render covariance it rests on
// (render::paired_image): an image against itself differs by nothing; the render's own two
// layers give the render's Delta E; two renders with independent Gaussian noise give the mean's
// variance sigma^2 / 2; the request's refusals name their parameter.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

#include "spectrad/api/compare_job.h"
#include "spectrad/io/text.h"
#include "spectrad/render/output.h"
#include "support/jobs.h"

using namespace spectrad;

TEST_CASE("paired_image: the pooled covariance of two noisy renders is the mean's variance", "[api][compare]") {
  // x1, x2 = m + e with e ~ N(0, sigma^2) in each channel, independent: Var((x1 + x2) / 2) =
  // sigma^2 / 2, and each pixel's (x1 - x2)^2 / 4 estimates it without bias.
  const int w = 64, h = 64;
  const double sigma = 0.3;
  std::mt19937_64 rng(20261223);
  std::normal_distribution<double> noise(0.0, sigma);
  render::LinearImage a, b;
  a.width = b.width = w;
  a.height = b.height = h;
  for (int i = 0; i < w * h; ++i) {
    const XYZ m{0.5, 0.6, 0.7};
    a.xyz.push_back({m.X + noise(rng), m.Y + noise(rng), m.Z + noise(rng)});
    b.xyz.push_back({m.X + noise(rng), m.Y + noise(rng), m.Z + noise(rng)});
  }
  const render::Image p = render::paired_image(a, b, 2);
  double xx = 0, xy = 0;
  for (const auto& c : p.xyz_cov) {
    xx += static_cast<double>(c[0]);
    xy += static_cast<double>(c[1]);
  }
  xx /= w * h;
  xy /= w * h;
  // Each (e1 - e2)^2 / 4 is sigma^2 / 2 times a chi^2 with one degree of freedom: the mean of
  // 4096 of them has a relative standard deviation of sqrt(2 / 4096) = 2.2 %; 4 sigma.
  CHECK(xx == Approx(sigma * sigma / 2).epsilon(4 * std::sqrt(2.0 / (w * h))));
  CHECK(std::abs(xy) < 4 * sigma * sigma / 2 / std::sqrt(w * h));       // independent channels
  CHECK(p.replicate_map[static_cast<std::size_t>(32 * w + 32)] == 26);  // 25 pixels' estimates + 1
  CHECK(p.replicate_map[0] == 10);                                      // a corner: 3 x 3
  CHECK(p.xyz[5].X == Approx((a.xyz[5].X + b.xyz[5].X) / 2));
}

TEST_CASE("compare job: itself, the render's layers, and the refusals", "[api][compare]") {
  const test::InFreshFolder folder("spectrad-compare-job");
  test::make_example_inputs("compare");
  api::CompareRequest q;
  q.a = q.b = "a.exr";
  q.layer_a = q.layer_b = "XYZ";
  q.output = "self.exr";
  const api::Report self = api::compare(q);
  CHECK(self["delta_e2000"]["max"].get<double>() == 0.0);
  CHECK(self["per_region"].size() == 16);
  CHECK(self["outputs"].size() == 3);
  for (const auto& p : self["outputs"]) CHECK(std::filesystem::exists(p.get<std::string>()));
  // The render's own two layers (the spectral XYZ and the RGB model's) against the render's
  // white: the render's Delta E map, to float precision.
  q.layer_b = "rgbXYZ";
  q.output = "layers.exr";
  const api::Report render_summary = api::Report::parse(read_text_file("a-summary.json"));
  const auto& w = render_summary["white"]["XYZ"];
  q.white_xyz = XYZ{w[0].get<double>(), w[1].get<double>(), w[2].get<double>()};
  const api::Report layers = api::compare(q);
  CHECK(layers["delta_e2000"]["mean"].get<double>() ==
        Approx(render_summary["delta_e2000"]["mean"].get<double>()).epsilon(1e-4));
  // Refusals, each naming its parameter.
  CHECK(test::refusal([&] { api::compare(q); }).first == "output");  // exists
  api::CompareRequest bad = q;
  bad.output = "other.exr";
  bad.a2 = "a2.exr";
  CHECK(test::refusal([&] { api::compare(bad); }).first == "b2");
  bad = q;
  bad.output = "other.exr";
  bad.layer_a = "nope";
  CHECK(test::refusal([&] { api::compare(bad); }).first == "layer_a");
  bad.layer_a = "XYZ";
  bad.a = "missing.exr";
  CHECK(test::refusal([&] { api::compare(bad); }).first == "a");
  CHECK(test::refused_field("compare", {{"a", std::string("a.exr")},
                                        {"b", std::string("a.exr")},
                                        {"layer_a", std::string("XYZ")},
                                        {"layer_b", std::string("XYZ")},
                                        {"white", std::string("1,0,1")}}) == "white");
  CHECK(test::refused_field(
            "compare", {{"a", std::string("a.exr")}, {"b", std::string("a.exr")}, {"regions", std::string("0x3")}}) ==
        "regions");
  CHECK_FALSE(std::filesystem::exists("other.exr"));
}
