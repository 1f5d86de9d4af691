#include "spectrad/render/shade_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include <Eigen/Geometry>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/mesh.h"
#include "spectrad/io/numeric_csv.h"
#include "spectrad/io/text.h"

namespace spectrad::shade {
namespace {

std::string extension(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext;
}

// Area-weighted normals of the faces round each position (unnormalised sums of edge crosses).
std::vector<Vec3> face_normals(const std::vector<Vec3>& pos, const std::vector<std::array<long, 3>>& tri) {
  std::vector<Vec3> n(pos.size(), Vec3::Zero());
  for (const auto& t : tri) {
    const Vec3 c = (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]);
    for (long v : t) n[static_cast<std::size_t>(v)] += c;
  }
  return n;
}

ShadeMesh read_obj(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<Vec3> pos, nrm;
  std::vector<std::string> materials{""};
  struct Corner {
    long v, n;
    int material;
  };
  std::vector<std::array<Corner, 3>> faces;
  int lineno = 0, current = 0;
  auto num = [&](std::istringstream& ss, const char* field) {
    std::string tok;
    ss >> tok;
    auto x = parse_finite_double(tok);
    if (!x) throw InputError({path, lineno, field}, "'" + tok + "' is not a finite number");
    return *x;
  };
  text::for_each_line(text, path, [&](int ln, std::string_view raw) {
    lineno = ln;
    const std::string t = text::trim(raw);
    if (t.empty() || t[0] == '#') return;
    std::istringstream ss(t);
    std::string w;
    ss >> w;
    if (w == "v") {
      const double x = num(ss, "v.x"), y = num(ss, "v.y"), z = num(ss, "v.z");
      pos.emplace_back(x, y, z);
    } else if (w == "vn") {
      const double x = num(ss, "vn.x"), y = num(ss, "vn.y"), z = num(ss, "vn.z");
      nrm.emplace_back(x, y, z);
    } else if (w == "usemtl") {
      std::string name;
      ss >> name;
      auto it = std::find(materials.begin(), materials.end(), name);
      if (it == materials.end()) it = materials.insert(materials.end(), name);
      current = static_cast<int>(it - materials.begin());
    } else if (w == "f") {
      std::vector<Corner> poly;
      std::string ref;
      while (ss >> ref) {
        const auto a = ref.find('/'), b = ref.rfind('/');
        const auto vi = parse_finite_double(ref.substr(0, a));
        std::optional<double> ni;
        if (a != std::string::npos && b != a) {
          ni = parse_finite_double(ref.substr(b + 1));
          if (!ni) throw InputError({path, ln, "f"}, "bad face reference '" + ref + "'");
        }
        if (!vi) throw InputError({path, ln, "f"}, "bad face reference '" + ref + "'");
        // An index must be a whole number no larger than the file can hold (5e7 vertices),
        // checked before the conversion to an integer (a larger double does not fit a long).
        for (const double x : {*vi, ni.value_or(1.0)})
          if (x != std::floor(x) || std::abs(x) > 1e9)
            throw InputError({path, ln, "f"}, "face reference '" + ref + "' is out of range");
        long v = static_cast<long>(*vi), n = ni ? static_cast<long>(*ni) : 0;
        v = v < 0 ? static_cast<long>(pos.size()) + v : v - 1;
        n = !ni ? -1 : n < 0 ? static_cast<long>(nrm.size()) + n : n - 1;
        if (v < 0 || v >= static_cast<long>(pos.size()) || (ni && (n < 0 || n >= static_cast<long>(nrm.size()))))
          throw InputError({path, ln, "f"}, "face reference '" + ref + "' is out of range");
        poly.push_back({v, n, current});
      }
      if (poly.size() < 3) throw InputError({path, ln, "f"}, "a face needs at least 3 corners");
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) faces.push_back({poly[0], poly[i], poly[i + 1]});
    }
    if (pos.size() > 50'000'000) throw InputError({path, ln, "v"}, "more than 5e7 vertices");
  });
  // Area-weighted normals for corners without one.
  std::vector<std::array<long, 3>> by_position;
  by_position.reserve(faces.size());
  for (const auto& f : faces) by_position.push_back({f[0].v, f[1].v, f[2].v});
  const std::vector<Vec3> computed = face_normals(pos, by_position);
  ShadeMesh m;
  m.vertices.resize(pos.size());
  m.vertex_material.assign(pos.size(), "");
  std::vector<char> placed(pos.size(), 0);
  std::map<std::tuple<long, long, int>, std::uint32_t> index;
  auto vertex_of = [&](const Corner& c) -> std::uint32_t {
    const auto key = std::make_tuple(c.v, c.n, c.material);
    if (auto it = index.find(key); it != index.end()) return it->second;
    const Vec3 n = c.n >= 0 ? nrm[static_cast<std::size_t>(c.n)] : computed[static_cast<std::size_t>(c.v)];
    if (c.n < 0 && !(n.norm() > 0.0))
      throw InputError({path, 0, "vn"}, "vertex " + std::to_string(c.v + 1) + " has no normal and no face area");
    std::uint32_t i;
    if (!placed[static_cast<std::size_t>(c.v)]) {
      i = static_cast<std::uint32_t>(c.v);
      placed[static_cast<std::size_t>(c.v)] = 1;
    } else {
      i = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.emplace_back();
      m.vertex_material.emplace_back();
    }
    m.vertices[i] = {pos[static_cast<std::size_t>(c.v)], n};
    m.vertex_material[i] = materials[static_cast<std::size_t>(c.material)];
    if (c.n < 0) ++m.computed_normals;
    index.emplace(key, i);
    return i;
  };
  for (const auto& f : faces) m.triangles.push_back({vertex_of(f[0]), vertex_of(f[1]), vertex_of(f[2])});
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (placed[i]) continue;
    if (nrm.size() != pos.size())
      throw InputError({path, 0, "vn"}, "vertex " + std::to_string(i + 1) + " has no normal (no face gives it one)");
    m.vertices[i] = {pos[i], nrm[i]};
  }
  return m;
}

