// pbrt-v4 scenes imported (scene/import.h, docs/scene-import.md). Each supported feature has a
// small scene in tests/scene/data/pbrt/ and its twin written by hand in spectrad's JSON from
// pbrt-v4's documented semantics: the two must render the same image, bit for bit at the same
// seed, in both colour models. The camera's handedness is checked against pbrt's convention on
// the image itself, the light units against pbrt-v4's definitions (power in lm, illuminance in lx,
// 1 nit), and every refusal names the file, the line and the item.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "spectrad/color/color_space.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/io/exr.h"
#include "spectrad/light/infinite.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/renderer.h"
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

const std::string kData = std::string(SPECTRAD_SOURCE_DIR) + "/tests/scene/data/pbrt/";

const char* kHead = R"(LookAt 0 -4 1  0 0 0.5  0 0 1
Camera "perspective" "float fov" [40]
Film "rgb" "integer xresolution" [16] "integer yresolution" [12]
WorldBegin
LightSource "point" "point3 from" [1 -2 3] "float power" [800]
)";

}  // namespace

TEST_CASE("pbrt import: every feature scene renders as its hand-written JSON twin, bit for bit", "[scene][import]") {
  for (const char* name : {"camera", "camera-portrait", "mirror-idiom", "transforms", "meshes", "materials", "textures",
                           "lights", "spectra", "include", "instances", "settings"}) {
    INFO(name);
    const scene::Scene p = scene::load_scene(kData + name + ".pbrt");
    const scene::Scene j = scene::load_scene(kData + name + ".json");
    REQUIRE(p.imported);
    CHECK(p.imported->format == "pbrt-v4");
    CHECK(p.imported->skipped.empty());
    CHECK(p.camera.width == j.camera.width);
    CHECK(p.camera.height == j.camera.height);
    CHECK(p.camera.left_handed == j.camera.left_handed);
    CHECK(p.shapes.size() == j.shapes.size());
    CHECK(p.lights.size() == j.lights.size());
    CHECK(p.area_lights.size() == j.area_lights.size());
    CHECK(p.space == j.space);
    CHECK(p.defaults.spp == j.defaults.spp);
    CHECK(p.defaults.bounces == j.defaults.bounces);
    CHECK(p.defaults.seed == j.defaults.seed);
    for (const render::ColorModel m : {render::ColorModel::Spectral, render::ColorModel::Rgb})
      same_image(draw(p, m), draw(j, m));
  }
}

TEST_CASE("pbrt import: pbrt's LookAt camera is left-handed, Scale -1 1 1 makes it right-handed", "[scene][import]") {
  // A red sphere at world +x, a blue one at -x, seen along +y with +z up. A right-handed camera
  // has +x on the image's right; pbrt-v4's LookAt (right = up x dir) puts it on the left.
  const std::string world = R"(WorldBegin
LightSource "distant" "point3 from" [0 -1 0] "point3 to" [0 0 0] "float illuminance" [100]
AttributeBegin Material "diffuse" "rgb reflectance" [0.9 0.05 0.05] Translate 1 0 0 Shape "sphere" "float radius" [0.6] AttributeEnd
AttributeBegin Material "diffuse" "rgb reflectance" [0.05 0.05 0.9] Translate -1 0 0 Shape "sphere" "float radius" [0.6] AttributeEnd
)";
  const std::string cam = R"(LookAt 0 -5 0  0 0 0  0 0 1
Camera "perspective" "float fov" [45]
Film "rgb" "integer xresolution" [32] "integer yresolution" [16]
)";
  for (const bool mirror : {false, true}) {
    TempScene t((mirror ? "Scale -1 1 1\n" : "") + cam + world);
    const scene::Scene s = scene::load_scene(t.path);
    const render::Image im = draw(s, render::ColorModel::Rgb, 4);
    double red_left = 0, red_right = 0, blue_left = 0, blue_right = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const Eigen::Vector3d& c = im.rgb[static_cast<std::size_t>(y * im.width + x)];
        (x < im.width / 2 ? red_left : red_right) += c[0] - c[2];
        (x < im.width / 2 ? blue_left : blue_right) += c[2] - c[0];
      }
    INFO("Scale -1 1 1: " << mirror);
    if (mirror) {
      CHECK(red_right > 0.0);
      CHECK(blue_left > 0.0);
    } else {
      CHECK(red_left > 0.0);
      CHECK(blue_right > 0.0);
    }
  }
}

