// Mitsuba 3 scenes imported (scene/import.h, docs/scene-import.md). As for pbrt-v4: each supported
// feature has a small scene in tests/scene/data/mitsuba/ and its twin written by hand in spectrad's
// JSON from Mitsuba 3's documented semantics, rendering the same image bit for bit; the camera's
// handedness is checked on the image, the RGB emission unit against the published integral of
// the CIE 1931 y-bar, and every refusal names the file, the line and the plugin or property.
#include <catch2/catch.hpp>
#include <string>

#include <Eigen/Geometry>

#include "spectrad/color/tristimulus.h"
#include "spectrad/io/exr.h"
#include "spectrad/light/light.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/scene/import.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/sampled.h"
#include "support/input_error.h"
#include "support/scene_files.h"

using namespace spectrad;
using test::draw;
using test::same_image;
using test::TempScene;

namespace {

const std::string kData = std::string(SPECTRAD_SOURCE_DIR) + "/tests/scene/data/mitsuba/";

// A scene with a sensor (lines 1-8) and `body` from line 9 on.
std::string with_sensor(const std::string& body, const std::string& camera = "") {
  return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\">\n<float name=\"fov\" value=\"45\"/>\n"
         "<transform name=\"to_world\">" +
         (camera.empty() ? std::string("<lookat origin=\"0, -5, 0\" target=\"0, 0, 0\" up=\"0, 0, 1\"/>") : camera) +
         "</transform>\n<film type=\"hdrfilm\"><integer name=\"width\" value=\"32\"/>"
         "<integer name=\"height\" value=\"16\"/></film>\n</sensor>\n"
         "<emitter type=\"directional\"><vector name=\"direction\" value=\"0, 1, 0\"/>"
         "<spectrum name=\"irradiance\" value=\"1\"/></emitter>\n\n" +
         body + "</scene>\n";
}

}  // namespace

TEST_CASE("Mitsuba import: every feature scene renders as its hand-written JSON twin, bit for bit", "[scene][import]") {
  for (const char* name : {"camera", "shapes", "bsdfs", "textures", "include"}) {
    INFO(name);
    const scene::Scene m = scene::load_scene(kData + name + ".xml");
    const scene::Scene j = scene::load_scene(kData + name + ".json");
    REQUIRE(m.imported);
    CHECK(m.imported->format == "mitsuba3");
    CHECK(m.imported->skipped.empty());
    CHECK(m.camera.left_handed == j.camera.left_handed);
    CHECK(m.shapes.size() == j.shapes.size());
    CHECK(m.lights.size() == j.lights.size());
    CHECK(m.area_lights.size() == j.area_lights.size());
    CHECK(m.defaults.spp == j.defaults.spp);
    CHECK(m.defaults.bounces == j.defaults.bounces);
    for (const render::ColorModel c : {render::ColorModel::Spectral, render::ColorModel::Rgb})
      same_image(draw(m, c), draw(j, c));
  }
}

TEST_CASE("Mitsuba import: the camera is right-handed (+x on the image's right looking along +y)", "[scene][import]") {
  const std::string balls =
      "<shape type=\"sphere\"><point name=\"center\" x=\"1\" y=\"0\" z=\"0\"/><float name=\"radius\" value=\"0.6\"/>"
      "<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.9, 0.05, 0.05\"/></bsdf></shape>\n"
      "<shape type=\"sphere\"><point name=\"center\" x=\"-1\" y=\"0\" z=\"0\"/><float name=\"radius\" value=\"0.6\"/>"
      "<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.05, 0.05, 0.9\"/></bsdf></shape>\n";
  // The same view as a lookat and as a matrix (Mitsuba's camera frame: +x left, +y up, +z forward).
  for (const std::string cam : {std::string("<lookat origin=\"0, -5, 0\" target=\"0, 0, 0\" up=\"0, 0, 1\"/>"),
                                std::string("<matrix value=\"-1 0 0 0  0 0 1 -5  0 1 0 0  0 0 0 1\"/>")}) {
    TempScene t(with_sensor(balls, cam), "s.xml");
    const scene::Scene s = scene::load_scene(t.path);
    INFO(cam);
    CHECK_FALSE(s.camera.left_handed);
    const render::Image im = draw(s, render::ColorModel::Rgb, 4);
    double red_right = 0, blue_left = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const Eigen::Vector3d& c = im.rgb[static_cast<std::size_t>(y * im.width + x)];
        if (x >= im.width / 2)
          red_right += c[0] - c[2];
        else
          blue_left += c[2] - c[0];
      }
    CHECK(red_right > 0.0);
    CHECK(blue_left > 0.0);
  }
}

TEST_CASE("Mitsuba import: an RGB emission of 1 has Mitsuba's luminance 1, K_m x the y-bar integral in cd/m^2",
          "[scene][import]") {
  TempScene t(with_sensor("<shape type=\"sphere\"><emitter type=\"area\"><rgb name=\"radiance\" value=\"1\"/>"
                          "</emitter></shape>\n<emitter type=\"constant\"><rgb name=\"radiance\" value=\"0, 1, 0\"/>"
                          "</emitter>\n"),
              "s.xml");
  const scene::Scene s = scene::load_scene(t.path);
  REQUIRE(s.area_lights.size() == 1);
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const double y = emissive_xyz(s.area_lights[0].radiance.spectral, obs, {TristimulusMethod::Exact}).Y;
  // The integral of the CIE 1931 y-bar over 360-830 nm at 1 nm: 106.856895 (pbrt-v4's CIE_Y_integral).
  CHECK(y / constants::kKm == Approx(106.856895).epsilon(2e-4));
  // Linear Rec. 709 green's relative luminance is 0.7152 (ITU-R BT.709-6).
  const double g = emissive_xyz(s.lights[1].emission.spectral, obs, {TristimulusMethod::Exact}).Y;
  CHECK(g / y == Approx(0.7152).epsilon(2e-4));
}

