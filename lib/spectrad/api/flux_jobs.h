#pragma once
// spectrad radiometry irradiance | flux (Python: radiometry_irradiance, radiometry_flux, and
// flux(source, detector)): the irradiance at a point from a closed-form source
// (radiometry/analytic_sources.h) and the flux from a source onto a finite detector
// (radiometry/flux.h), with the flux the detector reflects through a BRDF.
//
// Lengths in m; a point source's emission is its intensity [W/sr], a directional beam's the
// irradiance on a surface facing it [W/m^2], an area source's its radiance [W m^-2 sr^-1]; with a
// spectrum the emission is per nm and the flux its integral over the band. Directions point away
// from the surface: `direction` from the receiving point towards the light.
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/brdf_model.h"
#include "spectrad/api/job.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/radiometry/flux.h"

namespace spectrad::api {

/// A source as a request gives it: its kind, geometry and emission.
struct SourceRequest {
  flux::Source::Kind kind = flux::Source::Kind::Point;
  std::optional<Vec3> position, source_normal, direction;
  std::optional<double> radius;
  std::optional<std::vector<double>> vertices;  ///< x1,y1,z1,x2,...: at least 3 vertices
  std::optional<double> radiance, intensity, irradiance;
};

struct IrradianceRequest {
  SourceRequest source;
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();
};
Report irradiance(const IrradianceRequest& r);

struct FluxRequest {
  SourceRequest source;
  std::optional<std::string> spectrum;          ///< the emission per nm (a relative SPD with a number)
  std::optional<std::vector<double>> range_nm;  ///< lo, hi: the band
  flux::Detector::Kind detector = flux::Detector::Kind::Disk;
  Vec3 detector_position = Vec3::Zero();
  std::optional<Vec3> detector_normal;  ///< default +z (a polygon: its right-hand rule)
  std::optional<double> detector_radius;
  std::optional<std::vector<double>> detector_size;  ///< width, height
  Vec3 detector_edge = Vec3::UnitX();
  std::optional<std::vector<double>> detector_vertices;
  flux::Method method = flux::Method::Auto;
  double tolerance = 1e-9;  ///< relative
  long max_evaluations = 20000000;
  bool check = false;                    ///< every method beside the chosen one
  std::optional<BrdfModelRequest> brdf;  ///< the detector's BRDF: the flux it reflects
  integrators::Method albedo_method = integrators::Method::Nested;
  double wavelength_nm = 550.0;  ///< the reflected flux without a spectrum
  double step_nm = 10.0;         ///< the reflected flux with a spectrum: wavelengths every step
};
Report flux(const FluxRequest& r);

/// The source and detector of a flux request as the flux module takes them, validated (the
/// request's fields named in errors): the same conversion for the job and for Python's flux().
flux::Source source_of(const SourceRequest& r, const std::string& job);
flux::Detector detector_of(const FluxRequest& r, const std::string& job);

}  // namespace spectrad::api
