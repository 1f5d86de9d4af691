// spectrad radiometry solid-angle | irradiance | blackbody
#include <cmath>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/blackbody.h"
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

// Ray from the origin along w against the triangle/parallelogram (a, a+e1, a+e2 / a+e1+e2).
bool hit_parallelogram(const Vec3& w, const Vec3& a, const Vec3& e1, const Vec3& e2, bool triangle) {
  const Vec3 p = w.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0) return false;
  const double u = (-a).dot(p) / det;
  const Vec3 q = (-a).cross(e1);
  const double v = w.dot(q) / det, t = e2.dot(q) / det;
  if (t <= 0.0 || u < 0.0 || v < 0.0) return false;
  return triangle ? u + v <= 1.0 : (u <= 1.0 && v <= 1.0);
}

struct SolidAngleOptions {
  CommonOptions common;
  double cone_deg = std::nan("");
  std::string triangle, rectangle, disk, sphere, point = "0,0,0";
  bool check = false;
  int grid = 400;
};

void run_solid_angle(const SolidAngleOptions& o) {
  const int given =
      !std::isnan(o.cone_deg) + !o.triangle.empty() + !o.rectangle.empty() + !o.disk.empty() + !o.sphere.empty();
  if (given != 1)
    throw InputError({"solid-angle", 0, ""},
                     "give exactly one of --cone-half-angle-deg, --triangle, --rectangle, --disk, --sphere");
  const Vec3 p = vec(o.point, "point");
  double omega = 0.0;
  std::function<bool(const Vec3&)> hit;
  std::string shape;
  if (!std::isnan(o.cone_deg)) {
    shape = "cone";
    const double a = o.cone_deg * kDeg;
    omega = solid_angle_cone(a);
    hit = [a](const Vec3& w) { return w.z() >= std::cos(a); };
  } else if (!o.triangle.empty()) {
    shape = "triangle";
    const auto v = parse_numbers(o.triangle, 9, "triangle");
    const Vec3 a(v[0], v[1], v[2]), b(v[3], v[4], v[5]), c(v[6], v[7], v[8]);
    omega = solid_angle_triangle(a - p, b - p, c - p);
    hit = [=](const Vec3& w) { return hit_parallelogram(w, a - p, b - a, c - a, true); };
  } else if (!o.rectangle.empty()) {
    shape = "rectangle";
    const auto v = parse_numbers(o.rectangle, 9, "rectangle");
    const Vec3 c(v[0], v[1], v[2]), e1(v[3], v[4], v[5]), e2(v[6], v[7], v[8]);
    omega = solid_angle_rectangle(c, e1, e2, p);
    hit = [=](const Vec3& w) { return hit_parallelogram(w, c - p, e1, e2, false); };
  } else if (!o.disk.empty()) {
    shape = "disk";
    const auto v = parse_numbers(o.disk, 7, "disk");
    const Vec3 c(v[0], v[1], v[2]), n(v[3], v[4], v[5]);
    const double r = v[6];
    omega = solid_angle_disk(c, n, r, p);
    const Vec3 nn = n.normalized();
    hit = [=](const Vec3& w) {
      const double den = w.dot(nn);
      if (den == 0.0) return false;
      const double t = (c - p).dot(nn) / den;
      return t > 0.0 && ((p + t * w) - c).norm() <= r;
    };
  } else {
    shape = "sphere";
    const auto v = parse_numbers(o.sphere, 4, "sphere");
    const Vec3 c(v[0], v[1], v[2]);
    const double R = v[3];
    omega = solid_angle_sphere(c, R, p);
    hit = [=](const Vec3& w) {
      const Vec3 oc = p - c;
      const double b = oc.dot(w), disc = b * b - (oc.squaredNorm() - R * R);
      return disc >= 0.0 && -b - std::sqrt(disc) > 0.0;
    };
  }
  Json j;
  j["shape"] = shape;
  j["solid_angle_sr"] = omega;
  NumericEstimate e;
  if (o.check) {
    e = solid_angle_numeric(hit, o.grid);
    j["numeric_sr"] = e.value;
    j["numeric_error"] = e.error;
    j["numeric_evaluations"] = e.evaluations;
  }
  if (o.common.json) return print_json(j);
  std::cout << shape << ": " << fmt(omega, 12) << " sr";
  if (o.check)
    std::cout << "   (numerical check: " << fmt(e.value, 8) << " +- " << fmt(e.error, 2)
              << " sr, 95 %, n = " << e.evaluations << ")";
  std::cout << "\n";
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
    const std::string& text = need_s(o.vertices, "vertices");
    std::size_t count = 1;
    for (char ch : text) count += ch == ',';
    if (count % 3 != 0 || count < 9)
      throw InputError({"--vertices", 0, text}, "need x,y,z for each of at least 3 vertices");
    const auto v = parse_numbers(text, count, "vertices");
    std::vector<Vec3> poly;
    for (std::size_t i = 0; i < v.size(); i += 3) poly.emplace_back(v[i], v[i + 1], v[i + 2]);
    E = irradiance_polygon(need(o.radiance, "radiance"), poly, p, n);
    if (E == 0.0) throw InputError({"--vertices", 0, ""}, "the polygon is entirely behind the surface");
  } else {
    throw InputError({"--source", 0, o.source}, "use point, directional, disk, sphere or polygon");
  }
  Json j;
  j["source"] = o.source;
  j["irradiance_W_m2"] = E;
  if (o.common.json) return print_json(j);
  std::cout << o.source << ": E = " << fmt(E, 10) << " W/m^2\n";
}