ShadeMesh read_ply_mesh(const std::string& path) {
  const io::Mesh in = io::read_ply(path, false);
  ShadeMesh m;
  m.triangles = in.triangles;
  std::vector<Vec3> normals = in.normals;
  if (normals.size() != in.positions.size()) {
    if (in.triangles.empty()) throw InputError({path, 0, "nx"}, "vertex property missing (need x y z nx ny nz)");
    std::vector<std::array<long, 3>> t;
    for (const auto& f : in.triangles) t.push_back({f[0], f[1], f[2]});
    normals = face_normals(in.positions, t);
    for (std::size_t i = 0; i < normals.size(); ++i)
      if (!(normals[i].norm() > 0.0))
        throw InputError({path, 0, "nx"}, "vertex " + std::to_string(i) + " has no normal and no face area");
    m.computed_normals = static_cast<long>(normals.size());
  }
  for (std::size_t i = 0; i < in.positions.size(); ++i) m.vertices.push_back({in.positions[i], normals[i]});
  m.vertex_material.assign(m.vertices.size(), "");
  return m;
}

}  // namespace

ShadeMesh read_shade_mesh(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == ".ply") return read_ply_mesh(path);
  if (ext == ".obj") return read_obj(path);
  if (ext != ".csv") throw InputError({path, 0, ""}, "vertices must be .csv (x,y,z,nx,ny,nz), .ply or .obj");
  const NumericTable t = read_numeric_csv(path, {"x", "y", "z", "nx", "ny", "nz"});
  ShadeMesh m;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    const Vec3 n(r[3], r[4], r[5]);
    // Checked here, where the row's line is known (the header and comments are lines too).
    if (!(n.cwiseAbs().maxCoeff() > 0.0))
      throw InputError({path, t.lines[k], "nx"}, "vertex " + std::to_string(k) + " has a zero normal");
    m.vertices.push_back({Vec3(r[0], r[1], r[2]), n});
  }
  m.vertex_material.assign(m.vertices.size(), "");
  return m;
}