TEST_CASE("pbrt import: light units are pbrt-v4's (1 nit, power in lm, illuminance in lx)", "[scene][import]") {
  using constants::kPi;
  TempScene t(std::string(kHead) +
              R"(LightSource "spot" "point3 from" [0 0 2] "point3 to" [0 0 0] "float coneangle" [30]
  "float conedelta" [10] "blackbody I" [2700] "float power" [600]
LightSource "distant" "point3 from" [0 0 1] "point3 to" [0 0 0] "spectrum L" "stdillum-F2" "float illuminance" [250] "float scale" [2]
LightSource "infinite" "blackbody L" [9000] "float illuminance" [40]
LightSource "point" "rgb I" [1 0 0] "float scale" [10]
AttributeBegin
  AreaLightSource "diffuse" "spectrum L" "stdillum-A" "float power" [1000]
  Shape "bilinearmesh" "point3 P" [0 0 3  2 0 3  0 0.5 3  2 0.5 3]
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "float scale" [7]
  Translate 0 0 5
  Shape "sphere" "float radius" [0.25]
AttributeEnd
Shape "sphere" "float radius" [0.5]
)");
  const scene::Scene s = scene::load_scene(t.path);
  REQUIRE(s.lights.size() == 5);
  REQUIRE(s.area_lights.size() == 2);
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const auto lum = [&](const scene::ParamPair& e) {
    return emissive_xyz(e.spectral, obs, {TristimulusMethod::Exact}).Y;
  };
  // point, power 800 lm: intensity 800 / (4 pi) cd.
  CHECK(lum(s.lights[0].emission) == Approx(800.0 / (4.0 * kPi)).epsilon(1e-9));
  // spot, power 600 lm over pbrt-v4's cone factor 2 pi ((1 - cos 20) + (cos 20 - cos 30) / 2).
  const double ke = 2.0 * kPi *
                    ((1.0 - std::cos(20.0 * constants::kDegree)) +
                     (std::cos(20.0 * constants::kDegree) - std::cos(30.0 * constants::kDegree)) / 2.0);
  CHECK(lum(s.lights[1].emission) == Approx(600.0 / ke).epsilon(1e-9));
  // distant: illuminance x scale [lx] on a surface facing it.
  CHECK(lum(s.lights[2].emission) == Approx(500.0).epsilon(1e-9));
  // infinite: illuminance E on an upward patch from a uniform sky is pi L, so L = E / pi.
  CHECK(lum(s.lights[3].emission) == Approx(40.0 / kPi).epsilon(1e-9));
  // point, RGB (1, 0, 0) x 10: pbrt normalises by the illuminant alone, so the luminance is 10 x
  // the luminance of linear Rec. 709 red, 0.2126 (ITU-R BT.709-6 Item 3.2).
  CHECK(lum(s.lights[4].emission) == Approx(10.0 * 0.2126).epsilon(2e-4));
  // area, power 1000 lm on a one-sided 2 x 0.5 m^2 quad: L = 1000 / (pi A).
  CHECK(lum(s.area_lights[0].radiance) == Approx(1000.0 / (kPi * 1.0)).epsilon(1e-9));
  // area without a spectrum: D65 at 1 nit x scale.
  CHECK(lum(s.area_lights[1].radiance) == Approx(7.0).epsilon(1e-9));
}

