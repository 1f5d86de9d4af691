// spectrad shade: the lecture's per-vertex Phong job.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/light/delta.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::cli {
namespace {

using shade::Vec3;

shade::RGB3 rgb(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

// dir:x,y,z  |  pos:x,y,z  |  x,y,z (a direction)
std::pair<bool, Vec3> place(const std::string& text, const std::string& option) {
  bool infinity = true;
  std::string rest = text;
  if (text.rfind("dir:", 0) == 0)
    rest = text.substr(4);
  else if (text.rfind("pos:", 0) == 0) {
    infinity = false;
    rest = text.substr(4);
  }
  const auto v = parse_numbers(rest, 3, option);
  const Vec3 p(v[0], v[1], v[2]);
  if (infinity && p.norm() == 0.0) throw InputError({"--" + option, 0, text}, "a direction must be non-zero");
  return {infinity, p};
}

struct Options {
  CommonOptions common;
  std::string vertices, view = "dir:0,0,1", ambient = "0,0,0", diffuse = "0,0,0", specular = "0,0,0",
                        global_ambient = "1,1,1", out;
  std::vector<std::string> lights;
  double shininess = 1.0;
  bool hdr = false, force = false, spectral = false;
  std::string space = "lin_rec709", upsample;
};

// A number, a spectrum, or (for reflectances, with --upsample) a linear Rec. 709 RGB triple.
Spectrum param_spectrum(const std::string& text, const std::string& option, const std::string& upsample = "",
                        const std::string& space = "lin_rec709") {
  if (auto v = parse_finite_double(text)) return constant_spectrum(*v, {text, "", "1", "--" + option});
  if (text.find(',') != std::string::npos) {
    const auto v = parse_numbers(text, 3, option);
    if (v[0] != v[1] || v[1] != v[2]) {
      if (upsample.empty())
        throw InputError(
            {"--" + option, 0, text},
            "the spectral variant takes a number or a spectrum, not an RGB triple (or give --upsample METHOD "
            "for material colours)");
      if (space != "lin_rec709")
        throw InputError({"--upsample", 0, upsample}, "upsampling takes linear Rec. 709 RGB; use --space lin_rec709");
      return upsample_rgb({v[0], v[1], v[2]}, parse_upsample_method(upsample, "upsample"), "--" + option);
    }
    return constant_spectrum(v[0], {text, "", "1", "--" + option});
  }
  return resolve_spectrum(text, option);
}

// SPEC or SPEC*scale
std::pair<Spectrum, double> emission(const std::string& text) {
  const auto star = text.rfind('*');
  double scale = 1.0;
  std::string name = text;
  if (star != std::string::npos) {
    auto s = parse_finite_double(text.substr(star + 1));
    if (!s || *s < 0.0) throw InputError({"--light", 0, text}, "scale after '*' must be a number >= 0");
    scale = *s;
    name = text.substr(0, star);
  }
  return {param_spectrum(name, "light"), scale};
}

// The a,b,c of 1/(a + b r + c r^2); the lecture's default is no attenuation (1, 0, 0).
light::Attenuation attenuation(const std::vector<std::string>& parts) {
  if (parts.size() < 4) return {1.0, 0.0, 0.0};
  const auto a = parse_numbers(parts[3], 3, "light");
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

void run_spectral(const Options& o, const std::vector<shade::Vertex>& verts, const shade::Viewer& eye) {
  std::vector<light::LightPtr> lights;
  for (const auto& spec : o.lights) {
    const auto parts = split_colon(spec);
    if (parts.size() < 3 || parts.size() > 4 || (parts[0] != "dir" && parts[0] != "pos") ||
        (parts[0] == "dir" && parts.size() == 4))
      throw InputError({"--light", 0, spec}, "use dir:x,y,z:SPECTRUM[*scale] or pos:x,y,z:SPECTRUM[*scale][:a,b,c]");
    // The spectrum scaled so its Y (integral of c y-bar, no K_m) is `scale`: a light of
    // scale 1 matches an RGB light of luminance 1.
    const auto [e, scale] = emission(parts[2]);
    const double Y = emissive_xyz(e, observer(ObserverId::Cie1931_2)).Y / constants::kKm;
    if (!(Y > 0.0)) throw InputError({"--light", 0, spec}, "the emission spectrum has no luminance");
    lights.push_back(make_light(parts, light::Emission(e.scaled(scale / Y))));
  }
  shade::SpectralMaterial m{param_spectrum(o.ambient, "ambient", o.upsample, o.space),
                            param_spectrum(o.diffuse, "diffuse", o.upsample, o.space),
                            param_spectrum(o.specular, "specular", o.upsample, o.space), o.shininess};
  const std::string ga = o.global_ambient == "1,1,1" ? "D65" : o.global_ambient;
  const auto r = shade::shade_spectral(verts, eye, lights, m, param_spectrum(ga, "global-ambient"),
                                       parse_rgb_space(o.space), o.vertices);
  if (!o.out.empty()) {
    std::vector<shade::RGB3> c = r.rgb_spectral;
    if (!o.hdr)
      for (auto& x : c)
        for (double& v : x) v = std::clamp(v, 0.0, 1.0);
    shade::write_shaded(o.out, verts, c, o.hdr);
  }
  double mean = 0.0, mx = 0.0;
  for (double d : r.delta_e2000) {
    mean += d / static_cast<double>(std::max<std::size_t>(1, r.delta_e2000.size()));
    mx = std::max(mx, d);
  }
  Json j;
  j["mode"] = "spectral";
  j["space"] = o.space;
  j["rgb_model"] = rgb_model_definition(parse_rgb_space(o.space));
  j["lab_white"] = "D65, Y = 1";
  j["vertices"] = verts.size();
  j["renormalised_normals"] = r.renormalised;
  j["delta_e2000"] = {{"mean", mean}, {"max", mx}};
  if (!o.out.empty()) j["output"] = o.out;
  if (o.common.json) {
    Json rows = Json::array();
    for (std::size_t i = 0; i < verts.size() && i < 100000; ++i)
      rows.push_back(
          {{"rgb_spectral", r.rgb_spectral[i]}, {"rgb_rgb", r.rgb_model[i]}, {"delta_e2000", r.delta_e2000[i]}});
    j["per_vertex"] = rows;
    return print_json(j);
  }
  std::cout << "spectral shade of " << verts.size() << " vertices: dE2000 vs the RGB model mean " << fmt(mean, 4)
            << ", max " << fmt(mx, 4) << (o.out.empty() ? "" : "; wrote " + o.out) << "\n";
}

void run(const Options& o) {
  const auto verts = shade::read_vertices(o.vertices);
  shade::Viewer eye;
  std::tie(eye.at_infinity, eye.vector) = place(o.view, "view");
  if (!o.out.empty() && !o.force) {
    std::error_code ec;
    if (std::filesystem::exists(o.out, ec)) throw InputError({o.out, 0, "-o"}, "exists; pass --force to replace it");
  }
  if (o.spectral) return run_spectral(o, verts, eye);
  std::vector<light::LightPtr> lights;
  for (const auto& spec : o.lights) {
    // dir:x,y,z:r,g,b  or  pos:x,y,z:r,g,b[:a,b,c]
    const auto parts = split_colon(spec);
    if (parts.size() < 3 || (parts[0] != "dir" && parts[0] != "pos") || parts.size() > 4 ||
        (parts[0] == "dir" && parts.size() == 4))
      throw InputError({"--light", 0, spec}, "use dir:x,y,z:r,g,b or pos:x,y,z:r,g,b[:a,b,c]");
    const shade::RGB3 c = rgb(parts[2], "light");
    lights.push_back(make_light(parts, light::Emission::rgb_only(Eigen::Vector3d(c[0], c[1], c[2]))));
  }
  shade::Material m;
  m.ambient = rgb(o.ambient, "ambient");
  m.diffuse = rgb(o.diffuse, "diffuse");
  m.specular = rgb(o.specular, "specular");
  m.shininess = o.shininess;
  const auto r = shade::shade(verts, eye, lights, m, rgb(o.global_ambient, "global-ambient"), !o.hdr, o.vertices);
  if (!o.out.empty()) shade::write_shaded(o.out, verts, r.colour, o.hdr);
  Json j;
  j["vertices"] = verts.size();
  j["lights"] = lights.size();
  j["renormalised_normals"] = r.renormalised;
  j["clamped_channels"] = r.clamped;
  j["hdr"] = o.hdr;
  if (!o.out.empty()) j["output"] = o.out;
  if (o.common.json) {
    Json rows = Json::array();
    for (std::size_t i = 0; i < verts.size() && i < 100000; ++i)
      rows.push_back({verts[i].p.x(), verts[i].p.y(), verts[i].p.z(), r.colour[i][0], r.colour[i][1], r.colour[i][2]});
    j["colours"] = rows;
    return print_json(j);
  }
  std::cout << "shaded " << verts.size() << " vertices with " << lights.size() << " lights (" << r.renormalised
            << " normals renormalised, " << r.clamped << " channels clamped)"
            << (o.out.empty() ? "" : ": wrote " + o.out) << "\n";
  if (o.out.empty())
    for (std::size_t i = 0; i < verts.size() && i < 20; ++i)
      std::cout << "  " << fmt(verts[i].p.x()) << "," << fmt(verts[i].p.y()) << "," << fmt(verts[i].p.z()) << " -> "
                << fmt(r.colour[i][0]) << "," << fmt(r.colour[i][1]) << "," << fmt(r.colour[i][2]) << "\n";
}

}  // namespace

void register_shade(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("shade", "The lecture's per-vertex Phong job: [x,y,z,nx,ny,nz] -> [x,y,z,r,g,b]");
  cmd->add_option("vertices", o->vertices, "Vertices: .csv (x,y,z,nx,ny,nz), .ply (ascii or binary) or .obj")
      ->required();
  cmd->add_option("--view", o->view,
                  "dir:x,y,z: the direction from the surface towards the camera (V, pointing away from the "
                  "surface; camera at infinity), or pos:x,y,z: the camera's position")
      ->capture_default_str();
  cmd->add_option("--light", o->lights,
                  "dir:x,y,z:r,g,b: the direction from the surface towards the light (L, pointing away from the "
                  "surface; light at infinity), or pos:x,y,z:r,g,b[:a,b,c]: its position and the attenuation "
                  "1/(a + b r + c r^2) (repeatable)");
  cmd->add_option("--ambient", o->ambient, "Material ambient r,g,b")->capture_default_str();
  cmd->add_option("--diffuse", o->diffuse, "Material diffuse r,g,b")->capture_default_str();
  cmd->add_option("--specular", o->specular, "Material specular r,g,b")->capture_default_str();
  cmd->add_option("--shininess", o->shininess, "Phong exponent n")->capture_default_str();
  cmd->add_option("--global-ambient", o->global_ambient, "Ambient light A r,g,b")->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Write .csv or .ply (with vertex colours)");
  cmd->add_flag("--hdr", o->hdr, "Keep values outside [0, 1] (PLY colours as float)");
  cmd->add_flag("--force", o->force, "Replace an existing output");
  cmd->add_flag(
      "--spectral", o->spectral,
      "Spectral variant: lights SPECTRUM[*scale], material numbers or spectra; reports dE2000 against the RGB model");
  cmd->add_option("--space", o->space, "Spectral variant: RGB working space")->capture_default_str();
  cmd->add_option("--upsample", o->upsample,
                  "Spectral variant: turn RGB material colours into spectra with smits1999 | jakob-hanika2019");
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