TEST_CASE("Mitsuba import: outside the subset, the file, line and plugin are named; lenient lists them",
          "[scene][import]") {
  using test::refused_at;
  struct Case {
    std::string body, field, words;
    int line;
  };
  const Case cases[] = {
      {"<shape type=\"cylinder\"/>\n", "shape \"cylinder\"", "sphere, rectangle", 9},
      {"<shape type=\"sphere\"><bsdf type=\"plastic\"/></shape>\n", "bsdf \"plastic\"", "coated diffuse", 9},
      {"<shape type=\"sphere\"><bsdf type=\"roughdielectric\"/></shape>\n", "bsdf \"roughdielectric\"", "smooth", 9},
      {"<shape type=\"sphere\"><float name=\"wobble\" value=\"1\"/></shape>\n", "float \"wobble\"", "does not map", 9},
      {"<emitter type=\"envmap\"><string name=\"filename\" value=\"sky.exr\"/></emitter>\n", "string \"filename\"",
       "no file", 9},
      {"<emitter type=\"spot\"><rgb name=\"intensity\" value=\"1\"/></emitter>\n", "emitter \"spot\"", "linearly", 9},
      {"<shape type=\"sphere\"><bsdf type=\"conductor\"><string name=\"material\" value=\"Cr\"/></bsdf></shape>\n",
       "bsdf \"conductor\"", "Cr", 9},
      {"<shape type=\"sphere\"><float name=\"radius\" value=\"$big\"/></shape>\n", "float \"radius\"", "$big", 9},
      {"<shape type=\"obj\"><string name=\"filename\" value=\"missing.obj\"/></shape>\n", "string \"filename\"",
       "missing.obj", 9},
      {"<shape type=\"sphere\">\n<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"2, 0, 0\"/></bsdf></shape>\n",
       "rgb \"reflectance\"", "[0, 1]", 10},
      {"<medium type=\"homogeneous\"/>\n", "medium \"homogeneous\"", "media", 9},
      {"<shape type=\"sphere\"></shap>\n", "xml", "", 9},
  };
  for (const Case& c : cases) {
    TempScene t(with_sensor(c.body), "s.xml");
    refused_at([&] { (void)scene::load_scene(t.path); }, c.body, t.path, c.line, c.field, c.words);
  }
  TempScene t(with_sensor("<shape type=\"cylinder\"/>\n<shape type=\"sphere\"><float name=\"wobble\" value=\"1\"/>"
                          "</shape>\n<shape type=\"sphere\"><bsdf type=\"plastic\"/></shape>\n"),
              "s.xml");
  scene::SceneOverrides lenient;
  lenient.lenient = true;
  const scene::Scene s = scene::load_scene(t.path, lenient);
  REQUIRE(s.imported);
  REQUIRE(s.imported->skipped.size() == 3);
  CHECK(s.imported->skipped[0].line == 9);
  CHECK(s.imported->skipped[1].line == 10);
  CHECK_THAT(s.imported->skipped[1].reason, Catch::Contains("ignored"));
  CHECK(s.imported->skipped[2].line == 11);
  CHECK_THAT(s.imported->skipped[2].reason, Catch::Contains("default diffuse"));
  CHECK(s.objects.size() == 2);  // the sphere with its property ignored, the plastic one as diffuse
}

TEST_CASE("Mitsuba import: an envmap is looked up where Mitsuba 3 looks it up", "[scene][import]") {
  // An 8 x 4 map whose texel (x, y) holds R = (x + 1) / 16, G = (y + 1) / 8, B = 1/4 (linear), so
  // the RGB radiance in a direction names the texel found there. Mitsuba 3's envmap.cpp: in the
  // local frame v = to_world^-1 d, (u, v) = (atan2(v_x, -v_z) / 2 pi, acos(v_y) / pi), row 0 at
  // the top; at a texel's centre the bilinear lookup is that texel alone.
  TempScene t(with_sensor("<emitter type=\"envmap\"><string name=\"filename\" value=\"sky.exr\"/>"
                          "<transform name=\"to_world\"><rotate x=\"1\" y=\"2\" z=\"0.5\" angle=\"37\"/></transform>"
                          "</emitter>\n"),
              "s.xml");
  io::ExrImage im;
  im.width = 8;
  im.height = 4;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      im.channels["R"].push_back(static_cast<float>((x + 1) / 16.0));
      im.channels["G"].push_back(static_cast<float>((y + 1) / 8.0));
      im.channels["B"].push_back(0.25F);
    }
  io::write_exr((t.dir / "sky.exr").string(), im);
  const scene::Scene s = scene::load_scene(t.path);
  REQUIRE(s.lights.size() == 2);
  const light::Light& env = *s.emitters()[1];
  const Eigen::Matrix3d to_world =
      Eigen::AngleAxisd(37.0 * constants::kDegree, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const double u = (x + 0.5) / 8, v = (y + 0.5) / 4;
      const double phi = 2 * constants::kPi * u, theta = constants::kPi * v;
      // Mitsuba's local direction of (u, v): v_y = cos theta, (v_x, -v_z) = sin theta (sin phi, cos phi).
      const Eigen::Vector3d local(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      const SampledSpectrum L = env.radiance(Eigen::Vector3d::Zero(), to_world * local, rgb);
      INFO("texel " << x << ", " << y);
      CHECK(L[0] / L[2] == Approx(4.0 * (x + 1) / 16.0).epsilon(1e-6));
      CHECK(L[1] / L[2] == Approx(4.0 * (y + 1) / 8.0).epsilon(1e-6));
    }
}
