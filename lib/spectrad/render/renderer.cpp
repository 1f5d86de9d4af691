#include "spectrad/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/render/plan.h"

namespace spectrad::render {

using scene::Hit;
using scene::Ray;
using scene::Scene;
using scene::Vec3;

namespace {

constexpr double kPi = warp::kPi;
// Shape of the visible-wavelength density (Radziszewski et al. 2009; pbrt-v4).
constexpr double kVisA = 0.0072, kVisC = 538.0;

// p(lambda) = a / (tanh(a (hi - c)) - tanh(a (lo - c))) sech^2(a (lambda - c)) on [lo, hi]
// [1/nm] and its inverse CDF, with the range's constants computed once.
struct VisibleDensity {
  double lo, hi, ta, tb, norm;
  VisibleDensity(double lo_nm, double hi_nm)
      : lo(lo_nm),
        hi(hi_nm),
        ta(std::tanh(kVisA * (lo_nm - kVisC))),
        tb(std::tanh(kVisA * (hi_nm - kVisC))),
        norm(kVisA / (tb - ta)) {}
  double pdf(double nm) const {
    if (nm < lo || nm > hi) return 0.0;
    const double t = std::tanh(kVisA * (nm - kVisC));
    return norm * (1.0 - t * t);  // sech^2 = 1 - tanh^2
  }
  double sample(double u) const { return std::clamp(kVisC + std::atanh(ta + u * (tb - ta)) / kVisA, lo, hi); }
};

// SplitMix64 (Steele, Lea & Flood 2014): the per-pixel generator and the seed hash.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  Eigen::Vector2d uv() {
    const double a = uniform();
    return {a, uniform()};
  }
};

std::uint64_t pixel_seed(std::uint64_t seed, int x, int y, std::uint64_t stream) {
  Rng r(seed * 0x9e3779b97f4a7c15ULL ^ (static_cast<std::uint64_t>(y) << 32 | static_cast<std::uint32_t>(x)));
  r.next();
  return r.next() ^ (stream * 0xd1b54a32d192ed03ULL);
}

double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

// The per-model view of the scene's materials.
struct ModelView {
  bool rgb = false;
  const brdf::Brdf* material(const scene::Material& m, bool inside) const {
    if (inside) return (rgb ? m.rgb_inside : m.spectral_inside).get();
    return (rgb ? m.rgb : m.spectral).get();
  }
};

struct Frame {
  Vec3 t, b, n;
  Vec3 to_local(const Vec3& v) const { return {v.dot(t), v.dot(b), v.dot(n)}; }
  Vec3 to_world(const Vec3& v) const { return v.x() * t + v.y() * b + v.z() * n; }
};

class Integrator {
 public:
  Integrator(const Scene& s, const RenderOptions& o, bool rgb, const Plan& plan) : s_(s), o_(o), plan_(plan) {
    view_.rgb = rgb;
  }

