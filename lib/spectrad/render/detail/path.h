#pragma once
// The path integrator: the radiance along a camera ray, one estimator for every colour
// model (render/renderer.h). The colour model enters only through the wavelength set
// (wavelengths or the RGB model's channels) and the material instances it selects.
//
// A unidirectional path tracer (Veach 1997; Pharr, Jakob & Humphreys, pbrt 4th ed. ch. 13).
// At every non-delta vertex, next-event estimation through the light interface
// (light/light.h): delta lights exactly, by one shadow ray each; every other light by one
// sample each, combined with the BRDF sample by the power heuristic (beta = 2, Veach 1997
// eq. 9.13); a BRDF-sampled ray that reaches an emitter or escapes to an infinite light adds
// its emission with the complementary weight. Russian roulette from the third vertex with
// survival probability min(0.95, max over slots of beta). bounces = 0 is direct lighting
// only (plus emitters seen directly); bounces = n follows n reflections. At a dispersive
// surface (RenderOptions::dispersion) the choice of reflection or transmission is made once
// for the set (probability the mean Fresnel reflectance P over the slots, weight F_j / P or
// (1 - F_j) / (1 - P) per slot); a reflection keeps every slot on the path (its direction does
// not depend on the wavelength). On transmission, Split (the default) continues one
// single-wavelength path per slot, refracted at its own index, all with the same random
// numbers (with more slots than RenderOptions::split_children, one per group of adjacent
// slots, drawn in the group and weighted by its size); Terminate keeps one slot
// (SampledWavelengths::terminate_secondary; with emission lines the kept slot is chosen
// uniformly among all slots). On the default scene Split cut the noise of the Delta E map
// (p95) from 6.3 to 1.25 at 64 spp for 21 % more spectral render time (docs/performance.md).
//
// At a fluorescent surface (scene::Material::fluorescence; docs/fluorescence.md) the BRDF is
// (1/pi) [R(lo) delta(li - lo) + m(lo, li)]: slot j's light comes from its own wavelength
// (the diagonal) and from every shorter one (the kernel). Next-event estimation takes both
// from the same light sample and shadow ray: the diagonal at the slots' wavelengths, the
// kernel at one excitation wavelength per slot drawn from m(lo_j, .) / F(lo_j) (its weight
// F(lo_j)), and emission lines exactly (sum over lines of m(lo_j, line) E_line; no sampled
// strategy finds a line, so their weight is 1). The continuation picks the kernel with
// probability P = sum F_j / sum (R_j + F_j), the diagonal otherwise (all slots go on, weight
// R_j / (1 - P)); on the kernel the slots can no longer share a path: RenderOptions::
// fluorescence Terminate (the default) follows one slot chosen uniformly, Split one
// single-wavelength child per slot (per group of adjacent slots beyond split_children, as for
// dispersion). Each
// estimator's MIS weight uses its own strategy's density, the lobe's probability included:
// (1 - P) p_brdf for the diagonal, P / (group size) p_brdf for slot j's kernel. Line slots
// get no kernel: fluorescence emits a continuum. The RGB model's 3 x 3 matrix A (Material::
// rgb_matrix) is the same in three channels: next-event estimation applies A / pi to the
// light's RGB, and the continuation follows one child per output channel j with throughput
// beta_j A_j. (the row), or one channel chosen uniformly.
//
// The direct light's colour in closed form (RenderOptions::direct_colour Exact, the spectral
// model; docs/theory.md B8). At the camera's first vertex beta is 1 at every slot, and where
// the surface is Lambertian (f = rho(lambda) / pi, a constant or spectral rho, no texture, no
// fluorescence) and a light's sample is L = E(lambda) s (Light::colour_uniform: the spectrum
// does not vary over the light; not infinite, no lines), that light's next-event term is
// G E(lambda) rho(lambda) / pi with G = s cos(theta) w / pdf the same at every wavelength. Its
// contribution to the pixel's XYZ, K_m sum_j G E rho / pi cmf(lambda_j) / (N p(lambda_j)),
// has the expectation over the wavelengths G K, K = K_m / pi int cmf rho E d lambda over the
// plan's range: the path adds G K (exactly) instead, and only the geometry is sampled, as in
// the RGB model. This is conditioning on the path's geometry (Owen 2013, "Monte Carlo theory,
// methods and examples", sec. 8.7): the same expectation, a variance that is not larger. After
// such a first vertex reflected by its own sampling, beta = (cos / pdf) rho_0 / pi at every slot,
// and at a second Lambertian vertex the term is g G K2 with K2 = K_m / pi^2 int cmf rho_0 rho_1
// E d lambda and g = cos / pdf of the first bounce; an area light of one colour seen from the
// camera adds K0 = K_m int cmf E d lambda times its radiance_scale, and one found by that first
// bounce's sample g K (its MIS weight as ever). The factors are integrated once per render
// by the product rule of spectrum/integrate.h (Gauss-Legendre points between the knots of
// every table: exact for piecewise-linear data), at the values the renderer itself takes
// (Param::at, Emission::at). Every other term (deeper vertices, other materials, emission found
// deeper, infinite or textured lights) stays at the hero wavelengths, and the film adds
// both (Film::add's `exact`). Sets with line slots, the bands model and spectral bins use the
// sampled rule throughout.
#include "spectrad/numeric/sampler.h"
#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/plan.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

