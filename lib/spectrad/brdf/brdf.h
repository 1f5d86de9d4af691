#pragma once
// The BRDF interface.
//
// Frame: the local shading frame, normal n = +z. Both directions point away from the
// surface: wi towards the light, wo towards the viewer (Nori, pbrt). eval returns
// f_r(wi, wo) per wavelength [1/sr], without the cosine. sample draws wi given wo and a
// point u of the unit square, returns the pdf of wi **with respect to solid angle** and
// the weight f_r cos(theta_i) / pdf (for delta components, the weight alone: the
// fraction of energy reflected into the delta direction).
//
// Every colour parameter is a Param (spectrum/param.h) in one colour model, evaluated at the
// slots of the call's SampledWavelengths set: wavelengths, or the RGB model's channels. A
// model instance is built for one colour model; whatever it reduces from its parameters at
// construction (lobe probabilities, zero lobes) is computed in that model.
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "spectrad/spectrum/param.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::brdf {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
/// Directions within this cosine of the horizon count as on it: every model returns f = 0,
/// pdf = 0 and no sample there. The set has measure zero (no integral changes), and below
/// it the models' 1/cos factors (microfacet 1/(4 cos_i cos_o), the lecture's Phong, Ward's
/// 1/sqrt(cos_i cos_o), tan^2 = sin^2/cos^2) overflow to Inf and 0 Inf = NaN
/// (`spectrad stress` found this at the denormal cosine 4.9e-324).
inline constexpr double kHorizonCos = 1e-150;
/// True for a direction at or below the horizon (also for a NaN direction).
inline bool below_horizon(const Eigen::Vector3d& w) { return !(w.z() > kHorizonCos); }

/// The mirror direction of `w` about the normal in the local frame: (-x, -y, z)
/// (R = 2 (N . V) N - V with N = +z).
inline Vec3 mirror(const Vec3& w) { return {-w.x(), -w.y(), w.z()}; }

enum Flag : unsigned {
  kNone = 0,
  kDelta = 1u << 0,             ///< has a Dirac component (mirror, smooth dielectric)
  kReciprocal = 1u << 1,        ///< f(wi, wo) = f(wo, wi) by construction
  kEnergyConserving = 1u << 2,  ///< directional albedo <= 1 by construction (for valid parameters)
  kTransmits = 1u << 3,         ///< sample() may return directions below the surface
  /// f_r is one value for every pair of directions (Lambert's law): under a uniform
  /// environment of radiance L the reflected radiance is rho L exactly, rho = pi f_r.
  kLambertian = 1u << 4,
};

/// Samples of one wo for a set of points u (Brdf::sample_many): row j of `weight` holds the
/// weights of sample j at the set's slots (0 when the sample is not valid).
struct SampleBatch {
  std::vector<Eigen::Vector3d> wi;
  std::vector<double> pdf;
  std::vector<unsigned char> valid, delta;
  std::vector<double> weight;
  /// n invalid samples (wi = +z, pdf 0, weights 0) of k slots each: what sample_many fills in.
  void reset(std::size_t n, std::size_t k) {
    wi.assign(n, Eigen::Vector3d::UnitZ());
    pdf.assign(n, 0.0);
    valid.assign(n, 0);
    delta.assign(n, 0);
    weight.assign(n * k, 0.0);
  }
};

struct Sample {
  bool valid = false;  ///< false: no direction (e.g. pdf 0 at the warp's edge); weight is 0
  bool delta = false;
  Vec3 wi = Vec3::UnitZ();
  double pdf = 0.0;        ///< w.r.t. solid angle (0 for delta samples)
  SampledSpectrum weight;  ///< f cos / pdf, or the delta component's reflectance
};

class Brdf {
 public:
  virtual ~Brdf() = default;
  virtual std::string name() const = 0;
  virtual unsigned flags() const = 0;
  /// f_r(wi, wo) [1/sr]; 0 when either direction is below the surface.
  virtual SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const = 0;
  /// Density of sample()'s wi given wo, w.r.t. solid angle (non-delta part).
  virtual double pdf(const Vec3& wi, const Vec3& wo) const;
  /// Default: cosine-weighted hemisphere sampling.
  virtual Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const;
  /// Directional albedo rho(wo) in closed form, where one exists.
  virtual std::optional<SampledSpectrum> albedo(const Vec3& wo, const SampledWavelengths& l) const;
  /// A kLambertian model's reflectance rho as a parameter (eval() is rho / pi above both
  /// horizons, 0 below): the renderer integrates its direct light over wavelength exactly
  /// (render/detail/path.h). Null for every other model.
  virtual const Param* lambert_albedo() const { return nullptr; }
  /// Values of u[0] where sample() switches between lobes (the sampling map is
  /// discontinuous there); quadrature over the sampling map splits at them.
  virtual std::vector<double> sample_breaks() const { return {}; }

