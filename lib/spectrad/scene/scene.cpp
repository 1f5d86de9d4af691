#include "spectrad/scene/scene.h"

#include <algorithm>
#include <cmath>

#include "spectrad/spectrum/embedded_tables.h"

namespace spectrad::scene {

const char* to_string(LightKind k) {
  switch (k) {
    case LightKind::Point: return "point";
    case LightKind::Spot: return "spot";
    case LightKind::Directional: return "directional";
    case LightKind::Environment: return "environment";
  }
  return "?";
}

Param ParamPair::in(bool rgb_model) const {
  if (constant) return Param(*constant);
  return rgb_model ? Param::rgb(rgb) : Param(spectral);
}

SampledSpectrum ParamPair::emission(const SampledWavelengths& l) const {
  if (l.is_rgb()) return SampledSpectrum(rgb.array());
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum v(n);
  for (Eigen::Index q = 0; q < n; ++q) {
    const auto slot = static_cast<std::size_t>(q);
    const double nm = l.nm(slot);
    if (!l.is_line(slot)) {
      v[q] = spectral(nm);
      continue;
    }
    double sum = 0.0;
    for (const auto& [line_nm, value] : lines)
      if (line_nm == nm) sum += value;
    v[q] = sum;
  }
  return v;
}

double Light::spot_factor(const Vec3& w) const {
  if (kind != LightKind::Spot) return 1.0;
  const double c = w.dot(direction);
  if (c >= cos_inner) return 1.0;
  if (c <= cos_outer) return 0.0;
  // Smoothstep between the outer and inner cone (pbrt-v4 SpotLight::I).
  const double t = (c - cos_outer) / (cos_inner - cos_outer);
  return t * t * (3.0 - 2.0 * t);
}

Ray Camera::ray(double x, double y) const {
  // Pinhole: the image plane at unit distance spans tan(fov/2) vertically.
  const Vec3 w = (look_at - eye).normalized();
  const Vec3 u = w.cross(up).normalized();  // image right
  const Vec3 v = u.cross(w);                // image up
  const double th = std::tan(0.5 * fov_deg * 3.14159265358979323846 / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const double sx = (2.0 * x / width - 1.0) * th * aspect;
  const double sy = (1.0 - 2.0 * y / height) * th;
  Ray r;
  r.o = eye;
  r.d = (w + sx * u + sy * v).normalized();
  return r;
}

void Scene::finalize() { accel_ = Accelerator(&shapes); }

bool Scene::has_environment() const {
  return std::any_of(lights.begin(), lights.end(), [](const Light& l) { return l.kind == LightKind::Environment; });
}

std::string_view default_scene_json() { return embedded::table("spectrad/scene_default").text; }

Scene default_scene(const SceneOverrides& o) { return parse_scene(default_scene_json(), "<builtin:default>", ".", o); }

}  // namespace spectrad::scene
