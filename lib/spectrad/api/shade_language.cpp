#include "spectrad/api/detail/shade_language.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "spectrad/color/color_space.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/light/delta.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api::detail {

[[noreturn]] void refuse(const char* field, const std::string& why) { throw InputError({kShadeJob, 0, field}, why); }
[[noreturn]] void bad_material(const std::string& spec, const std::string& why) {
  refuse("material", "'" + spec + "': " + why);
}
[[noreturn]] void bad_assign(const std::string& spec, const std::string& why) {
  refuse("assign", "'" + spec + "': " + why);
}

// `count` finite numbers from "a,b,c" (InputError naming `field`).
std::vector<double> numbers(const std::string& text, std::size_t count, const char* field) {
  ParamSpec p = param(field, Kind::Numbers, "", "");
  p.count = count;
  std::vector<double> v = to_numbers(p, text, kShadeJob);
  check_numbers(p, v, kShadeJob);
  return v;
}

shade::RGB3 rgb(const std::string& text, const char* field) {
  const auto v = numbers(text, 3, field);
  return {v[0], v[1], v[2]};
}

// dir:x,y,z  |  pos:x,y,z  |  x,y,z (a direction)
std::pair<bool, shade::Vec3> place(const std::string& text, const char* field) {
  bool infinity = true;
  std::string rest = text;
  if (text.rfind("dir:", 0) == 0)
    rest = text.substr(4);
  else if (text.rfind("pos:", 0) == 0) {
    infinity = false;
    rest = text.substr(4);
  }
  const auto v = numbers(rest, 3, field);
  const shade::Vec3 p(v[0], v[1], v[2]);
  if (infinity && p.norm() == 0.0) refuse(field, "'" + text + "': a direction must be non-zero");
  return {infinity, p};
}

// The material definitions: the default one from --ambient ... --colour, and each --material
// NAME:key=value;key=value (keys ambient, diffuse, specular, shininess, highlight, colour;
// those not given take the default material's values). Text values: both variants parse them.

std::vector<MaterialText> material_texts(const ShadeRequest& o) {
  std::vector<MaterialText> out{{"default", o.ambient, o.diffuse, o.specular, o.highlight, o.colour, o.shininess}};
  for (const std::string& spec : o.materials) {
    const auto colon = spec.find(':');
    if (colon == std::string::npos || colon == 0)
      bad_material(spec,
                   "use NAME:key=value;key=value (ambient, diffuse, specular, "
                   "shininess, highlight, colour)");
    MaterialText m = out.front();
    m.name = spec.substr(0, colon);
    std::size_t start = colon + 1;
    while (start <= spec.size()) {
      const auto end = std::min(spec.find(';', start), spec.size());
      const std::string kv = spec.substr(start, end - start);
      start = end + 1;
      if (kv.empty()) continue;
      const auto eq = kv.find('=');
      const std::string key = eq == std::string::npos ? kv : kv.substr(0, eq),
                        value = eq == std::string::npos ? "" : kv.substr(eq + 1);
      if (value.empty()) bad_material(spec, "'" + key + "' needs a value (key=value)");
      if (key == "ambient")
        m.ambient = value;
      else if (key == "diffuse")
        m.diffuse = value;
      else if (key == "specular")
        m.specular = value;
      else if (key == "highlight")
        m.highlight = value;
      else if (key == "colour" || key == "color")
        m.colour = value;
      else if (key == "shininess") {
        const auto v = parse_finite_double(value);
        if (!v) bad_material(spec, "shininess must be a number");
        m.shininess = *v;
      } else
        bad_material(spec, "unknown key '" + key + "' (ambient, diffuse, specular, shininess, highlight, colour)");
    }
    auto same = std::find_if(out.begin(), out.end(), [&](const MaterialText& x) { return x.name == m.name; });
    if (same != out.begin() && same != out.end()) bad_material(spec, "material '" + m.name + "' is defined twice");
    if (same == out.begin())
      *same = m;
    else
      out.push_back(m);
  }
  return out;
}

shade::Highlight highlight_of(const std::string& text, const std::string& material) {
  return shade::highlight_names().parse(text, kShadeJob, material == "default" ? "highlight" : "material");
}

