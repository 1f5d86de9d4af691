#pragma once
// Reflected radiance L_r(wo) = integral f_r(wi, wo) L_i(wi) cos(theta_i) d wi for one light
// (light/light.h), per slot of the set [the light's radiance unit], at a surface point at the
// origin with normal +z (the local shading frame; the light is placed in that frame), by:
//   exact       delta lights (directional, point): no integral
//   gauss       product Gauss-Legendre x trapezoid on the hemisphere (see albedo.h)
//   mc-brdf     BRDF sampling
//   mc-light    light sampling
//   mis         one BRDF and one light sample per iteration, balance or power heuristic
//               (Veach 1997, Sec. 9.2)
// A uniform environment is the directional albedo times its radiance (albedo.h, with the
// method's own error). MC errors are 3 standard errors; invalid samples are counted.
#include <string>
#include <vector>

#include "spectrad/integrate/albedo.h"
#include "spectrad/light/light.h"
#include "spectrad/vocabulary.h"

namespace spectrad::integrators {

enum class ReflectMethod { Gauss, McBrdf, McLight, MisBalance, MisPower };
/// The vocabulary "reflect-method".
const Vocabulary<ReflectMethod>& reflect_method_names();
ReflectMethod parse_reflect_method(std::string_view name);

struct ReflectOptions {
  ReflectMethod method = ReflectMethod::MisPower;
  int samples = 4096;
  int gauss_n = 64;
  std::uint64_t seed = 1;
};

Estimate reflected_radiance(const brdf::Brdf& f, const light::Light& light, const brdf::Vec3& wo,
                            const SampledWavelengths& l, const ReflectOptions& o);

/// The sum over a set of lights; variances add (independent seeds per light), errors add.
Estimate reflected_radiance(const brdf::Brdf& f, const std::vector<light::LightPtr>& lights, const brdf::Vec3& wo,
                            const SampledWavelengths& l, const ReflectOptions& o);

}  // namespace spectrad::integrators
