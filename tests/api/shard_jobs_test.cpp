// Sharded renders through the request layer (api/shard_jobs.h, api/part_file.h): shards and a
// merge give the one-process render's files and report; every refusal names the part and its
// attribute or channel, and writes nothing; a cancelled shard leaves no part; a shard rerun
// reproduces its part's data bit for bit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "spectrad/api/job.h"
#include "spectrad/api/part_file.h"
#include "spectrad/api/shard_jobs.h"
#include "spectrad/io/exr.h"
#include "spectrad/render/options.h"
#include "support/jobs.h"

using namespace spectrad;

namespace {

const char* kScene = R"({
  "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 16, "height": 12},
  "materials": [{"name": "floor", "type": "lambert", "albedo": {"rgb": [0.2, 0.5, 0.3]}},
                {"name": "ball", "type": "lambert", "albedo": {"rgb": [0.7, 0.2, 0.1]}}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "floor"},
             {"type": "sphere", "center": [0, 0, 0.5], "radius": 0.5, "material": "ball"}],
  "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"spectrum": "F11", "intensity_cd": 10}}]})";

api::Args with(api::Args a, const api::Args& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

const api::Args kRender{{"scene", std::string("s.json")}, {"spp", 24.0}, {"no_png", true}};

void write_scene(const char* text = kScene) { std::ofstream("s.json") << text; }

api::Report shard(int k, int n, const api::Args& extra = {}, const std::string& out = "") {
  return api::job("render").run(with(with(kRender, {{"shard", std::to_string(k) + "/" + std::to_string(n)},
                                                    {"output", out.empty() ? "p" + std::to_string(k) + ".exr" : out}}),
                                     extra));
}

api::Report merge(const std::vector<std::string>& parts, const std::string& out = "m.exr") {
  return api::job("merge").run({{"parts", parts}, {"output", out}, {"no_png", true}});
}

std::pair<std::string, std::string> merge_refusal(const std::vector<std::string>& parts) {
  try {
    merge(parts);
  } catch (const InputError& e) {
    return {e.where().source + ":" + e.where().field, e.reason()};
  }
  FAIL("merge accepted");
  return {};
}

bool near_float(float a, float b) {
  return std::abs(a - b) <= 4 * std::numeric_limits<float>::epsilon() * std::max(std::abs(a), std::abs(b)) + 1e-30f;
}

}  // namespace

TEST_CASE("merge: four shards give the one-process render's EXR and report", "[api][shard]") {
  const test::InFreshFolder folder("spectrad-shards");
  write_scene();
  const api::Report one = api::job("render").run(with(kRender, {{"output", std::string("one.exr")}}));
  for (int k : {2, 0, 3, 1}) shard(k, 4);  // any order
  const api::Report m = merge({"p3.exr", "p1.exr", "p0.exr", "p2.exr"});
  CHECK(m.at("merge").at("shards") == 4);
  CHECK(m.at("merge").at("parts") == api::Report::array({"p0.exr", "p1.exr", "p2.exr", "p3.exr"}));
  CHECK(m.at("samples") == one.at("samples"));
  CHECK(m.at("rays") == one.at("rays"));
  for (const char* k : {"mean", "p95", "max"})
    CHECK(m.at("delta_e2000").at(k).get<double>() == Approx(one.at("delta_e2000").at(k).get<double>()).epsilon(1e-9));
  CHECK(m.at("significance").at("significant_pixels") == one.at("significance").at("significant_pixels"));
  REQUIRE(m.at("per_material").size() == one.at("per_material").size());
  for (std::size_t i = 0; i < m.at("per_material").size(); ++i)
    CHECK(m.at("per_material")[i].at("delta_e2000_of_mean").get<double>() ==
          Approx(one.at("per_material")[i].at("delta_e2000_of_mean").get<double>()).epsilon(1e-9));
  const io::ExrImage a = io::read_exr("m.exr"), b = io::read_exr("one.exr");
  REQUIRE(a.channels.size() == b.channels.size());
  int bad = 0;
  for (const auto& [name, data] : b.channels) {
    REQUIRE(a.channels.count(name));
    // float outputs of double results equal to double rounding: within a few float ulps
    // (Delta E and noise, nonlinear in them, likewise)
    for (std::size_t i = 0; i < data.size(); ++i) bad += !near_float(a.channels.at(name)[i], data[i]);
  }
  CHECK(bad == 0);
  CHECK(a.attributes.at("spectrad.spp") == b.attributes.at("spectrad.spp"));
  // One shard alone is the render bit for bit.
  shard(0, 1, {}, "whole.exr");
  merge({"whole.exr"}, "m1.exr");
  const io::ExrImage c = io::read_exr("m1.exr");
  CHECK(c.channels == b.channels);
}

