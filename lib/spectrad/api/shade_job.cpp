#include "spectrad/api/shade_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "spectrad/api/detail/shade_language.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/png.h"
#include "spectrad/io/text.h"
#include "spectrad/light/delta.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/metals.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/raster.h"
#include "spectrad/render/shade_mesh.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api {
namespace {

using Json = Report;
using detail::assign_materials;
using detail::attenuation;
using detail::colour_of;
using detail::emission;
using detail::highlight_of;
using detail::make_light;
using detail::material_texts;
using detail::MaterialText;
using detail::numbers;
using detail::param_spectrum;
using detail::place;
using detail::refuse;
using detail::rgb;
using detail::rgb_json;
using detail::split_colon;
constexpr const char* kJob = detail::kShadeJob;
constexpr std::size_t kMaxRows = 100000;  // the report's per-vertex rows (a larger mesh: write -o)

// The picture's size: WIDTHxHEIGHT (as render's) or WIDTH,HEIGHT, integers in [1, 16384].
std::pair<int, int> picture_size(const std::string& text) {
  const auto wh = parse_int_pair(text, 1, 16384, true);
  if (!wh) refuse("size", "'" + text + "': must be WIDTHxHEIGHT (or WIDTH,HEIGHT) with integers in [1, 16384]");
  return *wh;
}

const ParamSpec& spec(std::string_view name) { return find_param(shade_params(), name); }

void validate(const ShadeRequest& o) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.vertices, ec)) refuse("vertices", "'" + o.vertices + "': no such file");
  check_number(spec("shininess"), o.shininess, kJob);
  check_integer(spec("samples"), o.samples, kJob);
  (void)picture_size(o.size);
  check_choice(spec("interpolation"), o.interpolation, kJob);
  check_choice(spec("highlight"), o.highlight, kJob);
  if (!o.encoding.empty()) check_choice(spec("encoding"), o.encoding, kJob);
  check_choice(spec("space"), o.space, kJob);
  if (!o.upsample.empty()) check_choice(spec("upsample"), o.upsample, kJob);
}

// The colours' encoding: --encoding (default srgb8), or linear-float with --hdr, which keeps
// values outside [0, 1] that srgb8 and linear8 would clamp (so the two together are refused).
shade::Encoding output_encoding(const ShadeRequest& o) {
  if (!o.hdr) return shade::parse_encoding(o.encoding.empty() ? "srgb8" : o.encoding);
  if (!o.encoding.empty() && o.encoding != "linear-float")
    refuse("encoding", "`hdr` keeps values outside [0, 1], which " + o.encoding +
                           " would clamp: use `encoding` linear-float with `hdr`, or leave `hdr` out");
  return shade::Encoding::LinearFloat;
}

// The picture: vertex colours interpolated across the faces (Gouraud), or the equation per
// pixel from the interpolated position and normal (Phong interpolation; RGB mode), each sample
// taking the material of its triangle's nearest corner.
raster::Image picture(const ShadeRequest& o, const shade::ShadeMesh& mesh, const shade::Viewer& eye,
                      const std::vector<shade::RGB3>& colours, const std::vector<light::LightPtr>& lights,
                      const std::vector<shade::Material>* materials, const std::vector<int>& material_of,
                      const shade::RGB3& ga) {
  if (mesh.triangles.empty())
    throw InputError({o.vertices, 0, "faces"}, "a picture needs faces: give an OBJ or PLY mesh with faces");
  raster::Camera cam;
  cam.orthographic = eye.at_infinity;
  cam.vector = eye.vector;
  std::tie(cam.width, cam.height) = picture_size(o.size);
  cam.samples = o.samples;
  cam.background = rgb(o.background, "background");
  std::vector<Eigen::Vector3d> pos;
  for (const auto& v : mesh.vertices) pos.push_back(v.p);
  if (o.interpolation == "gouraud")
    return raster::rasterise(pos, mesh.triangles, cam, [&](std::size_t t, const std::array<double, 3>& b) {
      shade::RGB3 c{};
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) c[j] += b[k] * colours[mesh.triangles[t][k]][j];
      return c;
    });
  if (!materials)
    refuse("interpolation",
           "per-pixel Phong interpolation is for the RGB variant; the spectral variant's picture is Gouraud");
  return raster::rasterise(pos, mesh.triangles, cam, [&](std::size_t t, const std::array<double, 3>& b) {
    const auto& T = mesh.triangles[t];
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      p += b[k] * mesh.vertices[T[k]].p;
      n += b[k] * mesh.vertices[T[k]].n.normalized();
    }
    const int corner = static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
    const int mi = material_of.empty() ? 0 : material_of[T[corner]];
    if (!(n.norm() > 0.0)) return shade::RGB3{0, 0, 0};
    shade::RGB3 c = shade::phong(p, n.normalized(), shade::eye_direction(eye, p), lights,
                                 (*materials)[static_cast<std::size_t>(mi)], ga, o.vertices, T[corner]);
    if (!o.hdr)
      for (double& x : c) x = std::clamp(x, 0.0, 1.0);
    return c;
  });
}