  // Radiance along `ray` at the slots of `l` (wavelengths, lines or the RGB channels).
  // Through a dispersive interface the path keeps one slot (l.terminate_secondary()).
  SampledSpectrum radiance(Ray ray, SampledWavelengths& l, Rng& rng, Counters& c) const {
    const auto n = static_cast<Eigen::Index>(l.size());
    SampledSpectrum L = SampledSpectrum::Zero(n), beta = SampledSpectrum::Ones(n);
    bool prev_delta = true, prev_env_exact = false;
    double prev_pdf = 0.0;
    Vec3 prev_p = ray.o;
    for (int depth = 0;; ++depth) {
      ++c.rays;
      const auto hit = s_.accel().intersect(ray);
      if (!hit) {
        for (const auto& light : s_.lights) {
          if (light.kind != scene::LightKind::Environment) continue;
          // After a vertex whose environment light was added in closed form, the escaping
          // BRDF sample carries none of it (it was counted exactly).
          const double w = prev_env_exact ? 0.0 : prev_delta ? 1.0 : power_heuristic(prev_pdf, 1.0 / (4.0 * kPi));
          L += beta * light.emission.emission(l) * w;
        }
        break;
      }
      const scene::Shape& shape = s_.shapes[static_cast<std::size_t>(hit->shape)];
      if (shape.emitter >= 0) {
        const auto& al = s_.area_lights[static_cast<std::size_t>(shape.emitter)];
        if (hit->front || al.two_sided) {
          double w = 1.0;
          if (!prev_delta) {
            const double lp = shape.area() / al.area * scene::pdf_direction(shape, prev_p, hit->p, hit->ng);
            w = power_heuristic(prev_pdf, lp);
          }
          L += beta * al.radiance.emission(l) * w;
        }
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
      const brdf::Brdf* b = view_.material(mat, inside && transmits);
      if (b == nullptr) b = view_.material(mat, false);
      Frame f;
      f.n = ns;
      warp::orthonormal_basis(ns, f.t, f.b);
      const Vec3 wo_l = f.to_local(wo);
      const Vec3 p = hit->p;
      const unsigned flags = b->flags();

      const bool env_exact = plan_.lambert_environment_closed_form && mat.type == "lambert";
      if ((flags & brdf::kDelta) == 0) L += beta * direct(*b, f, p, ng, wo_l, l, rng, c, env_exact);

      // At the last vertex the continuation ray can only find emission (area lights, the
      // environment by MIS); with neither left to find, the plan does not trace it. Delta
      // materials are excluded: their continuation carries the direct light they get.
      if (o_.use_plan && depth == o_.bounces + 0 && (flags & brdf::kDelta) == 0 && s_.area_lights.empty() &&
          (!plan_.environment || env_exact))
        break;
      if (mat.dispersive && !view_.rgb && n > 1 && !l.secondary_terminated() && l.has_lines()) {
        // A dispersive interface refracts each wavelength its own way: if it transmits, the
        // path keeps one slot. Without lines that is slot 0, the hero, whose density is p
        // (the leading stratum follows its own low-discrepancy sequence). With lines, choose
        // the slot uniformly among all (hero, continuum or line): the BRDF refracts at the
        // set's hero slot, and keeping it with weight x n is unbiased for any mix of sampled
        // and exact slots.
        l.set_hero(static_cast<std::size_t>(
            std::min<double>(static_cast<double>(n - 1), std::floor(rng.uniform() * static_cast<double>(n)))));
      }
      const brdf::Sample smp = b->sample(wo_l, rng.uv(), l);
      if (!smp.valid) break;
      if (!smp.delta && !(smp.pdf > 0.0)) {
        ++c.zero_pdf;
        break;
      }
      beta *= smp.weight;
      const Vec3 wi = f.to_world(smp.wi).normalized();
      const bool transmitted = wi.dot(ng) < 0.0;
      if (transmitted && !transmits) break;  // a reflection model sampled below the surface: no light
      if (transmitted && mat.dispersive && !view_.rgb && n > 1) beta *= l.terminate_secondary();
      prev_delta = smp.delta;
      prev_env_exact = env_exact;
      prev_pdf = smp.pdf;
      prev_p = p;
      ray = Ray{scene::offset_origin(p, ng, transmitted ? -1.0 : 1.0), wi};
      if (depth >= 2) {
        const double q = std::min(0.95, beta.maxCoeff());
        if (!(q > 0.0) || rng.uniform() >= q) break;
        beta /= q;
      }
    }
    return L;
  }

 private:
  // Shadow ray from p (offset along ng) in direction wi, up to `dist` from p. The end is
  // pulled in by 1e-5 relative plus twice the origin offset, so a target point on a
  // surface (an area light) is not found as its own occluder.
  bool visible(const Vec3& p, const Vec3& ng, const Vec3& wi, double dist, Counters& c) const {
    if (!plan_.shadow_rays) return true;  // the plan proved that nothing can occlude
    ++c.rays;
    const Vec3 o = scene::offset_origin(p, ng, 1.0);
    double t_max = dist;
    if (std::isfinite(dist)) t_max = dist * (1.0 - 1e-5) - 2.0 * (o - p).norm();
    if (!(t_max > 0.0)) return true;
    Ray r{o, wi, 0.0, t_max};
    return !s_.accel().occluded(r);
  }

  SampledSpectrum direct(const brdf::Brdf& b, const Frame& f, const Vec3& p, const Vec3& ng, const Vec3& wo_l,
                         const SampledWavelengths& l, Rng& rng, Counters& c, bool env_exact) const {
    const auto n = static_cast<Eigen::Index>(l.size());
    SampledSpectrum L = SampledSpectrum::Zero(n);
    for (const auto& light : s_.lights) {
      Vec3 wi;
      double dist = std::numeric_limits<double>::infinity(), scale = 1.0;
      switch (light.kind) {
        case scene::LightKind::Point:
        case scene::LightKind::Spot: {
          const Vec3 d = light.position - p;
          dist = d.norm();
          if (!(dist > 0.0)) continue;
          wi = d / dist;
          scale = light.spot_factor(-wi) / (dist * dist);  // intensity -> irradiance, inverse square
          break;
        }
        case scene::LightKind::Directional: wi = -light.direction; break;
        case scene::LightKind::Environment: {
          if (env_exact) {
            // Lambert under an unoccluded uniform environment: the hemisphere integral of
            // (rho / pi) cos L_env is rho L_env; rho is the BRDF times pi.
            L += b.eval(Vec3::UnitZ(), wo_l, l) * kPi * light.emission.emission(l);
            continue;
          }
          // Uniform sphere sampling, pdf 1 / (4 pi) [1/sr], MIS with the BRDF.
          wi = warp::spherical(1.0 - 2.0 * rng.uniform(), 2.0 * kPi * rng.uniform());
          const Vec3 wl = f.to_local(wi);
          if (wl.z() <= 0.0 || wi.dot(ng) <= 0.0) continue;
          const double lp = 1.0 / (4.0 * kPi);
          const double w = power_heuristic(lp, b.pdf(wl, wo_l));
          if (!visible(p, ng, wi, dist, c)) continue;
          L += b.eval(wl, wo_l, l) * wl.z() * light.emission.emission(l) * (w / lp);
          continue;
        }
      }
      if (scale <= 0.0) continue;
      const Vec3 wl = f.to_local(wi);
      if (wl.z() <= 0.0 || wi.dot(ng) <= 0.0) continue;
      if (!visible(p, ng, wi, dist, c)) continue;
      L += b.eval(wl, wo_l, l) * (wl.z() * scale) * light.emission.emission(l);
    }
    for (const auto& al : s_.area_lights) {
      // One shape of the light, chosen by area, then a direction towards it.
      double u = rng.uniform() * al.area;
      std::size_t k = 0;
      while (k + 1 < al.shapes.size() && u >= s_.shapes[static_cast<std::size_t>(al.shapes[k])].area()) {
        u -= s_.shapes[static_cast<std::size_t>(al.shapes[k])].area();
        ++k;
      }
      const scene::Shape& sh = s_.shapes[static_cast<std::size_t>(al.shapes[k])];
      const scene::DirectionSample ds = scene::sample_direction(sh, p, rng.uv());
      if (!(ds.pdf > 0.0)) continue;
      if (!al.two_sided && ds.n.dot(ds.wi) >= 0.0) continue;  // the back of the emitter
      const Vec3 wl = f.to_local(ds.wi);
      if (wl.z() <= 0.0 || ds.wi.dot(ng) <= 0.0) continue;
      const double lp = sh.area() / al.area * ds.pdf;
      if (!visible(p, ng, ds.wi, ds.dist, c)) continue;
      const double w = (b.flags() & brdf::kDelta) ? 1.0 : power_heuristic(lp, b.pdf(wl, wo_l));
      L += b.eval(wl, wo_l, l) * al.radiance.emission(l) * (wl.z() * w / lp);
    }
    return L;
  }

  const Scene& s_;
  const RenderOptions& o_;
  const Plan& plan_;
  ModelView view_;
};

// Wavelength sets and their XYZ weights per model.
class WavelengthModel {
 public:
  WavelengthModel(const Scene& s, const RenderOptions& o)
      : o_(o), obs_(observer(s.observer)), vis_(o.lambda_min, o.lambda_max) {
    if (o.model == ColorModel::Spectral && o.density == WavelengthDensity::Scene) build_scene_density(s);
    if (o.model == ColorModel::Bands) {
      // K_m times each band's CMF integrals (exact: color/xyz_kernel.h binned_tristimulus).
      const int n = o.wavelengths;
      const double w = (o.lambda_max - o.lambda_min) / n;
      const std::vector<XYZ> bands = binned_tristimulus(nullptr, obs_, o.lambda_min, o.lambda_max, n);
      for (int j = 0; j < n; ++j) {
        band_nm_.push_back(o.lambda_min + (j + 0.5) * w);
        const XYZ& b = bands[static_cast<std::size_t>(j)];
        band_w_.push_back(constants::kKm * Eigen::Vector3d(b.X, b.Y, b.Z));
      }
    }
  }
  // The wavelengths of one camera sample, each with its estimator weight (1 / (p N) for
  // hero sampling, the band width for bands), and per slot K_m times the colour-matching
  // functions there (the band mean for bands), so XYZ = sum_j L_j cmf_j weight_j.
  // `u0`: the sample's offset in [0, 1) (stratified over a pixel's samples by the caller).
  // `u_lead` in [0, 1) picks which stratum leads (also from a low-discrepancy sequence).
  void draw(double u0, double u_lead, Rng& rng, SampledWavelengths& l, std::vector<Eigen::Vector3d>& cmf_km) const {
    const int n = o_.wavelengths;
    l.clear();
    cmf_km.clear();
    if (o_.model == ColorModel::Bands) {
      const int r = static_cast<int>(rng.uniform() * n) % n;  // the leading band, rotated
      (void)u0;
      const double width = (o_.lambda_max - o_.lambda_min) / n;
      for (int j = 0; j < n; ++j) {
        const auto k = static_cast<std::size_t>((j + r) % n);
        l.add(band_nm_[k], width);
        cmf_km.push_back(band_w_[k] / width);
      }
      return;
    }
    const double u = u0;
    // Which stratum leads (index 0, the hero that dispersive interfaces keep) is rotated by
    // u_lead, so the hero's marginal density is p itself and, over a pixel's samples, the
    // heroes spread over the strata.
    const int lead = std::min(n - 1, static_cast<int>(u_lead * n));
    for (int jj = 0; jj < n; ++jj) {
      const int j = (jj + lead) % n;
      // Stratum j of n, at the sample's offset u within it: over a pixel's samples u runs
      // through a rotated golden-ratio sequence, so each stratum is filled evenly. (Shifting
      // u by j / n instead would place the points at frac(n u) within the strata, which
      // clusters the golden-ratio points for n > 1.)
      const double uj = (static_cast<double>(j) + u) / n;
      double nm, pdf;
      if (cdf_.empty()) {
        nm = vis_.sample(uj);
        pdf = vis_.pdf(nm);
      } else {
        nm = sample_table(uj);
        pdf = table_pdf(nm);
      }
      l.add(nm, 1.0 / (pdf * n));
      const XYZ c = obs_.at(nm);
      cmf_km.push_back(constants::kKm * Eigen::Vector3d(c.X, c.Y, c.Z));
    }
  }

