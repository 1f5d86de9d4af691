// pbrt-v4 scenes: parameter values (docs/scene-import.md "Values"): numbers, points, spectra
// (RGB, blackbody, named, inline, files), textures and materials, as spectrad JSON values.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "spectrad/color/color_space.h"
#include "spectrad/optics/metals.h"
#include "spectrad/scene/import/pbrt_importer.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::scene::pbrt {

namespace {

const Param* typed(const Importer& im, const Directive& d, const char* name, std::initializer_list<const char*> types) {
  const Param* p = d.param(name);
  if (!p) return nullptr;
  if (std::none_of(types.begin(), types.end(), [&](const char* t) { return p->type == t; })) {
    std::string list;
    for (const char* t : types) list += (list.empty() ? "" : ", ") + std::string(t);
    im.bad(d, name, "is \"" + p->type + "\"; expected " + list);
  }
  return p;
}

RgbSpace space_of(const std::string& pbrt_space) {
  if (pbrt_space == "rec2020") return RgbSpace::LinRec2020;
  if (pbrt_space == "dci-p3") return RgbSpace::LinP3D65;
  return RgbSpace::LinRec709;
}

// pbrt-v4's named spectra (util/spectrum.cpp) that spectrad has: the CIE illuminants of its
// catalogue, "glass-BK7" as Schott's N-BK7 Sellmeier fit. Metals are the conductor's business.
std::optional<std::string> catalogue_name(const std::string& pbrt_name) {
  const std::string prefix = "stdillum-";
  if (pbrt_name.rfind(prefix, 0) == 0) {
    const std::string n = pbrt_name.substr(prefix.size());
    const std::vector<std::string> names = builtin_spectrum_names();
    if (std::find(names.begin(), names.end(), n) != names.end()) return n;
  }
  return std::nullopt;
}

}  // namespace

double Importer::number(const Directive& d, const char* name, double def) const {
  const Param* p = typed(*this, d, name, {"float", "integer"});
  if (!p) return def;
  if (p->numbers.size() != 1) bad(d, name, "must be one number");
  if (!std::isfinite(p->numbers[0])) bad(d, name, "must be finite");
  return p->numbers[0];
}

bool Importer::boolean(const Directive& d, const char* name, bool def) const {
  const Param* p = typed(*this, d, name, {"bool"});
  if (!p) return def;
  if (p->bools.size() != 1) bad(d, name, "must be one true or false");
  return p->bools[0];
}

std::string Importer::text(const Directive& d, const char* name, const std::string& def) const {
  const Param* p = typed(*this, d, name, {"string"});
  if (!p) return def;
  if (p->strings.size() != 1) bad(d, name, "must be one string");
  return p->strings[0];
}

Vec3 Importer::point(const Directive& d, const char* name, const Vec3& def) const {
  const Param* p = typed(*this, d, name, {"point3", "point", "vector3", "vector", "normal", "normal3"});
  if (!p) return def;
  if (p->numbers.size() != 3) bad(d, name, "must be three numbers");
  return Vec3(p->numbers[0], p->numbers[1], p->numbers[2]);
}

std::vector<double> Importer::numbers(const Directive& d, const char* name, const char* type, std::size_t group) const {
  const std::string t = type;
  const Param* p = t == "point3"   ? typed(*this, d, name, {"point3", "point"})
                   : t == "normal" ? typed(*this, d, name, {"normal", "normal3"})
                   : t == "point2" ? typed(*this, d, name, {"point2", "float"})
                                   : typed(*this, d, name, {type});
  if (!p) return {};
  if (p->numbers.empty() || p->numbers.size() % group != 0)
    bad(d, name, "must hold " + std::to_string(group) + " numbers per item");
  for (double v : p->numbers)
    if (!std::isfinite(v)) bad(d, name, "must be finite numbers");
  return p->numbers;
}