// Writes -o: .png (the picture, sRGB 8-bit), .ply (with faces) or .csv.
Json write_output(const ShadeRequest& o, const shade::ShadeMesh& mesh, const shade::Viewer& eye,
                  const std::vector<shade::RGB3>& colours, const std::vector<light::LightPtr>& lights,
                  const std::vector<shade::Material>* materials, const std::vector<int>& material_of,
                  const shade::RGB3& ga, shade::Encoding enc) {
  Json j;
  if (o.out.empty()) return j;
  std::string ext = o.out.size() >= 4 ? o.out.substr(o.out.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  j["path"] = o.out;
  if (ext == ".png") {
    const raster::Image img = picture(o, mesh, eye, colours, lights, materials, material_of, ga);
    io::write_png(o.out, img.width, img.height, raster::encode_srgb8(img), true);
    j["kind"] = "picture";
    j["size"] = {img.width, img.height};
    j["samples_per_pixel"] = o.samples * o.samples;
    j["interpolation"] = o.interpolation == "gouraud" ? "gouraud: vertex colours interpolated across faces"
                                                      : "phong: the equation per sample at the interpolated normal";
    j["projection"] = eye.at_infinity ? "orthographic along -view" : "perspective from the view position";
    j["encoding"] = "sRGB-encoded 8-bit PNG (IEC 61966-2-1), from linear Rec. 709 values clamped to [0, 1]";
    j["background"] = rgb_json(rgb(o.background, "background"));
    j["covered_fraction"] = static_cast<double>(img.covered_samples) /
                            (static_cast<double>(img.width) * img.height * o.samples * o.samples);
    return j;
  }
  shade::write_shaded_mesh(o.out, mesh, colours, enc);
  j["kind"] = ext == ".ply" ? "mesh" : "table";
  j["faces"] = ext == ".ply" ? mesh.triangles.size() : 0;
  j["encoding"] = shade::to_string(enc);
  j["encoding_description"] = shade::describe(enc);
  return j;
}

Json lights_json(const ShadeRequest& o) {
  Json a = Json::array();
  for (const auto& spec : o.lights) {
    const auto parts = split_colon(spec);
    Json l{{"spec", spec}, {"kind", parts[0] == "dir" ? "directional (towards the light)" : "point (position)"}};
    if (parts.size() > 1) l["vector"] = numbers(parts[1], 3, "light");
    if (parts.size() > 2) l["emission"] = parts[2];
    if (parts[0] == "pos") {
      const auto at = attenuation(parts);
      l["attenuation_abc"] = {at.a, at.b, at.c};
    }
    a.push_back(l);
  }
  return a;
}

Json per_material_json(const std::vector<std::string>& names, const std::vector<int>& of,
                       const std::vector<shade::RGB3>& c) {
  Json out = Json::array();
  for (std::size_t k = 0; k < names.size(); ++k) {
    long count = 0;
    shade::RGB3 mean{}, brightest{};
    double best = -1.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if ((of.empty() ? 0 : of[i]) != static_cast<int>(k)) continue;
      ++count;
      for (int j = 0; j < 3; ++j) mean[j] += c[i][j];
      const double y = 0.2126 * c[i][0] + 0.7152 * c[i][1] + 0.0722 * c[i][2];  // Rec. 709 luminance
      if (y > best) {
        best = y;
        brightest = c[i];
      }
    }
    if (count > 0)
      for (double& x : mean) x /= static_cast<double>(count);
    out.push_back({{"name", names[k]},
                   {"vertices", count},
                   {"mean_rgb", rgb_json(mean)},
                   {"brightest_rgb", rgb_json(brightest)}});
  }
  return out;
}