TEST_CASE("merge: another render's, a repeated, a missing or a corrupted part is refused, named, nothing written",
          "[api][shard][errors]") {
  const test::InFreshFolder folder("spectrad-shard-refusals");
  write_scene();
  for (int k : {0, 1, 2}) shard(k, 3);
  // missing
  auto [where, why] = merge_refusal({"p0.exr", "p2.exr"});
  CHECK(where == "merge:parts");
  CHECK(why.find("1 of 3 missing") != std::string::npos);
  // repeated (the same file twice, or a copy)
  std::filesystem::copy_file("p1.exr", "p1-copy.exr");
  std::tie(where, why) = merge_refusal({"p0.exr", "p1.exr", "p1-copy.exr", "p2.exr"});
  CHECK(where == "p1-copy.exr:spectrad.part.shard");
  CHECK(why.find("p1.exr") != std::string::npos);
  // another seed: the identity names the field that differs
  shard(1, 3, {{"seed", 9.0}}, "seed9.exr");
  std::tie(where, why) = merge_refusal({"p0.exr", "seed9.exr", "p2.exr"});
  CHECK(where == "seed9.exr:spectrad.part.identity");
  CHECK(why.find("seed is 9 where p0.exr has 1") != std::string::npos);  // the scene's seed is 1
  // another shard count
  shard(1, 4, {}, "of4.exr");
  std::tie(where, why) = merge_refusal({"p0.exr", "of4.exr", "p2.exr"});
  CHECK(where == "of4.exr:spectrad.part.shard");
  // not a part: a render's EXR
  api::job("render").run(with(kRender, {{"output", std::string("render.exr")}}));
  std::tie(where, why) = merge_refusal({"p0.exr", "render.exr", "p2.exr"});
  CHECK(where == "render.exr:spectrad.part.format");
  // a sum changed in a part (a rewritten file keeping the old digest): the digest catches it
  {
    io::ExrImage im = io::read_exr("p1.exr");
    im.uint_channels.at("spectral.u0.Y.lo")[5] ^= 1u;
    io::write_exr("p1-bad.exr", im);
  }
  std::tie(where, why) = merge_refusal({"p0.exr", "p1-bad.exr", "p2.exr"});
  CHECK(where == "p1-bad.exr:spectrad.part.digest");
  // a file cut short: OpenEXR's refusal, naming the file
  {
    const auto size = std::filesystem::file_size("p1.exr");
    std::filesystem::copy_file("p1.exr", "p1-cut.exr");
    std::filesystem::resize_file("p1-cut.exr", size / 2);
  }
  std::tie(where, why) = merge_refusal({"p0.exr", "p1-cut.exr", "p2.exr"});
  CHECK(where.rfind("p1-cut.exr:", 0) == 0);
  // the scene edited after the shards: the merge recomputes the identity
  write_scene(std::string(kScene).replace(std::string(kScene).find("0.7, 0.2"), 8, "0.6, 0.2").c_str());
  std::tie(where, why) = merge_refusal({"p0.exr", "p1.exr", "p2.exr"});
  CHECK(where.find(":scene") != std::string::npos);
  CHECK(why.find("scene_digest") != std::string::npos);
  CHECK(!std::filesystem::exists("m.exr"));
  CHECK(!std::filesystem::exists("m-summary.json"));
}

