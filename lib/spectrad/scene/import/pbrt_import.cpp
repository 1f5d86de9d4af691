// pbrt-v4 scenes (docs/scene-import.md): the walk over the directives (pbrt_parser.h) keeping
// pbrt's graphics state, and the mapping of cameras, transforms, shapes and lights onto a spectrad
// JSON scene. Units and defaults are pbrt-v4's (pbrt.org's file-format reference; lights.cpp).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "spectrad/numeric/constants.h"
#include "spectrad/scene/import/pbrt_importer.h"

namespace spectrad::scene::pbrt {

using import_detail::apply_point;
using import_detail::is_identity;
using import_detail::row_major;
using import_detail::similarity_scale;
using import_detail::vec;
constexpr double kPi = constants::kPi;

Importer::Importer(const std::string& path, bool lenient) : path_(path), report_(out_, lenient) {
  dir_ = import_detail::begin_import(out_, path, "pbrt-v4");
}

std::string Importer::label(const Directive& d) {
  return d.strings.empty() ? d.name : d.name + " \"" + d.strings.front() + "\"";
}

void Importer::skip(const Directive& d, const std::string& reason) const {
  report_.skip({d.file, d.line, label(d)}, reason);
}

void Importer::ignore(const Directive& d, const std::string& param, const std::string& reason) const {
  report_.ignore({d.file, d.line, label(d) + " " + param}, reason);
}

void Importer::note(const Directive& d, const std::string& what, const std::string& text) const {
  report_.note({d.file, d.line, what}, text);
}

void Importer::bad(const Directive& d, const std::string& param, const std::string& reason) const {
  throw InputError({d.file, d.line, label(d) + (param.empty() ? "" : " " + param)}, reason);
}

void Importer::only(const Directive& d, std::initializer_list<const char*> known) const {
  for (const Param& p : d.params)
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return p.name == k; }))
      ignore(d, "\"" + p.type + " " + p.name + "\"", "a parameter spectrad's import does not map");
}

// ---- the walk -------------------------------------------------------------------------------