/// The sampler dimensions of a camera sample (numeric/sampler.h): kPixelDim the position in
/// the pixel (2D, the renderer's); at path vertex `depth` (0 the first hit), path_dim(depth,
/// slot) with slot 0 the BRDF sample (2D), 1 Russian roulette, 2 the dispersive slot choice (at
/// a fluorescent surface, the lobe and slot choice), 3 + i emitter i's light sample (2D, in
/// Scene::emitters() order), and after the emitters' the excitation wavelengths of a
/// fluorescent surface: 3 + E for next-event estimation, 3 + E + 1 for the continuation. Both
/// colour models use the same dimension for the same decision.
inline constexpr std::uint32_t kPixelDim = 0;
inline std::uint32_t path_dim(int depth, int slot) {
  return 1u + (static_cast<std::uint32_t>(depth) << 16) + static_cast<std::uint32_t>(slot);
}

class PathIntegrator {
 public:
  /// `rgb`: render with the materials' RGB-model instances (the set must then be
  /// SampledWavelengths::rgb()).
  PathIntegrator(const scene::Scene& s, const RenderOptions& o, bool rgb, const Plan& plan);
  /// Radiance along `ray` at the slots of `l`; `l` may be changed by a dispersive interface.
  /// With `exact` (the spectral model's film), the direct light of the first vertex where it is
  /// integrated over wavelength exactly (header comment) goes to *exact as K_m-scaled XYZ
  /// instead of into the slots; *exact is set, not added to.
  SampledSpectrum radiance(const geometry::Ray& ray, SampledWavelengths& l, numeric::PathSampler& smp, Counters& c,
                           Eigen::Vector3d* exact = nullptr) const;