  /// The same for many directions at once, one wo: out[k * l.size() + j] = eval(wi[k], wo, l)[j]
  /// (out holds wi.size() * l.size() values). The integrators' fixed rules, their sampled
  /// checks and the harness call these, so a model evaluated elsewhere (the Python module's
  /// user BRDFs: one call of the user's vectorised function instead of thousands) answers a set
  /// in one go. The defaults call eval / pdf / sample per element, in order, so the results
  /// equal the single calls' exactly.
  virtual void eval_many(std::span<const Vec3> wi, const Vec3& wo, const SampledWavelengths& l,
                         std::span<double> out) const;
  /// f_r(wi[k], wo[k]) for pairs of directions (wi.size() == wo.size()), laid out as eval_many's.
  virtual void eval_pairs(std::span<const Vec3> wi, std::span<const Vec3> wo, const SampledWavelengths& l,
                          std::span<double> out) const;
  /// out[k] = pdf(wi[k], wo).
  virtual void pdf_many(std::span<const Vec3> wi, const Vec3& wo, std::span<double> out) const;
  /// sample(wo, u[k], l) for every k, into `out` (resized).
  virtual void sample_many(const Vec3& wo, std::span<const Vec2> u, const SampledWavelengths& l,
                           SampleBatch& out) const;
};

using BrdfPtr = std::shared_ptr<const Brdf>;

/// Reflectance parameters of the analytic models.
BrdfPtr make_lambert(Param albedo);
/// The lecture's Phong model exactly as taught: reflected radiance for a directional light
/// of normal irradiance E is L = (E / pi) (k_d (n . l) + k_s max(0, e . r)^n), with r the
/// mirror of l, e the eye direction; as a BRDF: f = k_d / pi + k_s max(0, e . r)^n / (pi cos theta_i).
/// Not reciprocal, not energy-conserving (the harness reports it).
BrdfPtr make_phong_classic(Param kd, Param ks, double exponent);
/// Normalised modified Phong (Lafortune & Willems 1994):
/// f = k_d / pi + k_s (n + 2) / (2 pi) max(0, r . wo)^n, r the mirror of wi. Reciprocal;
/// energy-conserving for k_d + k_s <= 1.
BrdfPtr make_phong_normalized(Param kd, Param ks, double exponent);
/// Normalised Blinn-Phong: f = k_d / pi + k_s (n + 8) / (8 pi) (n . h)^n (the common (n+8)/8pi
/// normalisation, Akenine-Moller et al., Real-Time Rendering, 3rd ed., Sec. 7.6); reciprocal;
/// not exactly energy-conserving.
BrdfPtr make_blinn_phong(Param kd, Param ks, double exponent);
/// Ward, anisotropic, with Walter's 2005 normalisation and sampling; reciprocal, not
/// energy-conserving at grazing angles.
BrdfPtr make_ward(Param rho_d, Param rho_s, double alpha_x, double alpha_y);
/// Oren-Nayar qualitative model (Oren & Nayar 1994, eq. 30), sigma = facet slope deviation [rad].
BrdfPtr make_oren_nayar(Param rho, double sigma_rad);
/// A smooth mirror with a spectral reflectance (delta).
BrdfPtr make_mirror(Param reflectance);
/// The reflectance of a specular reflector at cos(theta_o) and the given wavelengths.
using SpecularReflectance = std::function<SampledSpectrum(double cos_theta_o, const SampledWavelengths& l)>;
/// A delta reflection into the mirror direction weighted by r(cos theta_o, l): the mirror
/// (r constant in angle) and the microfacet models' alpha = 0 limit (r = Fresnel).
BrdfPtr make_specular_reflector(std::string name, SpecularReflectance r);
/// The model with its directions swapped, f'(wi, wo) = f(wo, wi). Its directional albedo at
/// w is the fraction of the light arriving from w that the original reflects,
/// integral of f(w, wo) cos(theta_o) d wo (the energy balance for incident light); for a
/// reciprocal model it equals the ordinary albedo. Sampled cosine-weighted (the original's
/// sampler is for the other argument). InputError for delta models.
BrdfPtr make_transposed(BrdfPtr f);

std::string describe_flags(unsigned flags);

}  // namespace spectrad::brdf
