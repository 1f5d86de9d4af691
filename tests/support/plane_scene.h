#pragma once
// A closed form for the renderer's tests (render/adaptive_test.cpp, render/shard_test.cpp): a
// Lambertian plane (albedo 0.6) under a point light of luminous intensity 10 cd with the CIE F11
// spectrum at (0.3, -0.2, 1.5), seen by a 24 x 18 camera. Its luminance through a pixel centre
// is rho/pi I_v cos theta / r^2 (the radiance of a Lambertian surface under a point source).
#include <cmath>
#include <optional>

#include "spectrad/numeric/constants.h"
#include "spectrad/scene/scene.h"

namespace spectrad::test {

inline const char* kF11Plane = R"({
  "camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 24, "height": 18},
  "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
  "lights": [{"type": "point", "position": [0.3, -0.2, 1.5], "intensity": {"spectrum": "F11", "intensity_cd": 10}}]})";

/// Luminance [cd m^-2] of the plane through the centre of pixel (x, y); none off the plane.
inline std::optional<double> plane_luminance(const scene::Scene& s, int x, int y) {
  const geometry::Ray r = s.camera.ray(x + 0.5, y + 0.5);
  if (!(r.d.z() < 0.0)) return std::nullopt;
  const scene::Vec3 p = r.o - r.o.z() / r.d.z() * r.d;
  const scene::Vec3 to = scene::Vec3(0.3, -0.2, 1.5) - p;
  const double r2 = to.squaredNorm();
  return 0.6 / constants::kPi * 10.0 * (to.z() / std::sqrt(r2)) / r2;
}

}  // namespace spectrad::test