void Importer::directive(const Directive& d) {
  const std::string& n = d.name;
  const auto need_world = [&](bool world) {
    if (in_world_ != world) bad(d, "", world ? "belongs after WorldBegin" : "belongs before WorldBegin");
  };
  Mat4& ctm = state_.ctm;
  // A LookAt on the identity (or on pbrt's Scale -1 1 1 idiom) is kept as written, for the
  // camera, while nothing else changes the CTM.
  const bool was_lookat_candidate = n == "LookAt" && (is_identity(ctm) || lookat_mirror_pending_);
  if (n == "Translate" || n == "Scale" || n == "Rotate" || n == "LookAt" || n == "Transform" ||
      n == "ConcatTransform" || n == "Identity" || n == "CoordSysTransform") {
    Mat4 m = Mat4::Identity();
    const std::vector<double>& a = d.numbers;
    if (n == "Translate") {
      m.topRightCorner<3, 1>() = Vec3(a[0], a[1], a[2]);
    } else if (n == "Scale") {
      m.diagonal().head<3>() = Vec3(a[0], a[1], a[2]);
      if (a[0] * a[1] * a[2] == 0.0) bad(d, "", "a scale by 0 flattens everything after it");
    } else if (n == "Rotate") {
      const Vec3 axis(a[1], a[2], a[3]);
      if (!(axis.norm() > 0.0)) bad(d, "", "the rotation axis is the zero vector");
      m.topLeftCorner<3, 3>() = import_detail::rotation(a[0], axis);  // pbrt-v4 Rotate
    } else if (n == "LookAt") {
      const Vec3 eye(a[0], a[1], a[2]), look(a[3], a[4], a[5]), up(a[6], a[7], a[8]);
      const Vec3 dir = look - eye;
      if (!(dir.norm() > 0.0)) bad(d, "", "the eye and the look-at point coincide");
      if (!(up.norm() > 0.0) || !(up.normalized().cross(dir.normalized()).norm() > 1e-9))
        bad(d, "", "the up vector is zero or parallel to the view direction");
      // pbrt-v4 LookAt: camera from world, the inverse of [right, up', dir, eye] with
      // right = normalize(up) x dir (a left-handed camera space).
      const Vec3 f = dir.normalized(), r = up.normalized().cross(f).normalized(), u = f.cross(r);
      Mat4 wc = Mat4::Identity();
      wc.block<3, 1>(0, 0) = r;
      wc.block<3, 1>(0, 1) = u;
      wc.block<3, 1>(0, 2) = f;
      wc.block<3, 1>(0, 3) = eye;
      m = wc.inverse();
      if (was_lookat_candidate) lookat_ = LookAt{eye, look, up, lookat_mirror_pending_};
    } else if (n == "Transform" || n == "ConcatTransform") {
      // The 16 numbers are the matrix column by column (pbrt-v4 transposes them on reading).
      for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) m(static_cast<int>(r), static_cast<int>(c)) = a[4 * c + r];
      if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) skip(d, "a projective transform (spectrad's are affine)");
      if (!(std::abs(m.topLeftCorner<3, 3>().determinant()) > 0.0)) bad(d, "", "a singular matrix");
    }
    if (n == "Transform" || n == "Identity") {
      ctm = m;
    } else if (n == "CoordSysTransform") {
      const auto it = coordinate_systems_.find(d.strings[0]);
      if (it == coordinate_systems_.end()) bad(d, "", "no coordinate system of this name (CoordinateSystem)");
      ctm = it->second;
    } else {
      ctm = ctm * m;
    }
    lookat_mirror_pending_ = n == "Scale" && is_identity(ctm * Mat4(Eigen::Vector4d(-1, 1, 1, 1).asDiagonal()));
    if (n != "LookAt" || !was_lookat_candidate) lookat_.reset();
    return;
  }
  if (n == "AttributeEnd" || n == "TransformEnd" || n == "WorldBegin") {
    lookat_.reset();
    lookat_mirror_pending_ = false;
  }
  if (n == "CoordinateSystem") {
    coordinate_systems_[d.strings[0]] = ctm;
  } else if (n == "ReverseOrientation") {
    state_.reverse = !state_.reverse;
  } else if (n == "TransformTimes") {
    note(d, "TransformTimes", "motion blur is not rendered: every transform is the one at the start time");
  } else if (n == "ActiveTransform") {
    if (d.strings.empty() || d.strings[0] != "All")
      skip(d, "motion blur (a transform at the end time) is not supported");
  } else if (n == "Option") {
    if (d.params.size() != 1) bad(d, "", "an Option sets one parameter");
    const Param& p = d.params.front();
    if (p.name == "seed") {
      doc_["render"]["seed"] = number(d, "seed", 0.0);
    } else {
      note(d, "Option \"" + p.name + "\"", "a pbrt run-time option, not applied");
    }
  } else if (n == "ColorSpace") {
    need_world(false);
    color_space_ = d.strings[0];
    color_space_line_ = d.line;
    static const std::map<std::string, std::string> kSpaces = {
        {"srgb", "lin_rec709"}, {"rec2020", "lin_rec2020"}, {"dci-p3", "lin_p3d65"}};
    const auto it = kSpaces.find(color_space_);
    if (it == kSpaces.end())
      skip(d, "spectrad has no working space for '" + color_space_ + "' (srgb, rec2020, dci-p3 are read)");
    doc_["color"]["space"] = it->second;
  } else if (n == "Camera") {
    need_world(false);
    camera(d);
  } else if (n == "Film") {
    need_world(false);
    if (d.strings[0] != "rgb" && d.strings[0] != "spectral")
      skip(d, "only the rgb and spectral films are read (spectrad writes its own outputs)");
    only(d, {"xresolution", "yresolution", "filename", "iso", "exposuretime", "whitebalance", "sensor", "diagonal",
             "savefp16", "maxcomponentvalue", "nbuckets", "lambdamin", "lambdamax"});
    const auto w = import_detail::whole_in(number(d, "xresolution", 1280), 1, 16384);
    const auto h = import_detail::whole_in(number(d, "yresolution", 720), 1, 16384);
    if (!w || !h) bad(d, "xresolution", "the resolution must be whole numbers in [1, 16384]");
    width_ = *w;
    height_ = *h;
    if (d.param("filename")) note(d, "Film filename", "spectrad names its outputs itself (render -o)");
    if (number(d, "iso", 100) != 100 || number(d, "exposuretime", 1) != 1)
      ignore(d, "iso/exposuretime", "the film's exposure scale is not applied (spectrad reports radiance)");
    if (text(d, "sensor", "cie1931") != "cie1931")
      ignore(d, "sensor", "camera sensor curves are not modelled (spectrad's observer is the CIE's)");
    if (number(d, "whitebalance", 0) != 0) ignore(d, "whitebalance", "white balancing is not applied");
    if (std::isfinite(number(d, "maxcomponentvalue", INFINITY)))
      ignore(d, "maxcomponentvalue", "spectrad does not clamp samples");
  } else if (n == "Sampler") {
    need_world(false);
    if (const Param* p = d.param("pixelsamples")) {
      (void)p;
      doc_["render"]["spp"] = number(d, "pixelsamples", 16);  // the scene reader checks it
    }
    note(d, label(d), "spectrad's own sampler (Owen-scrambled Sobol'); pixelsamples is the spp");
  } else if (n == "Integrator") {
    need_world(false);
    static const std::set<std::string> kPaths = {"path", "volpath", "bdpt", "mlt", "sppm", "simplepath"};
    if (!kPaths.count(d.strings[0]))
      skip(d, "spectrad renders the path-traced image; this integrator computes something else");
    const double depth = number(d, "maxdepth", 5);
    if (depth < 1 || depth > 1000 || depth != std::floor(depth))
      bad(d, "maxdepth", "must be a whole number in [1, 1000]");
    doc_["render"]["bounces"] = static_cast<int>(depth) - 1;
    note(d, label(d), "spectrad's path tracer (same expectation); maxdepth N is bounces N - 1");
  } else if (n == "PixelFilter") {
    need_world(false);
    note(d, label(d), "spectrad averages over each pixel's square (a box filter of width 1)");
  } else if (n == "Accelerator") {
    note(d, label(d), "spectrad builds its own BVH");
  } else if (n == "MakeNamedMedium") {
    skip(d, "participating media are not supported");
  } else if (n == "MediumInterface") {
    if (!d.strings[0].empty() || (d.strings.size() > 1 && !d.strings[1].empty()))
      skip(d, "participating media are not supported");
  } else if (n == "WorldBegin") {
    need_world(false);
    finish_camera();
    in_world_ = true;
    ctm = Mat4::Identity();
    coordinate_systems_["world"] = ctm;
  } else if (n == "AttributeBegin") {
    stack_.push_back(state_);
  } else if (n == "AttributeEnd") {
    if (stack_.empty()) bad(d, "", "AttributeEnd without AttributeBegin");
    state_ = stack_.back();
    stack_.pop_back();
  } else if (n == "TransformBegin") {
    transform_stack_.push_back(ctm);
  } else if (n == "TransformEnd") {
    if (transform_stack_.empty()) bad(d, "", "TransformEnd without TransformBegin");
    ctm = transform_stack_.back();
    transform_stack_.pop_back();
  } else if (n == "Attribute") {
    skip(d, "default parameters set by Attribute are not read");
  } else if (n == "ObjectBegin") {
    need_world(true);
    if (!open_object_.empty()) bad(d, "", "ObjectBegin inside ObjectBegin");
    open_object_ = d.strings[0];
    objects_[open_object_].clear();
    stack_.push_back(state_);
  } else if (n == "ObjectEnd") {
    if (open_object_.empty()) bad(d, "", "ObjectEnd without ObjectBegin");
    if (stack_.empty()) bad(d, "", "an AttributeEnd inside the object closed its ObjectBegin");
    open_object_.clear();
    state_ = stack_.back();
    stack_.pop_back();
  } else if (n == "ObjectInstance") {
    need_world(true);
    const auto it = objects_.find(d.strings[0]);
    if (it == objects_.end()) bad(d, "", "no object of this name (ObjectBegin)");
    for (const auto& [shape_d, s] : it->second) {
      State placed = s;
      placed.ctm = ctm * s.ctm;
      shape(*shape_d, placed);
    }
  } else if (n == "Shape") {
    need_world(true);
    if (!open_object_.empty()) {
      if (state_.area) skip(d, "area lights in object instances are not supported (nor are they in pbrt-v4)");
      objects_[open_object_].emplace_back(&d, state_);
    } else {
      shape(d, state_);
    }
  } else if (n == "LightSource") {
    need_world(true);
    light(d, state_);
  } else if (n == "AreaLightSource") {
    need_world(true);
    if (d.strings[0] != "diffuse") skip(d, "only the diffuse area light exists in pbrt-v4");
    state_.area = &d;
  } else if (n == "Material") {
    need_world(true);
    const std::string key = "@" + d.file + ":" + std::to_string(d.line);
    materials_[key] = {&d, d.strings[0], std::nullopt};
    state_.material = key;
  } else if (n == "MakeNamedMaterial") {
    need_world(true);
    const Param* t = d.param("type");
    if (!t || t->strings.size() != 1) bad(d, "type", "a named material needs \"string type\"");
    materials_[d.strings[0]] = {&d, t->strings[0], std::nullopt};
  } else if (n == "NamedMaterial") {
    need_world(true);
    if (!materials_.count(d.strings[0])) bad(d, "", "no material of this name (MakeNamedMaterial)");
    state_.material = d.strings[0];
  } else if (n == "Texture") {
    need_world(true);
    const std::string& kind = d.strings[1];
    if (kind != "spectrum" && kind != "float") bad(d, "", "a texture is \"spectrum\" or \"float\"");
    (kind == "float" ? float_textures_ : spectrum_textures_)[d.strings[0]] = &d;
  } else {
    skip(d, "not supported by spectrad's import");
  }
}