// Both variants' report after their own figures: per material, the usemtl names the file used
// but no material defines, and the output written.
void report_tail(Json& j, const ShadeRequest& o, const std::vector<std::string>& names, const std::vector<int>& of,
                 const std::vector<shade::RGB3>& colours, const std::vector<std::string>& ignored, const Json& out) {
  j["per_material"] = per_material_json(names, of, colours);
  if (!ignored.empty()) j["ignored_usemtl"] = ignored;
  if (!o.out.empty()) {
    j["output"] = o.out;
    j["written"] = out;
  }
}

Json run_spectral(const ShadeRequest& o, const shade::ShadeMesh& mesh, const shade::Viewer& eye, Json j) {
  const auto& verts = mesh.vertices;
  std::vector<light::LightPtr> lights;
  for (const auto& spec : o.lights) {
    const auto parts = split_colon(spec);
    if (parts.size() < 3 || parts.size() > 4 || (parts[0] != "dir" && parts[0] != "pos") ||
        (parts[0] == "dir" && parts.size() == 4))
      refuse("light", "'" + spec + "': use dir:x,y,z:SPECTRUM[*scale] or pos:x,y,z:SPECTRUM[*scale][:a,b,c]");
    // The spectrum scaled so its Y (integral of c y-bar, no K_m) is `scale`: a light of
    // scale 1 matches an RGB light of luminance 1.
    const auto [e, scale] = emission(parts[2]);
    const double Y = emissive_xyz(e, observer(ObserverId::Cie1931_2)).Y / constants::kKm;
    if (!(Y > 0.0)) refuse("light", "'" + spec + "': the emission spectrum has no luminance");
    lights.push_back(make_light(parts, light::Emission(e.scaled(scale / Y))));
  }
  const auto texts = material_texts(o);
  std::vector<shade::SpectralMaterial> mats;
  std::vector<std::string> names;
  Json jm = Json::array();
  for (const auto& t : texts) {
    shade::SpectralMaterial m{param_spectrum(t.ambient, "ambient", o.upsample, o.space),
                              param_spectrum(t.diffuse, "diffuse", o.upsample, o.space),
                              param_spectrum(t.specular, "specular", o.upsample, o.space), t.shininess,
                              highlight_of(t.highlight, t.name)};
    if (!t.colour.empty()) m.colour = param_spectrum(t.colour, "colour", o.upsample, o.space);
    m.name = t.name;
    mats.push_back(m);
    names.push_back(t.name);
    jm.push_back({{"name", t.name},
                  {"ambient", m.ambient.name()},
                  {"diffuse", m.diffuse.name()},
                  {"specular", m.specular.name()},
                  {"shininess", t.shininess},
                  {"highlight", shade::to_string(m.highlight)},
                  {"colour", t.colour.empty() ? "" : m.colour->name()}});
  }
  std::vector<std::string> ignored;
  const auto of = assign_materials(o, mesh, texts, ignored);
  const std::string ga = o.global_ambient == "1,1,1" ? "D65" : o.global_ambient;
  const auto r = shade::shade_spectral(verts, eye, lights, mats, of, param_spectrum(ga, "global_ambient"),
                                       parse_rgb_space(o.space), o.vertices);
  std::vector<shade::RGB3> c = r.rgb_spectral;
  if (!o.hdr)
    for (auto& x : c)
      for (double& v : x) v = std::clamp(v, 0.0, 1.0);
  if (!o.out.empty() && o.out.size() >= 4 && o.out.substr(o.out.size() - 4) == ".png" && o.space != "lin_rec709")
    refuse("space", "a PNG is sRGB: the picture needs `space` lin_rec709");
  const shade::Encoding enc = output_encoding(o);
  const Json out = write_output(o, mesh, eye, c, lights, nullptr, of, {1, 1, 1}, enc);
  double mean = 0.0, mx = 0.0;
  for (double d : r.delta_e2000) {
    mean += d / static_cast<double>(std::max<std::size_t>(1, r.delta_e2000.size()));
    mx = std::max(mx, d);
  }
  j["mode"] = "spectral";
  j["space"] = o.space;
  j["rgb_model"] = rgb_model_definition(parse_rgb_space(o.space));
  j["lab_white"] = "D65, Y = 1";
  j["parameters"]["global_ambient"] = ga;
  j["parameters"]["materials"] = jm;
  j["renormalised_normals"] = r.renormalised;
  j["delta_e2000"] = {{"mean", mean}, {"max", mx}};
  report_tail(j, o, names, of, c, ignored, out);
  Json rows = Json::array();
  for (std::size_t i = 0; i < verts.size() && i < kMaxRows; ++i)
    rows.push_back(
        {{"rgb_spectral", r.rgb_spectral[i]}, {"rgb_rgb", r.rgb_model[i]}, {"delta_e2000", r.delta_e2000[i]}});
  j["per_vertex"] = rows;
  return j;
}

