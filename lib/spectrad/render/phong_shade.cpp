#include "spectrad/render/phong_shade.h"
#include "spectrad/render/shade_mesh.h"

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
#include "spectrad/spectrum/visible.h"

namespace spectrad::shade {

// e = normalize(eye - p) or the fixed direction.
Vec3 eye_direction(const Viewer& eye, const Vec3& p, const std::string& source, std::size_t i) {
  if (eye.at_infinity) return eye.vector.normalized();
  const Vec3 e = eye.vector - p;
  if (e.norm() == 0.0)
    throw InputError({source, static_cast<int>(i + 1), "view"}, "the camera is at vertex " + std::to_string(i));
  return e.normalized();
}

const Vocabulary<Highlight>& highlight_names() {
  static constexpr Entry<Highlight> kTerms[] = {
      {Highlight::Light, {"light", "the highlight has the light's colour (a dielectric: plastic)", "plastic"}},
      {Highlight::Surface, {"surface", "the highlight has the surface's colour (a metal)", "metal"}},
  };
  static constexpr Vocabulary<Highlight> kVocabulary("highlight", "a highlight", "the colour of a Phong highlight",
                                                     kTerms);
  return kVocabulary;
}

const char* to_string(Highlight h) { return highlight_names().name_of(h); }

RGB3 Material::specular_term() const {
  if (highlight == Highlight::Light) return specular;
  RGB3 c = colour.value_or(diffuse);
  if (!colour) {
    const double mx = std::max({c[0], c[1], c[2]});
    if (!(mx > 0.0))
      throw InputError({name, 0, "colour"},
                       "a metal's highlight takes the surface colour: give the material a colour or a diffuse colour");
    for (double& x : c) x /= mx;
  }
  return {specular[0] * c[0], specular[1] * c[1], specular[2] * c[2]};
}

namespace {

Vec3 unit_normal(const Vertex& v, const std::string& source, std::size_t i, long& renormalised) {
  const double len = v.n.norm();
  if (!(len > 0.0) || !std::isfinite(len))
    throw InputError({source, 0, "normal"},  // the vertex's index: its line is the reader's to know
                     "vertex " + std::to_string(i) + " (from 0) has a zero or non-finite normal");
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

RGB3 phong(const Vec3& p, const Vec3& n, const Vec3& e, const std::vector<light::LightPtr>& lights, const Material& m,
           const RGB3& ga, const std::string& source, std::size_t i) {
  static const SampledWavelengths rgb = SampledWavelengths::rgb();
  const RGB3 ks = m.specular_term();
  RGB3 c{};
  for (int k = 0; k < 3; ++k) c[k] = ga[k] * m.ambient[k];
  for (const auto& L : lights) {
    const light::LightSample s = light_at(*L, p, rgb, source, i);  // s.L = L_l att_l
    const Vec3& l = s.wi;
    const double nl = n.dot(l);
    if (nl <= 0.0) continue;  // the light does not reach a surface facing away from it
    const Vec3 refl = 2.0 * nl * n - l;
    const double spec = std::pow(std::max(0.0, e.dot(refl)), m.shininess);
    for (int k = 0; k < 3; ++k) c[k] += s.L[k] * (m.diffuse[k] * nl + ks[k] * spec);
  }
  return c;
}

ShadeResult shade(const std::vector<Vertex>& vs, const Viewer& eye, const std::vector<light::LightPtr>& lights,
                  const Material& m, const RGB3& ga, bool clamp, const std::string& source) {
  return shade(vs, eye, lights, std::span<const Material>(&m, 1), {}, ga, clamp, source);
}

ShadeResult shade(const std::vector<Vertex>& vs, const Viewer& eye, const std::vector<light::LightPtr>& lights,
                  std::span<const Material> materials, std::span<const int> material_of, const RGB3& ga, bool clamp,
                  const std::string& source) {
  if (materials.empty()) throw InputError({source, 0, "material"}, "no material");
  if (!material_of.empty() && material_of.size() != vs.size())
    throw InputError({source, 0, "material"}, "one material index per vertex");
  for (const Material& m : materials) {
    if (!(m.shininess >= 0.0) || !std::isfinite(m.shininess))
      throw InputError({m.name, 0, "shininess"}, "must be finite and >= 0");
    (void)m.specular_term();
  }
  ShadeResult r;
  r.colour.reserve(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const int mi = material_of.empty() ? 0 : material_of[i];
    if (mi < 0 || mi >= static_cast<int>(materials.size()))
      throw InputError({source, static_cast<int>(i + 1), "material"}, "material index out of range");
    const Vec3 n = unit_normal(vs[i], source, i, r.renormalised);
    const Vec3 e = eye_direction(eye, vs[i].p, source, i);
    RGB3 c = phong(vs[i].p, n, e, lights, materials[static_cast<std::size_t>(mi)], ga, source, i);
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
  return shade_spectral(vs, eye, lights, std::span<const SpectralMaterial>(&m, 1), {}, ga, space, source);
}

namespace {
// A metal's specular spectrum: k_s(lambda) C(lambda), C its colour or its diffuse spectrum
// scaled to a largest value of 1, tabulated at 1 nm over 360-830 nm.
Spectrum specular_term(const SpectralMaterial& m) {
  if (m.highlight == Highlight::Light) return m.specular;
  const WavelengthGrid g = WavelengthGrid::regular(kVisibleMinNm, kVisibleMaxNm, 1.0);
  std::vector<double> c(g.size()), v(g.size());
  double mx = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    c[i] = m.colour ? (*m.colour)(g[i]) : m.diffuse(g[i]);
    mx = std::max(mx, c[i]);
  }
  if (!m.colour && !(mx > 0.0))
    throw InputError({m.name, 0, "colour"},
                     "a metal's highlight takes the surface colour: give the material a colour or a diffuse colour");
  const double k = m.colour ? 1.0 : 1.0 / mx;
  for (std::size_t i = 0; i < g.size(); ++i) v[i] = m.specular(g[i]) * c[i] * k;
  return Spectrum(g, v, Extrapolation::Zero,
                  {m.name + " specular x colour", "reflectance", "1", "spectrad shade (metal highlight)"});
}
}  // namespace

SpectralShadeResult shade_spectral(const std::vector<Vertex>& vs, const Viewer& eye,
                                   const std::vector<light::LightPtr>& lights,
                                   std::span<const SpectralMaterial> materials, std::span<const int> material_of,
                                   const Spectrum& ga, RgbSpace space, const std::string& source) {
  if (materials.empty()) throw InputError({source, 0, "material"}, "no material");
  if (!material_of.empty() && material_of.size() != vs.size())
    throw InputError({source, 0, "material"}, "one material index per vertex");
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
  for (const auto& l : lights)
    if (!l->emission().has_spectrum())
      throw InputError({source, 0, "light"}, "the spectral Phong job needs lights with an emission spectrum");
  struct Terms {
    Term ambient;
    std::vector<Term> diffuse, specular;
    double shininess;
  };
  std::vector<Terms> per_material;
  for (const SpectralMaterial& m : materials) {
    if (!(m.shininess >= 0.0) || !std::isfinite(m.shininess))
      throw InputError({m.name, 0, "shininess"}, "must be finite and >= 0");
    const Spectrum ks = specular_term(m);
    Terms t{term(m.ambient, ga, true), {}, {}, m.shininess};
    for (const auto& l : lights) {
      t.diffuse.push_back(term(m.diffuse, l->emission().continuum(), false));
      t.specular.push_back(term(ks, l->emission().continuum(), false));
    }
    per_material.push_back(std::move(t));
  }
  const SampledWavelengths probe = SampledWavelengths::single(560.0);  // for the geometry (s.scale) only
  const XYZ white = interchange_white();
  SpectralShadeResult r;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const int mi = material_of.empty() ? 0 : material_of[i];
    if (mi < 0 || mi >= static_cast<int>(materials.size()))
      throw InputError({source, static_cast<int>(i + 1), "material"}, "material index out of range");
    const Terms& t = per_material[static_cast<std::size_t>(mi)];
    const Vec3 n = unit_normal(vs[i], source, i, r.renormalised);
    const Vec3 e = eye_direction(eye, vs[i].p, source, i);
    Eigen::Vector3d X = t.ambient.xyz, C = t.ambient.rgb;
    for (std::size_t k = 0; k < lights.size(); ++k) {
      const light::LightSample s = light_at(*lights[k], vs[i].p, probe, source, i);
      const Vec3& l = s.wi;
      const double nl = n.dot(l);
      if (nl <= 0.0) continue;
      const double spec = std::pow(std::max(0.0, e.dot(2.0 * nl * n - l)), t.shininess);
      X += s.scale * (nl * t.diffuse[k].xyz + spec * t.specular[k].xyz);
      C += s.scale * (nl * t.diffuse[k].rgb + spec * t.specular[k].rgb);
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

std::vector<Vertex> read_vertices(const std::string& path) { return read_shade_mesh(path).vertices; }

void write_shaded(const std::string& path, const std::vector<Vertex>& v, const std::vector<RGB3>& c, bool hdr) {
  ShadeMesh m;
  m.vertices = v;
  write_shaded_mesh(path, m, c, hdr ? Encoding::LinearFloat : Encoding::Linear8);
}

}  // namespace spectrad::shade
