// Mitsuba 3 scenes (docs/scene-import.md): the walk over the XML (pugixml) with its <default>s and
// <include>s, and the mapping of the sensor, transforms, shapes and emitters onto a spectrad JSON
// scene. Names and defaults are Mitsuba 3's plugin reference's.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>

#include "spectrad/color/observer.h"
#include "spectrad/io/text.h"
#include "spectrad/scene/import/mitsuba_importer.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad::scene::mitsuba {

namespace {
using import_detail::apply_point;
using import_detail::is_identity;
using import_detail::row_major;
using import_detail::similarity_scale;
using import_detail::vec;
constexpr int kMaxIncludeDepth = 32;
}  // namespace

Importer::Importer(const std::string& path, bool lenient) : path_(path), report_(out_, lenient) {
  dir_ = import_detail::begin_import(out_, path, "mitsuba3");
}

const Importer::Doc* Importer::doc_of(const Node& n) const {
  const Node root = n.root();
  for (const auto& d : docs_)
    if (root == static_cast<const Node&>(d->xml)) return d.get();
  return nullptr;
}

InputLocation Importer::at(const Node& n, const std::string& item) const {
  const Doc* d = doc_of(n);
  if (d == nullptr) return {path_, 0, item.empty() ? label(n) : item};
  const auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, n.offset_debug()));
  const auto end = d->text.begin() + static_cast<long>(std::min(off, d->text.size()));
  const int line = 1 + static_cast<int>(std::count(d->text.begin(), end, '\n'));
  return {d->path, line, item.empty() ? label(n) : item};
}

std::string Importer::label(const Node& n) {
  std::string s = n.name();
  if (const auto t = n.attribute("type")) s += " \"" + std::string(t.value()) + "\"";
  if (const auto nm = n.attribute("name")) s += " \"" + std::string(nm.value()) + "\"";
  return s;
}

// ---- the walk -------------------------------------------------------------------------------

void Importer::scene_children(const Node& scene) {
  for (const Node& c : scene.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string tag = c.name();
    try {
      if (tag == "default") {
        const std::string name = attr(c, "name");
        if (!defaults_.count(name)) defaults_[name] = attr(c, "value");  // the first one holds
      } else if (tag == "include") {
        const Doc* here = doc_of(c);
        const std::filesystem::path given(attr(c, "filename"));
        const std::filesystem::path file =
            given.is_absolute() ? given : std::filesystem::path(here->path).parent_path() / given;
        for (const auto& d : docs_)
          if (d->path == file.string()) bad(c, "'" + file.string() + "' includes itself");
        if (docs_.size() > std::size_t{kMaxIncludeDepth} * 4) bad(c, "more than 128 included files");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec)) bad(c, "no file '" + file.string() + "'");
        auto d = std::make_unique<Doc>();
        d->path = file.string();
        d->text = read_text_file(d->path);
        const pugi::xml_parse_result r = d->xml.load_buffer(d->text.data(), d->text.size());
        if (!r) {
          const int line = 1 + static_cast<int>(std::count(
                                   d->text.begin(), d->text.begin() + std::min<long>(r.offset, d->text.size()), '\n'));
          throw InputError({d->path, line, "xml"}, r.description());
        }
        const Node root = d->xml.document_element();
        docs_.push_back(std::move(d));
        if (std::string(root.name()) != "scene") bad(root, "an included file holds a <scene>");
        scene_children(root);
      } else if (tag == "integrator") {
        integrator(c);
      } else if (tag == "sensor") {
        sensor(c);
      } else if (tag == "bsdf" || tag == "texture") {
        const std::string id = attr(c, "id", "");
        if (id.empty()) {
          note(c, "a top-level " + tag + " without an id is never used");
        } else {
          ids_[id] = c;
        }
      } else if (tag == "shape") {
        shape(c);
      } else if (tag == "emitter") {
        emitter(c);
      } else if (tag == "medium" || tag == "phase" || tag == "volume") {
        skip(c, "participating media are not supported");
      } else {
        skip(c, "not supported by spectrad's import");
      }
    } catch (const import_detail::SkipItem&) {
      // recorded by skip()
    }
  }
}

