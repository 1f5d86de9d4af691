#pragma once
// Triangle meshes from Wavefront OBJ and Stanford PLY files, for scenes.
//
// OBJ: "v x y z", "vn x y z", "vt u [v [w]]", "f a b c ..." with references v, v/vt, v//vn
// or v/vt/vn (1-based, negative = relative to the end); polygons are split into fans. A face
// corner with a normal or texture index gets that normal or those coordinates (a vertex is
// emitted per distinct (v, vt, vn) triple); either every corner has one or none.
// PLY: format ascii 1.0 or binary_little_endian 1.0; element vertex with x, y, z and
// optionally nx, ny, nz and texture coordinates u, v (or s, t, texture_u, texture_v,
// texture_s, texture_t) (float or double; other scalar properties skipped); element face
// with a list property vertex_indices (or vertex_index) of any integer types; polygons
// split into fans; other elements after the faces are ignored.
// Limits, checked before allocating: 5e7 vertices, 1e8 triangles.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spectrad::io {

struct Mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  ///< empty, or one per position
  std::vector<Eigen::Vector2d> uvs;      ///< texture coordinates: empty, or one per position
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// By extension (.obj or .ply). InputError naming the file, line (0 for binary data) and
/// field for malformed input: bad numbers, out-of-range indices, non-finite coordinates.
Mesh read_mesh(const std::string& path);

/// A PLY file's vertices (positions, and normals when the vertex element has nx ny nz) and,
/// when present, faces; `require_faces` false accepts a vertex-only file (point sets, the
/// per-vertex shading job).
Mesh read_ply(const std::string& path, bool require_faces = true);

}  // namespace spectrad::io
