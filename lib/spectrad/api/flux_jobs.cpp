#include "spectrad/api/flux_jobs.h"

#include <algorithm>
#include <cmath>

#include "spectrad/api/detail/report_util.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/error.h"
#include "spectrad/integrate/incident_albedo.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::api {
namespace {

constexpr const char* kIrradiance = "radiometry irradiance";
constexpr const char* kFlux = "radiometry flux";

using SourceKind = flux::Source::Kind;
using DetectorKind = flux::Detector::Kind;

ParamSpec numbers(const char* name, const char* unit, const char* help, std::size_t count) {
  ParamSpec p = param(name, Kind::Numbers, unit, help);
  p.count = count;
  return p;
}

ParamSpec number(const char* name, const char* unit, const char* help, Range r) {
  ParamSpec p = param(name, Kind::Number, unit, help);
  p.range = r;
  return p;
}

ParamSpec direction(const char* name, const char* help, std::optional<std::vector<double>> d = {}) {
  ParamSpec p = param(name, Kind::Direction, "1", help);
  if (d) p.default_value = *d;
  return p;
}

std::vector<ParamSpec> source_params() {
  ParamSpec source = choice_param("source", flux::source_kind_names(), "the source", SourceKind::Point);
  source.default_value = std::monostate{};
  source.required = true;
  return {
      source,
      numbers("position", "m", "x,y,z: a point source's position, a disk's or sphere's centre", 3),
      direction("source_normal", "x,y,z: a disk's emitting side"),
      number("radius", "m", "a disk's or sphere's radius", Range::positive()),
      param("vertices", Kind::Numbers, "m",
            "x1,y1,z1,x2,...: a polygon's vertices (at least 3; it emits on its right-hand-rule side)"),
      direction("direction", "x,y,z: a directional source, from the receiving point towards the light"),
      number("radiance", "W m^-2 sr^-1", "a Lambertian source's radiance", Range::non_negative()),
      number("intensity", "W sr^-1", "a point source's intensity", Range::non_negative()),
      number("irradiance", "W m^-2", "a directional source's irradiance on a surface facing it", Range::non_negative()),
  };
}

const std::vector<ParamSpec>& irradiance_params() {
  static const std::vector<ParamSpec> p = [] {
    std::vector<ParamSpec> v = source_params();
    ParamSpec point = numbers("point", "m", "x,y,z: the receiving point", 3);
    point.default_value = std::vector<double>{0.0, 0.0, 0.0};
    v.push_back(point);
    v.push_back(direction("normal", "x,y,z: the receiving surface's normal", std::vector<double>{0.0, 0.0, 1.0}));
    return v;
  }();
  return p;
}

const std::vector<ParamSpec>& flux_params() {
  static const std::vector<ParamSpec> p = [] {
    std::vector<ParamSpec> v = source_params();
    v.push_back(param("spectrum", Kind::Text, "",
                      "the emission per nm (a name or file); with a number, a relative SPD scaled to it"));
    ParamSpec range = numbers("range_nm", "nm", "lo,hi: the band (default: the spectrum's domain)", 2);
    range.range = Range::positive();
    v.push_back(range);
    ParamSpec det = choice_param("detector", flux::detector_kind_names(), "the detector", DetectorKind::Disk);
    v.push_back(det);
    ParamSpec pos = numbers("detector_position", "m", "x,y,z: a disk's or rectangle's centre", 3);
    pos.default_value = std::vector<double>{0.0, 0.0, 0.0};
    v.push_back(pos);
    v.push_back(
        direction("detector_normal", "x,y,z: the receiving side (default +z; a polygon's: its right-hand rule)"));
    v.push_back(number("detector_radius", "m", "a disk detector's radius", Range::positive()));
    ParamSpec size = numbers("detector_size", "m", "w,h: a rectangle detector's width and height", 2);
    size.range = Range::positive();
    v.push_back(size);
    v.push_back(direction("detector_edge", "x,y,z: a rectangle's width direction", std::vector<double>{1.0, 0.0, 0.0}));
    v.push_back(param("detector_vertices", Kind::Numbers, "m", "x1,y1,z1,...: a polygon detector's vertices"));
    v.push_back(choice_param("method", flux::method_names(), "how G is computed", flux::Method::Auto));
    ParamSpec tol = number("tolerance", "1", "the quadratures' relative tolerance", {0.0, 1.0, true, true});
    tol.default_value = 1e-9;
    v.push_back(tol);
    ParamSpec evals = number("max_evaluations", "1", "the quadratures' budget", Range::closed(1000.0, 1e10));
    evals.default_value = 2e7;
    evals.budget = true;
    v.push_back(evals);
    v.push_back(param("check", Kind::Flag, "", "compute G by every method too, and compare"));
    for (ParamSpec& m : brdf_model_params("detector_brdf")) v.push_back(m);
    v.push_back(choice_param("albedo_method", integrators::method_names(), "the detector's incident albedo",
                             integrators::Method::Nested));
    ParamSpec nm =
        number("wavelength_nm", "nm", "the reflected flux's wavelength without a spectrum", Range::positive());
    nm.default_value = 550.0;
    v.push_back(nm);
    ParamSpec step = number("step_nm", "nm", "the reflected flux's wavelength step with a spectrum", Range::positive());
    step.default_value = 10.0;
    v.push_back(step);
    return v;
  }();
  return p;
}

// The flux module names fields by its own structs; the request's names are the parameters'.
[[noreturn]] void rethrow(const InputError& e, const std::string& job) {
  const std::string& f = e.where().field;
  std::string field = f;
  if (e.where().source == "source") {
    if (f == "normal") field = "source_normal";
  } else if (e.where().source == "detector") {
    field = "detector_" + f;
  } else {
    throw e;
  }
  throw InputError({job, 0, field}, e.reason());
}

std::vector<Vec3> polygon(const std::vector<double>& v, const std::string& job, const char* field) {
  if (v.size() % 3 != 0 || v.size() < 9)
    throw InputError({job, 0, field}, "need x,y,z for each of at least 3 vertices");
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
  return out;
}

template <class T>
const T& need(const std::optional<T>& v, const std::string& job, const char* field) {
  if (!v) throw InputError({job, 0, field}, "is required for this source");
  return *v;
}

void check_source(const SourceRequest& r, const std::vector<ParamSpec>& params, const std::string& job) {
  for (const auto& [n, v] : {std::pair{"radius", r.radius}, std::pair{"radiance", r.radiance},
                             std::pair{"intensity", r.intensity}, std::pair{"irradiance", r.irradiance}})
    if (v) check_number(find_param(params, n), *v, job);
  if (r.position) check_numbers(find_param(params, "position"), {r.position->begin(), r.position->end()}, job);
  if (r.vertices) check_numbers(find_param(params, "vertices"), *r.vertices, job);
}

Report vector_list(const std::vector<Vec3>& v) {
  Report a = Report::array();
  for (const Vec3& p : v) a.push_back(vec_json(p));
  return a;
}

}  // namespace

