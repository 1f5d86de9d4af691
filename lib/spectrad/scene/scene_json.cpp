// The JSON scene reader (docs/scene-format.md). Every value is checked where it is read and
// an InputError names its JSON path; unknown keys are errors (a typo must not be ignored).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "spectrad/brdf/registry.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/io/mesh.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/scene/fluorescent.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::scene {

namespace {

using namespace json_values;  // NOLINT(google-build-using-namespace): the reader's own helpers

// ---- materials -----------------------------------------------------------------------------

brdf::DualParam dual(const ParamPair& p) { return {p.in(false), p.in(true)}; }

// The Fresnel object {"type": ..., "f0" | "eta" | "k" | "metal"} of a microfacet model.
brdf::FresnelArgs fresnel_args(const Context& c, const json& v, const std::string& path, Material& m) {
  Obj fo(v, path, c.source);
  brdf::FresnelArgs f;
  const std::string type = fo.str("type");
  const Entry<brdf::FresnelSpec::Kind>* kind = brdf::fresnel_kind_names().find(type);
  if (!kind) fo.fail(brdf::fresnel_kind_names().refusal(type), "type");
  f.type = kind->value;
  auto pair = [&](const char* key, bool index) {
    const ParamPair p = index ? index_param(c, fo.raw(key), fo.at(key)) : reflectance_param(c, fo.raw(key), fo.at(key));
    m.params.emplace_back(std::string("fresnel.") + key, p);
    return dual(p);
  };
  if (fo.has("f0")) f.f0 = pair("f0", false);
  if (fo.has("eta")) f.eta = pair("eta", true);
  if (fo.has("k")) f.k = pair("k", true);
  if (fo.has("metal")) f.metal = fo.str("metal");
  fo.done();
  return f;
}

// A material through the BRDF registry (brdf/registry.h): every parameter read once, the
// model built in both colour models from the same values.
// A fluorescent material (scene/fluorescent.h): its matrix from a built-in name, a CSV file or a
// pixel of a bispectral EXR, checked against the observer's range.
Material parse_fluorescent(const Context& c, Obj& o, std::string name) {
  const Observer& obs = observer(c.observer);
  const InputLocation where{c.source, 0, o.at("matrix")};
  const json& mv = o.raw("matrix");
  ReradiationTable t;
  if (mv.is_string()) {
    const std::string v = mv.get<std::string>();
    const auto builtin = builtin_bispectral_names();
    if (std::find(builtin.begin(), builtin.end(), v) != builtin.end()) {
      t = resolve_reradiation(v, where);
    } else {
      const std::string file = scene_file(c, v);
      c.read(file);
      t = resolve_reradiation(file, where);  // its own errors name the file, line and column
    }
  } else if (mv.is_object()) {
    Obj e(mv, o.at("matrix"), c.source);
    const std::string file = scene_file(c, e.str("exr"));
    const json& px = e.raw("pixel");
    if (!px.is_array() || px.size() != 2 || !px[0].is_number_integer() || !px[1].is_number_integer() ||
        px[0].get<long long>() < 0 || px[1].get<long long>() < 0 || px[0].get<long long>() > 1 << 30 ||
        px[1].get<long long>() > 1 << 30)
      e.fail("must be [x, y], two integers >= 0", "pixel");
    e.done();
    c.read(file);
    const texture::Image im = texture::read_image(file, {c.source, 0, e.at("exr")});
    t = bispectral_pixel(im, px[0].get<int>(), px[1].get<int>(), {c.source, 0, e.at("pixel")}, obs.min_nm(),
                         obs.max_nm());
  } else {
    o.fail("must be a built-in matrix's name, a CSV file, or {\"exr\": FILE, \"pixel\": [x, y]}", "matrix");
  }
  const std::string model = o.str("rgb_model", "matrix");
  if (model != "matrix" && model != "diagonal") o.fail("must be \"matrix\" or \"diagonal\"", "rgb_model");
  o.done();
  auto b = std::make_shared<const Bispectral>(std::move(t), where, obs.min_nm(), obs.max_nm());
  return fluorescent_material(std::move(name), std::move(b), model == "matrix", c.space, c.observer);
}

Material parse_material(const Context& c, const json& j, const std::string& path, int index) {
  Material m;
  Obj o(j, path, c.source);
  m.name = o.str("name", "material" + std::to_string(index));
  m.type = o.str("type");
  if (m.type == "fluorescent") return parse_fluorescent(c, o, m.name);
  const brdf::ModelSpec& spec =
      at_path(c, o.at("type"), [&]() -> const brdf::ModelSpec& { return brdf::model(m.type); });
  brdf::ModelArgs spectral(spec, false, c.space, c.observer), rgb(spec, true, c.space, c.observer);
  auto both = [&](const std::string& key, auto value) {
    at_path(c, o.at(key), [&] {
      spectral.set(key, value);
      rgb.set(key, value);
      return 0;
    });
  };
  for (const brdf::ParamSpec& p : spec.params) {
    const std::string& key = p.name;
    if (!o.has(key)) {
      if (p.kind == brdf::ParamKind::Colour && p.default_value) {
        ParamPair d;
        const double v = std::stod(*p.default_value);
        d.spectral = constant_spectrum(v);
        d.constant = v;
        d.rgb = Eigen::Vector3d::Constant(v);
        d.description = "constant " + *p.default_value + " (default)";
        m.params.emplace_back(key, d);
      }
      continue;
    }
    if (is_texture(o.raw(key)) && (p.kind == brdf::ParamKind::Colour || p.kind == brdf::ParamKind::Number)) {
      // A textured parameter: the template models take its value at the centre of texture space.
      const Vec2 centre(0.5, 0.5);
      if (p.kind == brdf::ParamKind::Colour) {
        texture::TexturePtr t = colour_texture(c, o.raw(key), o.at(key));
        if (t->max_value() > 1.0 + 1e-6)
          o.fail("a reflectance texture must stay <= 1 (it reaches " + std::to_string(t->max_value()) + ")", key);
        ParamPair q;
        q.spectral = t->spectral(centre, 0.0).spectrum();
        q.rgb = t->rgb(centre, 0.0);
        q.description = "texture " + t->description();
        m.params.emplace_back(key, q);
        both(key, brdf::DualParam{t->spectral(centre, 0.0), Param::rgb(q.rgb)});
        m.colour_textures.push_back({key, std::move(t)});
      } else {
        texture::ScalarTexturePtr t = number_texture(c, o.raw(key), o.at(key), p.min, p.max, p.min_exclusive);
        ParamPair q;
        q.description = "texture " + t->description();
        m.params.emplace_back(key, q);
        both(key, t->value(centre, 0.0));
        m.number_textures.push_back({key, std::move(t)});
      }
      continue;
    }
    switch (p.kind) {
      case brdf::ParamKind::Colour:
      case brdf::ParamKind::Index: {
        const ParamPair q = p.kind == brdf::ParamKind::Colour ? reflectance_param(c, o.raw(key), o.at(key))
                                                              : index_param(c, o.raw(key), o.at(key));
        m.params.emplace_back(key, q);
        both(key, dual(q));
        break;
      }
      case brdf::ParamKind::Number: both(key, o.num(key)); break;
      case brdf::ParamKind::Choice:
      case brdf::ParamKind::Metal: both(key, o.str(key)); break;
      case brdf::ParamKind::File: {
        const std::string file = scene_file(c, o.str(key));
        m.params.emplace_back(key,
                              ParamPair{constant_spectrum(0.0), Eigen::Vector3d::Zero(), std::nullopt, file, -1.0, {}});
        both(key, file);
        break;
      }
      case brdf::ParamKind::Fresnel: both(key, fresnel_args(c, o.raw(key), o.at(key), m)); break;
    }
  }
  o.done();  // every key read: anything else is not a parameter of the model
  const brdf::BuiltModel bs = at_path(c, path, [&] {
    spectral.check();
    return spec.make(spectral);
  });
  const brdf::BuiltModel br = at_path(c, path, [&] {
    rgb.check();
    return spec.make(rgb);
  });
  m.spectral = bs.outside;
  m.spectral_inside = bs.inside;
  m.dispersive = bs.dispersive;
  m.rgb = br.outside;
  m.rgb_inside = br.inside;
  if (m.textured()) {
    static std::atomic<std::uint64_t> serials{0};
    m.serial = ++serials;
    m.spec = &spec;
    m.args_spectral = std::make_shared<const brdf::ModelArgs>(spectral);
    m.args_rgb = std::make_shared<const brdf::ModelArgs>(rgb);
  }
  return m;
}

// ---- shapes ------------------------------------------------------------------------------

void parse_shape(const Context& c, const json& j, const std::string& path, Scene& s,
                 const std::vector<std::string>& material_names) {
  Obj o(j, path, c.source);
  const std::string type = o.str("type");
  Object obj;
  obj.name = o.str("name", type + std::to_string(s.objects.size()));
  const std::string mat = o.str("material", "");
  if (!mat.empty()) {
    const auto it = std::find(material_names.begin(), material_names.end(), mat);
    if (it == material_names.end()) o.fail("no material named '" + mat + "'", "material");
    obj.material = static_cast<int>(it - material_names.begin());
  }
  if (o.has("report_cells")) {  // the report's per_cell rows (scene::Object)
    const json& rc = o.raw("report_cells");
    if (rc.is_string()) {
      if (rc.get<std::string>() != "colorchecker")
        o.fail("must be [cols, rows] or \"colorchecker\" (6 x 4, the patches' names)", "report_cells");
      obj.cells_u = 6;
      obj.cells_v = 4;
      for (const Spectrum& p : colorchecker_spectra()) obj.cell_names.push_back(p.name());
    } else {
      if (!rc.is_array() || rc.size() != 2 || !rc[0].is_number_integer() || !rc[1].is_number_integer() ||
          rc[0].get<long>() < 1 || rc[1].get<long>() < 1 || rc[0].get<long>() > 64 || rc[1].get<long>() > 64)
        o.fail("must be [cols, rows], whole numbers in [1, 64], or \"colorchecker\"", "report_cells");
      obj.cells_u = rc[0].get<int>();
      obj.cells_v = rc[1].get<int>();
    }
    if (o.has("cell_names")) {
      const json& cn = o.raw("cell_names");
      if (!cn.is_array() || cn.size() != static_cast<std::size_t>(obj.cells_u) * static_cast<std::size_t>(obj.cells_v))
        o.fail("must name every cell (" + std::to_string(obj.cells_u * obj.cells_v) + " strings)", "cell_names");
      obj.cell_names.clear();
      for (const auto& n : cn) {
        if (!n.is_string()) o.fail("must be strings", "cell_names");
        obj.cell_names.push_back(n.get<std::string>());
      }
    }
  } else if (o.has("cell_names")) {
    o.fail("names the cells of report_cells, which is not given", "cell_names");
  }
  const std::size_t first = s.shapes.size();
  Shape sh;
  sh.material = obj.material;
  sh.object = static_cast<int>(s.objects.size());
  if (type == "sphere") {
    sh.kind = ShapeKind::Sphere;
    sh.p = o.vec3("center");
    sh.r = o.positive("radius");
    s.shapes.push_back(sh);
  } else if (type == "quad") {
    sh.kind = ShapeKind::Quad;
    sh.p = o.vec3("corner");
    sh.u = o.vec3("edge_u");
    sh.v = o.vec3("edge_v");
    if (!(sh.u.cross(sh.v).norm() > 0.0)) o.fail("edges must not be parallel or zero", "edge_v");
    s.shapes.push_back(sh);
  } else if (type == "disk") {
    sh.kind = ShapeKind::Disk;
    sh.p = o.vec3("center");
    sh.n = o.unit("normal");
    sh.r = o.positive("radius");
    s.shapes.push_back(sh);
  } else if (type == "plane") {
    sh.kind = ShapeKind::Plane;
    sh.p = o.vec3("point");
    sh.n = o.unit("normal");
    s.shapes.push_back(sh);
  } else if (type == "mesh") {
    const io::Mesh mesh = o.has("file") ? io::read_mesh(scene_file(c, o.str("file"))) : inline_mesh(o);
    const bool normals = !mesh.normals.empty() && o.boolean("smooth", true);
    if (!o.has("smooth")) o.mark("smooth");
    const bool face_forward = o.boolean("face_forward", false);
    MeshPlacement place = mesh_placement(o);
    if (face_forward && !mesh.normals.empty()) place.flip = false;  // the normals decide
    for (auto tri : mesh.triangles) {
      // The front follows the placed object (a mirroring placement reverses the winding);
      // flip_normals turns it; face_forward puts it on its vertex normals' side (pbrt-v4's rule).
      // (In object space: a mirroring placement reverses every winding's orientation.)
      bool swap = place.mirrors != place.flip;
      if (face_forward && !mesh.normals.empty()) {
        const Vec3 ns = mesh.normals[tri[0]] + mesh.normals[tri[1]] + mesh.normals[tri[2]];
        const Vec3 ng =
            (mesh.positions[tri[1]] - mesh.positions[tri[0]]).cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        swap = place.mirrors != ((place.flip ? -1.0 : 1.0) * ng.dot(ns) < 0.0);
      }
      if (swap) std::swap(tri[1], tri[2]);
      const Vec3 a = place.point(mesh.positions[tri[0]]), b = place.point(mesh.positions[tri[1]]),
                 d = place.point(mesh.positions[tri[2]]);
      Shape tr = geometry::make_triangle(a, b, d);  // the mesh's vertices exactly (watertight)
      tr.material = sh.material;
      tr.emitter = sh.emitter;
      tr.object = sh.object;
      if (!(tr.u.cross(tr.v).norm() > 0.0)) continue;  // degenerate triangles hold no area
      if (normals) {
        tr.has_vertex_normals = true;
        tr.n0 = place.normal(mesh.normals[tri[0]]);
        tr.n1 = place.normal(mesh.normals[tri[1]]);
        tr.n2 = place.normal(mesh.normals[tri[2]]);
        if (!tr.n0.allFinite() || !tr.n1.allFinite() || !tr.n2.allFinite()) tr.has_vertex_normals = false;
      }
      if (!mesh.uvs.empty()) {
        tr.has_uv = true;
        tr.uv0 = mesh.uvs[tri[0]];
        tr.uv1 = mesh.uvs[tri[1]];
        tr.uv2 = mesh.uvs[tri[2]];
      }
      s.shapes.push_back(tr);
    }
    if (s.shapes.size() == first)
      o.fail("the mesh has no triangle with non-zero area", o.has("file") ? "file" : "indices");
  } else {
    o.fail("unknown shape type '" + type + "' (sphere, quad, disk, plane, mesh)", "type");
  }
  if (o.has("emission")) {
    if (type == "plane") o.fail("an infinite plane cannot emit (use an environment light)", "emission");
    AreaLight al;
    al.name = obj.name;
    al.two_sided = o.boolean("two_sided", false);
    for (std::size_t i = first; i < s.shapes.size(); ++i) {
      al.shapes.push_back(static_cast<int>(i));
      al.area += s.shapes[i].area();
    }
    EmissionGeometry g{EmitterGeometry::Area, 0.0, al.area * (al.two_sided ? 2.0 : 1.0)};
    if (is_texture(o.raw("emission")))
      al.texture = emission_texture(c, o.raw("emission"), o.at("emission"), al.radiance);
    else
      al.radiance = emission_param(c, o.raw("emission"), o.at("emission"), g);
    obj.light = static_cast<int>(s.area_lights.size());
    for (std::size_t i = first; i < s.shapes.size(); ++i) s.shapes[i].emitter = obj.light;
    s.area_lights.push_back(std::move(al));
  } else {
    o.mark("two_sided");
  }
  if (obj.material < 0 && obj.light < 0) o.fail("a shape needs a material, an emission, or both", "material");
  o.done();
  s.objects.push_back(obj);
}

Light parse_light(const Context& c, const json& j, const std::string& path, int index) {
  Obj o(j, path, c.source);
  const std::string type = o.str("type");
  Light l;
  l.name = o.str("name", type + std::to_string(index));
  const Entry<const LightType*>* kind = light_type_names().find(type);
  if (!kind) o.fail(light_type_names().refusal(type) + " (area lights are shapes with \"emission\")", "type");
  l.type = kind->value;
  const EmissionGeometry g = l.type->read(o, l);
  const std::string key = l.type->emission_key;
  if (is_texture(o.raw(key))) {
    if (!l.type->environment)
      o.fail(
          "only an environment's radiance may be a texture (an environment map); area lights take "
          "emission textures on their shapes",
          key);
    l.map = emission_texture(c, o.raw(key), o.at(key), l.emission, true);
    // The sampling weights: each texel cell's luminance at its centre, the RGB model's Y.
    const auto [w, h] = l.map->size();
    const Eigen::RowVector3d y_row = rgb_to_native_xyz_matrix(c.space).row(1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        l.map_weights.push_back(std::max(0.0, y_row.dot(l.map->rgb(Vec2((x + 0.5) / w, 1.0 - (y + 0.5) / h), 0.0))));
  } else {
    l.emission = emission_param(c, o.raw(key), o.at(key), g);
  }
  o.done();
  return l;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source, const std::string& base_dir,
                  const SceneOverrides& overrides) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte offset; turn it into a line number.
    const std::size_t off = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(off), '\n'));
    std::string msg = e.what();
    const auto colon = msg.find("syntax error");
    throw InputError({source, line, "json"}, colon == std::string::npos ? msg : msg.substr(colon));
  } catch (const json::out_of_range& e) {
    // A number too large for a double (406, "number overflow parsing '1e999'") carries no
    // offset: the line is that of the number's first occurrence in the text.
    const std::string msg = e.what();
    const auto q0 = msg.find('\'');
    const auto q1 = q0 == std::string::npos ? q0 : msg.find('\'', q0 + 1);
    int line = 1;
    if (q1 != std::string::npos) {
      const auto at = text.find(std::string_view(msg).substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string_view::npos)
        line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    }
    const auto what = msg.find("number overflow");
    throw InputError({source, line, "json"}, what == std::string::npos ? msg : msg.substr(what));
  }
  Scene s;
  s.source = source;
  Context c{source, base_dir};
  c.files_read = &s.files;
  Obj top(root, "", source);
  top.mark("description");
  if (top.has("description") && !root.at("description").is_string()) top.fail("must be a string", "description");
  if (top.has("spectrad_scene")) {
    if (top.integer("spectrad_scene", 1, 1, 1) != 1) top.fail("unsupported version", "spectrad_scene");
  }
  std::string white_name;
  if (overrides.extrapolate) c.files = *overrides.extrapolate;
  c.images = overrides.images.get();
  if (top.has("color")) {
    Obj col(top.raw("color"), "color", source);
    if (col.has("extrapolate")) {
      const Extrapolation e = parse_file_extrapolation(col.str("extrapolate"), col.at("extrapolate"));
      if (!overrides.extrapolate) c.files = e;
    }
    if (col.has("space")) c.space = parse_rgb_space(col.str("space"), col.at("space"));
    if (col.has("observer")) c.observer = parse_observer(col.str("observer"), col.at("observer"));
    if (col.has("upsampling")) c.upsampling = parse_upsample_method(col.str("upsampling"), col.at("upsampling"));
    white_name = col.str("reference_white", "");
    if (!white_name.empty()) s.reference_white = named_spectrum(c, white_name, col.at("reference_white"));
    if (col.has("white_Y")) s.white_Y = col.positive("white_Y");
    col.done();
  }
  if (overrides.space) c.space = *overrides.space;
  if (overrides.observer) c.observer = *overrides.observer;
  if (overrides.upsampling) c.upsampling = *overrides.upsampling;
  s.space = c.space;
  s.observer = c.observer;
  s.upsampling = c.upsampling;
  if (top.has("camera")) {
    Obj cam(top.raw("camera"), "camera", source);
    s.camera.eye = cam.vec3("eye");
    s.camera.look_at = cam.vec3("look_at");
    s.camera.up = cam.unit("up", Vec3::UnitZ());
    s.camera.fov_deg = cam.num("fov_deg", 40.0);
    if (!(s.camera.fov_deg > 0.0 && s.camera.fov_deg < 180.0)) cam.fail("must be in (0, 180)", "fov_deg");
    s.camera.width = cam.integer("width", 320, 1, 16384);
    s.camera.height = cam.integer("height", 240, 1, 16384);
    const std::string hand = cam.str("handedness", "right");
    if (hand != "right" && hand != "left") cam.fail("must be \"right\" or \"left\"", "handedness");
    s.camera.left_handed = hand == "left";
    if (static_cast<long>(s.camera.width) * s.camera.height > scene::kMaxPixels)
      cam.fail("more than 16 Mpixel (4096 x 4096)", "width");
    const Vec3 fwd = s.camera.look_at - s.camera.eye;
    if (!(fwd.norm() > 0.0)) cam.fail("must differ from eye", "look_at");
    if (!(fwd.normalized().cross(s.camera.up).norm() > 1e-9))
      cam.fail("must not be parallel to the view direction", "up");
    cam.done();
  } else {
    top.fail("is required", "camera");
  }
  if (top.has("render")) {
    Obj r(top.raw("render"), "render", source);
    s.defaults.spp = r.integer("spp", s.defaults.spp, 1, 1 << 20);
    s.defaults.bounces = r.integer("bounces", s.defaults.bounces, 0, 1000);
    s.defaults.wavelengths = r.integer("wavelengths", s.defaults.wavelengths, 1, 1000);
    s.defaults.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 2147483647));
    if (r.has("target_noise")) s.defaults.target_noise = r.positive("target_noise");
    s.defaults.max_spp = r.integer("max_spp", s.defaults.max_spp, 16, 1 << 20);
    if (r.has("time_limit_s")) s.defaults.time_limit_s = r.non_negative("time_limit_s");
    r.done();
  }
  std::vector<std::string> names;
  if (top.has("materials")) {
    const json& ms = top.raw("materials");
    if (!ms.is_array()) top.fail("must be an array", "materials");
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const std::string p = "materials[" + std::to_string(i) + "]";
      s.materials.push_back(parse_material(c, ms[i], p, static_cast<int>(i)));
      if (std::find(names.begin(), names.end(), s.materials.back().name) != names.end())
        throw InputError({source, 0, p + ".name"}, "duplicate material name '" + s.materials.back().name + "'");
      names.push_back(s.materials.back().name);
    }
  }
  {
    const json& sh = top.raw("shapes");
    if (!sh.is_array()) top.fail("must be an array", "shapes");
    for (std::size_t i = 0; i < sh.size(); ++i) parse_shape(c, sh[i], "shapes[" + std::to_string(i) + "]", s, names);
  }
  if (top.has("lights")) {
    const json& ls = top.raw("lights");
    if (!ls.is_array()) top.fail("must be an array", "lights");
    for (std::size_t i = 0; i < ls.size(); ++i)
      s.lights.push_back(parse_light(c, ls[i], "lights[" + std::to_string(i) + "]", static_cast<int>(i)));
  }
  top.done();
  if (s.lights.empty() && s.area_lights.empty())
    top.fail("the scene has no light (lights[] or a shape with emission)", "lights");
  if (white_name.empty()) {
    s.reference_white =
        !s.lights.empty() ? s.lights.front().emission.spectral : s.area_lights.front().radiance.spectral;
  }
  finish_fluorescent(s);
  s.finalize();
  return s;
}

Scene load_scene(const std::string& path, const SceneOverrides& overrides) {
  if (is_imported_scene(path)) {
    const ImportedScene im = import_scene(path, overrides.lenient);
    Scene s;
    try {
      s = parse_scene(im.json_text, path, im.base_dir, overrides);
    } catch (const InputError& e) {
      throw imported_error(im, e);
    }
    s.files.insert(s.files.begin(), im.files.begin(), im.files.end());
    s.imported = im.report;
    return s;
  }
  const std::string text = read_text_file(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text, path, dir.empty() ? "." : dir, overrides);
}

}  // namespace spectrad::scene
