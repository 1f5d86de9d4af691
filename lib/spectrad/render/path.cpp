#include "spectrad/render/detail/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/mis.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::render {

using geometry::Ray;
using scene::Vec3;

struct PathIntegrator::Frame {
  Vec3 t, b, n;
  Vec3 to_local(const Vec3& v) const { return {v.dot(t), v.dot(b), v.dot(n)}; }
  Vec3 to_world(const Vec3& v) const { return v.x() * t + v.y() * b + v.z() * n; }
};

PathIntegrator::PathIntegrator(const scene::Scene& s, const RenderOptions& o, bool rgb, const Plan& plan)
    : s_(s), o_(o), plan_(plan), rgb_(rgb) {
  const double pixel = 2.0 * std::tan(0.5 * s.camera.fov_deg * constants::kDegree) / s.camera.height;
  spread_ = pixel * (o.jitter ? std::max(0.125, 1.0 / std::sqrt(static_cast<double>(std::max(1, o.spp)))) : 1.0);
}

const brdf::Brdf* PathIntegrator::material(const scene::Material& m, bool inside) const {
  if (inside) {
    const brdf::Brdf* b = (rgb_ ? m.rgb_inside : m.spectral_inside).get();
    if (b != nullptr) return b;
  }
  return (rgb_ ? m.rgb : m.spectral).get();
}

SampledSpectrum PathIntegrator::radiance(const Ray& ray, SampledWavelengths& l, numeric::PathSampler& smp,
                                         Counters& c) const {
  Vertex v;
  v.ray = ray;
  v.beta = SampledSpectrum::Ones(static_cast<Eigen::Index>(l.size()));
  v.prev_p = ray.o;
  return trace(v, l, smp, c);
}

SampledSpectrum PathIntegrator::split(const Vertex& at, const SampledWavelengths& l, numeric::PathSampler& smp,
                                      Counters& c) const {
  // Each child follows one slot from the dispersive surface on, with the same random numbers
  // (copies of the sampler): wavelengths close together then refract alike and take the same
  // decisions, so the colour of what is seen through the glass is as coherent as for a
  // non-dispersive path. With at most split_children slots, each slot has its child (its own
  // estimator, no factor). With more, the slots form split_children groups of adjacent slots
  // (the strata are in wavelength order) and each group's child follows one slot drawn
  // uniformly in the group with weight (group size), the others getting 0: unbiased for
  // every slot, and the rays behind the glass stay those of split_children slots while the
  // rest of the image has all the slots' wavelength noise.
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  const Eigen::Index groups = std::clamp<Eigen::Index>(o_.split_children, 1, n);
  const double u = groups < n ? smp.get1d(path_dim(at.depth, 2)) : 0.0;
  numeric::PathSampler furthest = smp;
  for (Eigen::Index g = 0; g < groups; ++g) {
    const Eigen::Index lo = g * n / groups, size = (g + 1) * n / groups - lo;
    const Eigen::Index j =
        lo + std::min<Eigen::Index>(size - 1, static_cast<Eigen::Index>(u * static_cast<double>(size)));
    if (at.beta[j] == 0.0) continue;
    const auto js = static_cast<std::size_t>(j);
    SampledWavelengths lj;
    lj.add(l.nm(js), l.weight(js), l.is_line(js));
    lj.terminate_secondary();  // a single slot: nothing to terminate, nothing to split again
    Vertex v = at;
    v.beta = SampledSpectrum::Constant(1, at.beta[j] * static_cast<double>(size));
    numeric::PathSampler sj = smp;
    L[j] = trace(v, lj, sj, c)[0];
    if (sj.draws() > furthest.draws()) furthest = sj;
  }
  smp = furthest;  // the independent stream goes on after the longest child's numbers
  return L;
}