flux::Source source_of(const SourceRequest& r, const std::string& job) {
  flux::Source s;
  s.kind = r.kind;
  switch (r.kind) {
    case SourceKind::Point: s.position = need(r.position, job, "position"); break;
    case SourceKind::Directional:
      s.to_source =
          check_direction(find_param(irradiance_params(), "direction"), need(r.direction, job, "direction"), job);
      break;
    case SourceKind::Disk:
      s.normal = check_direction(find_param(irradiance_params(), "source_normal"),
                                 need(r.source_normal, job, "source_normal"), job);
      [[fallthrough]];
    case SourceKind::Sphere:
      s.position = need(r.position, job, "position");
      s.radius = need(r.radius, job, "radius");
      break;
    case SourceKind::Polygon: s.vertices = polygon(need(r.vertices, job, "vertices"), job, "vertices"); break;
  }
  try {
    flux::validate(s);
  } catch (const InputError& e) {
    rethrow(e, job);
  }
  return s;
}

flux::Detector detector_of(const FluxRequest& r, const std::string& job) {
  const auto& params = flux_params();
  flux::Detector d;
  d.kind = r.detector;
  d.normal = r.detector_normal ? check_direction(find_param(params, "detector_normal"), *r.detector_normal, job)
                               : Vec3::UnitZ();
  switch (r.detector) {
    case DetectorKind::Disk:
      d.centre = r.detector_position;
      if (!r.detector_radius) throw InputError({job, 0, "detector_radius"}, "is required for a disk detector");
      d.radius = check_number(find_param(params, "detector_radius"), *r.detector_radius, job);
      break;
    case DetectorKind::Rectangle: {
      d.centre = r.detector_position;
      if (!r.detector_size) throw InputError({job, 0, "detector_size"}, "is required for a rectangle detector (w,h)");
      check_numbers(find_param(params, "detector_size"), *r.detector_size, job);
      d.width = (*r.detector_size)[0];
      d.height = (*r.detector_size)[1];
      d.edge = check_direction(find_param(params, "detector_edge"), r.detector_edge, job);
      break;
    }
    case DetectorKind::Polygon: {
      if (!r.detector_vertices) throw InputError({job, 0, "detector_vertices"}, "is required for a polygon detector");
      d.vertices = polygon(*r.detector_vertices, job, "detector_vertices");
      // The receiving side: detector_normal when given, else the vertices' right-hand rule.
      const Vec3 rh = (d.vertices[1] - d.vertices[0]).cross(d.vertices[2] - d.vertices[0]);
      if (!r.detector_normal && rh.norm() > 0.0) d.normal = rh.normalized();
      break;
    }
  }
  try {
    flux::validate(d);
  } catch (const InputError& e) {
    rethrow(e, job);
  }
  return d;
}

