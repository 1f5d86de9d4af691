#include <catch2/catch.hpp>

#include <string>

#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/catalog.h"

using namespace spectrad;
using namespace spectrad::scene;

namespace {

const char* kMinimal = R"({
  "camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 8, "height": 6},
  "materials": [{"name": "white", "type": "lambert", "albedo": 0.5}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "white"}],
  "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"spectrum": "D65", "scale": 0.01}}]
})";

// "<JSON path>: <reason>" of the InputError `json` raises (empty if none).
std::string error_of(const std::string& json) {
  try {
    (void)parse_scene(json, "test.json");
  } catch (const InputError& e) {
    CHECK(e.where().source == "test.json");
    return e.where().field + ": " + e.reason();
  }
  return "";
}

// The InputError `json` raises as (source, line, reason); fails the test if there is none.
struct Located {
  std::string source, reason;
  int line = 0;
};
Located located_error(const std::string& json, const std::string& source) {
  try {
    (void)parse_scene(json, source);
  } catch (const InputError& e) {
    return {e.where().source, e.reason(), e.where().line};
  }
  FAIL("expected an input error");
  return {};
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kMinimal;
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST_CASE("scene JSON: a minimal scene parses with its defaults", "[scene]") {
  const Scene s = parse_scene(kMinimal, "test.json");
  CHECK(s.camera.width == 8);
  REQUIRE(s.materials.size() == 1);
  CHECK(s.materials[0].rgb != nullptr);
  REQUIRE(s.lights.size() == 1);
  // The RGB model of a constant reflectance is that constant in every channel.
  CHECK(s.materials[0].params[0].second.rgb[0] == Approx(0.5).epsilon(1e-12));
  CHECK(s.materials[0].params[0].second.rgb[2] == Approx(0.5).epsilon(1e-12));
  // scale multiplies the named spectrum's values.
  CHECK(s.lights[0].emission.spectral(560.0) == Approx(resolve_spectrum("D65")(560.0) * 0.01));
}

TEST_CASE("scene JSON: errors name the JSON path of the bad field", "[scene][errors]") {
  CHECK(error_of(with(R"("albedo": 0.5)", R"("albedo": -0.5)")).find("materials[0].albedo") != std::string::npos);
  CHECK(error_of(with(R"("type": "lambert", "albedo": 0.5)", R"("type": "ggx", "alpha": -0.1)"))
            .find("materials[0].alpha: must be >= 0") != std::string::npos);
  CHECK(error_of(with(R"("type": "lambert", "albedo": 0.5)", R"("type": "ward", "rho_s": 0.5, "alpha": 0)"))
            .find("materials[0].alpha: must be > 0") != std::string::npos);
  CHECK(error_of(with(R"("material": "white")", R"("material": "black")")).find("shapes[0].material") !=
        std::string::npos);
  CHECK(error_of(with(R"("normal": [0, 0, 1])", R"("normal": [0, 0, 0])")).find("shapes[0].normal") !=
        std::string::npos);
  CHECK(error_of(with(R"("width": 8)", R"("widht": 8)")).find("camera.widht: unknown key") != std::string::npos);
  CHECK(error_of(with(R"("position": [0, 0, 2])", R"("position": [0, 0])")).find("lights[0].position") !=
        std::string::npos);
  CHECK(error_of(with(R"("spectrum": "D65")", R"("spectrum": "D66")")).find("lights[0].intensity") !=
        std::string::npos);
  CHECK(error_of(with(R"("type": "point")", R"("type": "laser")")).find("lights[0].type") != std::string::npos);
  CHECK(error_of(with(R"("albedo": 0.5)", R"("albedo": {"rgb": [0.2, 1.5, 0.1]})")).find("materials[0].albedo") !=
        std::string::npos);
  // Syntax errors give the line.
  const Located syntax = located_error("{\n\"camera\": {\n  \"eye\": [0, 0,, 1]\n}\n}", "bad.json");
  CHECK(syntax.source == "bad.json");
  CHECK(syntax.line == 3);
  // A number beyond a double's range (nlohmann's out_of_range 406, found by the fuzzer) is an
  // input error on the number's line, not an internal error.
  const Located big = located_error("{\n\"spectrad_scene\": 1,\n\"camera\": {\"width\": 666e6666}}", "big.json");
  CHECK(big.source == "big.json");
  CHECK(big.line == 3);
  CHECK(big.reason.find("number overflow") != std::string::npos);
  // No light at all.
  CHECK(error_of(R"({"camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0]},
                    "materials": [{"name": "w", "type": "lambert", "albedo": 0.5}],
                    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "w"}]})")
            .find("no light") != std::string::npos);
}

