#include "spectrad/render/detail/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "spectrad/color/observer.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/mis.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/integrate.h"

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
  if (!rgb && o.model == ColorModel::Spectral && o.direct_colour == DirectColour::Exact && o.spectral_bins == 0)
    build_exact_direct();
}

namespace {

/// Values of `f` at the rule's nodes, through a wavelength set per kMaxWavelengths nodes (the
/// renderer's own evaluation: Param::at, Emission::at).
template <class F>
std::vector<double> at_nodes(const WavelengthRule& r, F&& f) {
  std::vector<double> out(r.nodes.size());
  const auto chunk = static_cast<std::size_t>(kMaxWavelengths);
  for (std::size_t at = 0; at < r.nodes.size(); at += chunk) {
    SampledWavelengths l;
    const std::size_t end = std::min(r.nodes.size(), at + chunk);
    for (std::size_t q = at; q < end; ++q) l.add(r.nodes[q], 1.0);
    const SampledSpectrum v = f(l);
    for (std::size_t q = at; q < end; ++q) out[q] = v[static_cast<Eigen::Index>(q - at)];
  }
  return out;
}

}  // namespace

void PathIntegrator::build_exact_direct() {
  const auto& emitters = s_.emitters();
  const std::size_t M = s_.materials.size(), E = emitters.size();
  const double lo = plan_.lambda_min, hi = plan_.lambda_max;
  // The materials and lights that qualify (exact_k1_).
  std::vector<const Param*> rho(M, nullptr);
  std::size_t n_light = 0;
  for (std::size_t m = 0; m < M; ++m) {
    const scene::Material& mat = s_.materials[m];
    if (mat.textured() || !mat.spectral || (mat.fluorescence && mat.fluorescence->fluorescent())) continue;
    if ((mat.spectral->flags() & brdf::kLambertian) == 0) continue;
    const Param* r = mat.spectral->lambert_albedo();
    if (r == nullptr || (r->kind() != Param::Kind::Constant && r->kind() != Param::Kind::Spectral)) continue;
    rho[m] = r;
  }
  std::vector<char> light_ok(E, 0);
  for (std::size_t i = 0; i < E; ++i) {
    const light::Light& e = *emitters[i];
    light_ok[i] = !e.is_infinite() && e.colour_uniform() && e.emission().has_spectrum() && e.emission().lines().empty();
    n_light += light_ok[i] ? 1 : 0;
  }
  if (n_light == 0) return;
  // One rule for every product of the CMFs, two rhos and one emission (spectrum/integrate.h):
  // the breakpoints of all of them, Gauss-Legendre points for degree 4 between them (12 on
  // pieces of <= 1 nm if a factor is analytic). Exact for piecewise-linear tables.
  const Observer& obs = observer(s_.observer);
  std::vector<Spectrum> analytic;
  std::vector<double> breaks;
  auto add = [&](const Spectrum& sp) {
    if (sp.is_tabulated())
      breaks.insert(breaks.end(), sp.grid().nm().begin(), sp.grid().nm().end());
    else
      analytic.push_back(sp);
  };
  for (std::size_t m = 0; m < M; ++m)
    if (rho[m] != nullptr && rho[m]->kind() == Param::Kind::Spectral) add(rho[m]->spectrum());
  for (std::size_t i = 0; i < E; ++i)
    if (light_ok[i]) {
      add(emitters[i]->emission().continuum());
      breaks.push_back(emitters[i]->emission().floor_nm());  // the continuum is 0 below it
    }
  std::vector<const Spectrum*> factors{&obs.y};
  for (const Spectrum& sp : analytic) factors.push_back(&sp);
  WavelengthRule r;
  try {
    r = product_rule(factors, lo, hi, breaks, 3);
  } catch (const RangeError&) {
    return;  // a factor not defined over the range: the sampled path reports it
  }
  const std::size_t N = r.nodes.size();
  std::vector<Eigen::Vector3d> cmf(N);
  for (std::size_t q = 0; q < N; ++q) {
    const XYZ c = obs.at(r.nodes[q]);
    cmf[q] = r.weights[q] * constants::kKm * Eigen::Vector3d(c.X, c.Y, c.Z);
  }
  // A spectrum not defined over the whole range (a measured file read with Extrapolation::Error)
  // leaves its material or light to the sampled rule, which reports it if a path needs it.
  std::vector<std::vector<double>> rv(M), ev(E);
  for (std::size_t m = 0; m < M; ++m) {
    if (rho[m] == nullptr) continue;
    try {
      rv[m] = at_nodes(r, [&](const SampledWavelengths& l) { return rho[m]->at(l); });
    } catch (const RangeError&) {
      rho[m] = nullptr;
    }
  }
  for (std::size_t i = 0; i < E; ++i) {
    if (!light_ok[i]) continue;
    try {
      ev[i] = at_nodes(r, [&](const SampledWavelengths& l) { return emitters[i]->emission().at(l); });
    } catch (const RangeError&) {
      light_ok[i] = 0;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  exact_k0_.assign(E, Eigen::Vector3d::Constant(nan));
  for (std::size_t i = 0; i < E; ++i) {
    if (!light_ok[i]) continue;
    Eigen::Vector3d k = Eigen::Vector3d::Zero();
    for (std::size_t q = 0; q < N; ++q) k += ev[i][q] * cmf[q];
    if (k.allFinite()) exact_k0_[i] = k;
  }
  exact_on_ = true;
  // The qualifying materials' own numbering, for the pairs' table.
  exact_mat_.assign(M, -1);
  int n_q = 0;
  for (std::size_t m = 0; m < M; ++m)
    if (rho[m] != nullptr) exact_mat_[m] = n_q++;
  const auto Q = static_cast<std::size_t>(n_q);
  exact_q_ = n_q;
  exact_k1_.assign(M * E, Eigen::Vector3d::Constant(nan));
  // The pairs' table only while it stays small (a scene of many materials keeps the first
  // vertex's factors alone).
  const bool pairs = Q * Q * n_light <= kMaxExactPairs;
  if (pairs) exact_k2_.assign(Q * Q * E, Eigen::Vector3d::Constant(nan));
  std::vector<double> t(N);
  for (std::size_t m0 = 0; m0 < M; ++m0) {
    if (rho[m0] == nullptr) continue;
    for (std::size_t i = 0; i < E; ++i) {
      if (!light_ok[i]) continue;
      Eigen::Vector3d k = Eigen::Vector3d::Zero();
      for (std::size_t q = 0; q < N; ++q) {
        t[q] = rv[m0][q] * ev[i][q];
        k += t[q] * cmf[q];
      }
      if (k.allFinite()) exact_k1_[m0 * E + i] = k / constants::kPi;
      if (!pairs) continue;
      for (std::size_t m1 = 0; m1 < M; ++m1) {
        if (rho[m1] == nullptr) continue;
        Eigen::Vector3d k2 = Eigen::Vector3d::Zero();
        for (std::size_t q = 0; q < N; ++q) k2 += t[q] * rv[m1][q] * cmf[q];
        const auto q0 = static_cast<std::size_t>(exact_mat_[m0]), q1 = static_cast<std::size_t>(exact_mat_[m1]);
        if (k2.allFinite()) exact_k2_[(q0 * Q + q1) * E + i] = k2 / (constants::kPi * constants::kPi);
      }
    }
  }
}

const brdf::Brdf* PathIntegrator::material(const scene::Material& m, bool inside) const {
  if (inside) {
    const brdf::Brdf* b = (rgb_ ? m.rgb_inside : m.spectral_inside).get();
    if (b != nullptr) return b;
  }
  return (rgb_ ? m.rgb : m.spectral).get();
}

SampledSpectrum PathIntegrator::radiance(const Ray& ray, SampledWavelengths& l, numeric::PathSampler& smp, Counters& c,
                                         Eigen::Vector3d* exact) const {
  Vertex v;
  v.ray = ray;
  v.beta = SampledSpectrum::Ones(static_cast<Eigen::Index>(l.size()));
  v.prev_p = ray.o;
  if (exact != nullptr) exact->setZero();
  // Line slots carry the lines' exact integrals at their wavelengths, which the factors do not
  // hold apart: such sets keep every term at the slots.
  const bool exact_here = exact != nullptr && exact_on_ && !l.has_lines() && !l.is_rgb();
  return trace(v, l, smp, c, exact_here ? exact : nullptr);
}

SampledSpectrum PathIntegrator::split(const Vertex& at, const brdf::Brdf& b, const Frame& f, const Vec3& p,
                                      const Vec3& ng, const Vec3& wo_l, const SampledWavelengths& l,
                                      numeric::PathSampler& smp, Counters& c) const {
  // The set chose transmission (trace()); `at.beta` carries each slot's transmission weight
  // (1 - F_j) / (1 - P) and the Russian roulette's 1 / q.
  // Each child refracts at its own slot's index and follows that slot on, with the same
  // random numbers (copies of the sampler): wavelengths close together then refract alike and
  // take the same decisions, so the colour of what is seen through the glass is as coherent
  // as for a non-dispersive path. With at most split_children slots, each slot has its child
  // (its own estimator, no factor). With more, the slots form split_children groups of
  // adjacent slots (the strata are in wavelength order) and each group's child follows one
  // slot drawn uniformly in the group with weight (group size), the others getting 0:
  // unbiased for every slot, and the rays behind the glass stay those of split_children
  // slots while the rest of the image has all the slots' wavelength noise.
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  const Eigen::Index groups = std::clamp<Eigen::Index>(o_.split_children, 1, n);
  const double u = groups < n ? smp.get1d(path_dim(at.depth, 2)) : 0.0;
  numeric::PathSampler furthest = smp;
  // The smooth dielectric (brdf/dielectric.cpp) transmits for u[0] >= its reflection
  // probability, here the slot's own F_j, with weight (1 - F_j) / (1 - F_j) = 1: the largest
  // u below 1 asks a single slot for its refraction. Where F_j = 1 (total internal reflection
  // at lambda_j) it reflects instead, and the slot's transmission, of weight 1 - F_j = 0, has
  // no child.
  const Eigen::Vector2d transmit(std::nextafter(1.0, 0.0), 0.5);
  for (Eigen::Index g = 0; g < groups; ++g) {
    const Eigen::Index lo = g * n / groups, size = (g + 1) * n / groups - lo;
    const Eigen::Index j =
        lo + std::min<Eigen::Index>(size - 1, static_cast<Eigen::Index>(u * static_cast<double>(size)));
    if (at.beta[j] == 0.0) continue;
    const auto js = static_cast<std::size_t>(j);
    SampledWavelengths lj;
    lj.add(l.nm(js), l.weight(js), l.is_line(js));
    lj.terminate_secondary();  // a single slot: nothing to terminate, nothing to split again
    const brdf::Sample bj = b.sample(wo_l, transmit, lj);
    if (!bj.valid) continue;
    const Vec3 wi = f.to_world(bj.wi).normalized();
    if (wi.dot(ng) >= 0.0) continue;
    Vertex v = at;
    v.ray = Ray{geometry::offset_origin(p, ng, -1.0), wi};
    v.beta = SampledSpectrum::Constant(1, at.beta[j] * static_cast<double>(size) * bj.weight[0]);
    v.depth = at.depth + 1;
    numeric::PathSampler sj = smp;
    L[j] = trace(v, lj, sj, c)[0];
    if (sj.draws() > furthest.draws()) furthest = sj;
  }
  smp = furthest;  // the independent stream goes on after the longest child's numbers
  return L;
}

SampledSpectrum PathIntegrator::trace(Vertex v, SampledWavelengths& l, numeric::PathSampler& smp, Counters& c,
                                      Eigen::Vector3d* exact) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  Ray& ray = v.ray;
  SampledSpectrum& beta = v.beta;
  for (int& depth = v.depth;; ++depth) {
    ++c.rays;
    const std::optional<geometry::Hit> hit = s_.accel().intersect(ray);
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
    v.cone += spread_ * hit->t;  // the ray cone's width here
    if (shape.emitter >= 0) {
      const light::Light& e = s_.area_emitter(shape.emitter);
      const light::SurfacePoint sp{hit->p, hit->ng, hit->shape};
      const double w = v.prev_delta ? 1.0 : numeric::power_heuristic(v.prev_pdf, e.pdf(v.prev_p, ray.d, &sp));
      // The exact factors: the emitter seen from the camera (beta 1), or found by the first
      // vertex's own sampling (beta = g rho_0 / pi: exact_k1_, as its next-event term).
      const Eigen::Vector3d* k = nullptr;
      double ks = 1.0;
      if (exact != nullptr) {
        const std::size_t ei = s_.lights.size() + static_cast<std::size_t>(shape.emitter);
        if (depth == 0) {
          k = &exact_k0_[ei];
        } else if (depth == 1 && v.exact_m >= 0) {
          k = &exact_k1_[static_cast<std::size_t>(v.exact_m) * s_.emitters().size() + ei];
          ks = v.exact_g;
        }
        if (k != nullptr && std::isnan((*k)[0])) k = nullptr;
      }
      if (k != nullptr)
        *exact += *k * (ks * e.radiance_scale(v.prev_p, ray.d, &sp) * w);
      else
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
    if ((!rgb_ && mat.fluorescence && mat.fluorescence->fluorescent()) || (rgb_ && mat.rgb_matrix)) {
      // A fluorescent surface continues the path itself (both lobes, as children).
      L += fluorescent(v, mat, *b, f, p, ng, wo_l, l, smp, c, closed_form);
      break;
    }
    if ((flags & brdf::kDelta) == 0) {
      // The exact factors' row here, if any: the camera's first vertex (beta is 1 at every
      // slot), or the second after a first one that had factors (beta = g rho_0 / pi).
      const Eigen::Vector3d* row = nullptr;
      double row_scale = 1.0;
      const auto m = static_cast<std::size_t>(shape.material), ne = s_.emitters().size();
      if (exact != nullptr && !mat.textured()) {
        if (depth == 0) {
          row = &exact_k1_[m * ne];
        } else if (depth == 1 && v.exact_m >= 0 && !exact_k2_.empty() && exact_mat_[m] >= 0) {
          const auto Q = static_cast<std::size_t>(exact_q_);
          row = &exact_k2_[(static_cast<std::size_t>(exact_mat_[static_cast<std::size_t>(v.exact_m)]) * Q +
                            static_cast<std::size_t>(exact_mat_[m])) *
                           ne];
          row_scale = v.exact_g;
        }
      }
      L += beta * direct(*b, f, p, ng, wo_l, l, smp, depth, c, closed_form, row, row_scale, exact);
    }

    // At the last vertex the continuation ray can only find emission (area lights, the
    // environment by MIS); with neither left to find, the plan does not trace it. Delta
    // materials are excluded: their continuation carries the direct light they get.
    if (o_.use_plan && depth == o_.bounces + 0 && (flags & brdf::kDelta) == 0 && s_.area_lights.empty() &&
        (!plan_.environment || closed_form))
      break;
    // A dispersive interface with more than one slot: Split (one child per slot or group once
    // the set transmits) or Terminate (one slot on).
    const bool dispersive = mat.dispersive && !rgb_ && n > 1 && !l.secondary_terminated();
    const bool splits = dispersive && o_.dispersion == Dispersion::Split;
    if (dispersive && !splits && l.has_lines()) {  // Dispersion::Terminate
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
    // The second vertex's pair factors: after this first vertex's own (Lambertian) sampling,
    // beta = (cos / pdf) rho / pi at every slot.
    v.exact_m = -1;
    if (exact != nullptr && depth == 0 && !mat.textured() && !bs.delta &&
        exact_mat_[static_cast<std::size_t>(shape.material)] >= 0 && !brdf::below_horizon(bs.wi) &&
        !brdf::below_horizon(wo_l)) {
      v.exact_m = shape.material;
      v.exact_g = bs.wi.z() / bs.pdf;
    }
    const Vec3 wi = f.to_world(bs.wi).normalized();
    const bool transmitted = wi.dot(ng) < 0.0;
    if (transmitted && !transmits) break;  // a reflection model sampled below the surface: no light
    // The set's reflect-or-transmit choice is one (the sample's P, the mean F over the slots):
    // a reflection keeps every slot on this path, as its direction does not depend on the
    // wavelength; a transmission refracts each slot its own way.
    if (transmitted && dispersive && !splits) beta *= l.terminate_secondary();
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
    if (transmitted && splits) return L + split(v, *b, f, p, ng, wo_l, l, smp, c);
  }
  return L;
}

// Shadow ray from p (offset along ng) in direction wi, up to `dist` from p. The end is
// pulled in by 1e-5 relative plus twice the origin offset, so a target point on a surface
// (an area light) is not found as its own occluder.
bool PathIntegrator::visible(const Vec3& p, const Vec3& ng, const Vec3& wi, double dist, Counters& c,
                             int light_shape) const {
  if (!plan_.shadow_rays) return true;  // the plan proved that nothing can occlude
  ++c.rays;
  const Vec3 o = geometry::offset_origin(p, ng, 1.0);
  double t_max = dist;
  if (std::isfinite(dist)) t_max = dist * (1.0 - 1e-5) - 2.0 * (o - p).norm();
  if (!(t_max > 0.0)) return true;
  return !s_.accel().occluded(Ray{o, wi, 0.0, t_max}, light_shape);  // the sampled primitive cannot occlude
}

SampledSpectrum PathIntegrator::direct(const brdf::Brdf& b, const Frame& f, const Vec3& p, const Vec3& ng,
                                       const Vec3& wo_l, const SampledWavelengths& l, numeric::PathSampler& smp,
                                       int depth, Counters& c, bool closed_form_infinite,
                                       const Eigen::Vector3d* exact_row, double exact_scale,
                                       Eigen::Vector3d* exact) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum L = SampledSpectrum::Zero(n);
  const bool delta_brdf = (b.flags() & brdf::kDelta) != 0;
  int slot = 3;
  for (const auto& e : s_.emitters()) {
    const int dim = slot++;
    // This light's exact factor at this vertex (NaN: none).
    const Eigen::Vector3d* k =
        exact_row != nullptr && !std::isnan(exact_row[dim - 3][0]) ? &exact_row[dim - 3] : nullptr;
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
    if (!visible(p, ng, s.wi, s.dist, c, s.shape)) continue;
    const double w = s.delta || delta_brdf ? 1.0 : numeric::power_heuristic(s.pdf, b.pdf(wl, wo_l));
    if (k != nullptr) {
      // f = rho / pi above both horizons (Brdf::lambert_albedo), L = E scale (colour_uniform):
      // the sampled geometry times the colour's exact integral.
      if (!brdf::below_horizon(wl) && !brdf::below_horizon(wo_l))
        *exact += *k * (exact_scale * s.scale * wl.z() * w / s.pdf);
      continue;
    }
    L += b.eval(wl, wo_l, l) * s.L * (wl.z() * w / s.pdf);
  }
  return L;
}

SampledSpectrum PathIntegrator::fluorescent(const Vertex& v, const scene::Material& mat, const brdf::Brdf& b,
                                            const Frame& f, const Vec3& p, const Vec3& ng, const Vec3& wo_l,
                                            SampledWavelengths& l, numeric::PathSampler& smp, Counters& c,
                                            bool closed_form) const {
  const auto n = static_cast<Eigen::Index>(l.size());
  const int depth = v.depth;
  const SampledSpectrum& beta = v.beta;
  SampledSpectrum L = SampledSpectrum::Zero(n);
  const Bispectral* fl = rgb_ ? nullptr : mat.fluorescence.get();
  const Eigen::Matrix3d* A = rgb_ ? &*mat.rgb_matrix : nullptr;
  constexpr double kGolden = 0.6180339887498949;  // per-slot rotations of one uniform
  auto rotated = [](double u, Eigen::Index j) {
    const double x = u + static_cast<double>(j) * kGolden;
    return x - std::floor(x);
  };
  // The groups of slots whose kernels (rows of A) are followed, one child each: the slots, or
  // groups of adjacent ones beyond split_children; Terminate: one group of all.
  const Eigen::Index groups =
      o_.fluorescence == Dispersion::Split ? std::clamp<Eigen::Index>(o_.split_children, 1, n) : 1;
  auto group = [&](Eigen::Index g) { return std::make_pair(g * n / groups, (g + 1) * n / groups - g * n / groups); };
  SampledSpectrum size(n);
  for (Eigen::Index g = 0; g < groups; ++g) {
    const auto [lo, sz] = group(g);
    for (Eigen::Index j = lo; j < lo + sz; ++j) size[j] = static_cast<double>(sz);
  }
  // The lobes: R_j the diagonal (f = R / pi), F_j the kernel's albedo (0 at line slots: the
  // kernel emits a continuum). P the probability of following the kernel.
  const SampledSpectrum R = b.eval(Vec3::UnitZ(), Vec3::UnitZ(), l) * constants::kPi;
  SampledSpectrum F = SampledSpectrum::Zero(n);
  if (fl != nullptr)
    for (Eigen::Index j = 0; j < n; ++j)
      if (!l.is_line(static_cast<std::size_t>(j))) F[j] = fl->fluorescent_albedo(l.nm(static_cast<std::size_t>(j)));
  const double sF = F.sum(), sR = R.sum();
  const double P = fl != nullptr && sF > 0.0 ? sF / (sF + sR) : 0.0;
  // q_j: the probability that slot j's kernel (channel j's row of A) is followed.
  const SampledSpectrum q = (A != nullptr ? 1.0 : P) / size;

  // Next-event estimation: one excitation wavelength per slot from its kernel.
  SampledWavelengths lx;
  SampledSpectrum Fx = SampledSpectrum::Zero(n);
  if (sF > 0.0) {
    const double u = smp.get1d(fluo_dim(depth, 0));
    for (Eigen::Index j = 0; j < n; ++j) {
      const double nm = l.nm(static_cast<std::size_t>(j));
      double x = nm;
      if (F[j] > 0.0) {
        const Bispectral::Excitation e = fl->sample(nm, rotated(u, j));
        if (e.pdf > 0.0) {
          x = e.nm;
          Fx[j] = F[j];
        }
      }
      lx.add(x, 1.0);
    }
  }
  int slot = 3;
  for (const auto& e : s_.emitters()) {
    const int dim = slot++;
    // Emission lines excite exactly: no sampled wavelength finds one.
    SampledWavelengths ll;
    if (sF > 0.0)
      for (const auto& [nm, value] : e->emission().lines()) ll.add(nm, 1.0, true);
    auto add_lines = [&](const SampledSpectrum& El, double g) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (F[j] <= 0.0) continue;
        double sum = 0.0;
        for (std::size_t k = 0; k < ll.size(); ++k)
          sum += fl->kernel(l.nm(static_cast<std::size_t>(j)), ll.nm(k)) * El[static_cast<Eigen::Index>(k)];
        L[j] += beta[j] * sum * g;
      }
    };
    if (closed_form && e->is_infinite()) {
      if (const auto E = e->irradiance(p, f.n, l)) {
        if (A != nullptr) {
          L += beta * (*A * E->matrix()).array() / constants::kPi;
          continue;
        }
        L += beta * R * *E / constants::kPi;
        if (!lx.empty()) L += beta * Fx * *e->irradiance(p, f.n, lx) / constants::kPi;
        if (!ll.empty()) add_lines(*e->irradiance(p, f.n, ll), 1.0 / constants::kPi);
        continue;
      }
    }
    const Eigen::Vector2d u = e->is_delta() ? Eigen::Vector2d(0.5, 0.5) : smp.get2d(path_dim(depth, dim));
    const light::LightSample s = e->sample(p, u, l);
    if (!s.valid || s.scale == 0.0) continue;
    const Vec3 wl = f.to_local(s.wi);
    if (wl.z() <= 0.0 || s.wi.dot(ng) <= 0.0) continue;
    if (!visible(p, ng, s.wi, s.dist, c, s.shape)) continue;
    const double pb = b.pdf(wl, wo_l), g = wl.z() / (s.pdf * constants::kPi);
    auto w = [&](double lobe) { return s.delta ? 1.0 : numeric::power_heuristic(s.pdf, lobe * pb); };
    if (A != nullptr) {
      const Eigen::Vector3d x = *A * s.L.matrix();
      for (Eigen::Index j = 0; j < 3; ++j) L[j] += beta[j] * x[j] * g * w(q[j]);
      continue;
    }
    L += beta * R * s.L * (g * w(1.0 - P));
    if (!lx.empty()) {
      const light::LightSample sx = e->sample(p, u, lx);  // the same direction, at the excitations
      for (Eigen::Index j = 0; j < n; ++j)
        if (Fx[j] > 0.0) L[j] += beta[j] * Fx[j] * sx.L[j] * g * w(q[j]);
    }
    if (!ll.empty()) add_lines(e->sample(p, u, ll).L, g);
  }

  // The continuation (the rule of trace(): at the last vertex only emission is left to find).
  if (o_.use_plan && depth == o_.bounces && s_.area_lights.empty() && (!plan_.environment || closed_form)) return L;
  double rr = 1.0;
  if (depth >= 2) {
    rr = std::min(0.95, beta.maxCoeff());
    if (!(rr > 0.0) || smp.get1d(path_dim(depth, 1)) >= rr) return L;
  }
  const brdf::Sample bs = b.sample(wo_l, smp.get2d(path_dim(depth, 0)), l);
  if (!bs.valid) return L;
  if (!(bs.pdf > 0.0)) {
    ++c.zero_pdf;
    return L;
  }
  const Vec3 wi = f.to_world(bs.wi).normalized();
  Vertex child;
  child.ray = Ray{geometry::offset_origin(p, ng, 1.0), wi};
  child.prev_delta = false;
  child.prev_closed_form = closed_form;
  child.prev_p = p;
  child.depth = depth + 1;
  child.cone = v.cone;
  const double u = smp.get1d(path_dim(depth, 2));
  if (A != nullptr || u < P) {
    const double uu = A != nullptr ? u : std::min(u / P, 1.0 - 1e-16);  // uniform again in the lobe
    const double ux = fl != nullptr ? smp.get1d(fluo_dim(depth, 1)) : 0.0;
    numeric::PathSampler furthest = smp;
    for (Eigen::Index g = 0; g < groups; ++g) {
      const auto [lo, sz] = group(g);
      const Eigen::Index j =
          lo + std::min<Eigen::Index>(sz - 1, static_cast<Eigen::Index>(uu * static_cast<double>(sz)));
      if (beta[j] == 0.0) continue;
      child.prev_pdf = q[j] * bs.pdf;
      numeric::PathSampler sj = smp;
      if (A != nullptr) {
        // Output channel j's throughput over the input channels: beta_j A_j. (f cos / pdf = A).
        child.beta = (beta[j] * size[j] / rr) * A->row(j).transpose().array();
        L[j] += trace(child, l, sj, c).sum();
      } else {
        if (F[j] <= 0.0) continue;
        const Bispectral::Excitation e = fl->sample(l.nm(static_cast<std::size_t>(j)), rotated(ux, j));
        if (!(e.pdf > 0.0)) continue;
        SampledWavelengths lj;
        lj.add(e.nm, 1.0);
        lj.terminate_secondary();  // one slot: nothing to split again at a dispersive surface
        child.beta = SampledSpectrum::Constant(1, beta[j] * F[j] * size[j] / (P * rr));
        L[j] += trace(child, lj, sj, c)[0];
      }
      if (sj.draws() > furthest.draws()) furthest = sj;
    }
    smp = furthest;
    return L;
  }
  // The diagonal: every slot goes on at its own wavelength (Lambert's weight is R).
  child.beta = beta * bs.weight / ((1.0 - P) * rr);
  child.prev_pdf = (1.0 - P) * bs.pdf;
  return L + trace(child, l, smp, c);
}

}  // namespace spectrad::render
