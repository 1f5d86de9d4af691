// The render job (spectrad/api/render_job.h): one request, validation and report for the command
// line and Python. Checked here: the typed request is held to the parameters' rules (a C++
// caller too), the report against closed forms and against the images it summarises, the outputs
// (their names, no file replaced without force, the summary equal to the report, a cancellation
// between files leaving each output complete or absent), progress and the inline scene.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <tuple>

#include <unistd.h>

#include "spectrad/api/render_job.h"
#include "spectrad/io/text.h"
#include "spectrad/numeric/constants.h"
#include "support/jobs.h"

using namespace spectrad;
namespace fs = std::filesystem;

namespace {

// A Lambertian plane (albedo 0.6) under a point light of 0.01 W/sr/nm 2 m above the point the
// camera looks at: L = rho / pi * I cos(theta) / r^2 there (direct light only).
const char* kPlane = R"({"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 40, "height": 30},
 "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
 "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
 "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"constant": 0.01}}]})";

api::RenderRequest small(api::RenderMode mode = api::RenderMode::Both) {
  api::RenderRequest q;
  q.size = "16x12";
  q.settings.spp = 2;
  q.mode = mode;
  return q;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("spectrad-render-job-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

api::Report without_timing(api::Report r) {
  r.erase("timing_s");
  return r;
}

}  // namespace

TEST_CASE("render job: the typed request is held to the parameters' rules", "[api][render]") {
  const auto field = [](const api::RenderRequest& q) { return test::refusal([&] { api::render_scene(q); }).first; };
  api::RenderRequest q = small();
  q.settings.lambda_min = 200.0;  // below the renderer's 300 nm
  CHECK(field(q) == "lambda_min");
  q = small();
  q.settings.lambda_min = 600.0;
  q.settings.lambda_max = 500.0;
  CHECK(field(q) == "lambda_max");
  q = small();
  q.settings.spp = 0;
  q.settings.wavelengths = 4;
  q.target_delta_e = 0.5;
  CHECK(field(q) == "target_delta_e");
  q = small();
  q.scene = "no/such/scene.json";
  CHECK(field(q) == "scene");
  q.scene_json = kPlane;
  CHECK(field(q) == "scene_json");
  q = small();
  q.probes = {{16, 0}};  // x = width: outside
  CHECK(field(q) == "probe");
  q = small(api::RenderMode::Spectral);
  q.target_noise = 1.0;
  q.settings.spp = 0;
  CHECK(test::refusal([&] { api::render_scene(q); }).second.find("`mode` both") != std::string::npos);
  q = small();
  q.max_spp = 64;  // adaptive only, and spp is given
  CHECK(field(q) == "max_spp");
  q = small();
  q.model = render::ColorModel::Rgb;
  CHECK(field(q) == "model");
  // The job's own refusals name the parameter (and another parameter in backquotes).
  CHECK(test::refused_field("render", {{"size", std::string("8x6")}, {"spp", 2.5}}) == "spp");
  CHECK(test::refused_field("render", {{"probe", std::vector<std::vector<double>>{{1, 2, 3}}}}) == "probe");
  CHECK(test::refusal([] {
          test::run("render", {{"spp", 4.0}, {"target_noise", 1.0}});
        }).second == "give either `spp` or `target_noise`");
}

TEST_CASE("render job: the probe is rho/pi I cos/r^2, the report summarises the images", "[api][render]") {
  api::RenderRequest q;
  q.scene_json = kPlane;
  q.settings.spp = 16;
  q.settings.bounces = 0;
  q.probes = {{19, 14}, {20, 15}};  // the pixels around the image centre, where the camera looks
  const api::RenderResult r = api::render_scene(q);
  const double want = 0.6 / constants::kPi * 0.01 / 4.0;
  // The probe averages jittered rays over the pixel (0.1 m here), where L ~ cos/r^2 = 2/r^3
  // varies by < 1 %.
  for (const auto& p : r.report["probes"])
    for (const auto& v : p["radiance"]["values"]) CHECK(v.get<double>() == Approx(want).epsilon(0.01));
  CHECK(r.report["probes"][0]["object"] == "plane0");
  // The per-pixel statistics are those of the Delta E map the comparison holds (the map in
  // float32, the statistics from the doubles: 1e-7 relative).
  const auto& de = r.comparison->delta_e2000;
  const double mean = std::accumulate(de.begin(), de.end(), 0.0) / static_cast<double>(de.size());
  CHECK(r.report["delta_e2000"]["mean"].get<double>() == Approx(mean).epsilon(1e-6));
  CHECK(r.report["width"] == 40);
  CHECK(r.report["spp"] == 16);
  CHECK(r.report["bounces"] == 0);
  long long pixels = 0;
  for (const auto& m : r.report["per_material"]) pixels += m["pixels"].get<long long>();
  CHECK(pixels <= 40 * 30);  // the background is no material
  // A grey Lambertian plane under an achromatic light: the two models agree closely.
  CHECK(r.report["per_material"][0]["delta_e2000_of_mean"].get<double>() < 1.0);
}

TEST_CASE("render job: the inline scene is the scene file", "[api][render]") {
  TempDir dir;
  const fs::path file = dir.path / "plane.json";
  std::ofstream(file) << kPlane;
  api::RenderRequest a;
  a.scene = file.string();
  a.settings.spp = 4;
  api::RenderRequest b = a;
  b.scene.reset();
  b.scene_json = kPlane;
  api::Report ra = without_timing(api::render_scene(a).report), rb = without_timing(api::render_scene(b).report);
  CHECK(ra["scene"] != rb["scene"]);  // each names where it came from
  ra.erase("scene");
  rb.erase("scene");
  CHECK(ra == rb);
}

TEST_CASE("render job: outputs are named, kept, written whole, and equal to the report", "[api][render]") {
  TempDir dir;
  api::RenderRequest q = small();
  api::RenderOutputRequest o;
  o.output = (dir.path / "x.exr").string();
  const auto stem = (dir.path / "x").string();
  auto paths = api::render_output_paths(q, o);
  CHECK(paths == std::vector<std::string>{stem + ".exr", stem + "-compare.png", stem + "-deltaE.png",
                                          stem + "-significant.png", stem + "-summary.json"});
  o.png = false;
  q.mode = api::RenderMode::Spectral;
  CHECK(api::render_output_paths(q, o) == std::vector<std::string>{stem + ".exr", stem + "-summary.json"});
  o.png = true;
  CHECK(api::render_output_paths(q, o)[1] == stem + ".png");
  o.output = (dir.path / "x.png").string();
  CHECK(test::refusal([&] { api::render_output_paths(q, o); }).first == "output");

  // Written: every file, the summary last and equal to the report.
  q = small();
  o.output = (dir.path / "x.exr").string();
  paths = api::render_output_paths(q, o);
  api::RenderResult r = api::render_scene(q);
  api::write_render_outputs(r, o, paths);
  for (const auto& p : paths) CHECK(fs::file_size(p) > 0);
  CHECK(api::Report::parse(read_text_file(paths.back())) == r.report);
  CHECK(r.report["outputs"].size() == paths.size());
  // Not replaced without force; replaced with it.
  CHECK(test::refusal([&] { api::refuse_existing(paths, false); }).first == "output");
  api::refuse_existing(paths, true);
  CHECK(test::refused_field("render", {{"size", std::string("16x12")}, {"spp", 2.0}, {"output", *o.output}}) ==
        "output");

  // Cancelled before the writes: nothing new is written, and the message says so.
  for (const auto& p : paths) fs::remove(p);
  std::atomic<bool> cancel{true};
  api::RunContext context;
  context.cancel = &cancel;
  CHECK_THROWS_WITH(api::write_render_outputs(r, o, paths, context),
                    Catch::Contains("before writing") && Catch::Contains("no output was written"));
  for (const auto& p : paths) CHECK_FALSE(fs::exists(p));
  // Cancelled during the render: render::Cancelled, no image.
  CHECK_THROWS_AS(api::render_scene(small(), context), render::Cancelled);
}

TEST_CASE("render job: progress goes to the context, per stage, to its end", "[api][render]") {
  std::vector<std::tuple<std::string, int, int>> calls;
  api::RunContext context;
  context.progress = [&](const std::string& stage, int done, int total) { calls.emplace_back(stage, done, total); };
  api::render_scene(small(), context);
  REQUIRE_FALSE(calls.empty());
  CHECK(std::get<0>(calls.front()) == "spectral+rgb");
  for (std::size_t i = 1; i < calls.size(); ++i) CHECK(std::get<1>(calls[i]) >= std::get<1>(calls[i - 1]));
  CHECK(std::get<1>(calls.back()) == std::get<2>(calls.back()));
  calls.clear();
  api::render_scene(small(api::RenderMode::Rgb), context);
  REQUIRE_FALSE(calls.empty());
  CHECK(std::get<0>(calls.back()) == "rgb");
  CHECK(std::get<1>(calls.back()) == std::get<2>(calls.back()));
}