std::string Importer::rel_file(const Directive& d, const char* param, const std::string& file) const {
  namespace fs = std::filesystem;
  // pbrt-v4 resolves file names against the main scene file's folder; a name that only exists
  // beside an included file is taken from there.
  const fs::path f(file);
  std::error_code ec;
  if (f.is_absolute()) {
    if (!fs::is_regular_file(f, ec)) bad(d, param, "no file '" + file + "'");
    return file;
  }
  if (fs::is_regular_file(fs::path(dir_) / f, ec)) return file;
  const fs::path beside = fs::path(d.file).parent_path() / f;
  if (fs::is_regular_file(beside, ec)) return fs::relative(beside, dir_, ec).string();
  bad(d, param, "no file '" + (fs::path(dir_) / f).string() + "'");
}

json Importer::spectrum(const Directive& d, const char* name, Role role) const {
  const Param* p = typed(*this, d, name, {"rgb", "color", "spectrum", "blackbody", "float", "texture"});
  if (!p) return nullptr;
  const std::string& t = p->type;
  if (t == "texture") {
    if (role != Role::Albedo || p->strings.size() != 1) bad(d, name, "takes no texture here");
    return texture_value(d, p->strings[0], false);
  }
  if (t == "float") {
    if (p->numbers.size() != 1) bad(d, name, "must be one number");
    if (role == Role::Albedo && !(p->numbers[0] >= 0.0 && p->numbers[0] <= 1.0)) bad(d, name, "must be in [0, 1]");
    return p->numbers[0];
  }
  if (t == "rgb" || t == "color") {
    if (p->numbers.size() != 3) bad(d, name, "must be three numbers");
    for (double v : p->numbers)
      if (!(v >= 0.0) || !std::isfinite(v)) bad(d, name, "RGB values must be finite and >= 0");
    if (role == Role::Albedo && *std::max_element(p->numbers.begin(), p->numbers.end()) > 1.0)
      bad(d, name, "an RGB reflectance must be in [0, 1] (pbrt-v4 refuses it too)");
    if (role == Role::Unbounded) skip(d, std::string(name) + ": spectrad takes no RGB index of refraction");
    return json{{"rgb", p->numbers}};
  }
  if (t == "blackbody") {
    if (p->numbers.size() != 1 || !(p->numbers[0] > 0.0)) bad(d, name, "must be one temperature > 0 K");
    if (role != Role::Illuminant) skip(d, std::string(name) + ": a blackbody is an emission, not a reflectance");
    return json{{"blackbody_K", p->numbers[0]}};
  }
  // "spectrum": inline wavelength-value pairs, a named spectrum, or a file.
  if (!p->numbers.empty()) {
    if (p->numbers.size() % 2 != 0 || p->numbers.size() < 4)
      bad(d, name, "inline spectra are wavelength, value pairs (at least two)");
    json pairs = json::array();
    for (std::size_t i = 0; i < p->numbers.size(); i += 2) pairs.push_back({p->numbers[i], p->numbers[i + 1]});
    return pairs;
  }
  if (p->strings.size() != 1) bad(d, name, "must be one spectrum name or file, or wavelength-value pairs");
  const std::string& s = p->strings[0];
  if (const auto n = catalogue_name(s)) return *n;
  if (s == "glass-BK7") {
    note(d, "glass-BK7", "Schott N-BK7 from spectrad's Sellmeier catalogue (pbrt-v4 tabulates the same glass)");
    return "N-BK7";
  }
  if (s.rfind("metal-", 0) == 0 || s.rfind("glass-", 0) == 0 || s.rfind("stdillum-", 0) == 0 ||
      s.rfind("illum-", 0) == 0 || s.rfind("canon_", 0) == 0 || s.rfind("nikon_", 0) == 0 || s.rfind("sony_", 0) == 0)
    skip(d, std::string(name) + ": spectrad has no data for pbrt's named spectrum '" + s + "'");
  return rel_file(d, name, s);  // a file: the scene reader reads it, its errors naming this directive
}

json Importer::float_value(const Directive& d, const char* name, double def) const {
  const Param* p = typed(*this, d, name, {"float", "texture"});
  if (!p) return def;
  if (p->type == "texture") {
    if (p->strings.size() != 1) bad(d, name, "must name one texture");
    return texture_value(d, p->strings[0], true);
  }
  return number(d, name, def);
}

