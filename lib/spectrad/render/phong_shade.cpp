#include "spectrad/render/phong_shade.h"

#include <algorithm>

#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/mesh.h"
#include "spectrad/io/numeric_csv.h"
#include "spectrad/io/text.h"
#include "spectrad/spectrum/cgats.h"

namespace spectrad::shade {

namespace {

// e = normalize(eye - p) or the fixed direction.
Vec3 eye_direction(const Viewer& eye, const Vec3& p, const std::string& source, std::size_t i) {
  if (eye.at_infinity) return eye.vector.normalized();
  const Vec3 e = eye.vector - p;
  if (e.norm() == 0.0)
    throw InputError({source, static_cast<int>(i + 1), "view"}, "the camera is at vertex " + std::to_string(i));
  return e.normalized();
}

Vec3 unit_normal(const Vertex& v, const std::string& source, std::size_t i, long& renormalised) {
  const double len = v.n.norm();
  if (!(len > 0.0) || !std::isfinite(len))
    throw InputError({source, static_cast<int>(i + 1), "normal"},
                     "vertex " + std::to_string(i) + " has a zero or non-finite normal");
  if (std::abs(len - 1.0) > 1e-9) ++renormalised;
  return v.n / len;
}

// The light's direction and colour at vertex i: a delta light, one sample, no randomness.
light::LightSample light_at(const light::Light& light, const Vec3& p, const SampledWavelengths& l,
                            const std::string& source, std::size_t i) {
  if (!light.is_delta()) throw InputError({source, 0, "light"}, "the Phong job takes point and directional lights");
  light::LightSample s = light.sample(p, Eigen::Vector2d(0.5, 0.5), l);
  if (!s.valid)
    throw InputError({source, static_cast<int>(i + 1), "light"}, "a light is at vertex " + std::to_string(i));
  return s;
}

}  // namespace

ShadeResult shade(const std::vector<Vertex>& vs, const Viewer& eye, const std::vector<light::LightPtr>& lights,
                  const Material& m, const RGB3& ga, bool clamp, const std::string& source) {
  if (!(m.shininess >= 0.0) || !std::isfinite(m.shininess))
    throw InputError({source, 0, "shininess"}, "must be finite and >= 0");
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  ShadeResult r;
  r.colour.reserve(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Vec3 n = unit_normal(vs[i], source, i, r.renormalised);
    const Vec3 e = eye_direction(eye, vs[i].p, source, i);
    RGB3 c{};
    for (int k = 0; k < 3; ++k) c[k] = ga[k] * m.ambient[k];
    for (const auto& L : lights) {
      const light::LightSample s = light_at(*L, vs[i].p, rgb, source, i);  // s.L = L_l att_l
      const Vec3& l = s.wi;
      const double nl = n.dot(l);
      if (nl <= 0.0) continue;  // the light does not reach a surface facing away from it
      const Vec3 refl = 2.0 * nl * n - l;
      const double spec = std::pow(std::max(0.0, e.dot(refl)), m.shininess);
      for (int k = 0; k < 3; ++k) c[k] += s.L[k] * (m.diffuse[k] * nl + m.specular[k] * spec);
    }
    if (clamp)
      for (double& x : c)
        if (x < 0.0 || x > 1.0) {
          x = std::clamp(x, 0.0, 1.0);
          ++r.clamped;
        }
    r.colour.push_back(c);
  }
  return r;
}

SpectralShadeResult shade_spectral(const std::vector<Vertex>& vs, const Viewer& eye,
                                   const std::vector<light::LightPtr>& lights, const SpectralMaterial& m,
                                   const Spectrum& ga, RgbSpace space, const std::string& source) {
  if (!(m.shininess >= 0.0) || !std::isfinite(m.shininess))
    throw InputError({source, 0, "shininess"}, "must be finite and >= 0");
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(space), Ni = N.inverse();
  auto v3 = [](const XYZ& c) { return Eigen::Vector3d(c.X, c.Y, c.Z); };
  // By linearity each term's XYZ is a constant times a vertex-dependent factor (the light's
  // falloff and the cosines): the integral of c R cmf for a light continuum c and coefficient
  // R (the ambient light normalised to Y = 1). The light's RGB-model colour comes from the
  // same weights as the term (one tristimulus method for both), so a white coefficient gives
  // the same colour in both models.
  struct Term {
    Eigen::Vector3d xyz, rgb;
  };
  auto term = [&](const Spectrum& coefficient, const Spectrum& light, bool unit_luminance) {
    const TristimulusWeights w = TristimulusWeights::reflectance(light, {&coefficient}, obs);
    const double k = unit_luminance ? 0.01 : 1.0 / w.scale();  // Y = 1, or the light's own Y
    const Eigen::Vector3d e = Ni * v3(w.white()) * k;          // the light's RGB-model value
    return Term{v3(w.apply(coefficient)) * k, e.cwiseProduct(rgb_model_reflectance(coefficient, space))};
  };
  const Term ambient = term(m.ambient, ga, true);
  std::vector<Term> diffuse, specular;
  for (const auto& l : lights) {
    if (!l->emission().has_spectrum())
      throw InputError({source, 0, "light"}, "the spectral Phong job needs lights with an emission spectrum");
    diffuse.push_back(term(m.diffuse, l->emission().continuum(), false));
    specular.push_back(term(m.specular, l->emission().continuum(), false));
  }
  const SampledWavelengths probe = SampledWavelengths::single(560.0);  // for the geometry (s.scale) only
  const XYZ white = interchange_white();
  SpectralShadeResult r;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Vec3 n = unit_normal(vs[i], source, i, r.renormalised);
    const Vec3 e = eye_direction(eye, vs[i].p, source, i);
    Eigen::Vector3d X = ambient.xyz, C = ambient.rgb;
    for (std::size_t k = 0; k < lights.size(); ++k) {
      const light::LightSample s = light_at(*lights[k], vs[i].p, probe, source, i);
      const Vec3& l = s.wi;
      const double nl = n.dot(l);
      if (nl <= 0.0) continue;
      const double spec = std::pow(std::max(0.0, e.dot(2.0 * nl * n - l)), m.shininess);
      X += s.scale * (nl * diffuse[k].xyz + spec * specular[k].xyz);
      C += s.scale * (nl * diffuse[k].rgb + spec * specular[k].rgb);
    }
    const Eigen::Vector3d cs = Ni * X;
    const Eigen::Vector3d xm = N * C;
    r.rgb_spectral.push_back({cs[0], cs[1], cs[2]});
    r.rgb_model.push_back({C[0], C[1], C[2]});
    r.delta_e2000.push_back(
        delta_e_2000(to_Lab(XYZ{X[0], X[1], X[2]}, white), to_Lab(XYZ{xm[0], xm[1], xm[2]}, white)));
  }
  return r;
}