TEST_CASE("shard: a cancelled shard leaves no part; a rerun reproduces the part's data bit for bit", "[api][shard]") {
  const test::InFreshFolder folder("spectrad-shard-faults");
  write_scene();
  shard(1, 2);
  const io::ExrImage first = io::read_exr("p1.exr");
  std::filesystem::remove("p1.exr");
  std::atomic<bool> cancel{false};
  api::RunContext ctx;
  ctx.cancel = &cancel;
  ctx.progress = [&](const std::string&, int, int) { cancel = true; };  // as a signal mid-render
  CHECK_THROWS_AS(api::job("render").run(
                      with(kRender, {{"shard", std::string("1/2")}, {"output", std::string("p1.exr")}}), nullptr, ctx),
                  render::Cancelled);
  CHECK(!std::filesystem::exists("p1.exr"));
  shard(1, 2);
  const io::ExrImage again = io::read_exr("p1.exr");
  CHECK(again.uint_channels == first.uint_channels);
}

TEST_CASE("shard: adaptive shards take their counts from the pilot's plan, and merge to the one-process render",
          "[api][shard][adaptive]") {
  const test::InFreshFolder folder("spectrad-shard-adaptive");
  write_scene();
  const api::Args adaptive = {
      {"scene", std::string("s.json")}, {"target_noise", 2.0}, {"max_spp", 256.0}, {"no_png", true}};
  const api::Report one = api::job("render").run(with(adaptive, {{"output", std::string("one.exr")}}));
  api::job("render").run(with(adaptive, {{"pilot", true}, {"output", std::string("plan.exr")}}));
  // a shard without the plan, or with a time limit, is refused
  CHECK(test::refused_field("render", with(adaptive, {{"shard", std::string("0/2")}})) == "sample_plan");
  CHECK(test::refused_field("render", with(adaptive, {{"shard", std::string("0/2")},
                                                      {"time_limit", 5.0},
                                                      {"sample_plan", std::string("plan.exr")}})) == "time_limit");
  // another render's plan (another target) is named
  try {
    api::job("render").run({{"scene", std::string("s.json")},
                            {"target_noise", 3.0},
                            {"max_spp", 256.0},
                            {"shard", std::string("0/2")},
                            {"sample_plan", std::string("plan.exr")}});
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().field == "spectrad.pilot.identity");
    CHECK(std::string(e.what()).find("adaptive") != std::string::npos);
  }
  for (int k : {0, 1})
    api::job("render").run(with(adaptive, {{"shard", std::to_string(k) + "/2"},
                                           {"sample_plan", std::string("plan.exr")},
                                           {"output", "p" + std::to_string(k) + ".exr"}}));
  const api::Report m = merge({"p0.exr", "p1.exr"});
  CHECK(m.at("samples") == one.at("samples"));
  CHECK(m.at("adaptive").at("spp") == one.at("adaptive").at("spp"));
  CHECK(m.at("adaptive").at("pixels_at_max_spp") == one.at("adaptive").at("pixels_at_max_spp"));
  CHECK(m.at("adaptive").at("rounds") == one.at("adaptive").at("rounds"));
  CHECK(m.at("delta_e2000").at("mean").get<double>() ==
        Approx(one.at("delta_e2000").at("mean").get<double>()).epsilon(1e-9));
  CHECK(m.at("noise_delta_e2000").at("combined").at("mean").get<double>() ==
        Approx(one.at("noise_delta_e2000").at("combined").at("mean").get<double>()).epsilon(1e-6));
}