struct BlackbodyOptions {
  CommonOptions common;
  double T = std::nan("");
};

void run_blackbody(const BlackbodyOptions& o) {
  const BlackbodyIntegral I = blackbody_exitance_by_integration(o.T);
  const xyY c = blackbody_chromaticity(o.T);
  Json j;
  j["temperature_K"] = o.T;
  j["exitance_W_m2"] = blackbody_exitance(o.T);
  j["exitance_integrated_W_m2"] = I.total();
  j["integration"] = {
      {"band_nm", {100.0, 1e5}}, {"in_band", I.in_band}, {"tail_below", I.tail_below}, {"tail_above", I.tail_above}};
  j["peak_nm"] = blackbody_peak_nm(o.T);
  j["luminous_efficacy_lm_W"] = blackbody_luminous_efficacy(o.T);
  j["x"] = c.x;
  j["y"] = c.y;
  if (o.common.json) return print_json(j);
  std::cout << "Blackbody at " << fmt(o.T) << " K\n"
            << "  exitance sigma T^4    = " << fmt(blackbody_exitance(o.T), 10) << " W/m^2\n"
            << "  by integration        = " << fmt(I.total(), 10) << " W/m^2 (100 nm-100 um: " << fmt(I.in_band, 8)
            << ", tails " << fmt(I.tail_below, 3) << " + " << fmt(I.tail_above, 3) << ")\n"
            << "  peak (Wien)           = " << fmt(blackbody_peak_nm(o.T), 8) << " nm\n"
            << "  luminous efficacy     = " << fmt(blackbody_luminous_efficacy(o.T), 6) << " lm/W\n"
            << "  chromaticity x, y     = " << fmt(c.x, 6) << ", " << fmt(c.y, 6) << "\n";
}

struct PhotonOptions {
  CommonOptions common;
  double nm = std::nan(""), power = std::nan(""), step = 5.0;
  std::string spectrum, range;
};