TEST_CASE("scene JSON: emission normalised to a photometric or radiometric total", "[scene]") {
  // A point light of 1000 lm: luminous intensity 1000 / (4 pi) cd, so its RGB-model Y
  // (K_m times the y-bar integral) equals that, and 4 pi times the radiometric integral
  // of the spectral intensity reproduces power_W.
  const Scene a =
      parse_scene(with(R"({"spectrum": "D65", "scale": 0.01})", R"({"spectrum": "F11", "flux_lm": 1000})"), "t");
  const double I_v = photometric_total(a.lights[0].emission.spectral);
  CHECK(I_v * 4.0 * 3.14159265358979323846 == Approx(1000.0).epsilon(1e-9));
  const Scene b =
      parse_scene(with(R"({"spectrum": "D65", "scale": 0.01})", R"({"spectrum": "A", "power_W": 60})"), "t");
  CHECK(radiometric_total(b.lights[0].emission.spectral, 300.0, 1e6) * 4.0 * 3.14159265358979323846 ==
        Approx(60.0).epsilon(1e-9));
  // An area light with luminance: its RGB model's Y is the luminance.
  const std::string area = R"({
    "camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 4, "height": 4},
    "shapes": [{"type": "disk", "center": [0, 0, 2], "normal": [0, 0, -1], "radius": 0.5,
                "emission": {"blackbody_K": 3000, "luminance_cd_m2": 500}}]})";
  const Scene c = parse_scene(area, "t");
  REQUIRE(c.area_lights.size() == 1);
  const XYZ xyz = emissive_xyz(c.area_lights[0].radiance.spectral, observer(ObserverId::Cie1931_2));
  CHECK(xyz.Y == Approx(500.0).epsilon(1e-6));
  CHECK(c.area_lights[0].area == Approx(3.14159265358979323846 * 0.25));
}

TEST_CASE("scene JSON: the default scene has what the issue asks for", "[scene]") {
  const Scene s = default_scene();
  int tcs = 0;
  bool gold = false, glass = false, floor = false;
  for (const auto& m : s.materials) {
    tcs += m.name.rfind("TCS", 0) == 0;
    gold = gold || (m.name == "gold" && m.type == "conductor");
    glass = glass || (m.name == "glass" && m.type == "dielectric" && m.dispersive);
    floor = floor || (m.name == "floor" && m.type == "lambert");
  }
  CHECK(tcs == 14);
  CHECK(gold);
  CHECK(glass);
  CHECK(floor);
  REQUIRE(s.area_lights.size() == 1);
  CHECK(s.area_lights[0].radiance.description.find("F11") != std::string::npos);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].emission.description.find("D65") != std::string::npos);
  CHECK(s.defaults.bounces >= 2);  // inter-reflection
}

namespace {
// A scene of one mesh entry `mesh` (its other keys) under a point light.
std::string with_mesh(const std::string& mesh) {
  return R"({"camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 8, "height": 6},
    "materials": [{"name": "white", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "mesh", "material": "white", )" +
         mesh + R"(}],
    "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"spectrum": "D65", "scale": 0.01}}]})";
}
// The front normal (edge_u x edge_v) of the scene's first triangle, normalised.
Vec3 front(const Scene& s) { return s.shapes.at(0).u.cross(s.shapes.at(0).v).normalized(); }
}  // namespace