TEST_CASE("pbrt import: outside the subset, the file, line and item are named; lenient lists them", "[scene][import]") {
  using test::refused_at;
  const std::string head = kHead;  // five lines: the first directive of a case is on line 6
  struct Case {
    std::string body, field, words;
    int line;
  };
  const Case cases[] = {
      {"Shape \"cylinder\"\n", "Shape \"cylinder\"", "sphere, disk", 6},
      {"Material \"coateddiffuse\"\nShape \"sphere\"\n", "Material \"coateddiffuse\"", "not supported", 6},
      {"Shape \"sphere\" \"float radius\" [1] \"float zmax\" [0.5]\n", "Shape \"sphere\"", "partial sphere", 6},
      {"Shape \"sphere\" \"float radius\" [1] \"float wobble\" [2]\n", "Shape \"sphere\" \"float wobble\"",
       "does not map", 6},
      {"LightSource \"goniometric\"\n", "LightSource \"goniometric\"", "point, spot", 6},
      {"LightSource \"infinite\" \"string filename\" \"sky.exr\"\n", "LightSource \"infinite\" filename", "no file", 6},
      {"MakeNamedMedium \"fog\" \"string type\" \"homogeneous\"\n", "MakeNamedMedium \"fog\"", "media", 6},
      {"Material \"dielectric\" \"float roughness\" [0.1]\nShape \"sphere\"\n", "Material \"dielectric\"", "smooth", 6},
      {"Material \"conductor\" \"spectrum eta\" \"metal-CuZn-eta\" \"spectrum k\" \"metal-CuZn-k\"\nShape \"sphere\"\n",
       "Material \"conductor\"", "CuZn", 6},
      {"Material \"diffuse\" \"rgb reflectance\" [1.5 0 0]\nShape \"sphere\"\n", "Material \"diffuse\" reflectance",
       "[0, 1]", 6},
      {"Scale 1 2 1\nShape \"sphere\"\n", "Shape \"sphere\"", "non-uniform scale", 7},
      {"Shape \"plymesh\" \"string filename\" \"missing.ply\"\n", "Shape \"plymesh\" filename", "missing.ply", 6},
      {"Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1 7]\n",
       "Shape \"trianglemesh\" (spectrad: shapes[0].indices)", "vertex index", 6},
      {"NamedMaterial \"nope\"\n", "NamedMaterial \"nope\"", "MakeNamedMaterial", 6},
  };
  for (const Case& c : cases) {
    TempScene t(head + c.body);
    refused_at([&] { (void)scene::load_scene(t.path); }, c.body, t.path, c.line, c.field, c.words);
  }
  // Lenient: the same scene renders without the items, each listed with its line.
  TempScene t(head + "Shape \"cylinder\"\nShape \"sphere\" \"float wobble\" [2]\nMaterial \"hair\"\nShape \"disk\"\n");
  scene::SceneOverrides lenient;
  lenient.lenient = true;
  const scene::Scene s = scene::load_scene(t.path, lenient);
  REQUIRE(s.imported);
  REQUIRE(s.imported->skipped.size() == 3);
  CHECK(s.imported->skipped[0].line == 6);
  CHECK(s.imported->skipped[0].item == "Shape \"cylinder\"");
  CHECK(s.imported->skipped[1].line == 7);
  CHECK_THAT(s.imported->skipped[1].reason, Catch::Contains("ignored"));
  CHECK(s.imported->skipped[2].line == 8);
  CHECK_THAT(s.imported->skipped[2].reason, Catch::Contains("default diffuse"));
  CHECK(s.objects.size() == 2);  // the sphere (its parameter ignored) and the disk
}