void Importer::integrator(const Node& n) {
  const std::string type = attr(n, "type");
  static const std::set<std::string> kPaths = {"path",       "volpath", "volpathmis", "prb",
                                               "prbvolpath", "direct",  "ptracer"};
  if (!kPaths.count(type)) skip(n, "spectrad renders the path-traced image; this integrator computes something else");
  const auto p =
      properties(n, {"max_depth", "rr_depth", "hide_emitters", "samples_per_pass", "emitter_samples", "bsdf_samples"});
  if (boolean(p, "hide_emitters", false)) ignore(p.at("hide_emitters"), "emitters are always visible in spectrad");
  if (type == "direct") {
    doc_["render"]["bounces"] = 0;
    return;
  }
  const double depth = number(p, "max_depth", -1.0);
  if (depth == -1.0) {
    note(n, "max_depth -1 (unbounded): spectrad renders its render.bounces (default 4)");
  } else if (depth < 2 || depth > 1001 || depth != std::floor(depth)) {
    skip(n, "max_depth must be -1 or a whole number >= 2 (1 shows emitters only, which spectrad does not render)");
  } else {
    doc_["render"]["bounces"] = static_cast<int>(depth) - 2;  // Mitsuba counts the camera segment
  }
  note(n, "spectrad's path tracer (same expectation); Mitsuba's max_depth N is bounces N - 2");
}

// ---- the sensor ---------------------------------------------------------------------------