namespace {

// PLY through the shared reader (io/mesh.h): the vertex element must carry normals.
std::vector<Vertex> read_ply(const std::string& path) {
  const io::Mesh m = io::read_ply(path, false);
  if (m.normals.size() != m.positions.size())
    throw InputError({path, 0, "nx"}, "vertex property missing (need x y z nx ny nz)");
  std::vector<Vertex> v;
  v.reserve(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) v.push_back({m.positions[i], m.normals[i]});
  return v;
}

// OBJ: "v x y z" and "vn nx ny nz"; a vertex takes the normal its faces give it
// ("f v//vn" or "f v/vt/vn"), or the normal of the same index when there are as many
// normals as vertices and no face says otherwise.
std::vector<Vertex> read_obj(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<Vec3> pos, nrm;
  std::vector<long> assigned;
  int lineno = 0;
  auto num = [&](std::istringstream& ss, const char* field) {
    std::string tok;
    ss >> tok;
    auto x = parse_finite_double(tok);
    if (!x) throw InputError({path, lineno, field}, "'" + tok + "' is not a finite number");
    return *x;
  };
  std::vector<std::pair<long, long>> face_refs;  // (vertex, normal), 0-based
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
    } else if (w == "f") {
      std::string ref;
      while (ss >> ref) {
        const auto a = ref.find('/'), b = ref.rfind('/');
        if (a == std::string::npos || a == b) continue;  // "v" or "v/vt": no normal index
        const auto vi = parse_finite_double(ref.substr(0, a)), ni = parse_finite_double(ref.substr(b + 1));
        if (!vi || !ni) throw InputError({path, ln, "f"}, "bad face reference '" + ref + "'");
        long v = static_cast<long>(*vi), n = static_cast<long>(*ni);
        v = v < 0 ? static_cast<long>(pos.size()) + v : v - 1;
        n = n < 0 ? static_cast<long>(nrm.size()) + n : n - 1;
        if (v < 0 || v >= static_cast<long>(pos.size()) || n < 0 || n >= static_cast<long>(nrm.size()))
          throw InputError({path, ln, "f"}, "face reference '" + ref + "' is out of range");
        face_refs.emplace_back(v, n);
      }
    }
    if (pos.size() > 50'000'000) throw InputError({path, ln, "v"}, "more than 5e7 vertices");
  });
  assigned.assign(pos.size(), -1);
  for (const auto& [v, n] : face_refs)
    if (assigned[v] < 0) assigned[v] = n;
  std::vector<Vertex> out;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    long n = assigned[i];
    if (n < 0 && nrm.size() == pos.size()) n = static_cast<long>(i);
    if (n < 0) throw InputError({path, 0, "vn"}, "vertex " + std::to_string(i) + " has no normal");
    out.push_back({pos[i], nrm[static_cast<std::size_t>(n)]});
  }
  return out;
}

}  // namespace