Report irradiance(const IrradianceRequest& q) {
  const auto& params = irradiance_params();
  check_source(q.source, params, kIrradiance);
  check_numbers(find_param(params, "point"), {q.point.begin(), q.point.end()}, kIrradiance);
  const Vec3 p = q.point, n = check_direction(find_param(params, "normal"), q.normal, kIrradiance);
  const SourceRequest& s = q.source;
  const auto emission = [&](const std::optional<double>& v, const char* field) { return need(v, kIrradiance, field); };
  double E = 0.0;
  switch (s.kind) {
    case SourceKind::Point: {
      const Vec3 at = need(s.position, kIrradiance, "position");
      if ((at - p).dot(n) <= 0.0)
        throw InputError({kIrradiance, 0, "position"}, "the point source is behind the surface (or in its plane)");
      E = irradiance_point(emission(s.intensity, "intensity"), at, p, n);
      break;
    }
    case SourceKind::Directional: {
      const Vec3 l =
          check_direction(find_param(params, "direction"), need(s.direction, kIrradiance, "direction"), kIrradiance);
      if (l.dot(n) <= 0.0) throw InputError({kIrradiance, 0, "direction"}, "the light comes from behind the surface");
      E = irradiance_directional(emission(s.irradiance, "irradiance"), l, n);
      break;
    }
    case SourceKind::Disk: {
      const Vec3 c = need(s.position, kIrradiance, "position");
      const Vec3 dn = check_direction(find_param(params, "source_normal"),
                                      need(s.source_normal, kIrradiance, "source_normal"), kIrradiance);
      if (dn.dot(p - c) <= 0.0)
        throw InputError({kIrradiance, 0, "source_normal"}, "the disk faces away from the point");
      const double r = need(s.radius, kIrradiance, "radius");
      // Behind the surface is a question of geometry: asked at unit radiance (a radiance of 0 is valid).
      if (irradiance_disk(1.0, c, dn, r, p, n) == 0.0)
        throw InputError({kIrradiance, 0, "position"}, "the disk is entirely behind the surface");
      E = irradiance_disk(emission(s.radiance, "radiance"), c, dn, r, p, n);
      break;
    }
    case SourceKind::Sphere: {
      const Vec3 c = need(s.position, kIrradiance, "position");
      const double r = need(s.radius, kIrradiance, "radius");
      if (irradiance_sphere(1.0, c, r, p, n) == 0.0)
        throw InputError({kIrradiance, 0, "position"}, "the sphere is entirely behind the surface");
      E = irradiance_sphere(emission(s.radiance, "radiance"), c, r, p, n);
      break;
    }
    case SourceKind::Polygon: {
      const std::vector<Vec3> poly = polygon(need(s.vertices, kIrradiance, "vertices"), kIrradiance, "vertices");
      if (irradiance_polygon(1.0, poly, p, n) == 0.0)
        throw InputError({kIrradiance, 0, "vertices"}, "the polygon is entirely behind the surface");
      E = irradiance_polygon(emission(s.radiance, "radiance"), poly, p, n);
      break;
    }
  }
  Report j;
  j["source"] = flux::source_kind_names().name_of(s.kind);
  j["irradiance_W_m2"] = E;
  // Every parameter used, defaults included.
  Report used{{"point", vec_json(p)}, {"normal", vec_json(n)}};
  if (s.position) used["position"] = vec_json(*s.position);
  if (s.source_normal) used["source_normal"] = vec_json(s.source_normal->normalized());
  if (s.vertices) used["vertices"] = *s.vertices;
  if (s.direction) used["direction_to_light"] = vec_json(s.direction->normalized());
  for (const auto& [key, v] : {std::pair{"radius_m", s.radius}, std::pair{"radiance_W_m2_sr", s.radiance},
                               std::pair{"intensity_W_sr", s.intensity}, std::pair{"irradiance_W_m2", s.irradiance}})
    if (v) used[key] = *v;
  j["parameters"] = used;
  return j;
}