// E = h c / lambda per photon (h, c exact, SI 2019), in J and eV; a power P at one wavelength
// carries P / E photons/s; a spectral power Phi_lambda [W/nm] carries
// integral Phi_lambda lambda / (h c) d lambda photons/s (radiometry/photometry.h photon_total).
void run_photons(const PhotonOptions& o) {
  using constants::kAvogadro;
  using constants::kElementaryCharge;
  if (o.spectrum.empty() == std::isnan(o.nm))
    throw InputError({"--wavelength-nm", 0, ""}, "give exactly one of --wavelength-nm and --spectrum");
  if (!std::isnan(o.power) && !(o.power >= 0.0 && std::isfinite(o.power)))
    throw InputError({"--power-W", 0, std::to_string(o.power)}, "a power must be finite and >= 0");
  Json j;
  if (!std::isnan(o.nm)) {
    if (!(o.nm > 0.0) || !std::isfinite(o.nm))
      throw InputError({"--wavelength-nm", 0, std::to_string(o.nm)}, "a wavelength must be > 0");
    const double e = photon_energy_J(o.nm);
    j["wavelength_nm"] = o.nm;
    j["frequency_THz"] = constants::kSpeedOfLight / (o.nm * 1e-9) * 1e-12;
    j["photon_energy_J"] = e;
    j["photon_energy_eV"] = e / kElementaryCharge;
    if (!std::isnan(o.power)) {
      j["power_W"] = o.power;
      j["photons_per_s"] = o.power / e;
      j["micromol_photons_per_s"] = o.power / e / kAvogadro * 1e6;
    }
    if (o.common.json) return print_json(j);
    std::cout << "a photon of " << fmt(o.nm, 8) << " nm carries " << fmt(e, 8)
              << " J = " << fmt(e / kElementaryCharge, 8) << " eV\n";
    if (!std::isnan(o.power))
      std::cout << fmt(o.power) << " W at " << fmt(o.nm, 8) << " nm is " << fmt(o.power / e, 8) << " photons/s ("
                << fmt(o.power / e / kAvogadro * 1e6, 6) << " umol/s)\n";
    return;
  }
  Spectrum s = resolve_spectrum(o.spectrum, "spectrum");
  double lo = s.domain_min(), hi = s.domain_max();
  if (!o.range.empty()) {
    const auto r = parse_numbers(o.range, 2, "range-nm");
    lo = r[0];
    hi = r[1];
  }
  if (o.range.empty() && !s.is_tabulated())
    throw InputError({"--range-nm", 0, o.spectrum}, "an analytic spectrum needs the band: give --range-nm lo,hi");
  if (!(hi > lo && lo > 0.0)) throw InputError({"--range-nm", 0, o.range}, "need 0 < lo < hi [nm]");
  if (!(o.step > 0.0) || !std::isfinite(o.step))
    throw InputError({"--step-nm", 0, std::to_string(o.step)}, "must be > 0");
  if (!s.is_tabulated() && (hi - lo) / o.step > 1e5)
    throw InputError({"--step-nm", 0, std::to_string(o.step)}, "more than 1e5 rows: a larger step or a narrower band");
  // The spectrum as spectral power [W/nm]; with --power-W, a relative SPD scaled to that total.
  double scale = 1.0;
  const double raw = radiometric_total(s, lo, hi);
  if (!std::isnan(o.power)) {
    if (!(raw > 0.0))
      throw InputError({"--spectrum", 0, o.spectrum}, "integrates to 0 over the range: nothing to scale");
    scale = o.power / raw;
  }
  const double power = raw * scale, photons = photon_total(s, lo, hi) * scale;
  j["spectrum"] = s.name();
  j["range_nm"] = {lo, hi};
  j["units"] = !std::isnan(o.power) ? "relative SPD scaled to --power-W over the range: W/nm"
                                    : "the spectrum's values taken as spectral power: W/nm";
  j["power_W"] = power;
  j["photons_per_s"] = photons;
  j["micromol_photons_per_s"] = photons / kAvogadro * 1e6;
  if (photons > 0.0) j["mean_photon_energy_eV"] = power / photons / kElementaryCharge;
  // Per nm: at the table's own wavelengths in the range, else every --step-nm.
  std::vector<double> at;
  if (s.is_tabulated()) {
    for (double nm : s.grid().nm())
      if (nm >= lo && nm <= hi) at.push_back(nm);
  } else {
    for (double nm = lo; nm <= hi + 1e-9 * o.step; nm += o.step) at.push_back(std::min(nm, hi));
  }
  Json rows = Json::array();
  for (double nm : at) {
    const double w = s(nm) * scale;
    rows.push_back({{"wavelength_nm", nm}, {"W_per_nm", w}, {"photons_per_s_per_nm", w / photon_energy_J(nm)}});
  }
  j["per_nm"] = rows;
  if (o.common.json) return print_json(j);
  std::cout << s.name() << " over " << fmt(lo) << "-" << fmt(hi) << " nm: " << fmt(power, 8) << " W, "
            << fmt(photons, 8) << " photons/s (" << fmt(photons / kAvogadro * 1e6, 6) << " umol/s)";
  if (photons > 0.0) std::cout << ", mean photon energy " << fmt(power / photons / kElementaryCharge, 6) << " eV";
  std::cout << "\n  (" << j["units"].get<std::string>() << ")\n  nm, W/nm, photons/s/nm\n";
  for (const auto& r : rows)
    std::cout << "  " << fmt(r["wavelength_nm"].get<double>(), 8) << ", " << fmt(r["W_per_nm"].get<double>(), 8) << ", "
              << fmt(r["photons_per_s_per_nm"].get<double>(), 8) << "\n";
}

}  // namespace