 private:
  static constexpr double kMix = 0.8;
  void build_scene_density(const Scene& s) {
    std::vector<const Spectrum*> em;
    for (const auto& l : s.lights) em.push_back(&l.emission.spectral);
    for (const auto& a : s.area_lights) em.push_back(&a.radiance.spectral);
    const int nb = std::max(1, static_cast<int>(std::round(o_.lambda_max - o_.lambda_min)));
    step_ = (o_.lambda_max - o_.lambda_min) / nb;
    std::vector<double> dens(static_cast<std::size_t>(nb), 0.0);
    for (const Spectrum* e : em) {
      // Luminance-normalised emission x (x-bar + y-bar + z-bar): each bin's exact integral.
      const std::vector<XYZ> bins = binned_tristimulus(e, obs_, o_.lambda_min, o_.lambda_max, nb);
      double Y = 0.0;
      for (const XYZ& b : bins) Y += b.Y;
      if (!(Y > 0.0) || !std::isfinite(Y)) continue;
      for (int b = 0; b < nb; ++b) {
        const XYZ& c = bins[static_cast<std::size_t>(b)];
        dens[static_cast<std::size_t>(b)] += std::max(0.0, c.X + c.Y + c.Z) / Y;  // a density is >= 0
      }
    }
    double total = 0.0;
    for (double v : dens) total += v;
    if (!(total > 0.0) || !std::isfinite(total)) return;  // no usable emission: the visible density alone
    // One piecewise-constant table holds both parts of the mixture: kMix of the emission
    // table plus (1 - kMix) of the visible density's mass in each bin (exact, from its CDF).
    // Sampling and pdf are then a table lookup each, with no transcendental per wavelength,
    // and the stratified u maps monotonically onto the whole range.
    cdf_.assign(static_cast<std::size_t>(nb) + 1, 0.0);
    pdf_.resize(static_cast<std::size_t>(nb));
    const double vis_norm = 1.0 / (vis_.tb - vis_.ta);
    for (int b = 0; b < nb; ++b) {
      const double x0 = o_.lambda_min + b * step_, x1 = b + 1 == nb ? o_.lambda_max : x0 + step_;
      const double vis_mass = (std::tanh(kVisA * (x1 - kVisC)) - std::tanh(kVisA * (x0 - kVisC))) * vis_norm;
      const double mass = kMix * dens[static_cast<std::size_t>(b)] / total + (1.0 - kMix) * vis_mass;
      pdf_[static_cast<std::size_t>(b)] = mass / step_;
      cdf_[static_cast<std::size_t>(b) + 1] = cdf_[static_cast<std::size_t>(b)] + mass;
    }
    cdf_.back() = 1.0;
  }
  double sample_table(double u) const {
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    std::size_t b = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cdf_.begin())) - 1;
    b = std::min(b, pdf_.size() - 1);
    while (pdf_[b] == 0.0 && b + 1 < pdf_.size()) ++b;  // u on a flat stretch of the CDF
    const double width = cdf_[b + 1] - cdf_[b];
    const double f = width > 0.0 ? std::clamp((u - cdf_[b]) / width, 0.0, 1.0) : 0.5;
    return std::min(o_.lambda_min + (static_cast<double>(b) + f) * step_, o_.lambda_max);
  }
  double table_pdf(double nm) const {
    if (nm < o_.lambda_min || nm > o_.lambda_max) return 0.0;
    const auto b = std::min(pdf_.size() - 1, static_cast<std::size_t>((nm - o_.lambda_min) / step_));
    return pdf_[b];
  }
  const RenderOptions& o_;
  const Observer& obs_;
  VisibleDensity vis_;
  std::vector<double> cdf_, pdf_;
  double step_ = 1.0;
  std::vector<double> band_nm_;
  std::vector<Eigen::Vector3d> band_w_;
};

