// Mitsuba 3 scenes: property values (docs/scene-import.md "Values"): numbers, points, transforms,
// spectra (rgb, spectrum, blackbody, files), textures and BSDFs, as spectrad JSON values.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <Eigen/Geometry>

#include "spectrad/io/text.h"
#include "spectrad/optics/metals.h"
#include "spectrad/scene/import/mitsuba_importer.h"

namespace spectrad::scene::mitsuba {

namespace {

// Mitsuba 3's named indices of refraction (include/mitsuba/render/ior.h: measurements at about
// 589 nm between 0 and 20 degrees C), constants as Mitsuba uses them.
struct NamedIor {
  const char* name;
  double ior;
};
constexpr NamedIor kIors[] = {
    {"vacuum", 1.0},      {"helium", 1.000036},        {"hydrogen", 1.000132},
    {"air", 1.000277},    {"carbon dioxide", 1.00045}, {"water", 1.3330},
    {"acetone", 1.36},    {"ethanol", 1.361},          {"carbon tetrachloride", 1.461},
    {"glycerol", 1.4729}, {"benzene", 1.501},          {"silicone oil", 1.52045},
    {"bromine", 1.661},   {"water ice", 1.31},         {"fused quartz", 1.458},
    {"pyrex", 1.470},     {"acrylic glass", 1.49},     {"polypropylene", 1.49},
    {"bk7", 1.5046},      {"sodium chloride", 1.544},  {"amber", 1.55},
    {"pet", 1.5750},      {"diamond", 2.419},
};

std::vector<double> numbers_in(const std::string& s) {
  std::string t = s;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::vector<double> out;
  std::string w;
  while (in >> w) {
    const auto v = parse_finite_double(w);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

}  // namespace

std::string Importer::attr(const Node& n, const char* name, const std::optional<std::string>& def) const {
  const pugi::xml_attribute a = n.attribute(name);
  if (!a) {
    if (def) return *def;
    bad(n, std::string("needs the attribute '") + name + "'");
  }
  std::string v = a.value();
  // $name: a <default> (or an undefined parameter: an error naming it).
  for (std::size_t i = v.find('$'); i != std::string::npos; i = v.find('$', i)) {
    std::size_t j = i + 1;
    while (j < v.size() && (std::isalnum(static_cast<unsigned char>(v[j])) || v[j] == '_')) ++j;
    const std::string key = v.substr(i + 1, j - i - 1);
    const auto it = defaults_.find(key);
    if (it == defaults_.end()) bad(n, "'$" + key + "' has no <default>");
    v.replace(i, j - i, it->second);
    i += it->second.size();
  }
  return v;
}

double Importer::number_of(const Node& n, const char* attr_name) const {
  const std::string s = attr(n, attr_name);
  const auto v = parse_finite_double(s);
  if (!v) bad(n, "'" + s + "' is not a finite number");
  return *v;
}

std::map<std::string, Node> Importer::properties(const Node& plugin, std::initializer_list<const char*> known) const {
  static const std::set<std::string> kValues = {"float", "integer",  "boolean",   "string",  "point", "vector",
                                                "rgb",   "spectrum", "transform", "texture", "ref"};
  std::map<std::string, Node> out;
  for (const Node& c : plugin.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string tag = c.name();
    std::string key;
    if (kValues.count(tag) && c.attribute("name"))
      key = c.attribute("name").value();
    else if (tag == "ref")
      key = "ref";
    else
      key = tag;  // a nested plugin: bsdf, emitter, film, sampler, rfilter
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      ignore(c, "a property spectrad's import does not map");
      continue;
    }
    if (out.count(key)) bad(c, "'" + key + "' is given twice");
    out[key] = c;
  }
  return out;
}

double Importer::number(const std::map<std::string, Node>& p, const char* name, double def) const {
  const auto it = p.find(name);
  if (it == p.end()) return def;
  const std::string tag = it->second.name();
  if (tag != "float" && tag != "integer") bad(it->second, "must be a float or an integer");
  return number_of(it->second);
}

bool Importer::boolean(const std::map<std::string, Node>& p, const char* name, bool def) const {
  const auto it = p.find(name);
  if (it == p.end()) return def;
  if (std::string(it->second.name()) != "boolean") bad(it->second, "must be a boolean");
  const std::string v = attr(it->second, "value");
  if (v != "true" && v != "false") bad(it->second, "must be true or false");
  return v == "true";
}

std::string Importer::text(const std::map<std::string, Node>& p, const char* name, const std::string& def) const {
  const auto it = p.find(name);
  if (it == p.end()) return def;
  if (std::string(it->second.name()) != "string") bad(it->second, "must be a string");
  return attr(it->second, "value");
}

Vec3 Importer::vector_attr(const Node& n, const char* name) const {
  const std::vector<double> v = numbers_in(attr(n, name));
  if (v.size() != 3) bad(n, std::string("'") + name + "' must be three numbers");
  return Vec3(v[0], v[1], v[2]);
}

Vec3 Importer::vector(const Node& n) const {
  if (n.attribute("value")) {
    const std::vector<double> v = numbers_in(attr(n, "value"));
    if (v.size() == 1) return Vec3::Constant(v[0]);
    if (v.size() != 3) bad(n, "must be three numbers");
    return Vec3(v[0], v[1], v[2]);
  }
  Vec3 out = Vec3::Zero();
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (n.attribute(names[k])) {
      const auto v = parse_finite_double(attr(n, names[k]));
      if (!v) bad(n, std::string("'") + names[k] + "' is not a finite number");
      out[k] = *v;
    }
  return out;
}

Mat4 Importer::transform(const Node& t) const {
  if (std::string(t.name()) != "transform") bad(t, "must be a <transform>");
  Mat4 m = Mat4::Identity();
  for (const Node& c : t.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string op = c.name();
    Mat4 s = Mat4::Identity();
    if (op == "translate") {
      s.topRightCorner<3, 1>() = vector(c);
    } else if (op == "scale") {
      Vec3 k = Vec3::Ones();
      if (c.attribute("value")) {
        k = vector(c);
      } else {
        const char* names[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i)
          if (c.attribute(names[i])) k[i] = number_of(c, names[i]);
      }
      if (k.prod() == 0.0) bad(c, "a scale by 0 flattens the object");
      s.diagonal().head<3>() = k;
    } else if (op == "rotate") {
      const Vec3 axis = vector(c);  // x, y, z or value="x, y, z"
      if (!(axis.norm() > 0.0)) bad(c, "the rotation axis is the zero vector");
      s.topLeftCorner<3, 3>() = import_detail::rotation(number_of(c, "angle"), axis);
    } else if (op == "matrix") {
      const std::vector<double> v = numbers_in(attr(c, "value"));
      if (v.size() == 16) {
        for (std::size_t r = 0; r < 4; ++r)
          for (std::size_t k = 0; k < 4; ++k) s(static_cast<int>(r), static_cast<int>(k)) = v[4 * r + k];  // row by row
      } else if (v.size() == 9) {
        for (std::size_t r = 0; r < 3; ++r)
          for (std::size_t k = 0; k < 3; ++k) s(static_cast<int>(r), static_cast<int>(k)) = v[3 * r + k];
      } else {
        bad(c, "a matrix is 16 (or 9) numbers, row by row");
      }
      if (s.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) skip(c, "a projective matrix (spectrad's transforms are affine)");
      if (!(std::abs(s.topLeftCorner<3, 3>().determinant()) > 0.0)) bad(c, "a singular matrix");
    } else if (op == "lookat") {
      const Vec3 o = vector_attr(c, "origin"), target = vector_attr(c, "target");
      const Vec3 up = c.attribute("up") ? vector_attr(c, "up") : Vec3(0, 1, 0);
      const Vec3 dir = target - o;
      if (!(dir.norm() > 0.0)) bad(c, "the origin and the target coincide");
      if (!(up.normalized().cross(dir.normalized()).norm() > 1e-9)) bad(c, "up is zero or parallel to the view");
      // Mitsuba 3 look_at: [left, up', dir, origin], left = normalize(up x dir), up' = dir x left.
      const Vec3 f = dir.normalized(), left = up.normalized().cross(f).normalized(), u = f.cross(left);
      s.block<3, 1>(0, 0) = left;
      s.block<3, 1>(0, 1) = u;
      s.block<3, 1>(0, 2) = f;
      s.block<3, 1>(0, 3) = o;
    } else {
      skip(c, "a transform step spectrad's import does not read (translate, scale, rotate, matrix, lookat)");
    }
    m = s * m;  // each step applies after the ones before it
  }
  return m;
}

std::string Importer::rel_file(const Node& n, const std::string& file) const {
  namespace fs = std::filesystem;
  const fs::path f(file);
  std::error_code ec;
  if (f.is_absolute()) {
    if (!fs::is_regular_file(f, ec)) bad(n, "no file '" + file + "'");
    return file;
  }
  if (fs::is_regular_file(fs::path(dir_) / f, ec)) return file;
  const Doc* d = doc_of(n);
  const fs::path beside = d ? fs::path(d->path).parent_path() / f : f;
  if (fs::is_regular_file(beside, ec)) return fs::relative(beside, dir_, ec).string();
  bad(n, "no file '" + (fs::path(dir_) / f).string() + "'");
}

json Importer::spectrum(const std::map<std::string, Node>& p, const char* name, Role role) const {
  const auto it = p.find(name);
  if (it == p.end()) return nullptr;
  const Node& n = it->second;
  const std::string tag = n.name();
  if (tag == "float") {
    const double v = number_of(n);
    if (role == Role::Albedo && !(v >= 0.0 && v <= 1.0)) bad(n, "a reflectance must be in [0, 1]");
    return v;
  }
  if (tag == "rgb") {
    std::vector<double> v = numbers_in(attr(n, "value"));
    if (v.size() == 1) v = {v[0], v[0], v[0]};
    if (v.size() != 3) bad(n, "must be three numbers (or one)");
    for (double x : v)
      if (!(x >= 0.0)) bad(n, "RGB values must be >= 0");
    if (role == Role::Albedo && *std::max_element(v.begin(), v.end()) > 1.0)
      bad(n, "an RGB reflectance must be in [0, 1]");
    if (role == Role::Unbounded) skip(n, "spectrad takes no RGB index of refraction");
    return json{{"rgb", v}};
  }
  if (tag == "texture" || tag == "ref") {
    if (role != Role::Albedo) skip(n, "a texture is read for reflectances only");
    if (tag == "texture") return texture(n);
    const std::string id = attr(n, "id");
    const auto t = ids_.find(id);
    if (t == ids_.end() || std::string(t->second.name()) != "texture") bad(n, "no texture with id '" + id + "'");
    return texture(t->second);
  }
  if (tag != "spectrum") bad(n, "is not a spectrum, rgb, float or texture");
  const std::string type = attr(n, "type", "");
  if (type == "blackbody") {
    if (role != Role::Emission) skip(n, "a blackbody is an emission, not a reflectance");
    const auto bp = properties(n, {"temperature"});
    const double t = number(bp, "temperature", 0.0);
    if (!(t > 0.0)) bad(n, "needs a temperature > 0 K");
    note(n, "Mitsuba's blackbody read as Planck's spectral radiance [W m^-2 sr^-1 nm^-1]");
    return json{{"blackbody_K", t}};
  }
  if (!type.empty()) skip(n, "the spectrum type '" + type + "' is not read (blackbody, values, a file)");
  if (n.attribute("filename")) return rel_file(n, attr(n, "filename"));
  const std::string v = attr(n, "value");
  if (v.find(':') == std::string::npos) {
    const auto c = parse_finite_double(v);
    if (!c) bad(n, "'" + v + "' is not a number nor wavelength:value pairs");
    if (role == Role::Albedo && !(*c >= 0.0 && *c <= 1.0)) bad(n, "a reflectance must be in [0, 1]");
    return role == Role::Emission ? json{{"constant", *c}} : json(*c);
  }
  json pairs = json::array();
  std::string item;
  std::istringstream in(v);
  while (std::getline(in, item, ',')) {
    const auto colon = item.find(':');
    const auto nm = parse_finite_double(text::trim(item.substr(0, colon)));
    const auto val =
        colon == std::string::npos ? std::nullopt : parse_finite_double(text::trim(item.substr(colon + 1)));
    if (!nm || !val) bad(n, "'" + text::trim(item) + "' is not wavelength:value");
    pairs.push_back(json::array({*nm, *val}));
  }
  return pairs;
}

json Importer::texture(const Node& t) const {
  const std::string type = attr(t, "type");
  const auto p = properties(t, {"filename", "filter_type", "wrap_mode", "raw", "to_uv", "color0", "color1", "format"});
  double su = 1, sv = 1, ou = 0, ov = 0;
  if (p.count("to_uv")) {
    const Mat4 m = transform(p.at("to_uv"));
    if (m(0, 1) != 0 || m(1, 0) != 0 || m(0, 2) != 0 || m(1, 2) != 0)
      skip(p.at("to_uv"), "a to_uv other than a scale and a translation is not supported");
    su = m(0, 0), sv = m(1, 1), ou = m(0, 3), ov = m(1, 3);
  }
  if (type == "bitmap") {
    json j{{"texture", rel_file(p.count("filename") ? p.at("filename") : t, text(p, "filename", ""))}};
    const std::string filter = text(p, "filter_type", "bilinear");
    if (filter != "bilinear" && filter != "nearest") bad(t, "filter_type must be bilinear or nearest");
    j["filter"] = filter;
    const std::string wrap = text(p, "wrap_mode", "repeat");
    if (wrap != "repeat" && wrap != "mirror" && wrap != "clamp") bad(t, "wrap_mode must be repeat, mirror or clamp");
    j["wrap"] = wrap;
    if (boolean(p, "raw", false)) j["space"] = "lin_rec709";
    // Mitsuba's texture space has v = 0 at the image's top row, spectrad's at the bottom, and the
    // shapes' (u, v) are read with v turned over: a lookup at Mitsuba's (s_u u + o_u, s_v v + o_v)
    // is spectrad's at (s_u u + o_u, s_v v + 1 - s_v - o_v).
    if (su != 1 || sv != 1) j["uv_scale"] = {su, sv};
    if (ou != 0 || 1 - sv - ov != 0) j["uv_offset"] = {ou, 1 - sv - ov};
    return j;
  }
  if (type == "checkerboard") {
    if (ou != 0 || ov != 0) skip(t, "a shifted checkerboard (to_uv translate) is not supported");
    json a = spectrum(p, "color0", Role::Albedo), b = spectrum(p, "color1", Role::Albedo);
    if (a.is_null()) a = 0.4;
    if (b.is_null()) b = 0.2;
    // Mitsuba: color0 where frac(u) and frac(v) are on the same side of 1/2: 2 x 2 checks per unit.
    // With v turned over, which colour starts depends on whether 2 s_v is odd.
    const double n = 2.0 * sv;
    if (n != std::round(n) || std::abs(n) > 1e6)
      skip(t, "a checkerboard whose v scale is not a multiple of 1/2 (up to 5e5) is not supported");
    const bool odd = static_cast<long>(std::abs(n)) % 2 == 1;
    return json{{"checkerboard", odd ? json::array({a, b}) : json::array({b, a})}, {"checks", {2.0 * su, n}}};
  }
  skip(t, "the texture '" + type + "' is not read (bitmap, checkerboard)");
}

json Importer::emission(const std::map<std::string, Node>& p, const char* name, const Node& at_node) const {
  json v = spectrum(p, name, Role::Emission);
  if (v.is_null()) bad(at_node, std::string("needs a ") + name);
  // Spectra are spectrad's radiometric unit (W m^-2 sr^-1 nm^-1, W sr^-1 nm^-1, W m^-2 nm^-1). An
  // RGB emission v has Mitsuba's normalised luminance Y(v) (its film divides by the integral of
  // y-bar): its radiance is the upsampled colour x the integral of y-bar, times K_m in cd m^-2.
  double k = number(p, "scale", 1.0);
  if (!(k > 0.0)) bad(p.at("scale"), "must be > 0");
  if (v.is_object() && v.contains("rgb")) k *= emission_scale_;
  if (!v.is_object()) v = json{{"spectrum", v}};
  if (k != 1.0) v["scale"] = k;
  return v;
}

std::string Importer::material(const Node& b) {
  if (!b) {
    const char* kDefault = "mitsuba-default-diffuse";
    if (!material_names_.count(kDefault)) {
      material_names_.insert(kDefault);
      doc_["materials"].push_back({{"name", kDefault}, {"type", "lambert"}, {"albedo", 0.5}});
    }
    return kDefault;
  }
  if (const auto it = materials_.find(b.internal_object()); it != materials_.end()) return it->second;
  const std::string type = attr(b, "type");
  std::string name = attr(b, "id", "");
  if (name.empty())
    name = type + "@" + std::filesystem::path(at(b).source).filename().string() + ":" + std::to_string(at(b).line);
  json m{{"name", name}};
  if (type == "twosided") {
    Node inner;
    int count = 0;
    for (const Node& c : b.children("bsdf")) {
      inner = c;
      ++count;
    }
    if (count != 1) skip(b, "a twosided BSDF with two different sides is not supported");
    note(b, "twosided: spectrad's opaque surfaces reflect on both sides");
    std::string inner_name = material(inner);
    materials_[b.internal_object()] = inner_name;
    return inner_name;
  }
  const auto metal_fresnel = [&](const std::map<std::string, Node>& p) -> json {
    const std::string metal = text(p, "material", p.count("eta") ? "" : "none");
    if (!metal.empty() && metal != "none") {
      if (!is_metal(metal)) skip(b, "spectrad has no data for Mitsuba's material '" + metal + "' (Ag, Al, Au, Cu)");
      note(b,
           "Mitsuba's '" + metal + "': spectrad's Rakic et al. 1998 Lorentz-Drude model, not Mitsuba's tabulated data");
      return json{{"type", "conductor"}, {"metal", metal}};
    }
    if (metal == "none") return json{{"type", "none"}};
    return json{
        {"type", "conductor"}, {"eta", spectrum(p, "eta", Role::Unbounded)}, {"k", spectrum(p, "k", Role::Unbounded)}};
  };
  if (type == "diffuse") {
    const auto p = properties(b, {"reflectance", "id"});
    const json r = spectrum(p, "reflectance", Role::Albedo);
    m["type"] = "lambert";
    m["albedo"] = r.is_null() ? json(0.5) : r;
  } else if (type == "conductor" || type == "roughconductor") {
    const auto p = properties(b, {"material", "eta", "k", "specular_reflectance", "distribution", "alpha", "alpha_u",
                                  "alpha_v", "sample_visible", "id"});
    if (p.count("specular_reflectance"))
      skip(p.at("specular_reflectance"), "a specular_reflectance factor is not supported");
    const json fresnel = metal_fresnel(p);
    const bool rough = type == "roughconductor";
    const std::string dist = rough ? text(p, "distribution", "beckmann") : "ggx";
    if (dist != "ggx" && dist != "beckmann") bad(b, "distribution must be beckmann or ggx");
    if (!rough && fresnel["type"] == "none") {
      m["type"] = "mirror";
    } else {
      m["type"] = dist;
      const double a = rough ? number(p, "alpha", 0.1) : 0.0;
      const double au = number(p, "alpha_u", a), av = number(p, "alpha_v", a);
      if (!(au >= 0.0 && av >= 0.0)) bad(b, "alpha must be >= 0");
      if (au == av) {
        m["alpha"] = au;
      } else {
        m["alpha_x"] = au;
        m["alpha_y"] = av;
        note(b, "alpha_u/alpha_v along spectrad's tangent frame, which may differ from Mitsuba's");
      }
      m["masking"] = "separable";  // Mitsuba 3's Smith G1(wi) G1(wo)
      m["fresnel"] = fresnel;
    }
  } else if (type == "dielectric") {
    const auto p = properties(b, {"int_ior", "ext_ior", "specular_reflectance", "specular_transmittance", "id"});
    for (const char* k : {"specular_reflectance", "specular_transmittance"})
      if (p.count(k)) skip(p.at(k), "a specular reflectance or transmittance factor is not supported");
    const auto ior = [&](const char* key, const char* def) -> double {
      const auto it = p.find(key);
      if (it != p.end() && std::string(it->second.name()) == "float") return number_of(it->second);
      const std::string v = text(p, key, def);
      for (const NamedIor& i : kIors)
        if (v == i.name) return i.ior;
      bad(it == p.end() ? b : it->second, "'" + v + "' is not one of Mitsuba's named indices");
    };
    m["type"] = "dielectric";
    m["eta"] = ior("int_ior", "bk7") / ior("ext_ior", "air");
  } else {
    static const std::map<std::string, std::string> kWhy = {
        {"roughdielectric", "a rough dielectric: spectrad's dielectric is smooth"},
        {"thindielectric", "a thin dielectric sheet has no spectrad model"},
        {"plastic", "a coated diffuse (plastic) has no spectrad model"},
        {"roughplastic", "a coated diffuse (plastic) has no spectrad model"},
        {"principled", "the principled BSDF has no spectrad model"}};
    const auto it = kWhy.find(type);
    skip(b, it != kWhy.end() ? it->second
                             : "the BSDF '" + type +
                                   "' is not supported (diffuse, conductor, roughconductor, dielectric, twosided)");
  }
  materials_[b.internal_object()] = name;
  out_.origins.emplace_back("materials[" + std::to_string(doc_["materials"].size()) + "]", at(b));
  material_names_.insert(name);
  if (import_detail::has_texture(m)) textured_.insert(name);
  doc_["materials"].push_back(m);
  return name;
}

}  // namespace spectrad::scene::mitsuba
