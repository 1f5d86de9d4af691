#pragma once
// The shade job's small language (api/shade_job.h), read once for both front ends: colours
// ("0.5", "r,g,b", a spectrum or metal name), places ("dir:x,y,z", "pos:x,y,z"), lights
// ("dir:x,y,z:COLOUR", "pos:x,y,z:COLOUR[:a,b,c]", the spectral variant's SPECTRUM[*scale]),
// materials ("NAME:key=value;...") and their assignment ("NAME:FIRST-LAST"). Every refusal is
// an InputError of the job "shade" naming the parameter the text came from.
#include <string>
#include <utility>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/api/shade_job.h"
#include "spectrad/light/delta.h"
#include "spectrad/light/light.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/shade_mesh.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::api::detail {

inline constexpr const char* kShadeJob = "shade";

[[noreturn]] void refuse(const char* field, const std::string& why);
[[noreturn]] void bad_material(const std::string& spec, const std::string& why);
[[noreturn]] void bad_assign(const std::string& spec, const std::string& why);

/// `count` finite numbers from "a,b,c" (InputError naming `field`).
std::vector<double> numbers(const std::string& text, std::size_t count, const char* field);
/// "r,g,b".
shade::RGB3 rgb(const std::string& text, const char* field);
/// dir:x,y,z (at infinity, non-zero) | pos:x,y,z | x,y,z (a direction): (at infinity, the vector).
std::pair<bool, shade::Vec3> place(const std::string& text, const char* field);

/// The material definitions' text: the default one from the request's ambient ... colour, and
/// each `material` NAME:key=value;... (unset keys take the default material's values).
struct MaterialText {
  std::string name, ambient, diffuse, specular, highlight, colour;
  double shininess = 1.0;
};
std::vector<MaterialText> material_texts(const ShadeRequest& o);
/// A material's highlight (the default material's from `highlight`, the others' from `material`).
shade::Highlight highlight_of(const std::string& text, const std::string& material);
/// Per vertex, the index of its material: `assign` NAME:FIRST-LAST (0-based, inclusive) over the
/// OBJ's usemtl names over the default; the usemtl names no material defines go to `ignored_usemtl`.
std::vector<int> assign_materials(const ShadeRequest& o, const shade::ShadeMesh& mesh,
                                  const std::vector<MaterialText>& mats, std::vector<std::string>& ignored_usemtl);
/// A number, a spectrum, or (for reflectances, with `upsample`) a linear Rec. 709 RGB triple.
Spectrum param_spectrum(const std::string& text, const char* option, const std::string& upsample = "",
                        const std::string& space = "lin_rec709");
/// SPECTRUM or SPECTRUM*scale.
std::pair<Spectrum, double> emission(const std::string& text);
/// The a,b,c of 1/(a + b r + c r^2) (the 4th part of a light; none: (1, 0, 0), no attenuation).
light::Attenuation attenuation(const std::vector<std::string>& parts);
/// A light of the lecture: at infinity (dir:) or at a position (pos:), with its emission.
light::LightPtr make_light(const std::vector<std::string>& parts, light::Emission emission);
/// "a:b:c" -> {a, b, c}.
std::vector<std::string> split_colon(const std::string& spec);
/// An RGB-variant colour: r,g,b, a number (grey), or a spectrum or metal name taken as a
/// reflectance through the RGB model (color/rgb_model.h) in linear Rec. 709; `note` records
/// where a named one came from.
shade::RGB3 colour_of(const std::string& text, const char* option, Report* note = nullptr);
/// [r, g, b].
Report rgb_json(const shade::RGB3& c);

}  // namespace spectrad::api::detail