// ---- the camera -----------------------------------------------------------------------------

void Importer::camera(const Directive& d) {
  if (d.strings[0] != "perspective") skip(d, "only the perspective camera is read (spectrad's camera is a pinhole)");
  camera_ = &d;
  camera_from_world_ = state_.ctm;
  camera_lookat_ = lookat_;
  coordinate_systems_["camera"] = state_.ctm.inverse();
  only(d, {"fov", "lensradius", "focaldistance", "shutteropen", "shutterclose", "frameaspectratio", "screenwindow"});
  if (number(d, "lensradius", 0) != 0) ignore(d, "lensradius", "depth of field is not rendered (a pinhole camera)");
  if (d.param("frameaspectratio") || d.param("screenwindow"))
    ignore(d, "frameaspectratio/screenwindow", "the screen window is the image's own");
}

void Importer::finish_camera() {
  // pbrt-v4's default camera: perspective, fov 90, at the origin looking along +z (camera space).
  const Mat4 cw = camera_from_world_.value_or(Mat4::Identity());
  const Directive* d = camera_;
  const double fov = d ? number(*d, "fov", 90) : 90.0;
  if (!(fov > 0.0 && fov < 180.0)) bad(*d, "fov", "must be in (0, 180) degrees");
  // fov spans the image's shorter axis (pbrt-v4's screen window); spectrad's is vertical.
  const double w = width_, h = height_;
  const double fov_v =
      w >= h ? fov : 2.0 * std::atan(std::tan(0.5 * fov * constants::kDegree) * h / w) / constants::kDegree;
  json cam = json::object();
  if (camera_lookat_) {
    cam["eye"] = vec(camera_lookat_->eye);
    cam["look_at"] = vec(camera_lookat_->look);
    cam["up"] = vec(camera_lookat_->up);
    if (!camera_lookat_->mirrored) cam["handedness"] = "left";  // right is the default
  } else {
    const Mat4 wc = cw.inverse();
    const Eigen::Matrix3d l = wc.topLeftCorner<3, 3>();
    const Vec3 eye = wc.topRightCorner<3, 1>(), f = l.col(2), up = l.col(1), right = l.col(0);
    const double nf = f.norm(), nu = up.norm(), nr = right.norm();
    if (!(nf > 0 && nu > 0 && nr > 0) || std::abs(f.dot(up)) > 1e-9 * nf * nu ||
        std::abs(f.dot(right)) > 1e-9 * nf * nr || std::abs(up.dot(right)) > 1e-9 * nu * nr) {
      if (d) skip(*d, "the camera transform shears or flattens the view (spectrad's camera is rigid)");
      throw InputError({path_, 0, "Camera"}, "the camera transform shears or flattens the view");
    }
    cam["eye"] = vec(eye);
    cam["look_at"] = vec(eye + f / nf);
    cam["up"] = vec(up / nu);
    if (right.dot(f.cross(up)) < 0.0) cam["handedness"] = "left";
  }
  cam["fov_deg"] = fov_v;
  cam["width"] = width_;
  cam["height"] = height_;
  doc_["camera"] = cam;
  if (d) out_.origins.emplace_back("camera", InputLocation{d->file, d->line, label(*d)});
}

