#include "spectrad/brdf/detail/lobed.h"

#include <algorithm>
#include <cmath>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/error.h"

namespace spectrad::brdf {

void check_exponent(double n) {
  if (!(n >= 0.0) || !std::isfinite(n))
    throw InputError({"brdf", 0, "exponent"}, "the exponent must be finite and >= 0");
}

Vec3 sample_lobe(const Vec3& a, double n, const Vec2& u, double& pdf) {
  const double c = std::pow(std::max(u[0], 1e-300), 1.0 / (n + 1.0));
  const Vec3 l = warp::spherical(c, 2.0 * warp::kPi * u[1]);
  Vec3 t, b;
  warp::orthonormal_basis(a, t, b);
  pdf = (n + 1.0) / (2.0 * warp::kPi) * std::pow(c, n);
  return (l.x() * t + l.y() * b + l.z() * a).normalized();
}

double lobe_pdf(const Vec3& a, double n, const Vec3& w) {
  const double c = a.dot(w);
  return c > 0.0 ? (n + 1.0) / (2.0 * warp::kPi) * std::pow(c, n) : 0.0;
}

ModelSpec specs::lobed_model(std::string name, std::string summary, BrdfPtr (*make)(Param kd, Param ks, double n)) {
  ModelSpec m;
  m.name = std::move(name);
  m.summary = std::move(summary);
  m.params = {colour("kd", "diffuse coefficient k_d", "0"), colour("ks", "specular coefficient k_s", "0"),
              number("exponent", "1", "lobe exponent n", std::nullopt, 0.0, kInf)};
  m.make = [make](const ModelArgs& a) {
    return BuiltModel{make(a.param("kd"), a.param("ks"), a.number("exponent")), nullptr, false};
  };
  // The exponent over eleven decades (spectrad stress).
  for (const char* n : {"1", "100", "1e6"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, true});
  for (const char* n : {"0", "10", "1e4"})
    m.edges.push_back({std::string("_n") + n, {{"kd", "0.3"}, {"ks", "0.6"}, {"exponent", n}}, false});
  return m;
}

}  // namespace spectrad::brdf