void Importer::sensor(const Node& n) {
  if (have_camera_) skip(n, "a second sensor (spectrad renders one camera)");
  if (attr(n, "type") != "perspective") skip(n, "only the perspective sensor is read (spectrad's camera is a pinhole)");
  const auto p = properties(n, {"fov", "fov_axis", "to_world", "near_clip", "far_clip", "focus_distance", "film",
                                "sampler", "principal_point_offset_x", "principal_point_offset_y", "srf"});
  int w = 768, h = 576;
  if (p.count("film")) {
    const Node f = p.at("film");
    const std::string ft = attr(f, "type");
    if (ft != "hdrfilm" && ft != "specfilm") skip(f, "only hdrfilm and specfilm are read");
    const auto fp =
        properties(f, {"width", "height", "rfilter", "file_format", "pixel_format", "component_format", "banner",
                       "sample_border", "compensate", "crop_offset_x", "crop_offset_y", "crop_width", "crop_height"});
    const auto fw = import_detail::whole_in(number(fp, "width", 768), 1, 16384);
    const auto fh = import_detail::whole_in(number(fp, "height", 576), 1, 16384);
    if (!fw || !fh) bad(f, "width and height must be whole numbers in [1, 16384]");
    w = *fw;
    h = *fh;
    for (const char* k : {"crop_offset_x", "crop_offset_y", "crop_width", "crop_height"})
      if (fp.count(k)) ignore(fp.at(k), "crop windows are not supported");
    if (fp.count("rfilter")) note(fp.at("rfilter"), "spectrad averages over each pixel's square (a box filter)");
  }
  if (p.count("sampler")) {
    const auto sp = properties(p.at("sampler"), {"sample_count", "seed", "scramble_seed", "jitter"});
    // (The scene reader checks the ranges.)
    if (sp.count("sample_count")) doc_["render"]["spp"] = number(sp, "sample_count", 4);
    if (sp.count("seed")) doc_["render"]["seed"] = number(sp, "seed", 0);
    note(p.at("sampler"), "spectrad's own sampler (Owen-scrambled Sobol'); sample_count is the spp");
  }
  if (!p.count("fov")) skip(n, "spectrad reads the sensor's fov (a focal_length is not read)");
  const double fov = number(p, "fov", 0.0);
  if (!(fov > 0.0 && fov < 180.0)) bad(p.at("fov"), "must be in (0, 180) degrees");
  for (const char* k : {"principal_point_offset_x", "principal_point_offset_y"})
    if (number(p, k, 0.0) != 0.0) ignore(p.at(k), "an off-centre principal point is not supported");
  // The axis fov spans (Mitsuba 3: x by default); spectrad's fov_deg is vertical.
  std::string axis = text(p, "fov_axis", "x");
  if (axis == "smaller") axis = w < h ? "x" : "y";
  if (axis == "larger") axis = w > h ? "x" : "y";
  const double t = std::tan(0.5 * fov * constants::kDegree);
  double fov_v = fov;
  if (axis == "x") {
    if (w != h) fov_v = 2.0 * std::atan(t * h / w) / constants::kDegree;
  } else if (axis == "diagonal") {
    fov_v = 2.0 * std::atan(t * h / std::hypot(w, h)) / constants::kDegree;
  } else if (axis != "y") {
    bad(p.at("fov_axis"), "must be x, y, diagonal, smaller or larger");
  }
  json cam = json::object();
  // A to_world of one <lookat> is written as given (exact); else the matrix's frame. Mitsuba's
  // camera looks along +z with +x to the image's left (its sample space mirrors x): right-handed.
  const Node tw = p.count("to_world") ? p.at("to_world") : Node();
  const Node only = tw ? tw.first_child() : Node();
  if (only && std::string(only.name()) == "lookat" && !only.next_sibling()) {
    cam["eye"] = vec(vector_attr(only, "origin"));
    cam["look_at"] = vec(vector_attr(only, "target"));
    cam["up"] = vec(only.attribute("up") ? vector_attr(only, "up") : Vec3(0, 1, 0));
  } else {
    const Mat4 c = tw ? transform(tw) : Mat4::Identity();
    const Eigen::Matrix3d l = c.topLeftCorner<3, 3>();
    const Vec3 f = l.col(2), up = l.col(1), right = -l.col(0);
    const std::optional<double> k = similarity_scale(l);
    if (!k || std::abs(*k - 1.0) > 1e-9)
      skip(n, "the sensor's to_world must be a rotation and a translation (Mitsuba 3 refuses scales too)");
    cam["eye"] = vec(c.topRightCorner<3, 1>());
    cam["look_at"] = vec(c.topRightCorner<3, 1>() + f);
    cam["up"] = vec(up);
    if (right.dot(f.cross(up)) < 0.0) cam["handedness"] = "left";
  }
  cam["fov_deg"] = fov_v;
  cam["width"] = w;
  cam["height"] = h;
  doc_["camera"] = cam;
  have_camera_ = true;
  out_.origins.emplace_back("camera", at(n));
}

// ---- shapes ---------------------------------------------------------------------------------