// ---- shapes -----------------------------------------------------------------------------------

void Importer::shape(const Directive& d, const State& s) {
  const std::string& type = d.strings[0];
  const Eigen::Matrix3d l = s.ctm.topLeftCorner<3, 3>();
  const bool mirrors = l.determinant() < 0.0;
  json sh = json::object();
  sh["name"] = type + "@" + std::filesystem::path(d.file).filename().string() + ":" + std::to_string(d.line);
  if (d.param("alpha")) ignore(d, "alpha", "alpha cut-outs are not supported");
  if (d.param("displacement")) ignore(d, "displacement", "displacement is not supported");
  const bool emits = s.area != nullptr;
  const std::string material = material_for(s);
  const bool textured = textured_.count(material) != 0;
  const auto rigid_scale = [&](const char* what) {
    const auto [k, why] = import_detail::placed_scale(l, textured, what, "pbrt's");
    if (!why.empty()) skip(d, why);
    return k;
  };
  if (type == "sphere") {
    only(d, {"radius", "zmin", "zmax", "phimax", "alpha"});
    const double r = number(d, "radius", 1.0);
    if (!(r > 0.0)) bad(d, "radius", "must be > 0");
    if (d.param("zmin") || d.param("zmax") || number(d, "phimax", 360) != 360) {
      if (number(d, "zmin", -r) > -r || number(d, "zmax", r) < r || number(d, "phimax", 360) < 360)
        skip(d, "a partial sphere (zmin, zmax, phimax) is not supported");
    }
    const double k = rigid_scale("sphere");
    if (emits && (s.reverse != mirrors)) skip(d, "a sphere emitting inwards (ReverseOrientation) is not supported");
    sh["type"] = "sphere";
    sh["center"] = vec(s.ctm.topRightCorner<3, 1>());
    sh["radius"] = r * k;
  } else if (type == "disk") {
    only(d, {"height", "radius", "innerradius", "phimax", "alpha"});
    const double r = number(d, "radius", 1.0), h = number(d, "height", 0.0);
    if (!(r > 0.0)) bad(d, "radius", "must be > 0");
    if (number(d, "innerradius", 0) != 0 || number(d, "phimax", 360) != 360)
      skip(d, "an annulus or a partial disk (innerradius, phimax) is not supported");
    const double k = rigid_scale("disk");
    Vec3 nrm = l.inverse().transpose() * Vec3::UnitZ();  // normalised by the scene reader
    if (s.reverse) nrm = -nrm;
    sh["type"] = "disk";
    sh["center"] = vec(apply_point(s.ctm, Vec3(0, 0, h)));
    sh["normal"] = vec(nrm);
    sh["radius"] = r * k;
  } else if (type == "trianglemesh" || type == "plymesh" || type == "bilinearmesh") {
    sh["type"] = "mesh";
    bool has_normals = false;
    if (type == "plymesh") {
      only(d, {"filename", "displacement", "edgelength", "alpha"});
      const std::string file = text(d, "filename", "");
      if (file.empty()) bad(d, "filename", "is required");
      if (file.size() > 3 && file.substr(file.size() - 3) == ".gz")
        skip(d, "gzip-compressed PLY files are not read: gunzip it first");
      sh["file"] = rel_file(d, "filename", file);
      sh["face_forward"] = true;  // pbrt-v4: with vertex normals, the front is their side
    } else {
      only(d, {"P", "indices", "N", "uv", "S", "faceIndices", "alpha"});
      const std::vector<double> p = numbers(d, "P", "point3", 3);
      if (p.empty()) bad(d, "P", "is required");
      std::vector<double> idx = numbers(d, "indices", "integer", 1);
      const std::vector<double> nn = numbers(d, "N", "normal", 3), uv = numbers(d, "uv", "point2", 2);
      if (d.param("S")) note(d, label(d) + " S", "tangents are not used (spectrad's frames come from the normals)");
      if (type == "trianglemesh") {
        if (idx.empty() && p.size() == 9) idx = {0, 1, 2};
        if (idx.empty() || idx.size() % 3 != 0) bad(d, "indices", "must list three vertices per triangle");
        sh["positions"] = p;
        sh["indices"] = idx;
        if (!nn.empty()) sh["normals"] = nn;
        if (!uv.empty()) sh["uv"] = uv;
        has_normals = !nn.empty();
      } else {
        if (idx.empty() && p.size() == 12) idx = {0, 1, 2, 3};
        if (idx.empty() || idx.size() % 4 != 0) bad(d, "indices", "must list four vertices per patch");
        if (!nn.empty()) skip(d, "a bilinear patch mesh with normals is not supported");
        const std::size_t nv = p.size() / 3;
        for (double i : idx)
          if (i < 0 || i >= static_cast<double>(nv) || i != std::floor(i))
            bad(d, "indices", "a vertex index out of range");
        const auto P = [&](double i) {
          const auto k = static_cast<std::size_t>(3 * i);
          return Vec3(p[k], p[k + 1], p[k + 2]);
        };
        // A single flat parallelogram is spectrad's quad (exact (u, v): p00 (0, 0), p10 (1, 0),
        // p01 (0, 1)); otherwise two triangles per flat patch.
        const bool one = idx.size() == 4 && uv.empty();
        const Vec3 p00 = P(idx[0]), p10 = P(idx[1]), p01 = P(idx[2]), p11 = P(idx[3]);
        const double size = std::max({(p10 - p00).norm(), (p01 - p00).norm(), 1e-300});
        // (Mirrored or reversed, pbrt's front is not edge_u x edge_v: two triangles keep it.)
        if (one && (p11 - (p10 + p01 - p00)).norm() <= 1e-12 * size && !s.reverse && !mirrors) {
          sh["type"] = "quad";
          sh["corner"] = vec(apply_point(s.ctm, p00));
          sh["edge_u"] = vec(l * (p10 - p00));
          sh["edge_v"] = vec(l * (p01 - p00));
        }
        if (sh["type"] == "mesh") {
          std::vector<double> tri;
          std::vector<double> uvs = uv;
          if (uvs.empty() && idx.size() == 4 && nv == 4) uvs = {0, 0, 1, 0, 0, 1, 1, 1};
          for (std::size_t q = 0; q < idx.size(); q += 4) {
            const Vec3 a = P(idx[q]), b = P(idx[q + 1]), c = P(idx[q + 2]), e = P(idx[q + 3]);
            const Vec3 nq = (b - a).cross(c - a);
            if (std::abs(nq.normalized().dot(e - a)) > 1e-9 * std::max((e - a).norm(), 1e-300))
              skip(d, "a curved bilinear patch (its four vertices not in a plane) is not supported");
            if ((e - (b + c - a)).norm() > 1e-12 * size)
              note(d, label(d), "a flat patch that is not a parallelogram: (u, v) linear on two triangles");
            // p00 p10 p11 and p00 p11 p01: the patch's orientation (dp/du x dp/dv).
            tri.insert(tri.end(), {idx[q], idx[q + 1], idx[q + 3], idx[q], idx[q + 3], idx[q + 2]});
          }
          sh["positions"] = p;
          sh["indices"] = tri;
          if (!uvs.empty() && uvs.size() / 2 == nv) sh["uv"] = uvs;
          if (!is_identity(s.ctm)) sh["transform"] = row_major(s.ctm);
          if (s.reverse) sh["flip_normals"] = true;
        }
      }
    }
    if (sh["type"] == "mesh" && type != "bilinearmesh") {
      if (!is_identity(s.ctm)) sh["transform"] = row_major(s.ctm);
      if (has_normals)
        sh["face_forward"] = true;  // pbrt-v4 ignores ReverseOrientation then
      else if (s.reverse && type == "trianglemesh")
        sh["flip_normals"] = true;
      if (type == "plymesh" && s.reverse) sh["flip_normals"] = true;
    }
  } else {
    skip(d, "spectrad's import reads sphere, disk, trianglemesh, plymesh and bilinearmesh shapes");
  }
  if (!material.empty()) sh["material"] = material;
  if (emits) {
    json e = area_emission(s);
    sh["emission"] = e["emission"];
    if (e["two_sided"].get<bool>()) sh["two_sided"] = true;
  }
  if (material.empty() && !emits) return;  // pbrt's "interface" material: not rendered
  out_.origins.emplace_back("shapes[" + std::to_string(doc_["shapes"].size()) + "]",
                            InputLocation{d.file, d.line, label(d)});
  doc_["shapes"].push_back(sh);
}

