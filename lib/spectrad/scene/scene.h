#pragma once
// A scene: camera, materials, shapes, lights, and the colour settings of the comparison.
//
// Every material and light parameter is held in both colour models at once (ParamPair):
// the spectral function of wavelength, and its RGB-model value in the working space
// (docs/conventions.md "The RGB model"). A scene is therefore rendered by the same
// transport code in either model; only the BRDF instances and emission values differ.
//
// Units: lengths in metres; spectral radiance of area lights and the environment
// [W m^-2 sr^-1 nm^-1], spectral intensity of point and spot lights [W sr^-1 nm^-1],
// spectral irradiance of directional lights on a surface facing them [W m^-2 nm^-1].
// RGB-model emission values are K_m times the linear working-space RGB of the emission's
// XYZ (CIE 15:2004 eq. 7.3), so Y of an RGB render is in the photometric unit (cd m^-2).
//
// The JSON scene format is documented in docs/scene-format.md with a JSON Schema in
// docs/scene.schema.json. Errors name the JSON path of the bad field
// ("materials[2].alpha: must be > 0").
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/color/upsample.h"
#include "spectrad/geometry/bvh.h"
#include "spectrad/geometry/shape.h"
#include "spectrad/light/infinite.h"
#include "spectrad/light/light.h"
#include "spectrad/scene/import.h"
#include "spectrad/scene/light_types.h"
#include "spectrad/spectrum/bispectral.h"
#include "spectrad/spectrum/param.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/texture/texture.h"
#include "spectrad/vocabulary.h"

namespace spectrad::scene {

// The scene's shapes are geometry's primitives.
using geometry::Accelerator;
using geometry::Hit;
using geometry::Ray;
using geometry::Shape;
using geometry::ShapeKind;
using geometry::Vec2;
using geometry::Vec3;

/// The largest image a scene or `--size` may ask for (pixels): both colour models, their
/// XYZ, the Delta E map and the EXR layers take about 200 bytes per pixel, so 16 Mpixel stays
/// near 3 GiB.
inline constexpr long kMaxPixels = 4096L * 4096L;

/// A material or light parameter in both colour models at once.
struct ParamPair {
  Spectrum spectral;                              ///< function of wavelength [nm]
  Eigen::Vector3d rgb = Eigen::Vector3d::Zero();  ///< RGB-model value (working space)
  /// A number given for a reflectance or an index: the same value in both models (the
  /// RGB model of a constant reflectance is that constant in every channel exactly).
  std::optional<double> constant;
  std::string description;  ///< where it came from, e.g. "TCS01", "rgb(0.8,0.1,0.1) smits1999"
  /// For RGB inputs upsampled to a spectrum: the round trip's CIEDE2000 (else < 0).
  double upsample_delta_e2000 = -1.0;
  /// Emission only: spectral lines (wavelength [nm], integrated value in the light's unit
  /// without the per-nm: W sr^-1, W m^-2 or W m^-2 sr^-1), added to `spectral` (the
  /// continuum). The spectral renderer evaluates them exactly at their wavelengths.
  std::vector<std::pair<double, double>> lines;
  /// Emission only: the continuum is 0 below this wavelength [nm] (light::Emission::with_floor;
  /// set by Scene::finalize() for a fluorescent scene); 0: none.
  double floor_nm = 0.0;

  /// The parameter in one colour model (a material parameter; the constant in both).
  Param in(bool rgb_model) const;
  /// As a light's emission (both models: the continuum with its lines, and the RGB value).
  light::Emission emission() const;
};

struct Material {
  std::string name;
  std::string type;  ///< the JSON "type"
  /// The model built in each colour model: `spectral` (spectral and bands renders) with
  /// spectral parameters, `rgb` with their RGB-model values (ParamPair::in).
  brdf::BrdfPtr spectral, rgb;
  /// Transmissive materials seen from inside (relative index inverted); null otherwise.
  brdf::BrdfPtr spectral_inside, rgb_inside;
  /// The transmitted direction depends on wavelength (a dispersive dielectric): spectral
  /// paths through it keep only their hero wavelength (pbrt-v4 TerminateSecondary).
  bool dispersive = false;
  std::vector<std::pair<std::string, ParamPair>> params;  ///< for reports
  /// A fluorescent material (the JSON type "fluorescent", docs/fluorescence.md): a Lambertian
  /// surface whose reflectance is this bispectral matrix. `spectral` is then the Lambertian of
  /// its diagonal; the spectral transport adds the wavelength-changing part
  /// (render/detail/path.h). Null for every other material.
  std::shared_ptr<const Bispectral> fluorescence;
  /// The RGB model of a fluorescent material: with a value, the 3 x 3 matrix (RGB in -> RGB
  /// out) the RGB transport applies at the surface (`rgb` is then the Lambertian of its
  /// diagonal, for what does not depend on it: flags, sampling); without, the Lambertian of the
  /// diagonal's RGB value alone. The construction: scene/fluorescent.h.
  std::optional<Eigen::Matrix3d> rgb_matrix;
  /// How the RGB model was built, for reports ("matrix under <white>" or "diagonal").
  std::string rgb_construction;

