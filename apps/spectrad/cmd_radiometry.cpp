// spectrad radiometry solid-angle | irradiance | blackbody
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "brdf_options.h"
#include "cli_common.h"
#include "job_command.h"
#include "spectrad/error.h"
#include "spectrad/integrate/incident_albedo.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/blackbody.h"
#include "spectrad/radiometry/flux.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/radiometry/solid_angle.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::cli {
namespace {

using constants::kPi;
constexpr double kDeg = kPi / 180.0;

Vec3 vec(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

// The solid-angle job's text output (spectrad/api/solid_angle_job.h).
void print_solid_angle(const Json& j) {
  std::cout << j["shape"].get<std::string>() << ": " << fmt(j["solid_angle_sr"].get<double>(), 12) << " sr";
  if (j.contains("numeric_sr"))
    std::cout << "   (numerical check: " << fmt(j["numeric_sr"].get<double>(), 8) << " +- "
              << fmt(j["numeric_error"].get<double>(), 2) << " sr, 95 %, n = " << j["numeric_evaluations"].get<long>()
              << ", directions within " << fmt(j["sampled_cone"]["half_angle_deg"].get<double>(), 4)
              << " deg of the shape)";
  std::cout << "\n";
}

// x1,y1,z1,x2,y2,z2,... into at least three points.
std::vector<Vec3> parse_vertices(const std::string& text, const std::string& option) {
  std::size_t count = 1;
  for (char ch : text) count += ch == ',';
  if (count % 3 != 0 || count < 9)
    throw InputError({"--" + option, 0, text}, "need x,y,z for each of at least 3 vertices");
  const auto v = parse_numbers(text, count, option);
  std::vector<Vec3> poly;
  for (std::size_t i = 0; i < v.size(); i += 3) poly.emplace_back(v[i], v[i + 1], v[i + 2]);
  return poly;
}

struct IrradianceOptions {
  CommonOptions common;
  std::string source, position, source_normal, vertices, direction, point = "0,0,0", normal = "0,0,1";
  double radius = std::nan(""), radiance = std::nan(""), intensity = std::nan(""), irradiance = std::nan("");
};

void run_irradiance(const IrradianceOptions& o) {
  const Vec3 p = vec(o.point, "point"), n = vec(o.normal, "normal");
  auto need = [](double v, const char* opt) {
    if (std::isnan(v)) throw InputError({std::string("--") + opt, 0, ""}, "is required for this source");
    return v;
  };
  auto need_s = [](const std::string& v, const char* opt) -> const std::string& {
    if (v.empty()) throw InputError({std::string("--") + opt, 0, ""}, "is required for this source");
    return v;
  };
  double E = 0.0;
  if (o.source == "point") {
    const Vec3 s = vec(need_s(o.position, "position"), "position");
    if ((s - p).dot(n) <= 0.0)
      throw InputError({"--position", 0, o.position}, "the point source is behind the surface (or in its plane)");
    E = irradiance_point(need(o.intensity, "intensity"), s, p, n);
  } else if (o.source == "directional") {
    const Vec3 l = vec(need_s(o.direction, "direction"), "direction");
    if (l.dot(n) <= 0.0) throw InputError({"--direction", 0, o.direction}, "the light comes from behind the surface");
    E = irradiance_directional(need(o.irradiance, "irradiance"), l, n);
  } else if (o.source == "disk") {
    const Vec3 c = vec(need_s(o.position, "position"), "position"),
               dn = vec(need_s(o.source_normal, "source-normal"), "source-normal");
    if (dn.dot(p - c) <= 0.0)
      throw InputError({"--source-normal", 0, o.source_normal}, "the disk faces away from the point");
    E = irradiance_disk(need(o.radiance, "radiance"), c, dn, need(o.radius, "radius"), p, n);
    if (E == 0.0) throw InputError({"--position", 0, o.position}, "the disk is entirely behind the surface");
  } else if (o.source == "sphere") {
    E = irradiance_sphere(need(o.radiance, "radiance"), vec(need_s(o.position, "position"), "position"),
                          need(o.radius, "radius"), p, n);
    if (E == 0.0) throw InputError({"--position", 0, o.position}, "the sphere is entirely behind the surface");
  } else if (o.source == "polygon") {
    const std::vector<Vec3> poly = parse_vertices(need_s(o.vertices, "vertices"), "vertices");
    E = irradiance_polygon(need(o.radiance, "radiance"), poly, p, n);
    if (E == 0.0) throw InputError({"--vertices", 0, ""}, "the polygon is entirely behind the surface");
  } else {
    throw InputError({"--source", 0, o.source}, "use point, directional, disk, sphere or polygon");
  }
  Json j;
  j["source"] = o.source;
  j["irradiance_W_m2"] = E;
  // Every parameter used, defaults included.
  Json used{{"point", {p.x(), p.y(), p.z()}}, {"normal", {n.x(), n.y(), n.z()}}};
  for (const auto& [key, text] : {std::pair{"position", o.position}, std::pair{"source_normal", o.source_normal},
                                  std::pair{"vertices", o.vertices}, std::pair{"direction_to_light", o.direction}})
    if (!text.empty()) used[key] = text;
  for (const auto& [key, v] : {std::pair{"radius_m", o.radius}, std::pair{"radiance_W_m2_sr", o.radiance},
                               std::pair{"intensity_W_sr", o.intensity}, std::pair{"irradiance_W_m2", o.irradiance}})
    if (!std::isnan(v)) used[key] = v;
  j["parameters"] = used;
  if (o.common.json) return print_json(j);
  std::cout << o.source << ": E = " << fmt(E, 10) << " W/m^2\n";
}

// The blackbody job's text output (spectrad/api/blackbody_job.h).
void print_blackbody(const Json& j) {
  const auto num = [&](const char* k) { return j.at(k).get<double>(); };
  const Json& I = j["integration"];
  std::cout << "Blackbody at " << fmt(num("temperature_K")) << " K\n"
            << "  exitance sigma T^4    = " << fmt(num("exitance_W_m2"), 10) << " W/m^2\n"
            << "  by integration        = " << fmt(num("exitance_integrated_W_m2"), 10)
            << " W/m^2 (100 nm-100 um: " << fmt(I["in_band"].get<double>(), 8) << ", tails "
            << fmt(I["tail_below"].get<double>(), 3) << " + " << fmt(I["tail_above"].get<double>(), 3) << ")\n"
            << "  peak (Wien)           = " << fmt(num("peak_nm"), 8) << " nm\n"
            << "  luminous efficacy     = " << fmt(num("luminous_efficacy_lm_W"), 6) << " lm/W\n";
  if (j["x"].is_null())
    std::cout << "  chromaticity x, y     : " << j["chromaticity_note"].get<std::string>() << "\n";
  else
    std::cout << "  chromaticity x, y     = " << fmt(num("x"), 6) << ", " << fmt(num("y"), 6) << "\n";
}

// The photons job's text output (spectrad/api/photons_job.h).
void print_photons(const Json& j) {
  const auto num = [&](const Json& o, const char* k) { return o.at(k).get<double>(); };
  if (j.contains("wavelength_nm")) {
    const double nm = num(j, "wavelength_nm");
    std::cout << "a photon of " << fmt(nm, 8) << " nm carries " << fmt(num(j, "photon_energy_J"), 8)
              << " J = " << fmt(num(j, "photon_energy_eV"), 8) << " eV\n";
    if (j.contains("power_W"))
      std::cout << fmt(num(j, "power_W")) << " W at " << fmt(nm, 8) << " nm is " << fmt(num(j, "photons_per_s"), 8)
                << " photons/s (" << fmt(num(j, "micromol_photons_per_s"), 6) << " umol/s)\n";
    return;
  }
  std::cout << j["spectrum"].get<std::string>() << " over " << fmt(j["range_nm"][0].get<double>()) << "-"
            << fmt(j["range_nm"][1].get<double>()) << " nm: " << fmt(num(j, "power_W"), 8) << " W, "
            << fmt(num(j, "photons_per_s"), 8) << " photons/s (" << fmt(num(j, "micromol_photons_per_s"), 6)
            << " umol/s)";
  if (j.contains("mean_photon_energy_eV"))
    std::cout << ", mean photon energy " << fmt(num(j, "mean_photon_energy_eV"), 6) << " eV";
  std::cout << "\n  (" << j["units"].get<std::string>() << ")\n  nm, W/nm, photons/s/nm\n";
  for (const auto& r : j["per_nm"])
    std::cout << "  " << fmt(num(r, "wavelength_nm"), 8) << ", " << fmt(num(r, "W_per_nm"), 8) << ", "
              << fmt(num(r, "photons_per_s_per_nm"), 8) << "\n";
}

struct FluxOptions {
  CommonOptions common;
  std::string source, position, source_normal, vertices, direction, spectrum, range;
  double radius = std::nan(""), radiance = std::nan(""), intensity = std::nan(""), irradiance = std::nan("");
  std::string detector, d_position = "0,0,0", d_normal = "0,0,1", d_size, d_edge = "1,0,0", d_vertices;
  double d_radius = std::nan("");
  std::string method = "auto", albedo_method = "nested";
  double tolerance = 1e-9, wavelength = 550.0, step = 10.0;
  long max_evaluations = 20000000;
  bool check = false;
  ModelOptions brdf;
};

Json vec_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The flux of a source onto a finite detector (radiometry/flux.h): G by the chosen method,
// times the emission (a number, or a spectrum's integral), and with --detector-brdf the
// flux the detector reflects.
void run_flux(const FluxOptions& o) {
  using flux::Detector;
  using flux::Source;
  auto need_s = [](const std::string& v, const char* opt) -> const std::string& {
    if (v.empty()) throw InputError({std::string("--") + opt, 0, ""}, "is required for this source");
    return v;
  };
  Source s;
  Json js;
  js["kind"] = o.source;
  if (o.source == "point") {
    s.kind = Source::Kind::Point;
    s.position = vec(need_s(o.position, "position"), "position");
    js["position"] = vec_json(s.position);
  } else if (o.source == "directional") {
    s.kind = Source::Kind::Directional;
    s.to_source = parse_unit_vector(need_s(o.direction, "direction"), "direction");
    js["direction_to_light"] = vec_json(s.to_source);
  } else if (o.source == "disk" || o.source == "sphere") {
    s.kind = o.source == "disk" ? Source::Kind::Disk : Source::Kind::Sphere;
    s.position = vec(need_s(o.position, "position"), "position");
    if (std::isnan(o.radius)) throw InputError({"--radius", 0, ""}, "is required for this source");
    s.radius = o.radius;
    if (s.kind == Source::Kind::Disk) {
      s.normal = parse_unit_vector(need_s(o.source_normal, "source-normal"), "source-normal");
      js["normal"] = vec_json(s.normal);
    }
    js["centre"] = vec_json(s.position);
    js["radius_m"] = s.radius;
  } else if (o.source == "polygon") {
    s.kind = Source::Kind::Polygon;
    s.vertices = parse_vertices(need_s(o.vertices, "vertices"), "vertices");
    Json v = Json::array();
    for (const Vec3& p : s.vertices) v.push_back(vec_json(p));
    js["vertices"] = v;
  } else {
    throw InputError({"--source", 0, o.source}, "use point, directional, disk, sphere or polygon");
  }
  // The emission: a number in the source's unit, or a spectrum (per nm), or both (the number
  // is then the spectrum's integral: a relative SPD scaled to it).
  const char* quantity = flux::emission_quantity(s.kind);
  const double scalar = s.kind == Source::Kind::Point         ? o.intensity
                        : s.kind == Source::Kind::Directional ? o.irradiance
                                                              : o.radiance;
  const std::string flag = std::string("--") + quantity;
  for (const auto& [other, value] :
       {std::pair{"intensity", o.intensity}, std::pair{"radiance", o.radiance}, std::pair{"irradiance", o.irradiance}})
    if (!std::isnan(value) && std::string(other) != quantity)
      throw InputError({std::string("--") + other, 0, ""},
                       std::string("does not apply to a ") + o.source + " source: give " + flag);
  if (std::isnan(scalar) && o.spectrum.empty())
    throw InputError({flag, 0, ""}, std::string("give the source's ") + quantity + " [" + flux::emission_unit(s.kind) +
                                        "], or --spectrum");
  if (!std::isnan(scalar) && !(scalar >= 0.0 && std::isfinite(scalar)))
    throw InputError({flag, 0, std::to_string(scalar)}, "must be finite and >= 0");
  std::optional<Spectrum> spectral;
  double emission = scalar;
  if (!o.spectrum.empty()) {
    Spectrum sp = resolve_spectrum(o.spectrum, "spectrum");
    double lo = sp.is_tabulated() ? sp.domain_min() : 0.0, hi = sp.is_tabulated() ? sp.domain_max() : 0.0;
    if (!o.range.empty()) {
      const auto r = parse_numbers(o.range, 2, "range-nm");
      lo = r[0];
      hi = r[1];
    } else if (!sp.is_tabulated()) {
      throw InputError({"--range-nm", 0, o.spectrum}, "an analytic spectrum needs the band: give --range-nm lo,hi");
    }
    if (!(hi > lo && lo > 0.0) || hi - lo > 1e5)
      throw InputError({"--range-nm", 0, o.range}, "need 0 < lo < hi, hi - lo <= 1e5 [nm]");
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
    sp = Spectrum(
        WavelengthGrid::irregular(knots), vals, Extrapolation::Zero,
        {name, "spectral " + std::string(quantity), std::string(flux::emission_unit(s.kind)) + " per nm", o.spectrum});
    const double raw = radiometric_total(sp, lo, hi);
    if (!std::isnan(scalar)) {
      if (!(raw > 0.0)) throw InputError({"--spectrum", 0, o.spectrum}, "integrates to 0: nothing to scale");
      sp = sp.scaled(scalar / raw);
      js["spectrum_scaled_to"] = scalar;
    }
    emission = radiometric_total(sp, lo, hi);
    js["spectrum"] = sp.name();
    js["spectrum_range_nm"] = {sp.domain_min(), sp.domain_max()};
    spectral = sp;
  }
  js["emission"] = {{"quantity", quantity}, {"value", emission}, {"unit", flux::emission_unit(s.kind)}};
  if (spectral) js["emission"]["per_nm"] = std::string(flux::emission_unit(s.kind)) + " per nm";

  Detector d;
  Json jd;
  jd["kind"] = o.detector;
  d.normal = parse_unit_vector(o.d_normal, "detector-normal");
  if (o.detector == "disk") {
    d.kind = Detector::Kind::Disk;
    d.centre = vec(o.d_position, "detector-position");
    if (std::isnan(o.d_radius)) throw InputError({"--detector-radius", 0, ""}, "is required for a disk detector");
    d.radius = o.d_radius;
    jd["position"] = vec_json(d.centre);
    jd["radius_m"] = d.radius;
  } else if (o.detector == "rectangle") {
    d.kind = Detector::Kind::Rectangle;
    d.centre = vec(o.d_position, "detector-position");
    if (o.d_size.empty()) throw InputError({"--detector-size", 0, ""}, "is required for a rectangle detector (w,h)");
    const auto wh = parse_numbers(o.d_size, 2, "detector-size");
    d.width = wh[0];
    d.height = wh[1];
    d.edge = vec(o.d_edge, "detector-edge");
    jd["position"] = vec_json(d.centre);
    jd["size_m"] = {d.width, d.height};
    jd["edge"] = vec_json(d.edge);
  } else if (o.detector == "polygon") {
    d.kind = Detector::Kind::Polygon;
    if (o.d_vertices.empty()) throw InputError({"--detector-vertices", 0, ""}, "is required for a polygon detector");
    d.vertices = parse_vertices(o.d_vertices, "detector-vertices");
    // The receiving side: --detector-normal when given, else the vertices' right-hand rule.
    const Vec3 rh = (d.vertices[1] - d.vertices[0]).cross(d.vertices[2] - d.vertices[0]);
    if (o.d_normal == "0,0,1" && rh.norm() > 0.0) d.normal = rh.normalized();
    Json v = Json::array();
    for (const Vec3& p : d.vertices) v.push_back(vec_json(p));
    jd["vertices"] = v;
  } else {
    throw InputError({"--detector", 0, o.detector}, "use disk, rectangle or polygon");
  }
  jd["normal"] = vec_json(d.normal);
  try {
    flux::validate(s);
    flux::validate(d);
  } catch (const InputError& e) {
    const std::string prefix = e.where().source == "source" ? "--" : "--detector-";
    std::string field = e.where().field;
    if (e.where().source == "source" && field == "normal") field = "source-normal";
    throw InputError({prefix + field, 0, ""}, e.reason());
  }
  jd["area_m2"] = flux::detector_area(d);
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
    throw InputError({"--tolerance", 0, std::to_string(o.tolerance)}, "must be in (0, 1) (relative)");
  if (o.max_evaluations < 1000)
    throw InputError({"--max-evaluations", 0, std::to_string(o.max_evaluations)}, "must be >= 1000");

  // G by each method asked for.
  auto by = [&](const std::string& m) -> std::optional<flux::Result> {
    if (m == "closed-form") return flux::closed_form(s, d);
    if (m == "irradiance-quadrature") return flux::irradiance_quadrature(s, d, o.tolerance, o.max_evaluations);
    if (m == "double-quadrature") {
      const auto scale = flux::irradiance_quadrature(s, d, 1e-4, o.max_evaluations);
      const double one[] = {1.0};
      const auto w = flux::double_quadrature(
          s, d, [](double, std::span<double> out) { out[0] = 1.0; }, 1, one,
          std::max(o.tolerance * std::abs(scale.value), 1e-300), o.max_evaluations);
      flux::Result r;
      r.value = w.value[0];
      r.error = w.error[0];
      r.evaluations = w.evaluations;
      r.converged = w.converged;
      r.method = w.method;
      r.formula =
          "G = integral over the detector of the integral over the source of cos cos / r^2: nested adaptive "
          "(5, 11) Gauss-Kronrod cubatures (area x solid angle)";
      return r;
    }
    throw InputError({"--method", 0, m}, "use auto, closed-form, irradiance-quadrature or double-quadrature");
  };
  std::optional<flux::Result> g;
  if (o.method == "auto") {
    g = flux::closed_form(s, d);
    if (!g) g = by("irradiance-quadrature");
  } else {
    g = by(o.method);
    if (!g)
      throw InputError({"--method", 0, o.method},
                       "this geometry has no closed form (closed forms: a directional beam or a point onto any "
                       "detector, a sphere wholly in front of it, coaxial disks, facing identical rectangles, "
                       "perpendicular rectangles with a common edge); use auto or a quadrature");
  }
  Json j;
  j["source"] = js;
  j["detector"] = jd;
  j["method"] = g->method;
  j["formula"] = g->formula;
  j["geometric_factor"] = g->value;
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
  j["tolerance"] = o.tolerance;
  j["max_evaluations"] = o.max_evaluations;
  if (o.check) {
    Json checks = Json::array();
    for (const char* m : {"closed-form", "irradiance-quadrature", "double-quadrature"}) {
      const auto r = by(m);
      if (!r) continue;
      checks.push_back({{"method", m},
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
  if (!o.brdf.model.empty() || o.brdf.any_parameter()) {
    if (o.brdf.model.empty())
      throw InputError({"--detector-brdf", 0, ""}, "model parameters were given: name the detector's BRDF model");
    const brdf::BrdfPtr f = make_model(o.brdf, "radiometry flux");
    std::vector<double> nm, weight;  // wavelengths and their emission weights [emission unit]
    if (spectral) {
      if (!(o.step > 0.0)) throw InputError({"--step-nm", 0, std::to_string(o.step)}, "must be > 0");
      const double lo = std::max(spectral->domain_min(), 360.0), hi = std::min(spectral->domain_max(), 830.0);
      if (!(hi > lo)) throw InputError({"--spectrum", 0, o.spectrum}, "has no values in 360-830 nm");
      const auto n = static_cast<int>(std::ceil((hi - lo) / o.step - 1e-9));
      for (int i = 0; i <= n; ++i) nm.push_back(std::min(hi, lo + i * o.step));
      if (nm.size() > static_cast<std::size_t>(kMaxWavelengths))
        throw InputError({"--step-nm", 0, std::to_string(o.step)}, "too many wavelengths: a larger step");
    } else {
      if (!(o.wavelength > 0.0)) throw InputError({"--wavelength-nm", 0, std::to_string(o.wavelength)}, "must be > 0");
      nm = {o.wavelength};
    }
    const SampledWavelengths l = SampledWavelengths::at(nm);
    integrators::Options io;
    io.method = integrators::parse_method(o.albedo_method);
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
    const double rel = std::max(o.tolerance, 1e-6);
    const double tol = std::max(rel * std::max(rho_max, 1e-3) * std::abs(incident_W), 1e-300);
    const auto moments = flux::double_quadrature(
        s, d, [&](double mu, std::span<double> out) { table.basis(mu, out); }, K, ew, tol, o.max_evaluations);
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
    Json jr;
    jr["brdf"] = f->name();
    const Json used = parameters_used(o.brdf, "radiometry flux");
    jr["brdf_parameters"] = used["model_parameters"];
    jr["defaulted_parameters"] = used["defaulted_parameters"];
    jr["flux_W"] = flux_r;
    jr["error_estimate_W"] = err_r;
    if (spectral) {
      jr["wavelengths_nm"] = {{"from", nm.front()}, {"to", nm.back()}, {"step", o.step}, {"count", nm.size()}};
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
  if (o.common.json) return print_json(j);
  std::cout << o.source << " source onto a " << o.detector << " detector (" << fmt(flux::detector_area(d), 8)
            << " m^2): " << g->method << "\n  " << g->formula << "\n"
            << "  G = " << fmt(g->value, 12) << " " << flux::geometric_unit(s.kind) << " +- " << fmt(g->error, 2)
            << "\n  flux = " << fmt(g->value * emission, 10) << " W +- " << fmt(g->error * emission, 2) << " W";
  if (spectral) std::cout << " (" << fmt(j["flux_lm"].get<double>(), 8) << " lm)";
  std::cout << "\n";
  if (j.contains("fraction_of_source"))
    std::cout << "  of the " << fmt(total * emission, 8)
              << " W the source emits: " << fmt(j["fraction_of_source"].get<double>(), 8) << "\n";
  if (o.check)
    for (const auto& c : j["checks"])
      std::cout << "  check " << c["method"].get<std::string>() << ": " << fmt(c["flux_W"].get<double>(), 12)
                << " W +- " << fmt(c["error_estimate_W"].get<double>(), 2)
                << (c["agrees"].get<bool>() ? " (agrees)" : " (DISAGREES)") << "\n";
  if (j.contains("reflected"))
    std::cout << "  reflected by " << j["reflected"]["brdf"].get<std::string>() << ": "
              << fmt(j["reflected"]["flux_W"].get<double>(), 10) << " W +- "
              << fmt(j["reflected"]["error_estimate_W"].get<double>(), 2) << " W\n";
}

}  // namespace

void register_radiometry(CLI::App& app) {
  auto* r = app.add_subcommand(
      "radiometry", "Solid angles, closed-form irradiance, flux onto detectors, blackbody radiation, photons");
  r->require_subcommand(1);

  add_job_command(*r, api::job("radiometry solid-angle"), print_solid_angle);

  auto io = std::make_shared<IrradianceOptions>();
  auto* ir = r->add_subcommand("irradiance", "Irradiance [W/m^2] at a point from a closed-form source");
  ir->add_option("--source", io->source, "point | directional | disk | sphere | polygon")->required();
  ir->add_option("--position", io->position, "Point source position, or disk/sphere centre x,y,z");
  ir->add_option("--source-normal", io->source_normal, "Disk normal (emitting side) x,y,z");
  ir->add_option("--radius", io->radius, "Disk or sphere radius [m]");
  ir->add_option("--vertices", io->vertices, "Polygon vertices x1,y1,z1,x2,y2,z2,...");
  ir->add_option("--direction", io->direction,
                 "Directional source: x,y,z from the receiving point towards the light (away from the surface; a "
                 "scene's directional.direction is the opposite, the way the light travels)");
  ir->add_option("--radiance", io->radiance, "Radiance of a Lambertian source [W m^-2 sr^-1]");
  ir->add_option("--intensity", io->intensity, "Intensity of a point source [W/sr]");
  ir->add_option("--irradiance", io->irradiance, "Directional source: irradiance on a surface facing it [W/m^2]");
  ir->add_option("--point", io->point, "Receiving point x,y,z")->capture_default_str();
  ir->add_option("--normal", io->normal, "Receiving surface normal x,y,z")->capture_default_str();
  add_json_flag(*ir, io->common);
  ir->callback([io] { run_irradiance(*io); });

  auto fo = std::make_shared<FluxOptions>();
  fo->brdf.model.clear();
  auto* fl = r->add_subcommand("flux",
                               "Flux [W] from a point, directional, disk, sphere or polygon source onto a finite "
                               "detector, by closed form or adaptive quadrature, with an error estimate");
  fl->add_option("--source", fo->source, "point | directional | disk | sphere | polygon")->required();
  fl->add_option("--position", fo->position, "Point source position, or disk/sphere centre x,y,z [m]");
  fl->add_option("--source-normal", fo->source_normal, "Disk normal (emitting side) x,y,z");
  fl->add_option("--radius", fo->radius, "Disk or sphere radius [m]");
  fl->add_option("--vertices", fo->vertices,
                 "Polygon source vertices x1,y1,z1,... (emits on the side of the right-hand-rule normal)");
  fl->add_option("--direction", fo->direction,
                 "Directional source: x,y,z from the detector towards the light (away from the surface)");
  fl->add_option("--radiance", fo->radiance, "Radiance of a Lambertian disk, sphere or polygon [W m^-2 sr^-1]");
  fl->add_option("--intensity", fo->intensity, "Intensity of an isotropic point source [W/sr]");
  fl->add_option("--irradiance", fo->irradiance, "Directional source: irradiance on a surface facing it [W/m^2]");
  fl->add_option("--spectrum", fo->spectrum,
                 "A spectral source (name or file): its values per nm of the emission's unit, or a relative SPD "
                 "scaled to --radiance / --intensity / --irradiance; adds flux_lm");
  fl->add_option("--range-nm", fo->range,
                 "lo,hi: the band of --spectrum (default: a table's domain; required for an analytic spectrum)");
  fl->add_option("--detector", fo->detector, "disk | rectangle | polygon")->required();
  fl->add_option("--detector-position", fo->d_position, "Disk or rectangle centre x,y,z [m]")->capture_default_str();
  fl->add_option("--detector-normal", fo->d_normal,
                 "The receiving side x,y,z (polygon: default its vertices' right-hand rule)")
      ->capture_default_str();
  fl->add_option("--detector-radius", fo->d_radius, "Disk detector radius [m]");
  fl->add_option("--detector-size", fo->d_size, "Rectangle detector w,h [m]");
  fl->add_option("--detector-edge", fo->d_edge, "Rectangle: direction of its width x,y,z (its part in the plane)")
      ->capture_default_str();
  fl->add_option("--detector-vertices", fo->d_vertices, "Polygon detector vertices x1,y1,z1,...");
  fl->add_option("--method", fo->method, "auto | closed-form | irradiance-quadrature | double-quadrature")
      ->capture_default_str();
  fl->add_option("--tolerance", fo->tolerance, "Target error of the quadratures, relative to the flux")
      ->capture_default_str();
  fl->add_option("--max-evaluations", fo->max_evaluations, "Budget of integrand evaluations")->capture_default_str();
  fl->add_flag("--check", fo->check, "Also compute by every other method that applies, and compare");
  add_model_options(*fl, fo->brdf, "--detector-brdf");
  fl->add_option("--wavelength-nm", fo->wavelength,
                 "The wavelength of the detector BRDF for a source without --spectrum [nm]")
      ->capture_default_str();
  fl->add_option("--step-nm", fo->step, "Wavelength step of the reflected flux of a spectral source [nm]")
      ->capture_default_str();
  fl->add_option("--albedo-method", fo->albedo_method,
                 "The albedo integrator for the detector BRDF (brdf albedo --method)")
      ->capture_default_str();
  add_json_flag(*fl, fo->common);
  fl->callback([fo] { run_flux(*fo); });

  add_job_command(*r, api::job("radiometry blackbody"), print_blackbody);

  add_job_command(*r, api::job("radiometry photons"), print_photons);
}

}  // namespace spectrad::cli