// Per vertex, the index of its material: --assign NAME:FIRST-LAST (0-based, inclusive) over the
// OBJ's usemtl names over the default.
std::vector<int> assign_materials(const ShadeRequest& o, const shade::ShadeMesh& mesh,
                                  const std::vector<MaterialText>& mats, std::vector<std::string>& ignored_usemtl) {
  auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < mats.size(); ++i)
      if (mats[i].name == name) return static_cast<int>(i);
    return -1;
  };
  std::vector<int> of(mesh.vertices.size(), 0);
  std::set<std::string> missing;
  for (std::size_t i = 0; i < of.size(); ++i) {
    const std::string& u = mesh.vertex_material[i];
    if (u.empty()) continue;
    const int k = index_of(u);
    if (k >= 0)
      of[i] = k;
    else
      missing.insert(u);
  }
  if (!missing.empty() && mats.size() > 1)
    throw InputError({o.vertices, 0, "usemtl"}, "material '" + *missing.begin() +
                                                    "' is used by the file but not defined: add `material` " +
                                                    *missing.begin() + ":...");
  ignored_usemtl.assign(missing.begin(), missing.end());
  for (const std::string& a : o.assign) {
    const auto colon = a.rfind(':');
    const auto dash = colon == std::string::npos ? std::string::npos : a.find('-', colon);
    const auto first =
        colon == std::string::npos ? std::nullopt : parse_finite_double(a.substr(colon + 1, dash - colon - 1));
    const auto last = dash == std::string::npos ? first : parse_finite_double(a.substr(dash + 1));
    if (!first || !last || *first < 0 || *last < *first || *first != std::floor(*first) || *last != std::floor(*last))
      bad_assign(a, "use NAME:FIRST-LAST (vertex indices from 0, inclusive)");
    const int k = index_of(a.substr(0, colon));
    if (k < 0) bad_assign(a, "no material '" + a.substr(0, colon) + "' (define it with `material`)");
    if (*last >= static_cast<double>(of.size()))
      bad_assign(a, "the mesh has " + std::to_string(of.size()) + " vertices");
    for (auto i = static_cast<std::size_t>(*first); i <= static_cast<std::size_t>(*last); ++i) of[i] = k;
  }
  return of;
}

// A number, a spectrum, or (for reflectances, with --upsample) a linear Rec. 709 RGB triple.
Spectrum param_spectrum(const std::string& text, const char* option, const std::string& upsample,
                        const std::string& space) {
  if (auto v = parse_finite_double(text)) return constant_spectrum(*v, {text, "", "1", option});
  if (text.find(',') != std::string::npos) {
    const auto v = numbers(text, 3, option);
    if (v[0] != v[1] || v[1] != v[2]) {
      if (upsample.empty())
        refuse(option, "'" + text +
                           "': the spectral variant takes a number or a spectrum, not an RGB triple (or give "
                           "`upsample` METHOD for material colours)");
      if (space != "lin_rec709") refuse("upsample", "upsampling takes linear Rec. 709 RGB; use `space` lin_rec709");
      return upsample_rgb({v[0], v[1], v[2]}, parse_upsample_method(upsample, "upsample"), option);
    }
    return constant_spectrum(v[0], {text, "", "1", option});
  }
  return spectrum_or_metal(text, option);
}

// SPEC or SPEC*scale
std::pair<Spectrum, double> emission(const std::string& text) {
  const auto star = text.rfind('*');
  double scale = 1.0;
  std::string name = text;
  if (star != std::string::npos) {
    auto s = parse_finite_double(text.substr(star + 1));
    if (!s || *s < 0.0) refuse("light", "'" + text + "': the scale after '*' must be a number >= 0");
    scale = *s;
    name = text.substr(0, star);
  }
  return {param_spectrum(name, "light"), scale};
}

// The a,b,c of 1/(a + b r + c r^2); the lecture's default is no attenuation (1, 0, 0).
light::Attenuation attenuation(const std::vector<std::string>& parts) {
  if (parts.size() < 4) return {1.0, 0.0, 0.0};
  const auto a = numbers(parts[3], 3, "light");
  return {a[0], a[1], a[2]};
}

// A light of the lecture: at infinity (`dir:`) or at a position (`pos:`), with its emission.
light::LightPtr make_light(const std::vector<std::string>& parts, light::Emission emission) {
  const auto [at_infinity, v] = place(parts[0] + ":" + parts[1], "light");
  if (at_infinity) return std::make_shared<light::DirectionalLight>(v, std::move(emission));
  return std::make_shared<light::PointLight>(v, std::move(emission), std::nullopt, attenuation(parts));
}

std::vector<std::string> split_colon(const std::string& spec) {
  std::vector<std::string> parts;
  std::size_t s = 0;
  while (true) {
    const auto c = spec.find(':', s);
    parts.push_back(spec.substr(s, c == std::string::npos ? std::string::npos : c - s));
    if (c == std::string::npos) break;
    s = c + 1;
  }
  return parts;
}

// An RGB-mode colour: r,g,b, a number (grey), or a spectrum or metal name taken as a
// reflectance through the RGB model (color/rgb_model.h) in linear Rec. 709.
shade::RGB3 colour_of(const std::string& text, const char* option, Report* note) {
  if (auto v = parse_finite_double(text)) return {*v, *v, *v};
  if (text.find(',') != std::string::npos) return rgb(text, option);
  const Spectrum sp = spectrum_or_metal(text, option);
  const Eigen::Vector3d c = rgb_model_reflectance(sp, RgbSpace::LinRec709);
  if (note) (*note)[option] = {{"spectrum", sp.name()}, {"source", sp.info().source}, {"rgb", {c[0], c[1], c[2]}}};
  return {c[0], c[1], c[2]};
}

Report rgb_json(const shade::RGB3& c) { return Report::array({c[0], c[1], c[2]}); }

}  // namespace spectrad::api::detail