Report flux(const FluxRequest& q) {
  const auto& params = flux_params();
  check_source(q.source, params, kFlux);
  check_number(find_param(params, "tolerance"), q.tolerance, kFlux);
  check_number(find_param(params, "max_evaluations"), static_cast<double>(q.max_evaluations), kFlux);
  const flux::Source s = source_of(q.source, kFlux);
  Report js;
  js["kind"] = flux::source_kind_names().name_of(s.kind);
  switch (s.kind) {
    case SourceKind::Point: js["position"] = vec_json(s.position); break;
    case SourceKind::Directional: js["direction_to_light"] = vec_json(s.to_source); break;
    case SourceKind::Disk: js["normal"] = vec_json(s.normal); [[fallthrough]];
    case SourceKind::Sphere:
      js["centre"] = vec_json(s.position);
      js["radius_m"] = s.radius;
      break;
    case SourceKind::Polygon: js["vertices"] = vector_list(s.vertices); break;
  }
  // The emission: a number in the source's unit, or a spectrum (per nm), or both (the number
  // is then the spectrum's integral: a relative SPD scaled to it).
  const std::string quantity = flux::emission_quantity(s.kind);
  const std::optional<double> scalar = s.kind == SourceKind::Point         ? q.source.intensity
                                       : s.kind == SourceKind::Directional ? q.source.irradiance
                                                                           : q.source.radiance;
  for (const auto& [other, value] :
       {std::pair{"intensity", q.source.intensity}, std::pair{"radiance", q.source.radiance},
        std::pair{"irradiance", q.source.irradiance}})
    if (value && quantity != other)
      throw InputError({kFlux, 0, other}, std::string("does not apply to a ") + js["kind"].get<std::string>() +
                                              " source: give " + quantity);
  if (!scalar && !q.spectrum)
    throw InputError({kFlux, 0, quantity},
                     "give the source's " + quantity + " [" + flux::emission_unit(s.kind) + "], or a spectrum");
  std::optional<Spectrum> spectral;
  double emission = scalar.value_or(0.0);
  if (q.spectrum) {
    Spectrum sp = resolve_spectrum(*q.spectrum, "spectrum");
    double lo = sp.is_tabulated() ? sp.domain_min() : 0.0, hi = sp.is_tabulated() ? sp.domain_max() : 0.0;
    if (q.range_nm) {
      check_numbers(find_param(params, "range_nm"), *q.range_nm, kFlux);
      lo = (*q.range_nm)[0];
      hi = (*q.range_nm)[1];
    } else if (!sp.is_tabulated()) {
      throw InputError({kFlux, 0, "range_nm"}, "an analytic spectrum needs the band: give range_nm lo,hi");
    }
    if (!(hi > lo && lo > 0.0) || hi - lo > 1e5)
      throw InputError({kFlux, 0, "range_nm"}, "need 0 < lo < hi, hi - lo <= 1e5 [nm]");
    // The band's spectrum: a tabulated copy on [lo, hi] (1 nm, and the table's own knots), so
    // every later integral runs over the band alone.
    std::vector<double> knots;
    for (double x = lo; x < hi; x += 1.0) knots.push_back(x);
    if (sp.is_tabulated())
      for (double x : sp.grid().nm())
        if (x > lo && x < hi) knots.push_back(x);
    knots.push_back(hi);
    std::sort(knots.begin(), knots.end());
    knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    std::vector<double> vals;
    vals.reserve(knots.size());
    for (double x : knots) vals.push_back(sp(x));
    const std::string name = sp.name();
    sp = Spectrum(WavelengthGrid::irregular(knots), vals, Extrapolation::Zero,
                  {name, "spectral " + quantity, std::string(flux::emission_unit(s.kind)) + " per nm", *q.spectrum});
    const double raw = radiometric_total(sp, lo, hi);
    if (scalar) {
      if (!(raw > 0.0)) throw InputError({kFlux, 0, "spectrum"}, "integrates to 0: nothing to scale");
      sp = sp.scaled(*scalar / raw);
      js["spectrum_scaled_to"] = *scalar;
    }
    emission = radiometric_total(sp, lo, hi);
    js["spectrum"] = sp.name();
    js["spectrum_range_nm"] = {sp.domain_min(), sp.domain_max()};
    spectral = sp;
  }
  js["emission"] = {{"quantity", quantity}, {"value", emission}, {"unit", flux::emission_unit(s.kind)}};
  if (spectral) js["emission"]["per_nm"] = std::string(flux::emission_unit(s.kind)) + " per nm";

  const flux::Detector d = detector_of(q, kFlux);
  Report jd;
  jd["kind"] = flux::detector_kind_names().name_of(d.kind);
  if (d.kind == DetectorKind::Disk) {
    jd["position"] = vec_json(d.centre);
    jd["radius_m"] = d.radius;
  } else if (d.kind == DetectorKind::Rectangle) {
    jd["position"] = vec_json(d.centre);
    jd["size_m"] = {d.width, d.height};
    jd["edge"] = vec_json(d.edge);
  } else {
    jd["vertices"] = vector_list(d.vertices);
  }
  jd["normal"] = vec_json(d.normal);
  jd["area_m2"] = flux::detector_area(d);

  const std::optional<flux::Result> g = flux::geometric_factor(q.method, s, d, q.tolerance, q.max_evaluations);
  if (!g)
    throw InputError({kFlux, 0, "method"},
                     "this geometry has no closed form (closed forms: a directional beam or a point onto any "
                     "detector, a sphere wholly in front of it, coaxial disks, facing identical rectangles, "
                     "perpendicular rectangles with a common edge); use auto or a quadrature");
  Report j;
  j["source"] = js;
  j["detector"] = jd;
  j["method"] = g->method;
  j["formula"] = g->formula;
  j["geometric_factor"] = g->value;
  j["geometric_factor_error"] = g->error;
  j["geometric_factor_unit"] = flux::geometric_unit(s.kind);
  j["flux_W"] = g->value * emission;
  j["error_estimate_W"] = g->error * emission;
  if (spectral) j["flux_lm"] = g->value * photometric_total(*spectral);
  j["mean_irradiance_W_m2"] = g->value * emission / flux::detector_area(d);
  j["evaluations"] = g->evaluations;
  j["converged"] = g->converged;
  const double total = flux::source_total(s);
  if (std::isfinite(total)) {
    j["source_flux_W"] = total * emission;
    j["fraction_of_source"] = g->value / total;
  }
  j["tolerance"] = q.tolerance;
  j["max_evaluations"] = q.max_evaluations;
  if (q.check) {
    Report checks = Report::array();
    for (const flux::Method m :
         {flux::Method::ClosedForm, flux::Method::IrradianceQuadrature, flux::Method::DoubleQuadrature}) {
      const auto r = flux::geometric_factor(m, s, d, q.tolerance, q.max_evaluations);
      if (!r) continue;
      checks.push_back({{"method", flux::method_names().name_of(m)},
                        {"flux_W", r->value * emission},
                        {"error_estimate_W", r->error * emission},
                        {"evaluations", r->evaluations},
                        {"difference_W", (r->value - g->value) * emission},
                        {"agrees", std::abs(r->value - g->value) <= r->error + g->error}});
    }
    j["checks"] = checks;
  }

  // The reflected flux: the incident albedo rho_i(mu, lambda) as a Chebyshev interpolant
  // (integrate/incident_albedo.h), whose kNodes Lagrange basis functions are integrated
  // over the geometry once, whatever the number of wavelengths.
  if (q.brdf) {
    if (q.brdf->model.empty())
      throw InputError({kFlux, 0, "detector_brdf"}, "model parameters were given: name the detector's BRDF model");
    ResolvedBrdf model;
    try {
      model = resolve(*q.brdf, kFlux);
    } catch (const InputError& e) {  // the model's name is detector_brdf here
      if (e.where().field != "model") throw;
      throw InputError({kFlux, 0, "detector_brdf"}, e.reason());
    }
    const brdf::BrdfPtr f = build(model).outside;
    std::vector<double> nm, weight;  // wavelengths and their emission weights [emission unit]
    if (spectral) {
      check_number(find_param(params, "step_nm"), q.step_nm, kFlux);
      const double lo = std::max(spectral->domain_min(), kVisibleMinNm),
                   hi = std::min(spectral->domain_max(), kVisibleMaxNm);
      if (!(hi > lo)) throw InputError({kFlux, 0, "spectrum"}, "has no values in 360-830 nm");
      const auto n = static_cast<int>(std::ceil((hi - lo) / q.step_nm - 1e-9));
      if (n + 1 > kMaxWavelengths) throw InputError({kFlux, 0, "step_nm"}, "too many wavelengths: a larger step");
      for (int i = 0; i <= n; ++i) nm.push_back(std::min(hi, lo + i * q.step_nm));
    } else {
      nm = {check_number(find_param(params, "wavelength_nm"), q.wavelength_nm, kFlux)};
    }
    const SampledWavelengths l = SampledWavelengths::at(nm);
    integrators::Options io;
    io.method = q.albedo_method;
    const integrators::IncidentAlbedoTable table(*f, l, io);
    // Per wavelength: the emission weight (trapezoid in wavelength of the spectrum; or 1).
    if (spectral) {
      weight.assign(nm.size(), 0.0);
      for (std::size_t i = 0; i < nm.size(); ++i) {
        const double left = i > 0 ? nm[i] - nm[i - 1] : 0.0, right = i + 1 < nm.size() ? nm[i + 1] - nm[i] : 0.0;
        weight[i] = (*spectral)(nm[i]) * 0.5 * (left + right);
      }
    } else {
      weight = {emission};
    }
    constexpr int K = integrators::IncidentAlbedoTable::kNodes;
    std::vector<double> ew(K, 0.0);
    double rho_max = 0.0;
    for (int k = 0; k < K; ++k)
      for (std::size_t c = 0; c < nm.size(); ++c) {
        ew[k] += weight[c] * std::abs(table.coefficient(k, c));
        rho_max = std::max(rho_max, std::abs(table.coefficient(k, c)));
      }
    const double incident_W = g->value * (spectral ? radiometric_total(*spectral, nm.front(), nm.back()) : emission);
    // The four-dimensional path is held to 1e-6 at the tightest (relative): its error is then
    // below the albedo interpolant's, and its cost stays in seconds.
    const double rel = std::max(q.tolerance, 1e-6);
    const double tol = std::max(rel * std::max(rho_max, 1e-3) * std::abs(incident_W), 1e-300);
    const auto moments = flux::double_quadrature(
        s, d, [&](double mu, std::span<double> out) { table.basis(mu, out); }, K, ew, tol, q.max_evaluations);
    std::vector<double> reflected(nm.size(), 0.0);
    double flux_r = 0.0, err_r = 0.0;
    for (std::size_t c = 0; c < nm.size(); ++c) {
      double err_c = 0.0;
      for (int k = 0; k < K; ++k) {
        reflected[c] += table.coefficient(k, c) * moments.value[k];
        err_c += std::abs(table.coefficient(k, c)) * moments.error[k];
      }
      flux_r += weight[c] * reflected[c];
      // The albedo's own error applies to all the flux that arrives.
      err_r += weight[c] * (err_c + table.error()[c] * (g->value + g->error));
    }
    Report jr;
    jr["brdf"] = f->name();
    const Report used = parameters_json(model);
    jr["brdf_parameters"] = used["model_parameters"];
    jr["defaulted_parameters"] = used["defaulted_parameters"];
    jr["flux_W"] = flux_r;
    jr["error_estimate_W"] = err_r;
    if (spectral) {
      jr["wavelengths_nm"] = {{"from", nm.front()}, {"to", nm.back()}, {"step", q.step_nm}, {"count", nm.size()}};
      std::vector<double> per_nm(nm.size());
      for (std::size_t c = 0; c < nm.size(); ++c) per_nm[c] = (*spectral)(nm[c]) * reflected[c];
      const Spectrum rs(WavelengthGrid::irregular(nm), per_nm, Extrapolation::Zero);
      jr["flux_lm"] = photometric_total(rs);
      jr["incident_flux_W_same_band"] = incident_W;
    } else {
      jr["wavelength_nm"] = nm[0];
    }
    jr["reflected_fraction"] = incident_W > 0.0 ? flux_r / incident_W : 0.0;
    jr["method"] = "double-quadrature of the incident albedo's Chebyshev series (33 terms)";
    jr["albedo_method"] = table.method();
    jr["albedo_evaluations"] = table.evaluations();
    jr["evaluations"] = moments.evaluations;
    jr["converged"] = moments.converged;
    jr["tolerance"] = rel;
    j["reflected"] = jr;
  }
  return j;
}

