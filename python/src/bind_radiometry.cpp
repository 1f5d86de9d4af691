// Radiometry (solid angles, irradiance from closed-form sources, flux onto detectors, photons,
// blackbodies) and optics (reflection, refraction, Fresnel) on numpy arrays.
#include <complex>
#include <optional>

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/api/flux_jobs.h"
#include "spectrad/api/optics_jobs.h"
#include "spectrad/api/photons_job.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/blackbody.h"
#include "spectrad/radiometry/flux.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/radiometry/solid_angle.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::python {
namespace {

std::vector<Vec3> vertices_of(const Array& a, const char* what) {
  const Rows r = rows_of(a, 3, what);
  if (r.lead.size() != 1 || r.n < 3) value_error(what, "must be an (N, 3) array of N >= 3 vertices [m]");
  std::vector<Vec3> v(r.n);
  for (std::size_t i = 0; i < r.n; ++i) v[i] = Eigen::Map<const Vec3>(a.data() + 3 * i);
  return v;
}

/// f(point) over (..., 3) points.
template <class F>
Array over_points(const Array& points, F f) {
  const Rows r = rows_of(points, 3, "points");
  Array out(r.lead);
  for (std::size_t i = 0; i < r.n; ++i) out.mutable_data()[i] = f(Vec3(Eigen::Map<const Vec3>(points.data() + 3 * i)));
  return out;
}

/// f(point, normal) over (..., 3) points, with a normal (3,) for all or one per point.
template <class F>
Array over_points(const Array& points, const Array& normals, F f) {
  const Rows r = rows_of(points, 3, "points");
  const Rows nr = rows_of(normals, 3, "normal");
  const bool one = nr.n == 1 && nr.lead.size() <= 1;
  if (!one && nr.lead != r.lead) value_error("normal", "must be one direction (3,) or one per point");
  Array out(r.lead);
  for (std::size_t i = 0; i < r.n; ++i) {
    const Vec3 p = Eigen::Map<const Vec3>(points.data() + 3 * i);
    const Vec3 n = Eigen::Map<const Vec3>(normals.data() + (one ? 0 : 3 * i)).normalized();
    out.mutable_data()[i] = f(p, n);
  }
  return out;
}

template <class T>
T get_or(const py::dict& d, const char* key, T fallback) {
  return d.contains(key) ? d[key].cast<T>() : fallback;
}

void check_keys(const py::dict& d, const char* what, std::initializer_list<const char*> keys) {
  for (const auto& item : d) {
    const auto k = item.first.cast<std::string>();
    bool ok = false;
    for (const char* key : keys) ok = ok || k == key;
    if (!ok) {
      std::string list;
      for (const char* key : keys) {
        if (!list.empty()) list += ", ";
        list += key;
      }
      std::string m = "unknown key '";
      m.append(k).append("' (keys: ").append(list).append(")");
      value_error(what, m);
    }
  }
}

std::optional<Vec3> vec_opt(const py::dict& d, const char* key) {
  if (!d.contains(key)) return std::nullopt;
  return vec3(d[key].cast<Array>(), key);
}

std::optional<double> num_opt(const py::dict& d, const char* key) {
  if (!d.contains(key)) return std::nullopt;
  return d[key].cast<double>();
}

std::optional<std::vector<double>> flat_opt(const py::dict& d, const char* key) {
  if (!d.contains(key)) return std::nullopt;
  const Array a = d[key].cast<Array>();
  return std::vector<double>(a.data(), a.data() + a.size());
}

// The dicts as the flux job's request (api/flux_jobs.h): one conversion and one validation
// for the command line and Python. A missing position is the origin, as it always was here.
flux::Source source_of(const py::dict& d) {
  check_keys(d, "source", {"kind", "position", "normal", "to_source", "radius", "vertices"});
  api::SourceRequest r;
  r.kind = flux::source_kind_names().parse(get_or<std::string>(d, "kind", "point"), "flux source", "kind");
  r.position = vec_opt(d, "position").value_or(Vec3::Zero());
  r.source_normal = vec_opt(d, "normal");
  r.direction = vec_opt(d, "to_source");
  r.radius = num_opt(d, "radius");
  r.vertices = flat_opt(d, "vertices");
  return api::source_of(r, "flux");
}

flux::Detector detector_of(const py::dict& d) {
  check_keys(d, "detector", {"kind", "centre", "normal", "radius", "width", "height", "edge", "vertices"});
  api::FluxRequest r;
  r.detector = flux::detector_kind_names().parse(get_or<std::string>(d, "kind", "disk"), "flux detector", "kind");
  r.detector_position = vec_opt(d, "centre").value_or(Vec3::Zero());
  r.detector_normal = vec_opt(d, "normal");
  r.detector_radius = num_opt(d, "radius");
  if (d.contains("width") || d.contains("height"))
    r.detector_size = std::vector<double>{get_or<double>(d, "width", 0.0), get_or<double>(d, "height", 0.0)};
  r.detector_edge = vec_opt(d, "edge").value_or(Vec3::UnitX());
  r.detector_vertices = flat_opt(d, "vertices");
  return api::detector_of(r, "flux");
}

py::dict fresnel_dict(const std::vector<FresnelResult>& r, const std::vector<py::ssize_t>& shape) {
  py::dict d;
  const char* names[] = {"Rs", "Rp", "R", "Ts", "Tp", "T"};
  for (int k = 0; k < 6; ++k) {
    Array a(shape);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const FresnelResult& f = r[i];
      const double v[] = {f.Rs, f.Rp, f.R, f.Ts, f.Tp, f.T};
      a.mutable_data()[i] = v[k];
    }
    d[names[k]] = a;
  }
  py::array_t<bool> tir(shape);
  for (std::size_t i = 0; i < r.size(); ++i) tir.mutable_data()[i] = r[i].total_internal_reflection;
  d["total_internal_reflection"] = tir;
  return d;
}

}  // namespace