  /// Textured parameters (texture/texture.h): the model is built at each surface point with
  /// their values there (at()); `spectral` and `rgb` above are built with their values at
  /// (1/2, 1/2), for what does not vary (flags, transmission).
  struct ColourTexture {
    std::string name;
    texture::TexturePtr texture;
  };
  struct NumberTexture {
    std::string name;
    texture::ScalarTexturePtr texture;
  };
  std::vector<ColourTexture> colour_textures;
  std::vector<NumberTexture> number_textures;
  const brdf::ModelSpec* spec = nullptr;  ///< the registry's model
  /// A process-unique number of a textured material: the key of at()'s per-thread arguments.
  std::uint64_t serial = 0;
  std::shared_ptr<const brdf::ModelArgs> args_spectral, args_rgb;  ///< its arguments, textures aside
  bool textured() const { return !colour_textures.empty() || !number_textures.empty(); }
  /// The model in one colour model with every texture's value at `uv`, filtered over a
  /// footprint `width` wide in (u, v) (texture::Texture::spectral; 0: a point).
  brdf::BuiltModel at(const Vec2& uv, double width, bool rgb_model) const;
};

/// A light that is not a shape, as the scene file describes it (Scene::emitters() holds the
/// light::Light the transport uses). Spot: full intensity inside cos_inner, smooth falloff
/// (pbrt-v4's smoothstep, light::SpotCone) to zero at cos_outer.
struct Light {
  const LightType* type = nullptr;  ///< its type (scene/light_types.h): reading, emission key, transport
  std::string name;
  Vec3 position = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();  ///< the direction the light travels (spot axis; directional)
  double cos_inner = 1.0, cos_outer = 0.0;
  ParamPair emission;  ///< intensity / irradiance / radiance per kind (header comment); a map's mean
  /// An environment map (light::EnvMapLight): its emission texture and each texel cell's
  /// luminance, the RGB model's Y (the sampling weights); none for a uniform light.
  texture::TexturePtr map;
  std::vector<double> map_weights;
  /// An environment map's frame (the JSON "frame", 9 numbers row by row): world directions to
  /// the map's coordinates (light::EnvMapLight); none: the world's.
  std::optional<Eigen::Matrix3d> map_frame;
  /// How the map covers the sphere (the JSON "mapping": "latlong" or "equal-area-octahedral").
  light::EnvMapping map_mapping = light::EnvMapping::LatLong;
};

/// An emitting shape: uniform radiance on the front side (quad, disk, triangle: the side
/// of the normal; sphere: outward), or both sides.
struct AreaLight {
  std::string name;
  std::vector<int> shapes;      ///< indices into Scene::shapes (a mesh emits from all its triangles)
  ParamPair radiance;           ///< with a texture: the texture's mean (reports, the plan)
  texture::TexturePtr texture;  ///< an emission texture (texture/texture.h), or none: uniform
  bool two_sided = false;
  double area = 0.0;  ///< total [m^2]
};

struct Camera {
  Vec3 eye = Vec3(0, -5, 1), look_at = Vec3::Zero(), up = Vec3::UnitZ();
  double fov_deg = 40.0;  ///< vertical field of view
  int width = 320, height = 240;
  /// The image's right is up x forward instead of forward x up: the image a left-handed camera
  /// space gives (pbrt-v4's LookAt; docs/scene-import.md "Handedness"), mirrored left to right.
  bool left_handed = false;
  /// The primary ray through image position (x, y) in pixels (0,0 = top left corner).
  Ray ray(double x, double y) const;
};

/// Render settings a scene may carry (the command line overrides them).
struct RenderDefaults {
  int spp = 16;
  int bounces = 4;
  int wavelengths = 4;
  std::uint64_t seed = 1;
  /// > 0: with both models, sample adaptively to this Delta E2000 noise (render/adaptive.h)
  /// unless the command line gives --spp; max_spp and time_limit_s (0: none) bound it.
  double target_noise = 0.0;
  int max_spp = 4096;
  double time_limit_s = 0.0;
};

/// A scene object as the user wrote it (one JSON shapes[] entry), for per-object reports.
struct Object {
  std::string name;
  int material = -1;
  int light = -1;  ///< area light index, -1 if none
  /// Report cells (the JSON "report_cells": [cols, rows] or "colorchecker"): the render report's
  /// per_cell rows cut the object's pixels into cols x rows cells of its texture space, row by
  /// row from the top left; `cell_names` (as many, or empty: "cell (i, j)") name them.
  int cells_u = 0, cells_v = 0;
  std::vector<std::string> cell_names;
};

class Scene {
 public:
  Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Scene(Scene&&) = default;
  Scene& operator=(Scene&&) = default;