TEST_CASE("part files: the request survives its JSON, and the identity names what differs", "[api][shard]") {
  api::RenderRequest q;
  q.scene = "/tmp/x.json";
  q.settings.spp = 12;
  q.settings.seed = 5;
  q.settings.sampler = numeric::SamplerKind::ZSobol;
  q.target_noise = 1.5;
  q.max_spp = 300;
  q.probes = {{1, 2}, {3, 4}};
  q.use_plan = false;
  q.overrides.space = RgbSpace::AcesCg;
  const api::RenderRequest r = api::request_from_json(api::request_json(q), "part.exr");
  CHECK(api::request_json(r) == api::request_json(q));
  api::Report a{{"seed", 1}, {"spp", 4}}, b{{"seed", 2}, {"spp", 4}};
  CHECK(api::identity_difference(a, b, "B") == "seed is 1 where B has 2");
  CHECK(api::identity_difference(a, a, "B").empty());
}

TEST_CASE("merge: a tree of merges (partial merges into parts) gives the one-process render", "[api][shard]") {
  const test::InFreshFolder folder("spectrad-shard-tree");
  write_scene();
  const api::Report one = api::job("render").run(with(kRender, {{"output", std::string("one.exr")}}));
  for (int k = 0; k < 6; ++k) shard(k, 6);
  auto partial = [](const std::vector<std::string>& parts, const std::string& out) {
    return api::job("merge").run({{"parts", parts}, {"output", out}, {"partial", true}});
  };
  CHECK(partial({"p2.exr", "p0.exr", "p1.exr"}, "g0.exr").at("shards") == "0-2/6");
  CHECK(partial({"p4.exr", "p3.exr"}, "g1.exr").at("shards") == "3-4/6");
  CHECK(api::read_part("g0.exr", false).shard.text() == "0-2/6");
  // a part again inside a group, and a gap, are named
  try {
    partial({"g0.exr", "p1.exr"}, "bad.exr");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().field == "spectrad.part.shard");
    CHECK(std::string(e.what()).find("shard 1/6 again") != std::string::npos);
  }
  auto [where, why] = merge_refusal({"g0.exr", "p5.exr"});
  CHECK(where == "merge:parts");
  CHECK(why.find("shard(s) 3-4 of 6 missing (4 given)") != std::string::npos);
  CHECK(!std::filesystem::exists("bad.exr"));
  const api::Report m = merge({"p5.exr", "g1.exr", "g0.exr"});
  CHECK(m.at("samples") == one.at("samples"));
  CHECK(m.at("merge").at("parts") == api::Report::array({"g0.exr", "g1.exr", "p5.exr"}));
  const io::ExrImage a = io::read_exr("m.exr"), b = io::read_exr("one.exr");
  int bad = 0;
  for (const auto& [name, data] : b.channels)
    for (std::size_t i = 0; i < data.size(); ++i) bad += !near_float(a.channels.at(name)[i], data[i]);
  CHECK(bad == 0);
}

TEST_CASE("part files: shard sets parse, print and hold the shares of their shards", "[api][shard]") {
  const api::ShardSet s = api::parse_shard_set("0-3,7/8", "p.exr", "spectrad.part.shard");
  CHECK(s.text() == "0-3,7/8");
  CHECK(s.size() == 5);
  CHECK(api::parse_shard_set("2/5", "p", "f").text() == "2/5");
  CHECK(api::parse_shard_set("1,2,3/5", "p", "f").text() == "1-3/5");  // adjacent ranges joined
  for (const char* bad : {"3,1/8", "0-3,2/8", "8/8", "0-8/8", "a/8", "1-/8", "/8", "1"})
    CHECK(test::refusal([&] { api::parse_shard_set(bad, "p", "f"); }).first == "f");
  // share: the telescoped sum of the shards' ranges
  for (int size = 1; size < 40; ++size) {
    int want = 0;
    for (int k : {0, 1, 2, 3, 7}) {
      const auto [lo, hi] = render::shard_range(size, render::Shard{k, 8});
      want += hi - lo;
    }
    CHECK(s.share(size) == want);
  }
  CHECK(s.joined(api::parse_shard_set("4-6/8", "p", "f")).text() == "0-7/8");
}