 private:
  struct Frame;
  /// A path's state on arrival along `ray`.
  struct Vertex {
    geometry::Ray ray;
    SampledSpectrum beta;
    bool prev_delta = true, prev_closed_form = false;
    double prev_pdf = 0.0;
    scene::Vec3 prev_p;
    int depth = 0;
    double cone = 0.0;  ///< the ray cone's width at the ray's origin [m] (spread_)
    /// After a first vertex with exact factors (exact_k1_) that reflected by its own
    /// sampling: its material, and g = cos / pdf of the sample, so beta = g rho / pi at every
    /// slot (the second vertex's exact_k2_ apply); -1 otherwise.
    int exact_m = -1;
    double exact_g = 0.0;
  };
  SampledSpectrum trace(Vertex v, SampledWavelengths& l, numeric::PathSampler& smp, Counters& c,
                        Eigen::Vector3d* exact = nullptr) const;
  /// Dispersion::Split at a dispersive surface `b` the set `l` transmits through (at p, frame
  /// f): one single-slot path per slot, refracted at its own wavelength, or per group of slots
  /// beyond RenderOptions::split_children. `at` is the vertex after the interface's weight
  /// and Russian roulette (its ray unused).
  SampledSpectrum split(const Vertex& at, const brdf::Brdf& b, const Frame& f, const scene::Vec3& p,
                        const scene::Vec3& ng, const scene::Vec3& wo_l, const SampledWavelengths& l,
                        numeric::PathSampler& smp, Counters& c) const;
  /// The ray cone's spread [rad] for texture filtering (Akenine-Moller et al. 2019, "Texture
  /// Level of Detail Strategies for Real-Time Ray Tracing", Ray Tracing Gems ch. 20): a pixel's
  /// angle 2 tan(fov / 2) / height, times pbrt-v4's max(1/8, 1/sqrt(spp)) (with spp samples
  /// per pixel each covers less; 1 without jitter). The cone's width at a hit, cone + spread t,
  /// carries on unchanged through every bounce (no curvature term), and the footprint's width
  /// in (u, v) is that width over sqrt(|dp/du x dp/dv| |cos theta|): the area of the cone's
  /// ellipse on the surface kept (geometry::uv_area_density).
  double spread_ = 0.0;
  /// Whether nothing blocks wi from p up to `dist`; `light_shape`, the primitive a light sample
  /// lies on, is not tested (geometry::Accelerator::occluded).
  bool visible(const scene::Vec3& p, const scene::Vec3& ng, const scene::Vec3& wi, double dist, Counters& c,
               int light_shape = -1) const;
  /// Next-event estimation at p. With `exact_row` (a row of exact_k1_ or exact_k2_, and
  /// `exact`), the lights with a factor K there add exact_scale K times the sample's geometry
  /// to *exact instead of their sampled radiance to the result.
  SampledSpectrum direct(const brdf::Brdf& b, const Frame& f, const scene::Vec3& p, const scene::Vec3& ng,
                         const scene::Vec3& wo_l, const SampledWavelengths& l, numeric::PathSampler& smp, int depth,
                         Counters& c, bool closed_form_infinite, const Eigen::Vector3d* exact_row = nullptr,
                         double exact_scale = 1.0, Eigen::Vector3d* exact = nullptr) const;
  /// Per material and emitter (row-major, materials x emitters): K_m / pi times the integral
  /// over the plan's wavelength range of the CMFs times rho times the light's emission, for a
  /// material whose spectral model is Lambert with a constant or spectral rho (no texture, no
  /// fluorescence) and a light of one colour (Light::colour_uniform, no lines, not infinite);
  /// NaN where the pair has no exact factor. Empty unless the spectral model's exact direct
  /// light is on (RenderOptions::direct_colour) and something qualifies.
  std::vector<Eigen::Vector3d> exact_k1_;
  /// Per (first, second qualifying material: exact_mat_'s numbers; emitter): K_m / pi^2 times the integral of the
  /// CMFs times both rhos times the emission (the second vertex's direct light after a first
  /// Lambertian bounce); empty when the qualifying materials^2 x lights exceed kMaxExactPairs.
  std::vector<Eigen::Vector3d> exact_k2_;
  static constexpr std::size_t kMaxExactPairs = 4096;
  /// Per emitter: K_m times the integral of the CMFs times its emission (an area light seen
  /// directly from the camera); NaN where the light does not qualify (as for exact_k1_).
  std::vector<Eigen::Vector3d> exact_k0_;
  /// Per material: its number among the materials with factors (Lambertian, untextured), -1
  /// for the others; exact_k2_ is indexed by these numbers (exact_q_ of them).
  std::vector<int> exact_mat_;
  int exact_q_ = 0;
  bool exact_on_ = false;  ///< some factor exists: radiance() passes `exact` on
  const brdf::Brdf* material(const scene::Material& m, bool inside) const;
  /// The rest of the path from a fluorescent vertex (header comment): next-event estimation
  /// and the continuation of both lobes, as their children.
  SampledSpectrum fluorescent(const Vertex& v, const scene::Material& mat, const brdf::Brdf& b, const Frame& f,
                              const scene::Vec3& p, const scene::Vec3& ng, const scene::Vec3& wo_l,
                              SampledWavelengths& l, numeric::PathSampler& smp, Counters& c, bool closed_form) const;
  std::uint32_t fluo_dim(int depth, int k) const {
    return path_dim(depth, 3 + static_cast<int>(s_.emitters().size()) + k);
  }
  void build_exact_direct();
  const scene::Scene& s_;
  const RenderOptions& o_;
  const Plan& plan_;
  bool rgb_;
};

}  // namespace spectrad::render