Json run(const ShadeRequest& o) {
  validate(o);
  const shade::ShadeMesh mesh = shade::read_shade_mesh(o.vertices);
  const auto& verts = mesh.vertices;
  shade::Viewer eye;
  std::tie(eye.at_infinity, eye.vector) = place(o.view, "view");
  if (!o.out.empty() && !o.force) {
    std::error_code ec;
    if (std::filesystem::exists(o.out, ec)) refuse("output", "'" + o.out + "' exists (`force` replaces it)");
  }
  // Every parameter, defaults included, in the report.
  Json j;
  j["parameters"] = {
      {"view", o.view},
      {"view_meaning", eye.at_infinity ? "direction from the surface towards the camera" : "the camera's position"},
      {"lights", lights_json(o)},
      {"global_ambient", o.global_ambient},
      {"encoding", shade::to_string(output_encoding(o))},
      {"interpolation", o.interpolation},
      {"size", o.size},
      {"samples", o.samples},
      {"background", o.background}};
  j["vertices"] = verts.size();
  j["faces"] = mesh.triangles.size();
  j["computed_normals"] = mesh.computed_normals;
  j["lights"] = o.lights.size();
  if (o.spectral) return run_spectral(o, mesh, eye, j);
  std::vector<light::LightPtr> lights;
  for (const auto& spec : o.lights) {
    // dir:x,y,z:r,g,b  or  pos:x,y,z:r,g,b[:a,b,c]
    const auto parts = split_colon(spec);
    if (parts.size() < 3 || (parts[0] != "dir" && parts[0] != "pos") || parts.size() > 4 ||
        (parts[0] == "dir" && parts.size() == 4))
      refuse("light", "'" + spec + "': use dir:x,y,z:r,g,b or pos:x,y,z:r,g,b[:a,b,c]");
    const shade::RGB3 c = rgb(parts[2], "light");
    lights.push_back(make_light(parts, light::Emission::rgb_only(Eigen::Vector3d(c[0], c[1], c[2]))));
  }
  const auto texts = material_texts(o);
  std::vector<shade::Material> mats;
  std::vector<std::string> names;
  Json jm = Json::array();
  for (const auto& t : texts) {
    Json from = Json::object();
    shade::Material m;
    m.name = t.name;
    m.ambient = colour_of(t.ambient, "ambient", &from);
    m.diffuse = colour_of(t.diffuse, "diffuse", &from);
    m.specular = colour_of(t.specular, "specular", &from);
    m.shininess = t.shininess;
    m.highlight = highlight_of(t.highlight, t.name);
    if (!t.colour.empty()) m.colour = colour_of(t.colour, "colour", &from);
    Json e{{"name", t.name},
           {"ambient", rgb_json(m.ambient)},
           {"diffuse", rgb_json(m.diffuse)},
           {"specular", rgb_json(m.specular)},
           {"shininess", m.shininess},
           {"highlight", shade::to_string(m.highlight)},
           {"specular_term", rgb_json(m.specular_term())}};
    if (m.colour) e["colour"] = rgb_json(*m.colour);
    if (!from.empty()) e["from_spectra"] = from;
    jm.push_back(e);
    mats.push_back(m);
    names.push_back(t.name);
  }
  std::vector<std::string> ignored;
  const auto of = assign_materials(o, mesh, texts, ignored);
  const shade::RGB3 ga = rgb(o.global_ambient, "global_ambient");
  const auto r = shade::shade(verts, eye, lights, mats, of, ga, !o.hdr, o.vertices);
  const shade::Encoding enc = output_encoding(o);
  const Json out = write_output(o, mesh, eye, r.colour, lights, &mats, of, ga, enc);
  j["parameters"]["materials"] = jm;
  j["renormalised_normals"] = r.renormalised;
  j["clamped_channels"] = r.clamped;
  j["hdr"] = o.hdr;
  j["colour_meaning"] = "linear RGB (the lecture's numbers; shown as linear Rec. 709 in pictures)";
  report_tail(j, o, names, of, r.colour, ignored, out);
  Json rows = Json::array();
  for (std::size_t i = 0; i < verts.size() && i < kMaxRows; ++i)
    rows.push_back({verts[i].p.x(), verts[i].p.y(), verts[i].p.z(), r.colour[i][0], r.colour[i][1], r.colour[i][2]});
  j["colours"] = rows;
  return j;
}

}  // namespace