SampledSpectrum PathIntegrator::trace(Vertex v, SampledWavelengths& l, numeric::PathSampler& smp, Counters& c) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  Ray& ray = v.ray;
  SampledSpectrum& beta = v.beta;
  for (int& depth = v.depth;; ++depth) {
    if (!v.hit) {
      ++c.rays;
      v.hit = s_.accel().intersect(ray);
    }
    const auto hit = *std::exchange(v.hit, std::nullopt);
    if (!hit) {
      for (const auto& e : s_.emitters()) {
        if (!e->is_infinite()) continue;
        // After a vertex whose infinite lights were added in closed form, the escaping BRDF
        // sample carries none of them (they were counted exactly).
        const double w = v.prev_closed_form ? 0.0
                         : v.prev_delta     ? 1.0
                                            : numeric::power_heuristic(v.prev_pdf, e->pdf(v.prev_p, ray.d));
        if (w > 0.0) L += beta * e->radiance(v.prev_p, ray.d, l) * w;
      }
      break;
    }
    const geometry::Shape& shape = s_.shapes[static_cast<std::size_t>(hit->shape)];
    if (shape.material >= 0 && depth < o_.bounces + 1 && o_.dispersion == Dispersion::Split && !rgb_ && n > 1 &&
        !l.secondary_terminated() && s_.materials[static_cast<std::size_t>(shape.material)].dispersive) {
      v.hit = hit;  // the children start at this surface
      return L + split(v, l, smp, c);
    }
    v.cone += spread_ * hit->t;  // the ray cone's width here (the children above add it themselves)
    if (shape.emitter >= 0) {
      const light::Light& e = s_.area_emitter(shape.emitter);
      const light::SurfacePoint sp{hit->p, hit->ng, hit->shape};
      const double w = v.prev_delta ? 1.0 : numeric::power_heuristic(v.prev_pdf, e.pdf(v.prev_p, ray.d, &sp));
      L += beta * e.radiance(v.prev_p, ray.d, l, &sp) * w;
    }
    if (shape.material < 0 || depth >= o_.bounces + 1) break;
    const scene::Material& mat = s_.materials[static_cast<std::size_t>(shape.material)];
    const bool transmits = (mat.spectral->flags() & brdf::kTransmits) != 0;
    const Vec3 wo = -ray.d;
    Vec3 ng = hit->ng, ns = hit->ns;
    bool inside = false;
    if (!hit->front) {
      // Opaque surfaces are two-sided; transmissive ones are seen from inside.
      ng = -ng;
      ns = -ns;
      inside = transmits;
    }
    if (ns.dot(wo) <= 0.0) ns = ng;  // shading normal facing away: use the geometric one
    const brdf::Brdf* b = material(mat, inside);
    brdf::BrdfPtr textured;  // a textured material's model at this point, alive for the vertex
    if (mat.textured()) {
      const double uv_width = v.cone / std::sqrt(geometry::uv_area_density(shape, *hit) * std::abs(ray.d.dot(hit->ng)));
      const brdf::BuiltModel here = mat.at(geometry::surface_uv(shape, *hit), uv_width, rgb_);
      textured = inside && here.inside ? here.inside : here.outside;
      b = textured.get();
    }
    Frame f;
    f.n = ns;
    warp::orthonormal_basis(ns, f.t, f.b);
    const Vec3 wo_l = f.to_local(wo);
    const Vec3 p = hit->p;
    const unsigned flags = b->flags();

    // A Lambertian BRDF (its flag, whatever the material's name) reflects the uniform environment
    // in closed form.
    const bool closed_form = plan_.lambert_environment_closed_form && (flags & brdf::kLambertian) != 0;
    if ((flags & brdf::kDelta) == 0) L += beta * direct(*b, f, p, ng, wo_l, l, smp, depth, c, closed_form);

    // At the last vertex the continuation ray can only find emission (area lights, the
    // environment by MIS); with neither left to find, the plan does not trace it. Delta
    // materials are excluded: their continuation carries the direct light they get.
    if (o_.use_plan && depth == o_.bounces + 0 && (flags & brdf::kDelta) == 0 && s_.area_lights.empty() &&
        (!plan_.environment || closed_form))
      break;
    if (mat.dispersive && !rgb_ && n > 1 && !l.secondary_terminated() && l.has_lines()) {  // Dispersion::Terminate
      // A dispersive interface refracts each wavelength its own way: if it transmits, the
      // path keeps one slot. Without lines that is slot 0, the hero, whose density is p
      // (the leading stratum follows its own low-discrepancy sequence). With lines, choose
      // the slot uniformly among all (hero, continuum or line): the BRDF refracts at the
      // set's hero slot, and keeping it with weight x n is unbiased for any mix of sampled
      // and exact slots.
      l.set_hero(static_cast<std::size_t>(std::min<double>(
          static_cast<double>(n - 1), std::floor(smp.get1d(path_dim(depth, 2)) * static_cast<double>(n)))));
    }
    const brdf::Sample bs = b->sample(wo_l, smp.get2d(path_dim(depth, 0)), l);
    if (!bs.valid) break;
    if (!bs.delta && !(bs.pdf > 0.0)) {
      ++c.zero_pdf;
      break;
    }
    beta *= bs.weight;
    const Vec3 wi = f.to_world(bs.wi).normalized();
    const bool transmitted = wi.dot(ng) < 0.0;
    if (transmitted && !transmits) break;  // a reflection model sampled below the surface: no light
    if (transmitted && mat.dispersive && !rgb_ && n > 1) beta *= l.terminate_secondary();
    v.prev_delta = bs.delta;
    v.prev_closed_form = closed_form;
    v.prev_pdf = bs.pdf;
    v.prev_p = p;
    ray = Ray{geometry::offset_origin(p, ng, transmitted ? -1.0 : 1.0), wi};
    if (depth >= 2) {
      const double q = std::min(0.95, beta.maxCoeff());
      if (!(q > 0.0) || smp.get1d(path_dim(depth, 1)) >= q) break;
      beta /= q;
    }
  }
  return L;
}

