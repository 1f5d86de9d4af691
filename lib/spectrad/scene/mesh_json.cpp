// A mesh shape's inline geometry and its placement (scene_json.cpp reads the rest of the shape):
// "positions", "indices", "normals", "uv" as flat arrays (the layout of pbrt-v4's trianglemesh),
// and "scale" + "translate" or a 4 x 4 "transform" (row-major, affine), with "flip_normals".
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "spectrad/scene/detail/json_values.h"

namespace spectrad::scene::json_values {

namespace {

// The most numbers an inline array may hold: 3 x 2^26 (a 64-million-vertex mesh belongs in a file).
constexpr std::size_t kMaxInline = 3u << 26;

std::vector<double> flat_numbers(Obj& o, const std::string& key, std::size_t group) {
  const json& v = o.raw(key);
  if (!v.is_array() || v.empty() || v.size() % group != 0)
    o.fail("must be a non-empty flat array of numbers, " + std::to_string(group) + " per item", key);
  if (v.size() > kMaxInline) o.fail("has more than " + std::to_string(kMaxInline) + " numbers (use a mesh file)", key);
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      o.fail("item " + std::to_string(i) + " is not a finite number", key);
    out.push_back(v[i].get<double>());
  }
  return out;
}

}  // namespace

io::Mesh inline_mesh(Obj& o) {
  if (!o.has("positions")) o.fail("needs a \"file\" or inline \"positions\" and \"indices\"", "positions");
  io::Mesh m;
  const std::vector<double> p = flat_numbers(o, "positions", 3);
  for (std::size_t i = 0; i < p.size(); i += 3) m.positions.emplace_back(p[i], p[i + 1], p[i + 2]);
  const std::size_t n = m.positions.size();
  const std::vector<double> idx = flat_numbers(o, "indices", 3);
  for (std::size_t i = 0; i < idx.size(); i += 3) {
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const double d = idx[i + static_cast<std::size_t>(k)];
      if (d != std::floor(d) || d < 0 || d >= static_cast<double>(n))
        o.fail("item " + std::to_string(i + static_cast<std::size_t>(k)) + " (" + std::to_string(d) +
                   ") is not a vertex index in [0, " + std::to_string(n - 1) + "]",
               "indices");
      t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(d);
    }
    m.triangles.push_back(t);
  }
  if (o.has("normals")) {
    const std::vector<double> nv = flat_numbers(o, "normals", 3);
    if (nv.size() != p.size()) o.fail("must hold one normal per position", "normals");
    for (std::size_t i = 0; i < nv.size(); i += 3) m.normals.emplace_back(nv[i], nv[i + 1], nv[i + 2]);
  }
  if (o.has("uv")) {
    const std::vector<double> uv = flat_numbers(o, "uv", 2);
    if (uv.size() / 2 != n) o.fail("must hold one (u, v) per position", "uv");
    for (std::size_t i = 0; i < uv.size(); i += 2) m.uvs.emplace_back(uv[i], uv[i + 1]);
  }
  return m;
}

MeshPlacement mesh_placement(Obj& o) {
  MeshPlacement m;
  m.flip = o.boolean("flip_normals", false);
  if (!o.has("transform")) {
    m.scale = o.positive("scale", 1.0);
    m.offset = o.vec3("translate", Vec3::Zero());
    return m;
  }
  if (o.has("scale") || o.has("translate")) o.fail("give either transform or scale and translate", "transform");
  const std::vector<double> t = flat_numbers(o, "transform", 16);
  if (t.size() != 16) o.fail("must be 16 numbers, a 4 x 4 matrix row by row", "transform");
  if (t[12] != 0.0 || t[13] != 0.0 || t[14] != 0.0 || t[15] != 1.0)
    o.fail("must be affine: its last row 0, 0, 0, 1 (no projection)", "transform");
  Eigen::Matrix3d l;
  l << t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10];
  const double det = l.determinant();
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) o.fail("is singular: it flattens the mesh", "transform");
  m.transformed = true;
  m.linear = l;
  m.offset = Vec3(t[3], t[7], t[11]);
  m.normals = l.inverse().transpose();
  m.mirrors = det < 0.0;
  return m;
}

}  // namespace spectrad::scene::json_values