const std::vector<ParamSpec>& shade_params() {
  static const std::vector<ParamSpec> p = [] {
    auto text = [](const char* name, const char* help, const char* d = nullptr) {
      ParamSpec s = param(name, Kind::Text, "", help);
      if (d) s.default_value = std::string(d);
      return s;
    };
    auto many = [&](const char* name, const char* help) {
      ParamSpec s = text(name, help);
      s.repeatable = true;
      return s;
    };
    ParamSpec vertices = text("vertices", "vertices: .csv (x,y,z,nx,ny,nz), .ply (ascii or binary) or .obj");
    vertices.required = vertices.positional = true;
    ParamSpec shininess = param("shininess", Kind::Number, "1", "the Phong exponent n");
    shininess.range = Range::non_negative();
    shininess.default_value = 1.0;
    ParamSpec samples = param("samples", Kind::Number, "1", "picture: samples per pixel side (anti-aliasing)");
    samples.range = Range::closed(1, 8);
    samples.integer = true;
    samples.default_value = 2.0;
    ParamSpec colour = text("colour",
                            "a metal's surface colour r,g,b (default: its diffuse colour scaled to a largest channel "
                            "of 1)");
    colour.aliases = {"color"};
    ParamSpec output = text("output",
                            "write .png (the shaded mesh seen from the view), .ply (vertex colours and "
                            "faces) or .csv");
    output.short_name = 'o';
    ParamSpec interpolation = param("interpolation", Kind::Choice, "",
                                    "picture: gouraud (vertex colours across faces) or phong (the "
                                    "equation per pixel)");
    interpolation.choices = {"gouraud", "phong"};
    interpolation.default_value = std::string("gouraud");
    return std::vector<ParamSpec>{
        vertices,
        text("view",
             "dir:x,y,z: the direction from the surface towards the camera (V, away from the surface; camera at "
             "infinity), or pos:x,y,z: the camera's position",
             "dir:0,0,1"),
        many("light",
             "dir:x,y,z:r,g,b: the direction from the surface towards the light (L, away from the surface; light at "
             "infinity), or pos:x,y,z:r,g,b[:a,b,c]: its position and the attenuation 1/(a + b r + c r^2); the "
             "spectral variant takes SPECTRUM[*scale] for r,g,b (repeatable)"),
        text("ambient", "the material's ambient k_a: r,g,b, a number, or a spectrum or metal", "0,0,0"),
        text("diffuse", "the material's diffuse k_d", "0,0,0"),
        text("specular", "the material's specular k_s", "0,0,0"),
        shininess,
        text("global_ambient", "the ambient light A: r,g,b (the spectral variant: a spectrum, default D65)", "1,1,1"),
        choice_param("highlight", shade::highlight_names(),
                     "the default material's highlight: light (plastic) or surface (metal: k_s times the surface "
                     "colour)",
                     shade::Highlight::Light),
        colour,
        many("material",
             "NAME:key=value;... another material (keys ambient, diffuse, specular, shininess, highlight, colour; "
             "unset keys take the default material's); an OBJ's usemtl NAME selects it (repeatable)"),
        many("assign", "NAME:FIRST-LAST: vertices FIRST..LAST (from 0) take material NAME (repeatable)"),
        output,
        choice_param("encoding", shade::encoding_names().info(),
                     "PLY/CSV colours (default srgb8; linear-float with hdr; a PNG is always sRGB 8-bit)", ""),
        interpolation,
        text("size", "picture: WIDTHxHEIGHT (or WIDTH,HEIGHT) in pixels", "512x512"),
        samples,
        text("background", "picture: the background, linear r,g,b", "0.05,0.05,0.05"),
        param("hdr", Kind::Flag, "", "keep values outside [0, 1] (PLY colours as float: encoding linear-float)"),
        param("force", Kind::Flag, "", "replace an existing output"),
        param("spectral", Kind::Flag, "",
              "the spectral variant: lights SPECTRUM[*scale], material numbers or spectra; Delta E 2000 against the "
              "RGB model"),
        choice_param("space", rgb_space_names(), "the spectral variant's RGB working space", RgbSpace::LinRec709),
        choice_param("upsample", upsample_method_names().info(),
                     "the spectral variant: RGB material colours to spectra by this method", ""),
    };
  }();
  return p;
}

