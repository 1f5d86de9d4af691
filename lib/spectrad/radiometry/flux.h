#pragma once
// Radiant flux from a source onto a finite detector [W], per unit of the source's emission.
//
// Sources: an isotropic point of intensity I [W sr^-1], a collimated (directional) beam of
// irradiance E_perp [W m^-2] on a surface facing it, and uniform Lambertian disks, spheres and
// planar polygons of radiance L [W m^-2 sr^-1] (disks and polygons emit on one side). The
// detector is a planar disk, rectangle or polygon placed and tilted freely; it receives on the
// side its normal points to. Every flux here is the source's emission times a geometric factor
// G, so a spectral source gives a spectral flux Phi_lambda = G L_lambda:
//   point        G = integral over the detector of cos(theta_d) / r^2 dA             [sr]
//   directional  G = A max(0, n_d . l)                                                [m^2]
//   area         G = integral_D integral_S cos(theta_s) cos(theta_d) / r^2 dA_s dA_d  [m^2 sr]
//                  = integral_D E(x) / L dA_d, E the irradiance at x (analytic_sources.h)
// (the radiometric transfer equation between two surface elements, e.g. McCluney,
// Introduction to Radiometry and Photometry, 2nd ed., Sec. 2.8). For an area source,
// G = pi A_s F_sd with F_sd the configuration factor (radiometry/config_factors.h).
//
// Three ways to compute G, each with its error estimate:
//   closed-form           where the geometry has one (closed_form lists them);
//   irradiance-quadrature the area integral over the detector, by adaptive cubature
//                         (numeric/cubature.h), of the closed-form irradiance: the inner
//                         solid-angle integral is exact;
//   double-quadrature     area x solid angle: the same outer cubature of an inner cubature over
//                         the source (its area, or for a sphere the cone of directions it
//                         subtends), with an optional weight w(cos theta_d) of the arrival
//                         angle; with w = the detector's incident albedo it gives the flux the
//                         detector reflects (integrate/incident_albedo.h).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "spectrad/radiometry/solid_angle.h"
#include "spectrad/vocabulary.h"

namespace spectrad::flux {

struct Source {
  enum class Kind { Point, Directional, Disk, Sphere, Polygon };
  Kind kind = Kind::Point;
  Vec3 position = Vec3::Zero();    ///< the point; the disk's or sphere's centre [m]
  Vec3 normal = Vec3::UnitZ();     ///< disk: its emitting side
  Vec3 to_source = Vec3::UnitZ();  ///< directional: from the detector towards the light
  double radius = 0.0;             ///< disk, sphere [m]
  std::vector<Vec3> vertices;      ///< polygon (planar, simple): emits on its right-hand-rule side
};

struct Detector {
  enum class Kind { Disk, Rectangle, Polygon };
  Kind kind = Kind::Disk;
  Vec3 centre = Vec3::Zero();   ///< disk, rectangle [m]
  Vec3 normal = Vec3::UnitZ();  ///< the receiving side (polygon: must be normal to its plane)
  double radius = 0.0;          ///< disk [m]
  double width = 0.0;           ///< rectangle: along `edge` [m]
  double height = 0.0;          ///< rectangle: along normal x edge [m]
  Vec3 edge = Vec3::UnitX();    ///< rectangle: the width's direction (its part in the plane)
  std::vector<Vec3> vertices;   ///< polygon (planar, simple)
};

/// The vocabularies "flux-source" and "flux-detector".
const Vocabulary<Source::Kind>& source_kind_names();
const Vocabulary<Detector::Kind>& detector_kind_names();

/// InputError (field named) for a degenerate or non-finite source or detector.
void validate(const Source& s);
void validate(const Detector& d);

/// The emission a flux is per: "radiance" [W m^-2 sr^-1], "intensity" [W sr^-1] or
/// "irradiance" [W m^-2], and the unit of the geometric factor G ("m^2 sr", "sr", "m^2").
const char* emission_quantity(Source::Kind k);
const char* emission_unit(Source::Kind k);
const char* geometric_unit(Source::Kind k);

/// The detector's area [m^2].
double detector_area(const Detector& d);

/// All the flux the source emits, per unit emission: a point 4 pi [sr]; a Lambertian disk or
/// polygon pi A, a sphere pi 4 pi R^2 [m^2 sr] (exitance pi L times the area); NaN for a
/// directional beam (unbounded).
double source_total(const Source& s);

struct Result {
  double value = 0.0;  ///< G, per unit emission (geometric_unit)
  double error = 0.0;  ///< absolute error estimate of value
  long evaluations = 0;
  bool converged = true;
  std::string method;   ///< closed-form | irradiance-quadrature | double-quadrature
  std::string formula;  ///< the formula used, with its source
};

/// G in closed form where the geometry has one (else nullopt):
///   directional onto any detector         G = A max(0, n_d . l);
///   point onto any detector               G = Omega, the detector's solid angle from the point
///                                         when the point is in front of its plane (else 0);
///   sphere onto any detector              G = pi R^2 Omega(centre) when the sphere is wholly in
///                                         front of the detector's plane (outside the sphere its
///                                         field is an isotropic point's of I = pi R^2 L, while
///                                         no part is below a receiver's horizon; else 0 behind);
///   disk onto a coaxial facing disk       Howell C-41;
///   rectangle onto the facing identical   Howell C-11;
///   rectangle onto a perpendicular one    Howell C-14 (a common edge).
/// Geometries match to `tolerance` relative to their size.
std::optional<Result> closed_form(const Source& s, const Detector& d, double tolerance = 1e-9);

/// irradiance-quadrature, to a relative error `rel_tolerance` of G (or absolute 1e-300).
Result irradiance_quadrature(const Source& s, const Detector& d, double rel_tolerance = 1e-10,
                             long max_evaluations = 4000000);

/// w(cos theta_d, out): m weights of an arrival at angle theta_d to the detector's normal.
using CosineWeight = std::function<void(double cos_d, std::span<double> out)>;

struct WeightedResult {
  std::vector<double> value, error;  ///< per weight component, per unit emission
  long evaluations = 0;              ///< integrand evaluations, inner ones included
  bool converged = true;
  std::string method = "double-quadrature";
};

/// double-quadrature of G_k = integral_D integral_S w_k(cos theta_d) (...) for the m
/// components of w, to sum_k error_weights_k error_k <= tolerance (absolute). The error
/// is the outer rule's plus the inner rules' integrated over the detector.
WeightedResult double_quadrature(const Source& s, const Detector& d, const CosineWeight& w, int m,
                                 std::span<const double> error_weights, double tolerance,
                                 long max_evaluations = 20000000);

/// How G is computed (the vocabulary "flux-method"): Auto is the closed form where the geometry
/// has one, else the irradiance quadrature.
enum class Method { Auto, ClosedForm, IrradianceQuadrature, DoubleQuadrature };
const Vocabulary<Method>& method_names();

/// G by `method`, to `rel_tolerance` (relative) within `max_evaluations`: nullopt for
/// ClosedForm where the geometry has none. DoubleQuadrature is double_quadrature with w = 1,
/// its absolute tolerance rel_tolerance times a coarse irradiance-quadrature value of G.
std::optional<Result> geometric_factor(Method method, const Source& s, const Detector& d, double rel_tolerance,
                                       long max_evaluations);

}  // namespace spectrad::flux