// ---- lights ---------------------------------------------------------------------------------

json Importer::area_emission(const State& s) const {
  const Directive& a = *s.area;
  only(a, {"L", "scale", "twosided", "power", "filename"});
  if (a.param("filename")) skip(a, "image area lights (filename) are not read");
  const double scale = number(a, "scale", 1.0), power = number(a, "power", -1.0);
  json r = json::object();
  r["two_sided"] = boolean(a, "twosided", false);
  // pbrt-v4 DiffuseAreaLight::Create: L / SpectrumToPhotometric(L) x scale is "1 nit" x scale,
  // or, with power, scaled so that the light emits that (luminous) power.
  r["emission"] =
      power > 0.0 ? light_spectrum(a, "L", "flux_lm", scale * power) : light_spectrum(a, "L", "luminance_cd_m2", scale);
  return r;
}

void Importer::light(const Directive& d, const State& s) {
  const std::string& type = d.strings[0];
  const Eigen::Matrix3d l = s.ctm.topLeftCorner<3, 3>();
  json li = json::object();
  const double scale = number(d, "scale", 1.0);
  // Directions as the transform gives them (the scene reader normalises them).
  const auto direction = [&](const Vec3& v) {
    Vec3 w = l * v;
    if (!(w.norm() > 0.0)) bad(d, "to", "from and to coincide");
    return w;
  };
  if (type == "point") {
    only(d, {"I", "scale", "power", "from"});
    li["type"] = "point";
    li["position"] = vec(apply_point(s.ctm, point(d, "from", Vec3::Zero())));
    const double power = number(d, "power", -1.0);
    // pbrt-v4 PointLight::Create: I normalised to 1 (photometric), x scale; power: x power / 4 pi.
    li["intensity"] =
        power > 0.0 ? light_spectrum(d, "I", "flux_lm", scale * power) : light_spectrum(d, "I", "intensity_cd", scale);
  } else if (type == "spot") {
    only(d, {"I", "scale", "power", "from", "to", "coneangle", "conedelta"});
    const Vec3 from = point(d, "from", Vec3::Zero()), to = point(d, "to", Vec3(0, 0, 1));
    const double cone = number(d, "coneangle", 30.0), delta = number(d, "conedelta", 5.0);
    if (!(cone > 0.0 && cone <= 90.0)) bad(d, "coneangle", "must be in (0, 90] degrees");
    if (!(delta >= 0.0 && delta <= cone)) bad(d, "conedelta", "must be in [0, coneangle]");
    li["type"] = "spot";
    li["position"] = vec(apply_point(s.ctm, from));
    li["direction"] = vec(direction(to - from));
    li["cone_deg"] = cone;
    li["falloff_deg"] = delta;
    const double power = number(d, "power", -1.0);
    li["intensity"] =
        power > 0.0 ? light_spectrum(d, "I", "flux_lm", scale * power) : light_spectrum(d, "I", "intensity_cd", scale);
  } else if (type == "distant") {
    only(d, {"L", "scale", "illuminance", "from", "to"});
    const Vec3 from = point(d, "from", Vec3::Zero()), to = point(d, "to", Vec3(0, 0, 1));
    li["type"] = "directional";
    li["direction"] = vec(direction(to - from));
    const double e = number(d, "illuminance", -1.0);
    // pbrt-v4 DistantLight::Create: L normalised to 1, x scale, x illuminance when given.
    li["irradiance"] = light_spectrum(d, "L", "illuminance_lx", scale * (e > 0.0 ? e : 1.0));
  } else if (type == "infinite") {
    only(d, {"L", "scale", "illuminance", "filename", "portal"});
    if (d.param("portal")) ignore(d, "portal", "portals are not supported");
    const double e = number(d, "illuminance", -1.0);
    li["type"] = "environment";
    if (d.param("filename")) {
      // pbrt-v4's ImageInfiniteLight: an equal-area octahedral image (Clarberg 2008) in the light's
      // frame, RGB texels as RGBIlluminantSpectrum normalised by the colour space's illuminant, so a
      // texel's luminance is scale x its relative luminance: spectrad's RGB emission texel.
      if (d.param("L")) bad(d, "L", "give either L or filename");
      if (e > 0.0) skip(d, "an image environment's illuminance target is not supported (give scale)");
      const std::optional<double> k = similarity_scale(l);
      if (!k || std::abs(*k - 1.0) > 1e-9) skip(d, "an image environment's transform must be a rotation");
      li["radiance"] = json{{"texture", rel_file(d, "filename", text(d, "filename", ""))},
                            {"wrap", "clamp"},
                            {"filter", "bilinear"},
                            {"scale", scale}};
      li["mapping"] = "equal-area-octahedral";
      if (!is_identity(s.ctm)) {
        const Eigen::Matrix3d f = l.transpose();  // world directions to the light's frame
        li["frame"] = json::array({f(0, 0), f(0, 1), f(0, 2), f(1, 0), f(1, 1), f(1, 2), f(2, 0), f(2, 1), f(2, 2)});
      }
      note(d, label(d) + " filename",
           "bilinear lookups clamp at the square's edges (pbrt-v4 wraps them across the octahedron)");
    } else {
      // pbrt-v4 UniformInfiniteLight: L normalised, x scale; illuminance E: x E / pi (the
      // illuminance of uniform radiance on an upward patch is pi L).
      li["radiance"] = light_spectrum(d, "L", "luminance_cd_m2", scale * (e > 0.0 ? e / kPi : 1.0));
    }
  } else {
    skip(d, "spectrad's import reads point, spot, distant and infinite lights (and diffuse area lights)");
  }
  li["name"] = type + "@" + std::filesystem::path(d.file).filename().string() + ":" + std::to_string(d.line);
  out_.origins.emplace_back("lights[" + std::to_string(doc_["lights"].size()) + "]",
                            InputLocation{d.file, d.line, label(d)});
  doc_["lights"].push_back(li);
}