std::vector<Vertex> read_vertices(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".ply") return read_ply(path);
  if (ext == ".obj") return read_obj(path);
  if (ext != ".csv") throw InputError({path, 0, ""}, "vertices must be .csv (x,y,z,nx,ny,nz), .ply or .obj");
  const NumericTable t = read_numeric_csv(path, {"x", "y", "z", "nx", "ny", "nz"});
  std::vector<Vertex> v;
  for (const auto& r : t.rows) v.push_back({Vec3(r[0], r[1], r[2]), Vec3(r[3], r[4], r[5])});
  return v;
}

void write_shaded(const std::string& path, const std::vector<Vertex>& v, const std::vector<RGB3>& c, bool hdr) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (ext != ".csv" && ext != ".ply") throw InputError({path, 0, "-o"}, "output must be .csv or .ply");
  io::write_file_atomically(path, [&](std::ostream& out) {
    out.precision(17);
    if (ext == ".csv") {
      out << "x,y,z,r,g,b\n";
      for (std::size_t i = 0; i < v.size(); ++i)
        out << v[i].p.x() << "," << v[i].p.y() << "," << v[i].p.z() << "," << c[i][0] << "," << c[i][1] << ","
            << c[i][2] << "\n";
      return;
    }
    out << "ply\nformat ascii 1.0\ncomment spectrad shade: per-vertex Phong colours\nelement vertex " << v.size()
        << "\nproperty double x\nproperty double y\nproperty double z\n";
    const char* type = hdr ? "float" : "uchar";
    out << "property " << type << " red\nproperty " << type << " green\nproperty " << type << " blue\nend_header\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out << v[i].p.x() << " " << v[i].p.y() << " " << v[i].p.z();
      for (int k = 0; k < 3; ++k) {
        if (hdr)
          out << " " << c[i][k];
        else
          out << " " << static_cast<int>(std::lround(std::clamp(c[i][k], 0.0, 1.0) * 255.0));
      }
      out << "\n";
    }
  });
}

}  // namespace spectrad::shade