void check_options(const RenderOptions& o) {
  auto bad = [](const std::string& f, const std::string& m) { throw InputError({"render options", 0, f}, m); };
  if (o.spp < 1) bad("spp", "must be >= 1");
  if (o.bounces < 0) bad("bounces", "must be >= 0");
  if (o.wavelengths < 1 || o.wavelengths > 1000) bad("wavelengths", "must be in [1, 1000]");
  if (!(o.lambda_min >= 300.0 && o.lambda_max <= 900.0 && o.lambda_min < o.lambda_max))
    bad("lambda", "range must lie in [300, 900] nm with min < max");
  if (o.threads < 0) bad("threads", "must be >= 0");
  if (o.tile < 1) bad("tile", "must be >= 1");
}

}  // namespace

ColorModel parse_color_model(std::string_view name, const std::string& option) {
  if (name == "rgb") return ColorModel::Rgb;
  if (name == "bands") return ColorModel::Bands;
  if (name == "spectral") return ColorModel::Spectral;
  throw InputError({"render options", 0, option},
                   "'" + std::string(name) + "' is not a colour model (rgb, bands, spectral)");
}

const char* to_string(ColorModel m) {
  switch (m) {
    case ColorModel::Rgb: return "rgb";
    case ColorModel::Bands: return "bands";
    case ColorModel::Spectral: return "spectral";
  }
  return "?";
}