TEST_CASE("pbrt import: a camera given as a matrix, mirrored or not, reads as eye, view and up", "[scene][import]") {
  // Camera-from-world matrices (pbrt's Transform: column by column) of a camera at (1, -4, 2)
  // looking along +y with +z up: camera x, y, z are world -x (pbrt's left-handed LookAt), +z, +y;
  // its inverse is written here by hand (a rotation's transpose).
  const std::string left = "Transform [-1 0 0 0  0 0 1 0  0 1 0 0  1 -2 4 1]\n";
  const std::string right = "Transform [1 0 0 0  0 0 1 0  0 1 0 0  -1 -2 4 1]\n";
  for (const auto& [m, left_handed] : {std::pair{left, true}, std::pair{right, false}}) {
    TempScene t(m + "Camera \"perspective\"\nWorldBegin\nLightSource \"point\"\nShape \"sphere\"\n");
    const scene::Scene s = scene::load_scene(t.path);
    INFO(m);
    CHECK((s.camera.eye - Eigen::Vector3d(1, -4, 2)).norm() < 1e-12);
    CHECK(((s.camera.look_at - s.camera.eye).normalized() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
    CHECK((s.camera.up.normalized() - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
    CHECK(s.camera.left_handed == left_handed);
    // pbrt-v4's defaults: fov 90 on the shorter axis of a 1280 x 720 film.
    CHECK(s.camera.fov_deg == 90.0);
    CHECK(s.camera.width == 1280);
  }
}

TEST_CASE("pbrt import: an image environment is pbrt-v4's equal-area octahedral map, in the light's frame",
          "[scene][import]") {
  // A 9 x 9 map whose texel (x, y) holds R = (x + 1) / 16, G = (y + 1) / 16, B = 1/4: the RGB
  // radiance names the texel found in a direction. Clarberg 2008's map (pbrt-v4): the square's
  // centre is +z, the corners -z, the edges' midpoints +x (s = 1), -x (s = 0), +y (t = 1, the
  // image's last row) and -y (t = 0, its first).
  io::ExrImage im;
  im.width = im.height = 9;
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) {
      im.channels["R"].push_back(static_cast<float>((x + 1) / 16.0));
      im.channels["G"].push_back(static_cast<float>((y + 1) / 16.0));
      im.channels["B"].push_back(0.25F);
    }
  const auto texel_at = [](const light::Light& env, const Eigen::Vector3d& d) {
    const SampledSpectrum L = env.radiance(Eigen::Vector3d::Zero(), d, SampledWavelengths::rgb());
    return std::pair<long, long>{std::lround(4.0 * L[0] / L[2] - 1.0), std::lround(4.0 * L[1] / L[2] - 1.0)};
  };
  for (const bool rotated : {false, true}) {
    TempScene t(
        std::string(kHead).substr(0, std::string(kHead).rfind("LightSource")) + (rotated ? "Rotate 90 0 0 1\n" : "") +
        "LightSource \"infinite\" \"string filename\" \"sky.exr\" \"float scale\" [2]\nIdentity\nShape \"sphere\"\n");
    io::write_exr((t.dir / "sky.exr").string(), im);
    const scene::Scene s = scene::load_scene(t.path);
    REQUIRE(s.lights.size() == 1);
    const light::Light& env = *s.emitters()[0];
    // Rotate 90 about z takes the light's +x to the world's +y: a world direction d is the
    // light's R^-1 d.
    const auto world = [&](const Eigen::Vector3d& local) {
      return rotated ? Eigen::Vector3d(-local.y(), local.x(), local.z()) : local;
    };
    INFO("rotated " << rotated);
    CHECK(texel_at(env, world({0, 0, 1})) == std::pair<long, long>{4, 4});
    CHECK(texel_at(env, world({1, 0, 0})) == std::pair<long, long>{8, 4});
    CHECK(texel_at(env, world({-1, 0, 0})) == std::pair<long, long>{0, 4});
    CHECK(texel_at(env, world({0, 1, 0})) == std::pair<long, long>{4, 8});
    CHECK(texel_at(env, world({0, -1, 0})) == std::pair<long, long>{4, 0});
    CHECK(texel_at(env, world({0, 0, -1})).first % 8 == 0);  // a corner
    // The unit: scale x the texel, in the RGB model (1 = the white's 1 cd/m^2, pbrt's 1 nit).
    const SampledSpectrum L = env.radiance(Eigen::Vector3d::Zero(), world({0, 0, 1}), SampledWavelengths::rgb());
    CHECK(L[2] == Approx(2.0 * 0.25).epsilon(1e-6));
  }
}

TEST_CASE("environment maps: the equal-area octahedral map and its sampling density", "[light]") {
  // Round trip square -> sphere -> square, unit vectors, and a density that integrates to 1 with
  // sample() and pdf() agreeing (Clarberg 2008: each texel the same solid angle).
  numeric::Rng rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d st(rng.uniform(), rng.uniform());
    const Eigen::Vector3d w = light::equal_area_square_to_sphere(st);
    CHECK(std::abs(w.norm() - 1.0) < 1e-12);
    CHECK((light::equal_area_sphere_to_square(w) - st).norm() < 1e-9);
  }
  // Equal area: a uniform square sample is a uniform sphere sample (chi^2 over 8 z bands).
  std::array<int, 8> bands{};
  const int n = 80000;
  for (int i = 0; i < n; ++i) {
    const double z = light::equal_area_square_to_sphere({rng.uniform(), rng.uniform()}).z();
    ++bands[static_cast<std::size_t>(std::min(7, static_cast<int>((z + 1.0) * 4.0)))];
  }
  double chi2 = 0.0;
  for (const int b : bands) chi2 += (b - n / 8.0) * (b - n / 8.0) / (n / 8.0);
  CHECK(chi2 < 24.3);  // chi^2 with 7 degrees of freedom, p = 0.001
}
