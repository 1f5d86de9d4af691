// The render request's shared pieces (spectrad/api/render_request.h): one "WxH" rule for the
// command line and Python (integers in [1, 16384], at most 16 Mpixel: std::stoi had read
// "8.5x6" as 8 x 6 in Python), the scene defaults filling what is not given, the mode and model.
#include <catch2/catch.hpp>

#include "spectrad/api/render_request.h"
#include "support/jobs.h"

using namespace spectrad;

TEST_CASE("render request: the size rule, the defaults' merge, the mode", "[api][render]") {
  scene::Scene sc = scene::default_scene();
  api::apply_size(sc, "320x240", "render");
  CHECK(sc.camera.width == 320);
  CHECK(sc.camera.height == 240);
  for (const char* bad : {"8.5x6", "0x10", "10", "x10", "16385x1", "axb", "1e9x1", "nanx3"})
    CHECK(test::refusal([&] { api::apply_size(sc, bad, "render"); }).first == "size");
  CHECK(test::refusal([&] { api::apply_size(sc, "16384x16384", "render"); }).second.find("16 Mpixel") !=
        std::string::npos);
  // Nothing given: the scene's render defaults; given: the request's.
  api::RenderSettings s;
  render::RenderOptions ro = api::render_options(sc, s);
  CHECK(ro.spp == sc.defaults.spp);
  CHECK(ro.bounces == sc.defaults.bounces);
  CHECK(ro.wavelengths == sc.defaults.wavelengths);
  CHECK(ro.seed == sc.defaults.seed);
  s.spp = 7;
  s.bounces = 0;
  s.seed = 0;
  ro = api::render_options(sc, s);
  CHECK(ro.spp == 7);
  CHECK(ro.bounces == 0);  // 0 bounces is a request, not "the default"
  CHECK(ro.seed == 0);
  CHECK(api::render_mode_names().parse("both", "render", "mode") == api::RenderMode::Both);
  CHECK(test::refusal([] { api::render_mode_names().parse("fast", "render", "mode"); }).first == "mode");
  CHECK(test::refusal([] { api::spectral_model("rgb", "render"); }).first == "model");
  CHECK(api::spectral_model("bands", "render") == render::ColorModel::Bands);
}