const Vocabulary<Encoding>& encoding_names() {
  static constexpr Entry<Encoding> kTerms[] = {
      {Encoding::Srgb8, {"srgb8", "sRGB-encoded 8-bit (IEC 61966-2-1), linear values clamped to [0, 1]", ""}},
      {Encoding::Linear8, {"linear8", "linear 8-bit: round(255 x), x clamped to [0, 1]", ""}},
      {Encoding::LinearFloat, {"linear-float", "linear float, unclamped", ""}},
  };
  static constexpr Vocabulary<Encoding> kVocabulary("encoding", "an encoding", "how shaded colours are written",
                                                    kTerms);
  return kVocabulary;
}

Encoding parse_encoding(const std::string& name) { return encoding_names().parse(name, "encoding", "encoding"); }

const char* to_string(Encoding e) { return encoding_names().name_of(e); }

std::string describe(Encoding e) {
  switch (e) {
    case Encoding::Srgb8:
      return "sRGB-encoded 8-bit (IEC 61966-2-1 transfer function), linear values clamped to [0, 1]";
    case Encoding::Linear8: return "linear 8-bit: round(255 x), x clamped to [0, 1], no transfer function";
    case Encoding::LinearFloat:
    default: return "linear float, unclamped";
  }
}

void write_shaded_mesh(const std::string& path, const ShadeMesh& mesh, const std::vector<RGB3>& c, Encoding encoding) {
  const std::string ext = extension(path);
  if (ext != ".csv" && ext != ".ply") throw InputError({path, 0, "-o"}, "output must be .csv, .ply or .png");
  if (c.size() != mesh.vertices.size()) throw InputError({path, 0, "colours"}, "one colour per vertex");
  auto value = [&](double x) -> std::string {
    switch (encoding) {
      case Encoding::Srgb8: return std::to_string(std::lround(srgb_encode(std::clamp(x, 0.0, 1.0)) * 255.0));
      case Encoding::Linear8: return std::to_string(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
      case Encoding::LinearFloat:
      default: {
        std::ostringstream s;
        s.precision(9);
        s << x;
        return s.str();
      }
    }
  };
  const auto& v = mesh.vertices;
  io::write_file_atomically(path, [&](std::ostream& out) {
    out.precision(17);
    if (ext == ".csv") {
      out << "x,y,z,r,g,b\n";
      for (std::size_t i = 0; i < v.size(); ++i)
        out << v[i].p.x() << "," << v[i].p.y() << "," << v[i].p.z() << "," << value(c[i][0]) << "," << value(c[i][1])
            << "," << value(c[i][2]) << "\n";
      return;
    }
    out << "ply\nformat ascii 1.0\ncomment spectrad shade: per-vertex Phong colours\ncomment colour encoding: "
        << describe(encoding) << "\nelement vertex " << v.size()
        << "\nproperty double x\nproperty double y\nproperty double z\n";
    const char* type = encoding == Encoding::LinearFloat ? "float" : "uchar";
    out << "property " << type << " red\nproperty " << type << " green\nproperty " << type << " blue\n";
    if (!mesh.triangles.empty())
      out << "element face " << mesh.triangles.size() << "\nproperty list uchar uint vertex_indices\n";
    out << "end_header\n";
    for (std::size_t i = 0; i < v.size(); ++i)
      out << v[i].p.x() << " " << v[i].p.y() << " " << v[i].p.z() << " " << value(c[i][0]) << " " << value(c[i][1])
          << " " << value(c[i][2]) << "\n";
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  });
}

}  // namespace spectrad::shade
