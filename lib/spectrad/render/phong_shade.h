#pragma once
// The per-vertex Phong job of the lecture (spectrad shade).
//
// For each vertex p with unit normal n, viewer direction e (towards the camera: a fixed
// direction for a camera at infinity, or normalize(camera - p)) and lights (light/light.h:
// light::DirectionalLight for a light at infinity, light::PointLight at a position, each
// sampled at p for its direction l towards the light and its colour at p):
//
//   L = A (.) k_a + sum_lights E_l (.) ( k_d max(0, n . l) + k_s max(0, e . r)^s ),
//   r = 2 (n . l) n - l,   E_l = L_l att_l,  att_l = 1 / (a + b r + c r^2) (light::Attenuation;
//                                            1 for lights at infinity),
//
// (.) the channel-wise product, A the global ambient light (default (1, 1, 1), so the
// ambient term is k_a as written in the lecture), s the shininess. A light behind the
// surface (n . l <= 0) contributes nothing, specular included (the lecture's convention
// that the light must reach the surface). Normals that are not unit length are normalised
// and counted; a zero normal is an error naming the vertex.
//
// The highlight's colour is a material property (Foley, van Dam et al., Computer Graphics:
// Principles and Practice, 2nd ed., Sec. 16.2.5; Cook and Torrance 1982): a plastic's highlight
// is the light's colour (its k_s as given, grey), a metal's takes the surface colour, k_s (.) C
// with C the material's `colour`, by default its diffuse colour scaled to a largest channel of 1.
// Several materials shade one mesh, one per vertex (material_of).
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/light/light.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/vocabulary.h"

namespace spectrad::shade {

using Vec3 = Eigen::Vector3d;
using RGB3 = std::array<double, 3>;

enum class Highlight { Light, Surface };  ///< plastic: the light's colour; metal: the surface's
const char* to_string(Highlight h);
/// The vocabulary "highlight": light (also plastic) | surface (also metal).
const Vocabulary<Highlight>& highlight_names();

struct Material {
  RGB3 ambient{0, 0, 0}, diffuse{0, 0, 0}, specular{0, 0, 0};
  double shininess = 1.0;
  Highlight highlight = Highlight::Light;
  std::optional<RGB3> colour = std::nullopt;  ///< a metal's surface colour (default: diffuse, largest channel 1)
  std::string name = "default";
  /// The specular coefficient the equation uses: k_s, or k_s (.) C for a metal. InputError
  /// (naming the material) for a metal without a colour.
  RGB3 specular_term() const;
};

struct Viewer {
  bool at_infinity = true;
  Vec3 vector = Vec3::UnitZ();  ///< direction towards the viewer, or its position
};

struct Vertex {
  Vec3 p, n;
};

struct ShadeResult {
  std::vector<RGB3> colour;
  long renormalised = 0;  ///< normals that were not unit length
  long clamped = 0;       ///< channels clamped to [0, 1] (when clamping)
};

/// The unit direction towards the viewer at p (InputError, naming vertex i of `source`, for a
/// camera at p).
Vec3 eye_direction(const Viewer& eye, const Vec3& p, const std::string& source = "vertices", std::size_t i = 0);

/// The equation at one point p with unit normal n and unit eye direction e, unclamped (the
/// per-pixel Phong interpolation of the rasteriser calls it per pixel).
RGB3 phong(const Vec3& p, const Vec3& n, const Vec3& e, const std::vector<light::LightPtr>& lights, const Material& m,
           const RGB3& global_ambient, const std::string& source = "vertices", std::size_t i = 0);

/// The lights' emission is their RGB value (light::Emission::rgb_only).
ShadeResult shade(const std::vector<Vertex>& v, const Viewer& eye, const std::vector<light::LightPtr>& lights,
                  const Material& m, const RGB3& global_ambient = {1, 1, 1}, bool clamp = true,
                  const std::string& source = "vertices");
/// Several materials: vertex i takes materials[material_of[i]] (material_of empty: all the first).
ShadeResult shade(const std::vector<Vertex>& v, const Viewer& eye, const std::vector<light::LightPtr>& lights,
                  std::span<const Material> materials, std::span<const int> material_of, const RGB3& global_ambient,
                  bool clamp, const std::string& source);

/// The spectral variant: the same equation per wavelength, with spectra for the lights'
/// emission (each light's continuum c; its strength Y = integral c y-bar d lambda, so a light
/// of Y = 1 matches an RGB light of luminance 1), the global ambient light (normalised to
/// Y = 1) and the material's coefficients (reflectance-like spectra), integrated to XYZ; and
/// the 3-sample RGB model of color/rgb_model.h applied to the same inputs (each light's RGB
/// from the same tristimulus weights as its spectral term). Per vertex: both linear RGBs in
/// `space` and CIEDE2000 between them in CIELAB relative to the D65 white (Y = 1).
struct SpectralMaterial {
  Spectrum ambient, diffuse, specular;
  double shininess = 1.0;
  Highlight highlight = Highlight::Light;
  std::optional<Spectrum> colour = std::nullopt;  ///< a metal's surface colour (default: diffuse, largest value 1)
  std::string name = "default";
};
struct SpectralShadeResult {
  std::vector<RGB3> rgb_spectral, rgb_model;
  std::vector<double> delta_e2000;
  long renormalised = 0;
};
SpectralShadeResult shade_spectral(const std::vector<Vertex>& v, const Viewer& eye,
                                   const std::vector<light::LightPtr>& lights, const SpectralMaterial& m,
                                   const Spectrum& global_ambient, RgbSpace space,
                                   const std::string& source = "vertices");
/// Several materials, as for shade().
SpectralShadeResult shade_spectral(const std::vector<Vertex>& v, const Viewer& eye,
                                   const std::vector<light::LightPtr>& lights,
                                   std::span<const SpectralMaterial> materials, std::span<const int> material_of,
                                   const Spectrum& global_ambient, RgbSpace space, const std::string& source);

/// The vertices of a CSV, PLY or OBJ file (render/shade_mesh.h read_shade_mesh, without the faces).
std::vector<Vertex> read_vertices(const std::string& path);

/// Writes x,y,z,r,g,b as CSV, or as PLY (ascii) with linear uchar red/green/blue (clamped)
/// or float red/green/blue (HDR), atomically (shade_mesh.h write_shaded_mesh, no faces).
void write_shaded(const std::string& path, const std::vector<Vertex>& v, const std::vector<RGB3>& c, bool hdr);

}  // namespace spectrad::shade