ShadeRequest shade_request(const Bound& b) {
  ShadeRequest q;
  q.vertices = *b.text("vertices");
  q.view = *b.text("view");
  q.lights = b.texts("light").value_or(std::vector<std::string>{});
  q.ambient = *b.text("ambient");
  q.diffuse = *b.text("diffuse");
  q.specular = *b.text("specular");
  q.shininess = check_number(spec("shininess"), *b.number("shininess"), kJob);
  q.global_ambient = *b.text("global_ambient");
  q.highlight = *b.choice("highlight");
  q.colour = b.text("colour").value_or("");
  q.materials = b.texts("material").value_or(std::vector<std::string>{});
  q.assign = b.texts("assign").value_or(std::vector<std::string>{});
  q.out = b.text("output").value_or("");
  q.encoding = b.choice("encoding").value_or("");
  q.interpolation = *b.choice("interpolation");
  q.size = *b.text("size");
  q.samples = static_cast<int>(*b.integer("samples"));
  q.background = *b.text("background");
  q.hdr = b.flag("hdr");
  q.force = b.flag("force");
  q.spectral = b.flag("spectral");
  q.space = *b.choice("space");
  q.upsample = b.choice("upsample").value_or("");
  return q;
}

Report shade(const ShadeRequest& q) { return run(q); }

Job make_shade_job() {
  using S = std::string;
  using L = std::vector<std::string>;
  return {kJob,
          "The lecture's per-vertex Phong job: [x,y,z,nx,ny,nz] -> [x,y,z,r,g,b] (RGB, or spectral against RGB)",
          shade_params(),
          [](const Bound& b) { return shade(shade_request(b)); },
          {{{"vertices", S("v.csv")},
            {"light", L{"dir:0,0,1:1,1,1", "pos:0,0,2:0.5,0.5,0.5:1,0.5,0.25"}},
            {"diffuse", S("0.6,0.3,0.2")},
            {"specular", S("0.4")},
            {"shininess", 20.0}},
           {{"vertices", S("v.csv")},
            {"spectral", true},
            {"light", L{"dir:0,1,1:F11"}},
            {"diffuse", S("TCS09")},
            {"specular", S("0.2")},
            {"shininess", 8.0}}}};
}

}  // namespace spectrad::api