void Importer::shape(const Node& n) {
  const std::string type = attr(n, "type");
  static const std::set<std::string> kShapes = {"sphere", "disk", "rectangle", "cube", "obj", "ply"};
  if (!kShapes.count(type)) skip(n, "spectrad's import reads sphere, rectangle, disk, cube, obj and ply shapes");
  const Node* bsdf = nullptr;
  Node emitter_node;
  auto p = properties(n, {"to_world", "flip_normals", "center", "radius", "filename", "face_normals", "flip_tex_coords",
                          "bsdf", "emitter", "ref", "id"});
  if (p.count("bsdf")) bsdf = &p.at("bsdf");
  if (p.count("ref")) {
    const std::string id = attr(p.at("ref"), "id");
    if (!ids_.count(id)) bad(p.at("ref"), "no bsdf with id '" + id + "' (declare it before the shape)");
    if (std::string(ids_.at(id).name()) != "bsdf") bad(p.at("ref"), "'" + id + "' is not a bsdf");
    bsdf = &ids_.at(id);
  }
  if (p.count("emitter")) {
    emitter_node = p.at("emitter");
    if (attr(emitter_node, "type") != "area") skip(emitter_node, "a shape's emitter is an area emitter");
  }
  const Mat4 m = p.count("to_world") ? transform(p.at("to_world")) : Mat4::Identity();
  const Eigen::Matrix3d l = m.topLeftCorner<3, 3>();
  const bool mirrors = l.determinant() < 0.0, flip = boolean(p, "flip_normals", false);
  std::string mat;
  try {
    mat = bsdf ? material(*bsdf) : material(Node());
  } catch (const import_detail::SkipItem&) {
    // Lenient: the BSDF was listed as skipped; the shape takes Mitsuba's default diffuse.
    mat = material(Node());
    out_.report.skipped.back().reason += "; its shape gets the default diffuse (reflectance 0.5)";
  }
  const bool textured = textured_.count(mat) != 0;
  const bool emits = static_cast<bool>(emitter_node);
  json sh = json::object();
  sh["name"] = type + "@" + std::filesystem::path(at(n).source).filename().string() + ":" + std::to_string(at(n).line);
  const auto rigid = [&](const char* what) {
    const auto [k, why] = import_detail::placed_scale(l, textured, what, "Mitsuba's");
    if (!why.empty()) skip(n, why);
    return k;
  };
  const auto mesh = [&](const std::vector<double>& pos, const std::vector<double>& idx, const std::vector<double>& uv) {
    sh["type"] = "mesh";
    sh["positions"] = pos;
    sh["indices"] = idx;
    if (!uv.empty()) sh["uv"] = uv;
    if (!is_identity(m)) sh["transform"] = row_major(m);
    if (flip) sh["flip_normals"] = true;  // the front follows the placed object, as Mitsuba's normal
  };
  if (type == "sphere") {
    const double k = rigid("sphere");
    if (emits && (flip != mirrors)) skip(n, "a sphere emitting inwards (flip_normals) is not supported");
    const Vec3 c = p.count("center") ? vector(p.at("center")) : Vec3::Zero();
    const double r = number(p, "radius", 1.0);
    if (!(r > 0.0)) bad(p.at("radius"), "must be > 0");
    sh["type"] = "sphere";
    sh["center"] = vec(apply_point(m, c));
    sh["radius"] = r * k;
  } else if (type == "disk") {
    const double k = rigid("disk");
    if (textured) skip(n, "a textured disk: spectrad's (u, v) on a disk differ from Mitsuba's");
    Vec3 nrm = l.inverse().transpose() * Vec3::UnitZ();
    if (flip) nrm = -nrm;
    sh["type"] = "disk";
    sh["center"] = vec(m.topRightCorner<3, 1>());
    sh["normal"] = vec(nrm);
    sh["radius"] = k;
  } else if (type == "rectangle") {
    // [-1, 1]^2 at z = 0, normal +z, (u, v) = ((x + 1) / 2, (y + 1) / 2) with v = 0 the image's top
    // row; spectrad's v = 0 is the bottom: v is turned over per vertex (mitsuba_values.cpp turns
    // the textures' v the same way).
    if (!textured && !mirrors && !flip) {
      sh["type"] = "quad";
      sh["corner"] = vec(apply_point(m, Vec3(-1, -1, 0)));
      sh["edge_u"] = vec(l * Vec3(2, 0, 0));
      sh["edge_v"] = vec(l * Vec3(0, 2, 0));
    } else {
      mesh({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, {0, 1, 2, 0, 2, 3}, {0, 1, 1, 1, 1, 0, 0, 0});
    }
  } else if (type == "cube") {
    if (textured) skip(n, "a textured cube: its faces' (u, v) are not mapped");
    mesh({-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1},
         {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5},
         {});
  } else if (type == "obj" || type == "ply") {
    const std::string file = text(p, "filename", "");
    if (file.empty()) bad(n, "a mesh needs a filename");
    sh["type"] = "mesh";
    sh["file"] = rel_file(p.at("filename"), file);
    if (!is_identity(m)) sh["transform"] = row_major(m);
    // Mitsuba computes a face's normal from its placed vertices: a mirroring to_world turns it,
    // where spectrad's transform keeps the object's front; flip_normals restores Mitsuba's.
    if (flip != mirrors) sh["flip_normals"] = true;
    if (boolean(p, "face_normals", false)) sh["smooth"] = false;
    const bool flip_uv = boolean(p, "flip_tex_coords", type == "obj");
    if (textured && (type == "ply" || !flip_uv))
      skip(n,
           "a textured mesh whose (u, v) Mitsuba reads with v = 0 at the image's top (ply, or obj with "
           "flip_tex_coords false): spectrad's texture space has v = 0 at the bottom");
  } else {
    skip(n, "spectrad's import reads sphere, rectangle, disk, cube, obj and ply shapes");
  }
  if (!mat.empty()) sh["material"] = mat;
  if (emits) {
    const auto ep = properties(emitter_node, {"radiance"});
    if (!ep.count("radiance")) bad(emitter_node, "an area emitter needs a radiance");
    sh["emission"] = emission(ep, "radiance", emitter_node);
  }
  out_.origins.emplace_back("shapes[" + std::to_string(doc_["shapes"].size()) + "]", at(n));
  doc_["shapes"].push_back(sh);
}

// ---- emitters -------------------------------------------------------------------------------

void Importer::emitter(const Node& n) {
  const std::string type = attr(n, "type");
  if (type != "envmap" && type != "point" && type != "spot" && type != "directional" && type != "constant")
    skip(n, "spectrad's import reads point, spot, directional and constant emitters (and area emitters)");
  json li = json::object();
  const auto p = properties(n, {"to_world", "position", "direction", "intensity", "irradiance", "radiance",
                                "cutoff_angle", "beam_width", "scale", "filename", "filter_type", "mis_compensation"});
  const Mat4 m = p.count("to_world") ? transform(p.at("to_world")) : Mat4::Identity();
  const Eigen::Matrix3d l = m.topLeftCorner<3, 3>();
  if (type == "point") {
    li["type"] = "point";
    li["position"] = vec(p.count("position") ? vector(p.at("position")) : Vec3(m.topRightCorner<3, 1>()));
    if (!p.count("intensity")) bad(n, "a point emitter needs an intensity");
    li["intensity"] = emission(p, "intensity", n);
  } else if (type == "spot") {
    const double cutoff = number(p, "cutoff_angle", 20.0), beam = number(p, "beam_width", 0.75 * cutoff);
    if (beam < cutoff)
      skip(n,
           "Mitsuba's spot falls off linearly in cos theta from beam_width to cutoff_angle; spectrad's spot "
           "(pbrt-v4's smoothstep) does not: only beam_width = cutoff_angle (a hard edge) maps");
    li["type"] = "spot";
    li["position"] = vec(m.topRightCorner<3, 1>());
    li["direction"] = vec(l * Vec3::UnitZ());
    li["cone_deg"] = cutoff;
    li["falloff_deg"] = 0.0;
    if (!p.count("intensity")) bad(n, "a spot emitter needs an intensity");
    li["intensity"] = emission(p, "intensity", n);
  } else if (type == "directional") {
    li["type"] = "directional";
    li["direction"] = vec(p.count("direction") ? vector(p.at("direction")) : Vec3(l * Vec3::UnitZ()));
    if (!p.count("irradiance")) bad(n, "a directional emitter needs an irradiance");
    li["irradiance"] = emission(p, "irradiance", n);
  } else if (type == "envmap") {
    // Mitsuba 3's envmap: a latitude-longitude image whose pole (its top row) is the local +y, with
    // u = atan2(x, -z) / 2 pi (envmap.cpp); spectrad's map has +z at the top and u = atan2(y, x) /
    // 2 pi. In spectrad's map coordinates (x, y, z) = (-v_z, v_x, v_y) of Mitsuba's local v: the
    // frame P to_world^-1 (P has determinant -1: the two maps' u run opposite ways).
    const std::optional<double> k = similarity_scale(l);
    if (!k || std::abs(*k - 1.0) > 1e-9) skip(n, "an envmap's to_world must be a rotation");
    Eigen::Matrix3d pm;
    pm << 0, 0, -1, 1, 0, 0, 0, 1, 0;
    const Eigen::Matrix3d f = pm * l.transpose();
    const std::string file = text(p, "filename", "");
    if (file.empty()) bad(n, "an envmap needs a filename");
    json tex{{"texture", rel_file(p.at("filename"), file)}, {"filter", text(p, "filter_type", "bilinear")}};
    if (tex["filter"] != "bilinear" && tex["filter"] != "nearest")
      bad(p.at("filter_type"), "must be bilinear or nearest");
    const double s = number(p, "scale", 1.0);
    if (!(s > 0.0)) bad(p.at("scale"), "must be > 0");
    tex["scale"] = s * emission_scale_;  // RGB texels in Mitsuba's normalised luminance (emission())
    li["type"] = "environment";
    li["radiance"] = tex;
    li["frame"] = json::array({f(0, 0), f(0, 1), f(0, 2), f(1, 0), f(1, 1), f(1, 2), f(2, 0), f(2, 1), f(2, 2)});
    note(n, "Mitsuba's latitude-longitude map in spectrad's orientation (the light's frame)");
  } else {  // constant
    li["type"] = "environment";
    if (!p.count("radiance")) bad(n, "a constant emitter needs a radiance");
    li["radiance"] = emission(p, "radiance", n);
  }
  li["name"] = type + "@" + std::filesystem::path(at(n).source).filename().string() + ":" + std::to_string(at(n).line);
  out_.origins.emplace_back("lights[" + std::to_string(doc_["lights"].size()) + "]", at(n));
  doc_["lights"].push_back(li);
}

// ---- the whole ------------------------------------------------------------------------------

ImportedScene Importer::run(const std::string* text) {
  // An RGB emission's unit (mitsuba_values.cpp): K_m x the integral of the CIE 1931 y-bar.
  const Observer& obs = observer(ObserverId::Cie1931_2);
  emission_scale_ = constants::kKm * integrate(obs.y, obs.min_nm(), obs.max_nm());
  auto d = std::make_unique<Doc>();
  d->path = path_;
  d->text = text ? *text : read_text_file(path_);
  const pugi::xml_parse_result r = d->xml.load_buffer(d->text.data(), d->text.size());
  if (!r) {
    const long off = std::min<long>(r.offset, static_cast<long>(d->text.size()));
    const int line = 1 + static_cast<int>(std::count(d->text.begin(), d->text.begin() + off, '\n'));
    throw InputError({path_, line, "xml"}, r.description());
  }
  const Node root = d->xml.document_element();
  docs_.push_back(std::move(d));
  if (!root || std::string(root.name()) != "scene")
    throw InputError({path_, 1, "scene"}, "a Mitsuba scene is a <scene>");
  const std::string version = attr(root, "version", "");
  if (version.empty() || version[0] < '2' || version[0] > '9' || (version.size() > 1 && version[1] != '.'))
    bad(root, "version '" + version + "': spectrad reads Mitsuba 2 and 3 scenes (version=\"3.0.0\")");
  doc_["spectrad_scene"] = 1;
  doc_["description"] = "imported from " + std::filesystem::path(path_).filename().string() + " (Mitsuba 3)";
  doc_["materials"] = json::array();
  doc_["shapes"] = json::array();
  doc_["lights"] = json::array();
  scene_children(root);
  if (!have_camera_) throw InputError({path_, 0, "sensor"}, "the scene has no perspective sensor");
  if (doc_["lights"].empty()) doc_.erase("lights");
  if (doc_["materials"].empty()) doc_.erase("materials");
  out_.json_text = doc_.dump(2);
  for (std::size_t i = 1; i < docs_.size(); ++i) out_.files.push_back(docs_[i]->path);
  return out_;
}

ImportedScene import(const std::string& path, bool lenient) { return Importer(path, lenient).run(); }
ImportedScene import_text(const std::string& text, const std::string& path, bool lenient) {
  return Importer(path, lenient).run(&text);
}

}  // namespace spectrad::scene::mitsuba