TEST_CASE("scene JSON: inline meshes, their transform and which side is their front", "[scene]") {
  // A triangle in z = 0, counter-clockwise seen from +z: its front is +z.
  const std::string tri = R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2])";
  const Scene plain = parse_scene(with_mesh(tri), "m.json");
  CHECK((front(plain) - Vec3::UnitZ()).norm() < 1e-15);
  // A transform places the vertices (here: x scaled by 2, translated by (1, 2, 3)).
  const Scene moved =
      parse_scene(with_mesh(tri + R"(, "transform": [2, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1])"), "m.json");
  CHECK(moved.shapes.at(0).p == Vec3(1, 2, 3));
  CHECK(moved.shapes.at(0).p + moved.shapes.at(0).u == Vec3(3, 2, 3));
  CHECK(moved.shapes.at(0).p + moved.shapes.at(0).v == Vec3(1, 3, 3));
  // A mirror (x -> -x) keeps the object's front (+z), flip_normals turns it.
  const std::string mirror = R"(, "transform": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])";
  CHECK((front(parse_scene(with_mesh(tri + mirror), "m.json")) - Vec3::UnitZ()).norm() < 1e-15);
  CHECK((front(parse_scene(with_mesh(tri + mirror + R"(, "flip_normals": true)"), "m.json")) + Vec3::UnitZ()).norm() <
        1e-15);
  // face_forward: the front on the vertex normals' side (-z here), whatever the winding.
  const std::string down = R"(, "normals": [0, 0, -1, 0, 0, -1, 0, 0, -1], "face_forward": true)";
  CHECK((front(parse_scene(with_mesh(tri + down), "m.json")) + Vec3::UnitZ()).norm() < 1e-15);
  CHECK((front(parse_scene(with_mesh(tri + down + mirror), "m.json")) + Vec3::UnitZ()).norm() < 1e-15);
  // Refusals name the field.
  CHECK(error_of(with_mesh(R"("positions": [0, 0, 0, 1, 0], "indices": [0, 1, 2])")).rfind("shapes[0].positions:", 0) ==
        0);
  CHECK(error_of(with_mesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 3])"))
            .rfind("shapes[0].indices: item 2", 0) == 0);
  CHECK(
      error_of(with_mesh(tri + R"(, "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1])")).find("affine") !=
      std::string::npos);
  CHECK(error_of(with_mesh(tri + R"(, "transform": [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])"))
            .find("singular") != std::string::npos);
  CHECK(error_of(with_mesh(tri + R"(, "scale": 2, "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])"))
            .find("either") != std::string::npos);
}

TEST_CASE("scene JSON: inline spectral samples and the left-handed camera", "[scene]") {
  std::string s = kMinimal;
  const std::string grey = R"("albedo": 0.5)";
  s.replace(s.find(grey), grey.size(), R"("albedo": [[360, 0.2], [600, 0.6], [830, 0.4]])");
  const Scene sc = parse_scene(s, "s.json");
  CHECK(sc.materials[0].params.at(0).second.spectral(480.0) == Approx(0.4).epsilon(1e-12));  // linear between samples
  std::string bad = kMinimal;
  bad.replace(bad.find(grey), grey.size(), R"("albedo": [[500, 0.2], [400, 0.6]])");
  CHECK(error_of(bad) == "materials[0].albedo[1]: wavelengths must increase");
  // A left-handed camera's rays are the right-handed camera's mirrored about the view plane.
  std::string left = kMinimal;
  left.replace(left.find("\"height\": 6"), 11, "\"height\": 6, \"handedness\": \"left\"");
  const Scene l = parse_scene(left, "l.json"), r = parse_scene(kMinimal, "r.json");
  CHECK(l.camera.left_handed);
  for (const double x : {0.0, 1.5, 4.0, 7.25}) {
    const Vec3 dl = l.camera.ray(x, 2.5).d, dr = r.camera.ray(8.0 - x, 2.5).d;
    CHECK((dl - dr).norm() < 1e-15);
  }
  std::string wrong = kMinimal;
  wrong.replace(wrong.find("\"height\": 6"), 11, "\"height\": 6, \"handedness\": \"up\"");
  CHECK(error_of(wrong) == "camera.handedness: must be \"right\" or \"left\"");
}