json Importer::light_spectrum(const Directive& d, const char* name, const std::string& key, double total) const {
  if (!(total > 0.0)) skip(d, "the light emits nothing (scale or power 0)");
  const Param* p = d.param(name);
  json e;
  if (!p) {
    // pbrt-v4: the colour space's illuminant (D65 for srgb, rec2020 and dci-p3).
    e = json{{"spectrum", "D65"}};
  } else {
    json v = spectrum(d, name, Role::Illuminant);
    if (v.is_object() && v.contains("rgb")) {
      // pbrt-v4 normalises an RGB light by its illuminant alone (SpectrumToPhotometric of an
      // RGBIlluminantSpectrum), so the light's luminance is total x the RGB's relative luminance.
      const Eigen::Vector3d rgb(v["rgb"][0].get<double>(), v["rgb"][1].get<double>(), v["rgb"][2].get<double>());
      const double rel = import_detail::relative_luminance(rgb, space_of(color_space_));
      if (!(rel > 0.0)) skip(d, "the light emits nothing (RGB 0)");
      total *= rel;
      e = v;
    } else if (v.is_object()) {
      e = v;  // {"blackbody_K": T}
    } else {
      e = json{{"spectrum", v}};
    }
  }
  e[key] = total;
  return e;
}

json Importer::texture_value(const Directive& at, const std::string& name, bool is_float) const {
  const auto& table = is_float ? float_textures_ : spectrum_textures_;
  const auto it = table.find(name);
  if (it == table.end())
    bad(at, "", "no " + std::string(is_float ? "float" : "spectrum") + " texture named '" + name + "'");
  const Directive& d = *it->second;
  const std::string& cls = d.strings[2];
  if (text(d, "mapping", "uv") != "uv") skip(d, "only the uv texture mapping is read");
  const double us = number(d, "uscale", 1), vs = number(d, "vscale", 1), ud = number(d, "udelta", 0),
               vd = number(d, "vdelta", 0);
  if (cls == "imagemap") {
    only(d, {"filename", "wrap", "filter", "encoding", "scale", "invert", "mapping", "uscale", "vscale", "udelta",
             "vdelta", "maxanisotropy"});
    const std::string file = text(d, "filename", "");
    if (file.empty()) bad(d, "filename", "is required");
    if (number(d, "scale", 1) != 1) skip(d, "a scaled image texture (scale) is not supported");
    if (boolean(d, "invert", false)) skip(d, "an inverted image texture (invert) is not supported");
    json t{{"texture", rel_file(d, "filename", file)}};
    static const std::map<std::string, std::string> kWrap = {
        {"repeat", "repeat"}, {"black", "black"}, {"clamp", "clamp"}};
    const std::string wrap = text(d, "wrap", "repeat");
    if (!kWrap.count(wrap)) skip(d, "the wrap mode '" + wrap + "' is not supported");
    t["wrap"] = kWrap.at(wrap);
    const std::string filter = text(d, "filter", "bilinear");
    if (filter == "point")
      t["filter"] = "nearest";
    else if (filter == "bilinear" || filter == "trilinear")
      t["filter"] = filter;
    else if (filter == "ewa") {
      t["filter"] = "trilinear";
      note(d, "imagemap filter \"ewa\"", "spectrad's trilinear MIP map (isotropic) instead of EWA");
    } else
      skip(d, "the filter '" + filter + "' is not supported");
    if (const Param* e = d.param("encoding")) {
      const std::string enc = text(d, "encoding", "");
      if (enc == "sRGB")
        t[is_float ? "encoding" : "space"] = "srgb";
      else if (enc == "linear")
        t[is_float ? "encoding" : "space"] = is_float ? "linear" : "lin_rec709";
      else
        skip(d, "the encoding '" + enc + "' is not supported (sRGB, linear)");
      (void)e;
    }
    if (us != 1 || vs != 1) t["uv_scale"] = {us, vs};
    if (ud != 0 || vd != 0) t["uv_offset"] = {ud, vd};
    return t;
  }
  if (cls == "checkerboard") {
    only(d, {"tex1", "tex2", "dimension", "mapping", "uscale", "vscale", "udelta", "vdelta"});
    if (is_float) skip(d, "a float checkerboard is not supported (spectrad's checkerboard is of two colours)");
    if (number(d, "dimension", 2) != 2) skip(d, "only the 2D checkerboard is read");
    if (ud != 0 || vd != 0) skip(d, "a shifted checkerboard (udelta, vdelta) is not supported");
    for (const char* k : {"tex1", "tex2"})
      if (d.param(k) && d.param(k)->type == "texture")
        skip(d, std::string(k) + ": a checkerboard of textures is not supported");
    json a = spectrum(d, "tex1", Role::Albedo), b = spectrum(d, "tex2", Role::Albedo);
    if (a.is_null()) a = 1.0;
    if (b.is_null()) b = 0.0;
    return json{{"checkerboard", {a, b}}, {"checks", {us, vs}}};
  }
  if (cls == "constant" || cls == "scale") {
    only(d, {"value", "tex", "scale", "mapping", "uscale", "vscale", "udelta", "vdelta"});
    const char* key = cls == "constant" ? "value" : "tex";
    if (d.param(key) && d.param(key)->type == "texture") skip(d, "a scaled texture is not supported");
    if (d.param("scale") && d.param("scale")->type == "texture") skip(d, "a texture as scale is not supported");
    json v = is_float ? json(number(d, key, 1.0)) : spectrum(d, key, Role::Albedo);
    if (v.is_null()) v = 1.0;
    const double k = cls == "scale" ? number(d, "scale", 1.0) : 1.0;
    if (k == 1.0) return v;
    if (v.is_number()) return v.get<double>() * k;
    if (v.is_object()) {
      v["scale"] = k;
      return v;
    }
    return json{{"spectrum", v}, {"scale", k}};
  }
  skip(d, "the texture class '" + cls + "' is not supported (imagemap, checkerboard, scale, constant)");
}