void bind_radiometry(py::module_& m) {
  m.def("solid_angle_cone", py::vectorize(&solid_angle_cone), py::arg("half_angle_rad"),
        "Solid angle of a cone [sr]: 2 pi (1 - cos a).");
  m.def(
      "solid_angle_sphere",
      [](const Array& centre, double radius, const Array& points) {
        const Vec3 c = vec3(centre, "centre");
        return over_points(points, [&](const Vec3& p) { return solid_angle_sphere(c, radius, p); });
      },
      py::arg("centre"), py::arg("radius"), py::arg("points"),
      "Solid angle [sr] a sphere subtends from each of (..., 3) points: 2 pi (1 - sqrt(1 - (R/d)^2)).");
  m.def(
      "solid_angle_disk",
      [](const Array& centre, const Array& normal, double radius, const Array& points) {
        const Vec3 c = vec3(centre, "centre"), n = vec3(normal, "normal");
        return over_points(points, [&](const Vec3& p) { return solid_angle_disk(c, n, radius, p); });
      },
      py::arg("centre"), py::arg("normal"), py::arg("radius"), py::arg("points"),
      "Solid angle [sr] of a disk from each of (..., 3) points (closed form, any position).");
  m.def(
      "solid_angle_polygon",
      [](const Array& vertices, const Array& points) {
        const auto v = vertices_of(vertices, "vertices");
        return over_points(points, [&](const Vec3& p) { return solid_angle_polygon(v, p); });
      },
      py::arg("vertices"), py::arg("points"),
      "Solid angle [sr] of a planar polygon ((N, 3) vertices) from each of (..., 3) points (Van Oosterom & "
      "Strackee 1983 per triangle of a fan).");

  m.def(
      "irradiance_point",
      [](double I, const Array& source, const Array& points, const Array& normal) {
        const Vec3 s = vec3(source, "source");
        return over_points(points, normal, [&](const Vec3& p, const Vec3& n) { return irradiance_point(I, s, p, n); });
      },
      py::arg("intensity"), py::arg("source"), py::arg("points"), py::arg("normal"),
      "Irradiance [W m^-2] of an isotropic point of intensity I [W sr^-1]: I cos(theta) / r^2 (0 behind).");
  m.def(
      "irradiance_disk",
      [](double L, const Array& centre, const Array& disk_normal, double radius, const Array& points,
         const Array& normal) {
        const Vec3 c = vec3(centre, "centre"), dn = vec3(disk_normal, "disk_normal");
        return over_points(points, normal,
                           [&](const Vec3& p, const Vec3& n) { return irradiance_disk(L, c, dn, radius, p, n); });
      },
      py::arg("radiance"), py::arg("centre"), py::arg("disk_normal"), py::arg("radius"), py::arg("points"),
      py::arg("normal"), "Irradiance [W m^-2] of a Lambertian disk of radiance L [W m^-2 sr^-1] (closed form).");
  m.def(
      "irradiance_sphere",
      [](double L, const Array& centre, double radius, const Array& points, const Array& normal) {
        const Vec3 c = vec3(centre, "centre");
        return over_points(points, normal,
                           [&](const Vec3& p, const Vec3& n) { return irradiance_sphere(L, c, radius, p, n); });
      },
      py::arg("radiance"), py::arg("centre"), py::arg("radius"), py::arg("points"), py::arg("normal"),
      "Irradiance [W m^-2] of a Lambertian sphere of radiance L (closed form, horizon-clipped).");
  m.def(
      "irradiance_polygon",
      [](double L, const Array& vertices, const Array& points, const Array& normal) {
        const auto v = vertices_of(vertices, "vertices");
        return over_points(points, normal,
                           [&](const Vec3& p, const Vec3& n) { return irradiance_polygon(L, v, p, n); });
      },
      py::arg("radiance"), py::arg("vertices"), py::arg("points"), py::arg("normal"),
      "Irradiance [W m^-2] of a Lambertian polygon of radiance L (Lambert's formula, horizon-clipped).");

  m.def(
      "flux",
      [](const py::dict& source, const py::dict& detector, const std::string& method, double rel_tolerance) {
        const flux::Source s = source_of(source);
        const flux::Detector d = detector_of(detector);
        const flux::Method how = flux::method_names().parse(method, "flux", "method");
        if (!(rel_tolerance > 0.0 && rel_tolerance < 1.0)) value_error("rel_tolerance", "must be in (0, 1)");
        std::optional<flux::Result> r;
        {
          py::gil_scoped_release release;
          r = flux::geometric_factor(how, s, d, rel_tolerance, 20000000);
        }
        if (!r) value_error("method", "closed-form: this geometry has no closed form here; use a quadrature");
        py::dict out;
        out["G"] = r->value;
        out["error"] = r->error;
        out["evaluations"] = r->evaluations;
        out["converged"] = r->converged;
        out["method"] = r->method;
        out["formula"] = r->formula;
        out["unit"] = flux::geometric_unit(s.kind);
        out["per"] = std::string(flux::emission_quantity(s.kind)) + " [" + flux::emission_unit(s.kind) + "]";
        out["source_total"] = flux::source_total(s);
        out["detector_area"] = flux::detector_area(d);
        return out;
      },
      py::arg("source"), py::arg("detector"), py::arg("method") = "auto", py::arg("rel_tolerance") = 1e-10,
      R"(The geometric factor G of the flux from a source onto a detector: flux = G x emission.

source: dict(kind='point'|'directional'|'disk'|'sphere'|'polygon', position, normal, to_source,
radius, vertices); detector: dict(kind='disk'|'rectangle'|'polygon', centre, normal, radius, width,
height, edge, vertices). Lengths in m. G is in sr (point: per W sr^-1 of intensity), m^2
(directional: per W m^-2) or m^2 sr (area sources: per W m^-2 sr^-1 of radiance; G = pi A_s F).
method: 'auto' (closed form where one exists: Howell C-11, C-14, C-41, point and sphere solid
angles), 'closed-form', 'irradiance-quadrature' (adaptive cubature with an error estimate) or
'double-quadrature' (nested cubatures, area x solid angle). The job radiometry_flux(...) has the
command line's parameters (emission, spectra, the detector's BRDF) and report.)");

  m.def("photon_energy", py::vectorize(&api::photon_energy_J_checked), py::arg("nm"),
        "Photon energy E = h c / lambda [J] at vacuum wavelength `nm` [nm] (finite, > 0: the rule of the job "
        "radiometry_photons).");
  m.def(
      "photons", [](const Spectrum& s, double lo, double hi) { return photon_total(s, lo, hi); }, py::arg("spectrum"),
      py::arg("lo") = kVisibleMinNm, py::arg("hi") = kVisibleMaxNm,
      "Photon rate of a spectral quantity: integral of S lambda / (h c) d lambda over [lo, hi] nm "
      "(W nm^-1 ... in gives photons s^-1 ...).");
  m.def(
      "photons",
      [](double nm, double power_W) {
        api::PhotonsRequest q;
        q.wavelength_nm = nm;
        q.power_W = power_W;
        return *api::photons(q).photons_per_s;
      },
      py::arg("nm"), py::arg("power_W"),
      "Photon rate [photons/s] of a power `power_W` [W] at one vacuum wavelength `nm` [nm]: P lambda / (h c) "
      "(the job radiometry_photons).");
  m.def("luminous", &photometric_total, py::arg("spectrum"),
        "K_m integral S V d lambda: lm, lx, cd or cd m^-2 for the matching spectral radiometric unit "
        "(CIE 15:2004 eq. 7.3, K_m = 683 lm/W).");
  m.def("blackbody_exitance", py::vectorize(&blackbody_exitance), py::arg("T"),
        "sigma T^4 [W m^-2] (Stefan-Boltzmann, sigma computed from h, c, k_B).");
  m.def("blackbody_peak_nm", py::vectorize(&blackbody_peak_nm), py::arg("T"), "Wien's peak b / T [nm].");
  m.def("blackbody_band_exitance", py::vectorize(&blackbody_band_exitance), py::arg("T"), py::arg("lo"), py::arg("hi"),
        "Exitance [W m^-2] between lo and hi nm (exact series).");
  m.def("blackbody_luminous_efficacy", py::vectorize(&blackbody_luminous_efficacy), py::arg("T"),
        "Luminous efficacy of radiation [lm/W] of a blackbody at T [K].");

  // reflect and refract over arrays: each element through the library's optics jobs
  // (api/optics_jobs.h), so they normalise, flip and refuse exactly as `spectrad optics` does.
  m.def(
      "reflect",
      [](const Array& v, const Array& n) {
        const Rows r = rows_of(v, 3, "v");
        const Rows nr = rows_of(n, 3, "n");
        const bool one = nr.n == 1 && nr.lead.size() <= 1;
        if (!one && nr.lead != r.lead) value_error("n", "must be one normal (3,) or one per direction");
        Array out = make_array(r.lead, {3});
        for (std::size_t i = 0; i < r.n; ++i) {
          api::ReflectRequest q;
          q.view = Eigen::Map<const Vec3>(v.data() + 3 * i);
          q.normal = Eigen::Map<const Vec3>(n.data() + (one ? 0 : 3 * i));
          Eigen::Map<Vec3>(out.mutable_data() + 3 * i) = api::reflect_vector(q).reflected;
        }
        return out;
      },
      py::arg("v"), py::arg("n"),
      "Mirror directions R = 2 (N . V) N - V of (..., 3) directions V (pointing away from the surface) about "
      "normals N (both of any non-zero length: normalised; R is a unit vector). Element by element the "
      "job optics_reflect(view=V, normal=N).");
  m.def(
      "refract",
      [](const Array& wi, const Array& n, double eta_i, double eta_t) {
        const Rows r = rows_of(wi, 3, "wi");
        const Rows nr = rows_of(n, 3, "n");
        const bool one = nr.n == 1 && nr.lead.size() <= 1;
        if (!one && nr.lead != r.lead) value_error("n", "must be one normal (3,) or one per direction");
        Array out = make_array(r.lead, {3});
        py::array_t<bool> tir(r.lead), flipped(r.lead);
        std::vector<FresnelResult> fr(r.n);
        for (std::size_t i = 0; i < r.n; ++i) {
          api::RefractRequest q;
          q.direction = -Vec3(Eigen::Map<const Vec3>(wi.data() + 3 * i));  // travel = -wi
          q.normal = Eigen::Map<const Vec3>(n.data() + (one ? 0 : 3 * i));
          q.ior_in = eta_i;
          q.ior_out = eta_t;
          const api::RefractReport t = api::refract_vector(q);
          tir.mutable_data()[i] = t.tir;
          flipped.mutable_data()[i] = t.normal_flipped;
          Eigen::Map<Vec3>(out.mutable_data() + 3 * i) = t.refracted ? *t.refracted : Vec3::Constant(std::nan(""));
          fr[i] = t.fresnel;
        }
        py::dict d = fresnel_dict(fr, r.lead);
        d["direction"] = out;
        d["total_internal_reflection"] = tir;
        d["normal_flipped"] = flipped;
        return d;
      },
      py::arg("wi"), py::arg("n"), py::arg("eta_i"), py::arg("eta_t"),
      "Snell refraction of (..., 3) directions wi (towards the light, pointing away from the surface; any "
      "non-zero length: normalised) into the medium eta_t: dict with 'direction' (unit; NaN where totally "
      "reflected), 'total_internal_reflection', 'normal_flipped' (the normal turned to face wi) and the "
      "Fresnel R, T (Rs, Rp, Ts, Tp). Element by element the job optics_refract(direction=-wi, normal=n, "
      "ior_in=eta_i, ior_out=eta_t).");
  m.def(
      "fresnel_dielectric",
      [](const Array& cos_i, double eta_i, double eta_t) {
        std::vector<FresnelResult> fr(static_cast<std::size_t>(cos_i.size()));
        for (std::size_t i = 0; i < fr.size(); ++i) fr[i] = fresnel_dielectric(cos_i.data()[i], eta_i, eta_t);
        return fresnel_dict(fr, std::vector<py::ssize_t>(cos_i.shape(), cos_i.shape() + cos_i.ndim()));
      },
      py::arg("cos_i"), py::arg("eta_i"), py::arg("eta_t"),
      "Fresnel reflectances and transmittances (energy) of a dielectric interface (Born & Wolf Sec. 1.5) at "
      "cos(theta_i): dict of arrays Rs, Rp, R, Ts, Tp, T, total_internal_reflection.");
  m.def(
      "fresnel_conductor",
      [](const Array& cos_i, const py::object& eta, double eta_i, const std::optional<Array>& nm) {
        const std::size_t n = static_cast<std::size_t>(cos_i.size());
        std::vector<FresnelResult> fr(n);
        if (py::isinstance<py::str>(eta)) {
          // nm: one wavelength for all, or one per cosine.
          if (!nm || (nm->size() != cos_i.size() && nm->size() != 1))
            value_error("nm", "a metal's index depends on wavelength: give nm [nm], one or with cos_i's shape");
          const LorentzDrudeMetal& met = metal(eta.cast<std::string>());
          const bool one = nm->size() == 1;
          for (std::size_t i = 0; i < n; ++i)
            fr[i] = fresnel_conductor(cos_i.data()[i], eta_i, met.index(nm->data()[one ? 0 : i]));
        } else {
          const auto e = eta.cast<std::complex<double>>();
          for (std::size_t i = 0; i < n; ++i) fr[i] = fresnel_conductor(cos_i.data()[i], eta_i, e);
        }
        return fresnel_dict(fr, std::vector<py::ssize_t>(cos_i.shape(), cos_i.shape() + cos_i.ndim()));
      },
      py::arg("cos_i"), py::arg("eta"), py::arg("eta_i") = 1.0, py::arg("nm") = py::none(),
      "Fresnel reflectance of a conductor of complex index eta = n + i k (a number, or a metal name such as "
      "'Au' with wavelengths nm, Rakic et al. 1998's Lorentz-Drude fits) at cos(theta_i).");
  m.def(
      "snell",
      [](double theta_i, double eta_i, double eta_t) {
        const SnellAngle a = snell(theta_i, eta_i, eta_t);
        return py::make_tuple(a.total_internal_reflection ? std::nan("") : a.theta_t_rad, a.total_internal_reflection);
      },
      py::arg("theta_i_rad"), py::arg("eta_i"), py::arg("eta_t"),
      "(theta_t [rad], total internal reflection) by eta_i sin(theta_i) = eta_t sin(theta_t).");
  m.def("critical_angle", &critical_angle, py::arg("eta_i"), py::arg("eta_t"),
        "asin(eta_t / eta_i) [rad], None when eta_t >= eta_i.");
  m.def(
      "glass_index",
      [](const std::string& name, const Array& nm) {
        const SellmeierGlass& g = glass(name);
        Array out(std::vector<py::ssize_t>(nm.shape(), nm.shape() + nm.ndim()));
        for (py::ssize_t i = 0; i < nm.size(); ++i) out.mutable_data()[i] = g.index(nm.data()[i]);
        return out;
      },
      py::arg("name"), py::arg("nm"),
      "Refractive index of a catalogue glass (e.g. 'N-BK7') at wavelengths nm [nm] (in its source's convention: "
      "Schott's catalogue is relative to air), by its Sellmeier "
      "equation n^2 = 1 + sum B_i l^2 / (l^2 - C_i) (coefficients and source in spectra/glasses_sellmeier.csv).");
  m.def(
      "abbe_number", [](const std::string& name) { return abbe_number(glass(name)); }, py::arg("name"),
      "V_d = (n_d - 1) / (n_F - n_C) of a catalogue glass (d 587.6 nm, F 486.1 nm, C 656.3 nm).");
  m.def(
      "glass_names",
      [] {
        std::vector<std::string> names;
        for (const auto& g : glass_catalogue()) names.push_back(g.name);
        return names;
      },
      "The glasses of the catalogue.");
  m.def("brewster_angle", &brewster_angle, py::arg("eta_i"), py::arg("eta_t"), "atan(eta_t / eta_i) [rad].");
}

}  // namespace spectrad::python