// Shadow ray from p (offset along ng) in direction wi, up to `dist` from p. The end is
// pulled in by 1e-5 relative plus twice the origin offset, so a target point on a surface
// (an area light) is not found as its own occluder.
bool PathIntegrator::visible(const Vec3& p, const Vec3& ng, const Vec3& wi, double dist, Counters& c) const {
  if (!plan_.shadow_rays) return true;  // the plan proved that nothing can occlude
  ++c.rays;
  const Vec3 o = geometry::offset_origin(p, ng, 1.0);
  double t_max = dist;
  if (std::isfinite(dist)) t_max = dist * (1.0 - 1e-5) - 2.0 * (o - p).norm();
  if (!(t_max > 0.0)) return true;
  return !s_.accel().occluded(Ray{o, wi, 0.0, t_max});
}

SampledSpectrum PathIntegrator::direct(const brdf::Brdf& b, const Frame& f, const Vec3& p, const Vec3& ng,
                                       const Vec3& wo_l, const SampledWavelengths& l, numeric::PathSampler& smp,
                                       int depth, Counters& c, bool closed_form_infinite) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  const bool delta_brdf = (b.flags() & brdf::kDelta) != 0;
  int slot = 3;
  for (const auto& e : s_.emitters()) {
    const int dim = slot++;
    if (closed_form_infinite && e->is_infinite()) {
      // Lambert under unoccluded infinite lights (the plan's rule): the hemisphere integral
      // of (rho / pi) cos L is (rho / pi) E with E the light's closed-form irradiance.
      if (const auto E = e->irradiance(p, f.n, l)) {
        L += b.eval(Vec3::UnitZ(), wo_l, l) * *E;
        continue;
      }
    }
    // Delta lights need no random numbers; the others take two.
    const Eigen::Vector2d u = e->is_delta() ? Eigen::Vector2d(0.5, 0.5) : smp.get2d(path_dim(depth, dim));
    const light::LightSample s = e->sample(p, u, l);
    if (!s.valid || s.scale == 0.0) continue;  // no direction, the back of an emitter, outside a spot
    const Vec3 wl = f.to_local(s.wi);
    if (wl.z() <= 0.0 || s.wi.dot(ng) <= 0.0) continue;
    if (!visible(p, ng, s.wi, s.dist, c)) continue;
    const double w = s.delta || delta_brdf ? 1.0 : numeric::power_heuristic(s.pdf, b.pdf(wl, wo_l));
    L += b.eval(wl, wo_l, l) * s.L * (wl.z() * w / s.pdf);
  }
  return L;
}

}  // namespace spectrad::render