  std::string source;  ///< file path or "<builtin:default>"
  /// The files the scene read besides its own text (meshes, textures, spectra, tables), as
  /// resolved, in the order first read: what a render's identity hashes (api/part_file.h).
  std::vector<std::string> files;
  /// A scene imported from another renderer's format (scene/import.h): what was skipped
  /// (lenient) and what the mapping assumed; none for a spectrad JSON scene.
  std::optional<ImportReport> imported;
  Camera camera;
  RenderDefaults defaults;
  RgbSpace space = RgbSpace::LinRec709;
  ObserverId observer = ObserverId::Cie1931_2;
  UpsampleMethod upsampling = UpsampleMethod::JakobHanika2019;
  /// The white of CIELAB for Delta E: its chromaticity from this spectrum; its Y from
  /// white_Y when given, else the 99th percentile of the spectral render's Y.
  Spectrum reference_white;
  std::optional<double> white_Y;

  std::vector<Material> materials;
  std::vector<Shape> shapes;
  std::vector<Object> objects;
  std::vector<Light> lights;
  std::vector<AreaLight> area_lights;

  /// Builds the accelerator and the lights; call after shapes and lights are final.
  void finalize();
  const Accelerator& accel() const { return accel_; }
  bool has_environment() const;
  /// The lights as the transport sees them (light/light.h): one per entry of `lights`, in
  /// order, then one light::ShapeLight per area light.
  const std::vector<light::LightPtr>& emitters() const { return emitters_; }
  /// The light of area light k (Shape::emitter).
  const light::Light& area_emitter(int k) const { return *emitters_[lights.size() + static_cast<std::size_t>(k)]; }
  /// The shortest wavelength a fluorescent material of the scene is excited at [nm], 0 without
  /// fluorescence (Material::fluorescence; set by finalize()).
  double excitation_min_nm() const { return excitation_min_nm_; }

 private:
  Accelerator accel_;
  std::vector<light::LightPtr> emitters_;
  double excitation_min_nm_ = 0.0;
};

/// Run-time choices that override the scene's "color" block (the command line's
/// --observer, --space, --upsampling): every RGB-model value is computed with them.
struct SceneOverrides {
  std::optional<ObserverId> observer;
  std::optional<RgbSpace> space;
  std::optional<UpsampleMethod> upsampling;
  std::optional<Extrapolation> extrapolate;  ///< --extrapolate: spectra read from files
  /// --lenient: an imported scene (pbrt-v4, Mitsuba 3) renders without what its import does not
  /// support, each item listed (Scene::imported); else such an item is an error.
  bool lenient = false;
  /// Images given in memory (the Python module's numpy arrays): a texture whose "texture" names
  /// one of them reads it instead of a file (texture::check_image checks it as a file's).
  std::shared_ptr<const std::map<std::string, texture::Image>> images;
};

/// Parses a scene from JSON text. `source` names it in messages; relative file names
/// inside it (spectra, meshes, BRDF tables) resolve against `base_dir`. InputError with
/// the JSON path on any bad field.
Scene parse_scene(std::string_view json_text, const std::string& source, const std::string& base_dir = ".",
                  const SceneOverrides& overrides = {});
Scene load_scene(const std::string& path, const SceneOverrides& overrides = {});
/// The built-in default scene (docs/scene-format.md describes it).
Scene default_scene(const SceneOverrides& overrides = {});
/// Its JSON text.
std::string_view default_scene_json();
/// The text of scenes/examples/cornell-box.json, built in (spectrad bench's second scene).
std::string_view cornell_box_scene_json();

}  // namespace spectrad::scene
