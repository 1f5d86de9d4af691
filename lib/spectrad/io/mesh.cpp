#include "spectrad/io/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "spectrad/error.h"
#include "spectrad/io/text.h"

namespace spectrad::io {

namespace {

constexpr std::size_t kMaxVertices = 50'000'000;
constexpr std::size_t kMaxTriangles = 100'000'000;

std::string lower_extension(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void add_fan(Mesh& m, const std::vector<std::uint32_t>& poly, const std::string& path, int line) {
  if (poly.size() < 3) throw InputError({path, line, "f"}, "a face needs at least 3 vertices");
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    if (m.triangles.size() >= kMaxTriangles) throw InputError({path, line, "f"}, "more than 1e8 triangles");
    m.triangles.push_back({poly[0], poly[k], poly[k + 1]});
  }
}

// Whitespace-separated tokens of a line, as views into it (no allocation per token).
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  bool next(std::string_view& tok) {
    while (i_ < s_.size() && space(s_[i_])) ++i_;
    if (i_ >= s_.size()) return false;
    const std::size_t j = i_;
    while (i_ < s_.size() && !space(s_[i_])) ++i_;
    tok = s_.substr(j, i_ - j);
    return true;
  }

 private:
  // The C locale's white space, as istream's >> skips it.
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
  std::string_view s_;
  std::size_t i_ = 0;
};

// The (position, normal) pair of a face corner, hashed for the corner map.
struct CornerHash {
  std::size_t operator()(const std::array<long, 3>& k) const noexcept {
    return std::hash<std::uint64_t>()(
        (static_cast<std::uint64_t>(k[0]) * 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(k[1])) *
            0xbf58476d1ce4e5b9ULL ^
        static_cast<std::uint64_t>(k[2]));
  }
};

Mesh read_obj(const std::string& path) {
  const std::string text = read_text_file(path, std::size_t{2} << 30);
  std::vector<Eigen::Vector3d> pos, nrm;
  std::vector<Eigen::Vector2d> tex;
  std::unordered_map<std::array<long, 3>, std::uint32_t, CornerHash> corner;  // (v, vt, vn) -> output vertex
  Mesh m;
  bool any_normal = false, any_without = false, any_uv = false, any_without_uv = false;
  std::vector<std::uint32_t> poly;
  text::for_each_line(text, path, [&](int ln, std::string_view raw) {
    Tokens ts(raw);
    std::string_view w;
    if (!ts.next(w) || w[0] == '#') return;
    auto vec = [&](const char* field) {
      Eigen::Vector3d x;
      for (int k = 0; k < 3; ++k) {
        std::string_view tok;
        ts.next(tok);
        const auto d = parse_finite_double(tok);
        if (!d) throw InputError({path, ln, field}, "'" + std::string(tok) + "' is not a finite number");
        x[k] = *d;
      }
      return x;
    };
    if (w == "v") {
      if (pos.size() >= kMaxVertices) throw InputError({path, ln, "v"}, "more than 5e7 vertices");
      pos.push_back(vec("v"));
    } else if (w == "vn") {
      if (nrm.size() >= kMaxVertices) throw InputError({path, ln, "vn"}, "more than 5e7 normals");
      nrm.push_back(vec("vn"));
    } else if (w == "vt") {
      if (tex.size() >= kMaxVertices) throw InputError({path, ln, "vt"}, "more than 5e7 texture coordinates");
      Eigen::Vector2d t = Eigen::Vector2d::Zero();  // "vt u [v [w]]": v defaults to 0, w is unused
      std::string_view tok;
      for (int k = 0; k < 3 && ts.next(tok); ++k) {
        const auto d = parse_finite_double(tok);
        if (!d) throw InputError({path, ln, "vt"}, "'" + std::string(tok) + "' is not a finite number");
        if (k < 2) t[k] = *d;
      }
      if (tok.empty()) throw InputError({path, ln, "vt"}, "needs at least u");
      tex.push_back(t);
    } else if (w == "f") {
      poly.clear();
      std::string_view ref;
      while (ts.next(ref)) {
        const auto a = ref.find('/'), b = ref.rfind('/');
        auto index = [&](std::string_view s, std::size_t count, const char* what) -> long {
          const auto d = parse_finite_double(s);
          if (!d || *d != std::floor(*d) || *d == 0.0)
            throw InputError({path, ln, "f"}, "bad " + std::string(what) + " reference '" + std::string(ref) + "'");
          // Range first: converting a double beyond long's range is undefined (the fuzzer's
          // first find: a 150-digit index).
          if (std::abs(*d) > static_cast<double>(count))
            throw InputError({path, ln, "f"}, "face reference '" + std::string(ref) + "' is out of range");
          long i = static_cast<long>(*d);
          i = i < 0 ? static_cast<long>(count) + i : i - 1;
          if (i < 0 || i >= static_cast<long>(count))
            throw InputError({path, ln, "f"}, "face reference '" + std::string(ref) + "' is out of range");
          return i;
        };
        const long v = index(ref.substr(0, a), pos.size(), "vertex");
        long n = -1, t = -1;
        if (a != std::string_view::npos && b != a && b + 1 < ref.size())
          n = index(ref.substr(b + 1), nrm.size(), "normal");
        if (a != std::string_view::npos) {
          const std::string_view vt = b == a ? ref.substr(a + 1) : ref.substr(a + 1, b - a - 1);
          if (!vt.empty()) t = index(vt, tex.size(), "texture coordinate");
        }
        (n >= 0 ? any_normal : any_without) = true;
        (t >= 0 ? any_uv : any_without_uv) = true;
        auto [it, inserted] = corner.try_emplace({v, t, n}, static_cast<std::uint32_t>(m.positions.size()));
        if (inserted) {
          m.positions.push_back(pos[static_cast<std::size_t>(v)]);
          m.normals.push_back(n >= 0 ? nrm[static_cast<std::size_t>(n)] : Eigen::Vector3d::Zero());
          m.uvs.push_back(t >= 0 ? tex[static_cast<std::size_t>(t)] : Eigen::Vector2d::Zero());
        }
        poly.push_back(it->second);
      }
      add_fan(m, poly, path, ln);
    }
  });
  if (m.triangles.empty()) throw InputError({path, 0, "f"}, "no faces");
  if (any_normal && any_without) throw InputError({path, 0, "f"}, "some face corners have normals and some do not");
  if (!any_normal) m.normals.clear();
  if (any_uv && any_without_uv)
    throw InputError({path, 0, "f"}, "some face corners have texture coordinates and some do not");
  if (!any_uv) m.uvs.clear();
  return m;
}

struct PlyProperty {
  std::string type, name;
  bool list = false;
  std::string count_type;
};

int type_size(const std::string& t, const std::string& path, int line) {
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  throw InputError({path, line, "property"}, "unknown PLY property type '" + t + "'");
}

double decode(const char* b, const std::string& t) {
  if (t == "char" || t == "int8") return static_cast<signed char>(b[0]);
  if (t == "uchar" || t == "uint8") return static_cast<unsigned char>(b[0]);
  if (t == "short" || t == "int16") {
    std::int16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  if (t == "ushort" || t == "uint16") {
    std::uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  if (t == "int" || t == "int32") {
    std::int32_t v;
    std::memcpy(&v, b, 4);
    return v;
  }
  if (t == "uint" || t == "uint32") {
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
  }
  if (t == "float" || t == "float32") {
    float v;
    std::memcpy(&v, b, 4);
    return v;
  }
  double v;
  std::memcpy(&v, b, 8);
  return v;
}

}  // namespace

Mesh read_ply(const std::string& path, bool require_faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open file");
  std::string line;
  int lineno = 1;
  if (!std::getline(in, line) || text::trim(line) != "ply") throw InputError({path, 1, "magic"}, "not a PLY file");
  struct Element {
    std::string name;
    long count = 0;
    std::vector<PlyProperty> props;
  };
  std::vector<Element> elements;
  bool binary = false, ended = false;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ss(text::trim(line));
    std::string w;
    ss >> w;
    if (w == "format") {
      std::string f;
      ss >> f;
      if (f == "binary_little_endian")
        binary = true;
      else if (f != "ascii")
        throw InputError({path, lineno, "format"}, "only ascii and binary_little_endian PLY are supported");
    } else if (w == "element") {
      Element e;
      std::string count;
      ss >> e.name >> count;
      const auto c = parse_finite_double(count);
      if (!c || *c < 0 || *c != std::floor(*c) || *c > 1e9)
        throw InputError({path, lineno, "element " + e.name}, "bad count '" + count + "'");
      e.count = static_cast<long>(*c);
      if (e.name == "vertex" && e.count > static_cast<long>(kMaxVertices))
        throw InputError({path, lineno, "element vertex"}, "more than 5e7 vertices");
      if (e.name == "face" && e.count > static_cast<long>(kMaxTriangles))
        throw InputError({path, lineno, "element face"}, "more than 1e8 faces");
      elements.push_back(e);
    } else if (w == "property") {
      if (elements.empty()) throw InputError({path, lineno, "property"}, "property before any element");
      PlyProperty p;
      ss >> p.type;
      if (p.type == "list") {
        p.list = true;
        ss >> p.count_type >> p.type;
        type_size(p.count_type, path, lineno);
      }
      type_size(p.type, path, lineno);
      ss >> p.name;
      elements.back().props.push_back(p);
    } else if (w == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended) throw InputError({path, lineno, "end_header"}, "header does not end");
  Mesh m;
  bool have_vertex = false, have_face = false;
  for (const Element& e : elements) {
    if (have_vertex && (have_face || !require_faces)) break;  // later elements are ignored
    int ix[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    int fi = -1;
    static const char* names[6] = {"x", "y", "z", "nx", "ny", "nz"};
    // Texture coordinates under their common names (the first pair found).
    static const char* uv_names[4][2] = {
        {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
    for (std::size_t j = 0; j < e.props.size(); ++j) {
      for (int k = 0; k < 6; ++k)
        if (e.props[j].name == names[k] && !e.props[j].list) ix[k] = static_cast<int>(j);
      for (const auto& uvn : uv_names)
        for (int k = 0; k < 2; ++k)
          if (e.props[j].name == uvn[k] && !e.props[j].list && ix[6 + k] < 0) ix[6 + k] = static_cast<int>(j);
      if (e.props[j].list && (e.props[j].name == "vertex_indices" || e.props[j].name == "vertex_index"))
        fi = static_cast<int>(j);
    }
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex) {
      for (int k = 0; k < 3; ++k)
        if (ix[k] < 0) throw InputError({path, 0, names[k]}, "vertex property missing (need x y z)");
      m.positions.reserve(static_cast<std::size_t>(e.count));
    }
    if (is_face && fi < 0) throw InputError({path, 0, "vertex_indices"}, "face element has no vertex_indices list");
    const bool normals = is_vertex && ix[3] >= 0 && ix[4] >= 0 && ix[5] >= 0;
    const bool uvs = is_vertex && ix[6] >= 0 && ix[7] >= 0;
    // A binary element without properties occupies no bytes, whatever its count (a header
    // claiming 10^8 of them must not cost 10^8 iterations).
    if (binary && e.props.empty()) continue;
    for (long i = 0; i < e.count; ++i) {
      const std::string where = e.name + " " + std::to_string(i);
      std::istringstream row;
      if (!binary) {
        if (!std::getline(in, line))
          throw InputError({path, lineno, where}, "file ends inside the " + e.name + " data");
        ++lineno;
        row.str(line);
      }
      auto read_value = [&](const std::string& type, const std::string& field) -> double {
        if (binary) {
          char buf[8];
          if (!in.read(buf, type_size(type, path, 0)))
            throw InputError({path, 0, where}, "file ends inside the " + e.name + " data");
          return decode(buf, type);
        }
        std::string tok;
        row >> tok;
        const auto d = parse_finite_double(tok);
        if (!d) {
          std::string msg = "'" + tok;
          msg += "' is not a finite number (";
          msg += where;
          msg += ")";
          throw InputError({path, lineno, field}, msg);
        }
        return *d;
      };
      std::vector<double> vals(e.props.size(), 0.0);
      std::vector<std::uint32_t> poly;
      for (std::size_t j = 0; j < e.props.size(); ++j) {
        const PlyProperty& p = e.props[j];
        if (!p.list) {
          vals[j] = read_value(p.type, p.name);
          continue;
        }
        const double n = read_value(p.count_type, p.name);
        if (n < 0 || n > 1000 || n != std::floor(n))
          throw InputError({path, binary ? 0 : lineno, p.name}, "bad list length (" + where + ")");
        for (int k = 0; k < static_cast<int>(n); ++k) {
          const double idx = read_value(p.type, p.name);
          if (static_cast<int>(j) == fi) {
            if (idx < 0 || idx != std::floor(idx) || idx >= static_cast<double>(m.positions.size()))
              throw InputError({path, binary ? 0 : lineno, p.name}, "vertex index out of range (" + where + ")");
            poly.push_back(static_cast<std::uint32_t>(idx));
          }
        }
      }
      if (is_vertex) {
        const Eigen::Vector3d q(vals[ix[0]], vals[ix[1]], vals[ix[2]]);
        if (!q.allFinite()) throw InputError({path, binary ? 0 : lineno, "x"}, "not finite (" + where + ")");
        m.positions.push_back(q);
        if (normals) {
          const Eigen::Vector3d nn(vals[ix[3]], vals[ix[4]], vals[ix[5]]);
          if (!nn.allFinite()) throw InputError({path, binary ? 0 : lineno, "nx"}, "not finite (" + where + ")");
          m.normals.push_back(nn);
        }
        if (uvs) {
          const Eigen::Vector2d t(vals[ix[6]], vals[ix[7]]);
          if (!t.allFinite()) throw InputError({path, binary ? 0 : lineno, "u"}, "not finite (" + where + ")");
          m.uvs.push_back(t);
        }
      }
      if (is_face) add_fan(m, poly, path, binary ? 0 : lineno);
    }
    have_vertex = have_vertex || is_vertex;
    have_face = have_face || is_face;
  }
  if (!have_vertex) throw InputError({path, 0, "element vertex"}, "no vertex element");
  if (require_faces && m.triangles.empty()) throw InputError({path, 0, "element face"}, "no faces");
  return m;
}

Mesh read_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path);
  throw InputError({path, 0, "file"}, "meshes must be .obj or .ply");
}

}  // namespace spectrad::io