// ---- materials --------------------------------------------------------------------------------

std::string Importer::material_for(const State& s) {
  if (s.material.empty()) {
    static const char* kDefault = "pbrt-default-diffuse";
    if (!json_material_names_.count(kDefault)) {
      json_material_names_.insert(kDefault);
      doc_["materials"].push_back({{"name", kDefault}, {"type", "lambert"}, {"albedo", 0.5}});
    }
    return kDefault;
  }
  MaterialDef& m = materials_.at(s.material);
  if (!m.json_name) {
    const std::string name = s.material[0] == '@' ? "Material@" + std::filesystem::path(m.d->file).filename().string() +
                                                        ":" + std::to_string(m.d->line)
                                                  : s.material;
    try {
      m.json_name = make_material(*m.d, m.type, name);
    } catch (const import_detail::SkipItem&) {
      // Lenient: the material was listed as skipped; its shapes take pbrt's default diffuse.
      m.json_name = material_for(State{});
      out_.report.skipped.back().reason += "; its shapes get the default diffuse (reflectance 0.5)";
    }
  }
  return *m.json_name;
}

std::string Importer::make_material(const Directive& d, const std::string& type, const std::string& name) {
  if (type == "interface") return "";
  json m{{"name", name}};
  for (const char* k : {"displacement", "normalmap"})
    if (d.param(k)) ignore(d, k, "bump and normal mapping are not supported");
  const auto alpha = [&](bool conductor) {
    const bool remap = boolean(d, "remaproughness", true);
    json r = float_value(d, "roughness", 0.0);
    json u = d.param("uroughness") ? float_value(d, "uroughness", 0.0) : r;
    json v = d.param("vroughness") ? float_value(d, "vroughness", 0.0) : r;
    const auto to_alpha = [&](const json& x) -> json {
      if (!x.is_number()) {
        if (remap) skip(d, "a roughness texture with remaproughness true (alpha = sqrt(roughness)) is not supported");
        return x;
      }
      const double a = x.get<double>();
      if (!(a >= 0.0)) bad(d, "roughness", "must be >= 0");
      // pbrt-v4 TrowbridgeReitzDistribution::RoughnessToAlpha: alpha = sqrt(roughness).
      return remap ? std::sqrt(a) : a;
    };
    u = to_alpha(u);
    v = to_alpha(v);
    if (!conductor) {
      if (!(u.is_number() && v.is_number() && u.get<double>() == 0.0 && v.get<double>() == 0.0))
        skip(d, "a rough dielectric is not supported (spectrad's dielectric is smooth)");
      return;
    }
    if (u == v) {
      m["alpha"] = u;
    } else {
      m["alpha_x"] = u;
      m["alpha_y"] = v;
      note(d, label(d) + " uroughness/vroughness",
           "anisotropy along spectrad's tangent frame, which may differ from pbrt's dp/du");
    }
  };
  if (type == "diffuse") {
    only(d, {"type", "reflectance", "displacement", "normalmap"});
    m["type"] = "lambert";
    const json r = spectrum(d, "reflectance", Role::Albedo);
    m["albedo"] = r.is_null() ? json(0.5) : r;
  } else if (type == "conductor") {
    only(d, {"type", "eta", "k", "reflectance", "roughness", "uroughness", "vroughness", "remaproughness",
             "displacement", "normalmap"});
    if (d.param("reflectance")) skip(d, "a conductor given by reflectance is not supported (give eta and k)");
    m["type"] = "conductor";
    const Param* pe = d.param("eta");
    const Param* pk = d.param("k");
    const auto metal_of = [](const Param* p, const char* part) -> std::optional<std::string> {
      if (!p || p->type != "spectrum" || p->strings.size() != 1) return std::nullopt;
      const std::string& s = p->strings[0];
      const std::string tail = std::string("-") + part;
      if (s.rfind("metal-", 0) != 0 || s.size() <= 6 + tail.size() || s.substr(s.size() - tail.size()) != tail)
        return std::nullopt;
      return s.substr(6, s.size() - 6 - tail.size());
    };
    const auto me = pe ? metal_of(pe, "eta") : std::optional<std::string>("Cu");
    const auto mk = pk ? metal_of(pk, "k") : std::optional<std::string>("Cu");
    if (me || mk) {
      if (!me || !mk || *me != *mk) skip(d, "eta and k must name the same pbrt metal, or both be spectra");
      if (!is_metal(*me)) skip(d, "spectrad has no data for pbrt's metal '" + *me + "' (Ag, Al, Au, Cu)");
      m["metal"] = *me;
      note(d, "metal-" + *me + "-eta/k",
           "spectrad's " + *me + " (Rakic et al. 1998 Lorentz-Drude model), not pbrt-v4's tabulated data" +
               (pe ? "" : "; pbrt's default conductor is copper"));
    } else {
      m["eta"] = spectrum(d, "eta", Role::Unbounded);
      m["k"] = spectrum(d, "k", Role::Unbounded);
    }
    alpha(true);
  } else if (type == "dielectric") {
    only(d, {"type", "eta", "roughness", "uroughness", "vroughness", "remaproughness", "displacement", "normalmap"});
    m["type"] = "dielectric";
    const json e = spectrum(d, "eta", Role::Unbounded);
    m["eta"] = e.is_null() ? json(1.5) : e;
    alpha(false);
  } else {
    skip(d, "the material '" + type +
                "' is not supported (diffuse, conductor, dielectric and interface are read; see "
                "docs/scene-import.md)");
  }
  out_.origins.emplace_back("materials[" + std::to_string(doc_["materials"].size()) + "]",
                            InputLocation{d.file, d.line, label(d)});
  json_material_names_.insert(name);
  if (import_detail::has_texture(m)) textured_.insert(name);
  doc_["materials"].push_back(m);
  return name;
}

}  // namespace spectrad::scene::pbrt