WavelengthDensity parse_wavelength_density(std::string_view name, const std::string& option) {
  if (name == "visible") return WavelengthDensity::Visible;
  if (name == "scene") return WavelengthDensity::Scene;
  throw InputError({"render options", 0, option},
                   "'" + std::string(name) + "' is not a wavelength density (visible, scene)");
}

const char* to_string(WavelengthDensity d) { return d == WavelengthDensity::Visible ? "visible" : "scene"; }

Counters& Counters::operator+=(const Counters& o) {
  nan += o.nan;
  inf += o.inf;
  zero_pdf += o.zero_pdf;
  samples += o.samples;
  rays += o.rays;
  return *this;
}

double visible_wavelength_pdf(double nm, double lo, double hi) { return VisibleDensity(lo, hi).pdf(nm); }

double sample_visible_wavelength(double u, double lo, double hi) { return VisibleDensity(lo, hi).sample(u); }

Image render(const Scene& s, const RenderOptions& o) {
  check_options(o);
  const auto t0 = std::chrono::steady_clock::now();
  Image img;
  img.width = s.camera.width;
  img.height = s.camera.height;
  img.model = o.model;
  img.spp = o.spp;
  const std::size_t npix = static_cast<std::size_t>(img.width) * img.height;
  img.xyz.assign(npix, XYZ{});
  if (o.spp >= 2) img.xyz_odd.assign(npix, XYZ{});
  const bool rgb = o.model == ColorModel::Rgb;
  if (rgb) img.rgb.assign(npix, Eigen::Vector3d::Zero());
  const int nb = rgb ? 0 : o.spectral_bins;
  const double bin_w = nb > 0 ? (o.lambda_max - o.lambda_min) / nb : 1.0;
  img.bin_count = nb;
  if (nb > 0) img.bins.assign(npix * static_cast<std::size_t>(nb), 0.0f);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(s.space);
  Plan plan;
  plan.lambda_min = o.lambda_min;
  plan.lambda_max = o.lambda_max;
  if (o.use_plan) plan = make_plan(s, o.lambda_min, o.lambda_max);
  img.plan = plan.notes;
  RenderOptions eff = o;  // the wavelength range the plan kept
  eff.lambda_min = plan.lambda_min;
  eff.lambda_max = plan.lambda_max;
  const Integrator integ(s, o, rgb, plan);
  const WavelengthModel wm(s, eff);
  // Spectral lines of the emitters inside the range: one exact slot each on every path,
  // weighted K_m cmf(lambda_line) (their values are integrals over the line).
  std::vector<double> line_nm;
  std::vector<Eigen::Vector3d> line_w;
  if (!rgb) {
    auto add = [&](const scene::ParamPair& p) {
      for (const auto& ln : p.lines)
        if (ln.first >= o.lambda_min && ln.first <= o.lambda_max &&
            std::find(line_nm.begin(), line_nm.end(), ln.first) == line_nm.end())
          line_nm.push_back(ln.first);
    };
    for (const auto& li : s.lights) add(li.emission);
    for (const auto& a : s.area_lights) add(a.radiance);
    const Observer& obs = observer(s.observer);
    for (double nm : line_nm) {
      const XYZ c = obs.at(nm);
      line_w.push_back(constants::kKm * Eigen::Vector3d(c.X, c.Y, c.Z));
    }
  }
  if (o.wavelengths + static_cast<int>(line_nm.size()) > kMaxWavelengths)
    throw InputError({"render options", 0, "wavelengths"},
                     std::to_string(o.wavelengths) + " sampled wavelengths + " + std::to_string(line_nm.size()) +
                         " emission lines exceed the " + std::to_string(kMaxWavelengths) + " a path carries");

  const int tx = (img.width + o.tile - 1) / o.tile, ty = (img.height + o.tile - 1) / o.tile;
  const int tiles = tx * ty;
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::mutex mu;
  Counters total;
  unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int nthreads = std::max(1, std::min(o.threads > 0 ? o.threads : static_cast<int>(hw), tiles));
  img.threads_used = nthreads;
  std::exception_ptr error;

  auto worker = [&]() {
    Counters c;
    SampledWavelengths l, channels = SampledWavelengths::rgb();
    std::vector<Eigen::Vector3d> w;
    std::vector<double> bins(static_cast<std::size_t>(std::max(nb, 0)));
    try {
      for (;;) {
        if (o.cancel && o.cancel->load()) {
          cancelled = true;
          break;
        }
        const int t = next++;
        if (t >= tiles) break;
        const int x0 = (t % tx) * o.tile, y0 = (t / tx) * o.tile;
        for (int y = y0; y < std::min(y0 + o.tile, img.height); ++y)
          for (int x = x0; x < std::min(x0 + o.tile, img.width); ++x) {
            Rng path(pixel_seed(o.seed, x, y, 0)), lam(pixel_seed(o.seed, x, y, 1));
            Eigen::Vector3d acc = Eigen::Vector3d::Zero(), odd = Eigen::Vector3d::Zero();
            std::fill(bins.begin(), bins.end(), 0.0);
            // Wavelength offsets stratified over the pixel's samples: a Weyl sequence
            // (k / golden ratio mod 1) with a random per-pixel rotation (Cranley &
            // Patterson 1976), so each sample's offset is uniform and the set is spread.
            const double rot = lam.uniform(), rot2 = lam.uniform();
            for (int k = 0; k < o.spp; ++k) {
              ++c.samples;
              const Eigen::Vector2d j = o.jitter ? path.uv() : Eigen::Vector2d(0.5, 0.5);
              const Ray ray = s.camera.ray(x + j[0], y + j[1]);
              Eigen::Vector3d v;
              if (rgb) {
                const SampledSpectrum L = integ.radiance(ray, channels, path, c);
                v = Eigen::Vector3d(L[0], L[1], L[2]);
              } else {
                double u0 = rot + 0.6180339887498949 * k, ul = rot2 + 0.41421356237309503 * k;
                u0 -= std::floor(u0);
                ul -= std::floor(ul);
                wm.draw(u0, ul, lam, l, w);
                for (std::size_t q = 0; q < line_nm.size(); ++q) {  // spectral lines: exact slots
                  l.add(line_nm[q], 1.0, true);
                  w.push_back(line_w[q]);
                }
                const SampledSpectrum L = integ.radiance(ray, l, path, c);
                v.setZero();
                for (std::size_t q = 0; q < l.size(); ++q) v += L[static_cast<Eigen::Index>(q)] * l.weight(q) * w[q];
                if (nb > 0 && L.allFinite())
                  for (std::size_t q = 0; q < l.size(); ++q) {
                    const int b = std::clamp(static_cast<int>((l.nm(q) - o.lambda_min) / bin_w), 0, nb - 1);
                    bins[static_cast<std::size_t>(b)] += L[static_cast<Eigen::Index>(q)] * l.weight(q) / bin_w;
                  }
              }
              if (v.hasNaN()) {
                ++c.nan;
                continue;
              }
              if (!v.allFinite()) {
                ++c.inf;
                continue;
              }
              acc += v;
              if (k % 2 == 1) odd += v;
            }
            acc /= o.spp;
            if (o.spp >= 2) {
              odd /= static_cast<double>(o.spp / 2);
              const Eigen::Vector3d X = rgb ? Eigen::Vector3d(N * odd) : odd;
              img.xyz_odd[static_cast<std::size_t>(y) * img.width + x] = XYZ{X[0], X[1], X[2]};
            }
            const std::size_t i = static_cast<std::size_t>(y) * img.width + x;
            if (rgb) {
              img.rgb[i] = acc;
              const Eigen::Vector3d X = N * acc;
              img.xyz[i] = XYZ{X[0], X[1], X[2]};
            } else {
              img.xyz[i] = XYZ{acc[0], acc[1], acc[2]};
              for (int b = 0; b < nb; ++b)
                img.bins[i * static_cast<std::size_t>(nb) + static_cast<std::size_t>(b)] =
                    static_cast<float>(bins[static_cast<std::size_t>(b)] / o.spp);
            }
          }
        const int d = ++done;
        if (o.progress) {
          std::lock_guard<std::mutex> g(mu);
          o.progress(d, tiles);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> g(mu);
      if (!error) error = std::current_exception();
      cancelled = true;
    }
    std::lock_guard<std::mutex> g(mu);
    total += c;
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < nthreads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  if (cancelled) throw Cancelled("render cancelled; no output was written");
  img.counters = total;
  img.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return img;
}

std::vector<int> object_ids(const Scene& s) {
  std::vector<int> ids(static_cast<std::size_t>(s.camera.width) * s.camera.height, -1);
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const auto h = s.accel().intersect(s.camera.ray(x + 0.5, y + 0.5));
      if (h)
        ids[static_cast<std::size_t>(y) * s.camera.width + x] = s.shapes[static_cast<std::size_t>(h->shape)].object;
    }
  return ids;
}

WavelengthChoice choose_wavelength_count(const Scene& s, const RenderOptions& o, double target_delta_e) {
  check_options(o);
  if (!(target_delta_e > 0.0)) throw InputError({"render options", 0, "target_delta_e"}, "must be > 0");
  // The pilot pixel: a white Lambertian reflector lit by every emitter at once (each
  // normalised to unit luminance), so L(lambda) is the scene's emission mix. Its XYZ
  // is exact (color/xyz_kernel.h); the estimate is the renderer's wavelength estimator with
  // spp samples of N hero wavelengths, offsets rotated per trial.
  const Plan plan = o.use_plan ? make_plan(s, o.lambda_min, o.lambda_max) : Plan{};
  RenderOptions eff = o;
  eff.model = ColorModel::Spectral;
  if (o.use_plan) {
    eff.lambda_min = plan.lambda_min;
    eff.lambda_max = plan.lambda_max;
  }
  const Observer& obs = observer(s.observer);
  std::vector<std::pair<const Spectrum*, double>> em;
  for (const auto& l : s.lights) em.emplace_back(&l.emission.spectral, 0.0);
  for (const auto& a : s.area_lights) em.emplace_back(&a.radiance.spectral, 0.0);
  // Each emitter normalised to unit Y over the range; the mix's XYZ is their sum (exact).
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (auto& [e, k] : em) {
    const XYZ c = binned_tristimulus(e, obs, eff.lambda_min, eff.lambda_max, 1).front();
    k = c.Y > 0.0 ? 1.0 / c.Y : 0.0;
    truth += k * Eigen::Vector3d(c.X, c.Y, c.Z);
  }
  auto mix = [&](double nm) {
    double v = 0.0;
    for (const auto& [e, k] : em) v += k * std::max(0.0, (*e)(nm));
    return v;
  };
  const XYZ white{truth[0] / truth[1], 1.0, truth[2] / truth[1]};
  WavelengthChoice out;
  out.target_delta_e = target_delta_e;
  for (int n = 1; n <= 256; n *= 2) {
    eff.wavelengths = n;
    const WavelengthModel wm(s, eff);
    Rng rng(pixel_seed(o.seed, 0, 0, 7));
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> w;
    double sum = 0.0;
    const int trials = 32;
    for (int t = 0; t < trials; ++t) {
      const double rot = rng.uniform(), rot2 = rng.uniform();
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      for (int k = 0; k < o.spp; ++k) {
        double u0 = rot + 0.6180339887498949 * k, ul = rot2 + 0.41421356237309503 * k;
        u0 -= std::floor(u0);
        ul -= std::floor(ul);
        wm.draw(u0, ul, rng, l, w);
        for (std::size_t q = 0; q < l.size(); ++q) acc += mix(l.nm(q)) * l.weight(q) * w[q] / constants::kKm;
      }
      acc /= o.spp;
      sum += delta_e_2000(to_Lab(XYZ{acc[0] / truth[1], acc[1] / truth[1], acc[2] / truth[1]}, white),
                          to_Lab(white, white));
    }
    out.tried.emplace_back(n, sum / trials);
    out.wavelengths = n;
    out.predicted_delta_e = sum / trials;
    if (out.predicted_delta_e <= target_delta_e) break;
  }
  return out;
}

std::vector<double> probe_spectrum(const Scene& s, int x, int y, const std::vector<double>& nm,
                                   const RenderOptions& o) {
  check_options(o);
  if (x < 0 || y < 0 || x >= s.camera.width || y >= s.camera.height)
    throw InputError({"render options", 0, "probe"}, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                                         ") is outside the " + std::to_string(s.camera.width) + "x" +
                                                         std::to_string(s.camera.height) + " image");
  // One wavelength at a time (so dispersive paths need no hero termination), each with
  // the pixel's camera seeds.
  Plan plan;
  if (o.use_plan) plan = make_plan(s, o.lambda_min, o.lambda_max);
  const Integrator integ(s, o, false, plan);
  Counters c;
  std::vector<double> out(nm.size(), 0.0);
  for (std::size_t q = 0; q < nm.size(); ++q) {
    SampledWavelengths l = SampledWavelengths::single(nm[q]);
    Rng path(pixel_seed(o.seed, x, y, 0));
    double acc = 0.0;
    int used = 0;
    for (int k = 0; k < o.spp; ++k) {
      const Eigen::Vector2d j = o.jitter ? path.uv() : Eigen::Vector2d(0.5, 0.5);
      const SampledSpectrum L = integ.radiance(s.camera.ray(x + j[0], y + j[1]), l, path, c);
      if (!L.allFinite()) continue;
      acc += L[0];
      ++used;
    }
    out[q] = used > 0 ? acc / used : 0.0;
  }
  return out;
}

}  // namespace spectrad::render