// ---- the whole ------------------------------------------------------------------------------

ImportedScene Importer::run(const std::string* text) {
  directives_ = text ? parse(*text, path_, dir_) : parse_file(path_);
  doc_["spectrad_scene"] = 1;
  doc_["description"] = "imported from " + std::filesystem::path(path_).filename().string() + " (pbrt-v4)";
  doc_["materials"] = json::array();
  doc_["shapes"] = json::array();
  doc_["lights"] = json::array();
  for (const Directive& d : directives_) {
    try {
      directive(d);
    } catch (const import_detail::SkipItem&) {
      // recorded by skip()
    }
  }
  if (!in_world_) throw InputError({path_, 0, "WorldBegin"}, "the file has no WorldBegin: no scene to render");
  if (!stack_.empty()) note(directives_.back(), "AttributeBegin", "an AttributeBegin is never closed");
  if (doc_["lights"].empty()) doc_.erase("lights");
  if (doc_["materials"].empty()) doc_.erase("materials");
  out_.json_text = doc_.dump(2);
  for (const Directive& d : directives_)
    if (d.file != path_ && std::find(out_.files.begin(), out_.files.end(), d.file) == out_.files.end())
      out_.files.push_back(d.file);
  return out_;
}

ImportedScene import(const std::string& path, bool lenient) { return Importer(path, lenient).run(); }
ImportedScene import_text(const std::string& text, const std::string& path, bool lenient) {
  return Importer(path, lenient).run(&text);
}

}  // namespace spectrad::scene::pbrt
