#pragma once
// spectrad shade (Python: spectrad.shade(vertices=..., light=[...], ...)): the lecture's
// per-vertex Phong job, [x,y,z,nx,ny,nz] -> [x,y,z,r,g,b] (render/phong_shade.h), from a CSV,
// PLY or OBJ, with several lights (at infinity, or at a position with the attenuation
// 1/(a + b r + c r^2)) and materials; optionally its picture (.png), the shaded mesh (.ply) or
// table (.csv); or the spectral variant against the RGB model (Delta E 2000 per vertex).
// Python's spectrad.phong_vertices is the same equation on arrays in memory.
//
// The lights, the materials and the colours are given in the command line's small language
// (docs/cli.md): "dir:x,y,z:r,g,b", "NAME:diffuse=0.5;shininess=20", "0.2" or "r,g,b" or a
// spectrum's name; the job parses them (InputError naming the parameter), once for both front ends.
#include <string>
#include <vector>

#include "spectrad/api/job.h"

namespace spectrad::api {

struct ShadeRequest {
  std::string vertices;             ///< .csv, .ply or .obj
  std::string view = "dir:0,0,1";   ///< dir:x,y,z (towards the camera) or pos:x,y,z
  std::vector<std::string> lights;  ///< dir:x,y,z:COLOUR or pos:x,y,z:COLOUR[:a,b,c]
  std::string ambient = "0,0,0", diffuse = "0,0,0", specular = "0,0,0";
  double shininess = 1.0;
  std::string global_ambient = "1,1,1";
  std::string highlight = "light";        ///< light (plastic) | surface (metal)
  std::string colour;                     ///< a metal's surface colour ("": from its diffuse)
  std::vector<std::string> materials;     ///< NAME:key=value;...
  std::vector<std::string> assign;        ///< NAME:FIRST-LAST
  std::string out;                        ///< .png, .ply or .csv ("": none)
  std::string encoding;                   ///< "" (srgb8; linear-float with hdr) | srgb8 | linear8 | linear-float
  std::string interpolation = "gouraud";  ///< picture: gouraud | phong
  std::string size = "512x512";           ///< picture: WxH or W,H
  int samples = 2;                        ///< picture: per pixel side
  std::string background = "0.05,0.05,0.05";
  bool hdr = false, force = false, spectral = false;
  std::string space = "lin_rec709";  ///< the spectral variant's working space
  std::string upsample;              ///< the spectral variant: RGB colours to spectra ("": refused)
};

/// Shades (and writes the output when given). The report: parameters (every one, defaults
/// included), vertices, faces, computed_normals, lights, renormalised_normals, per_material,
/// ignored_usemtl, output and written {path, kind, ...}; the RGB variant clamped_channels, hdr,
/// colour_meaning and colours [[x, y, z, r, g, b], ...]; the spectral variant mode, space,
/// rgb_model, lab_white, delta_e2000 {mean, max} and per_vertex [{rgb_spectral, rgb_rgb,
/// delta_e2000}]; at most 100000 rows.
Report shade(const ShadeRequest& q);

/// The job's parameters and the typed request from bound arguments.
const std::vector<ParamSpec>& shade_params();
ShadeRequest shade_request(const Bound& b);

}  // namespace spectrad::api