namespace {

std::optional<Vec3> point3(const Bound& b, const char* name) {
  const auto v = b.numbers(name);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

SourceRequest source_request(const Bound& b) {
  SourceRequest s;
  s.kind = flux::source_kind_names().parse(*b.choice("source"), b.job(), "source");
  s.position = point3(b, "position");
  s.source_normal = b.vector3("source_normal");
  s.direction = b.vector3("direction");
  s.radius = b.number("radius");
  s.vertices = b.numbers("vertices");
  s.radiance = b.number("radiance");
  s.intensity = b.number("intensity");
  s.irradiance = b.number("irradiance");
  return s;
}

}  // namespace

Job make_radiometry_irradiance_job() {
  using N = std::vector<double>;
  return {kIrradiance,
          "Irradiance [W/m^2] at a point from a closed-form source",
          irradiance_params(),
          [](const Bound& b) {
            return irradiance({source_request(b), *point3(b, "point"), *b.vector3("normal")});
          },
          {{{"source", std::string("point")}, {"position", N{0, 0, 2}}, {"intensity", 10.0}},
           {{"source", std::string("disk")},
            {"position", N{0, 0, 1}},
            {"source_normal", N{0, 0, -1}},
            {"radius", 0.5},
            {"radiance", 100.0}},
           {{"source", std::string("directional")}, {"direction", N{1, 0, 1}}, {"irradiance", 1000.0}},
           {{"source", std::string("polygon")},
            {"vertices", N{-1, -1, 1, -1, 1, 1, 1, 1, 1, 1, -1, 1}},
            {"radiance", 1.0}}}};
}

Job make_radiometry_flux_job() {
  using N = std::vector<double>;
  return {kFlux,
          "Flux [W] from a point, directional, disk, sphere or polygon source onto a finite detector, by closed form "
          "or adaptive quadrature, with an error estimate",
          flux_params(),
          [](const Bound& b) {
            FluxRequest q;
            q.source = source_request(b);
            q.spectrum = b.text("spectrum");
            q.range_nm = b.numbers("range_nm");
            q.detector = flux::detector_kind_names().parse(*b.choice("detector"), b.job(), "detector");
            q.detector_position = *point3(b, "detector_position");
            if (b.given("detector_normal")) q.detector_normal = b.vector3("detector_normal");
            q.detector_radius = b.number("detector_radius");
            q.detector_size = b.numbers("detector_size");
            q.detector_edge = *b.vector3("detector_edge");
            q.detector_vertices = b.numbers("detector_vertices");
            q.method = flux::method_names().parse(*b.choice("method"), b.job(), "method");
            q.tolerance = *b.number("tolerance");
            const double evals = *b.number("max_evaluations");
            if (evals != std::floor(evals)) throw InputError({b.job(), 0, "max_evaluations"}, "must be an integer");
            q.max_evaluations = static_cast<long>(evals);
            q.check = b.flag("check");
            BrdfModelRequest m = brdf_model_request(b, "detector_brdf");
            if (b.given("detector_brdf") || m.any_parameter()) {
              if (!b.given("detector_brdf")) m.model.clear();
              q.brdf = m;
            }
            q.albedo_method = integrators::method_names().parse(*b.choice("albedo_method"), b.job(), "albedo_method");
            q.wavelength_nm = *b.number("wavelength_nm");
            q.step_nm = *b.number("step_nm");
            return flux(q);
          },
          {{{"source", std::string("point")}, {"position", N{0, 0, 1}}, {"intensity", 1.0}, {"detector_radius", 0.1}},
           {{"source", std::string("disk")},
            {"position", N{0, 0, 1}},
            {"source_normal", N{0, 0, -1}},
            {"radius", 0.2},
            {"radiance", 10.0},
            {"detector_radius", 0.3},
            {"check", true}},
           {{"source", std::string("sphere")},
            {"position", N{0, 0, 2}},
            {"radius", 0.1},
            {"spectrum", std::string("D65")},
            {"radiance", 1.0},
            {"detector", std::string("rectangle")},
            {"detector_size", N{0.5, 0.5}}},
           {{"source", std::string("point")},
            {"position", N{0, 0, 1}},
            {"intensity", 1.0},
            {"detector_radius", 0.5},
            {"detector_brdf", std::string("lambert")},
            {"albedo", 0.5}}}};
}

}  // namespace spectrad::api