void register_radiometry(CLI::App& app) {
  auto* r = app.add_subcommand("radiometry", "Solid angles, closed-form irradiance, blackbody radiation, photons");
  r->require_subcommand(1);

  auto so = std::make_shared<SolidAngleOptions>();
  auto* sa = r->add_subcommand("solid-angle",
                               "Solid angle [sr] of a cone, triangle, rectangle, disk or sphere seen from a point");
  sa->add_option("--cone-half-angle-deg", so->cone_deg, "Cone half-angle [deg]");
  sa->add_option("--triangle", so->triangle, "x1,y1,z1,x2,y2,z2,x3,y3,z3");
  sa->add_option("--rectangle", so->rectangle, "corner x,y,z, edge1 x,y,z, edge2 x,y,z");
  sa->add_option("--disk", so->disk, "center x,y,z, normal x,y,z, radius");
  sa->add_option("--sphere", so->sphere, "center x,y,z, radius");
  sa->add_option("--point", so->point, "The viewpoint x,y,z")->capture_default_str();
  sa->add_flag("--check", so->check, "Also integrate numerically over the sphere (stratified, 8 replicas)");
  sa->add_option("--grid", so->grid, "Numerical check: n for the n x 2n grid")->capture_default_str();
  add_json_flag(*sa, so->common);
  sa->callback([so] { run_solid_angle(*so); });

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

  auto bo = std::make_shared<BlackbodyOptions>();
  auto* bb = r->add_subcommand("blackbody", "Exitance, peak, luminous efficacy and chromaticity of a blackbody");
  bb->add_option("--temperature-K", bo->T, "Temperature [K]")->required();
  add_json_flag(*bb, bo->common);
  bb->callback([bo] { run_blackbody(*bo); });

  auto po = std::make_shared<PhotonOptions>();
  auto* ph = r->add_subcommand("photons", "Photon energy E = hc/lambda, and photon rates of a power or a spectrum");
  ph->add_option("--wavelength-nm", po->nm, "Vacuum wavelength [nm]: the photon energy (J, eV)");
  ph->add_option("--power-W", po->power,
                 "Radiant power [W]: at --wavelength-nm, the photon rate; with --spectrum, the total a relative SPD "
                 "is scaled to");
  ph->add_option("--spectrum", po->spectrum,
                 "A spectrum (name or file) as spectral power [W/nm], or a relative SPD with --power-W");
  ph->add_option("--range-nm", po->range, "lo,hi: the band to integrate over (default: the spectrum's domain)");
  ph->add_option("--step-nm", po->step, "Step of the per-nm table for an analytic spectrum [nm]")
      ->capture_default_str();
  add_json_flag(*ph, po->common);
  ph->callback([po] { run_photons(*po); });
}

}  // namespace spectrad::cli
