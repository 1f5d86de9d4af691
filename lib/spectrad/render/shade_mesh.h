#pragma once
// The meshes of the per-vertex Phong job (spectrad shade): vertices with normals, the faces
// that join them (for PLY output and the rasterised picture), and the material each vertex
// takes from an OBJ file's `usemtl` statements.
//
// OBJ: "v", "vn", "f" (v, v/vt, v//vn, v/vt/vn; 1-based or negative), "usemtl NAME"; polygons
// split into fans. A vertex is a distinct (position, normal, material) of the face corners: the
// first of each position keeps the position's index (so a file whose v i goes with vn i, the
// common case, keeps its order), further ones (a hard edge, a material boundary) follow at the
// end. A position no face references takes the normal of the same index when there are as
// many normals as positions. A corner without a normal takes the area-weighted average of the
// normals of the faces round its position (Gouraud 1971 averaged them; weighting by area is
// the usual refinement), and is counted.
// PLY: io::read_ply (vertices, normals, faces); normals computed the same way when absent.
// CSV: x,y,z,nx,ny,nz, no faces.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "spectrad/render/phong_shade.h"
#include "spectrad/vocabulary.h"

namespace spectrad::shade {

struct ShadeMesh {
  std::vector<Vertex> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::string> vertex_material;  ///< per vertex: the usemtl name in force ("" if none)
  long computed_normals = 0;                 ///< vertices whose normal was computed from faces
};

ShadeMesh read_shade_mesh(const std::string& path);

/// How colours are written: sRGB-encoded 8-bit (IEC 61966-2-1, clamped to [0, 1]: what a mesh
/// viewer shows as is), linear 8-bit (clamped, value x 255), or linear float (unclamped).
enum class Encoding { Srgb8, Linear8, LinearFloat };
/// The vocabulary "encoding".
const Vocabulary<Encoding>& encoding_names();
Encoding parse_encoding(const std::string& name);
const char* to_string(Encoding e);
/// One sentence for file comments and reports.
std::string describe(Encoding e);

/// x,y,z,r,g,b as CSV, or as ASCII PLY with the faces (when there are any) as
/// `element face` / `property list uchar uint vertex_indices`; atomically. The encoding is
/// stated in a PLY comment.
void write_shaded_mesh(const std::string& path, const ShadeMesh& mesh, const std::vector<RGB3>& colours,
                       Encoding encoding);

}  // namespace spectrad::shade
