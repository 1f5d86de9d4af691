// spectrad optics fresnel | refract | reflect
#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"

namespace spectrad::cli {
namespace {

constexpr double kDeg = constants::kPi / 180.0;

double check_angle(double deg) {
  if (!(deg >= 0.0 && deg <= 90.0))
    throw InputError({"--angle-deg", 0, std::to_string(deg)}, "incidence angle must be in [0, 90] degrees");
  return deg * kDeg;
}

struct FresnelOptions {
  CommonOptions common;
  std::string ior, material;
  double wavelength_nm = 587.5618, angle_deg = std::nan(""), outside = 1.0;
};

void run_fresnel(const FresnelOptions& o) {
  if (o.ior.empty() == o.material.empty())
    throw InputError({"--ior", 0, ""}, "give exactly one of --ior and --material");
  const double theta = check_angle(o.angle_deg);
  if (!(o.outside > 0.0)) throw InputError({"--outside-ior", 0, std::to_string(o.outside)}, "must be > 0");
  std::complex<double> eta;
  std::string what;
  if (!o.material.empty()) {
    if (is_metal(o.material)) {
      eta = metal(o.material).index(o.wavelength_nm);
    } else {
      eta = glass(o.material).index(o.wavelength_nm);
    }
    what = o.material + " at " + fmt(o.wavelength_nm) + " nm";
  } else {
    const std::size_t commas = std::count(o.ior.begin(), o.ior.end(), ',');
    const auto v = parse_numbers(o.ior, commas + 1, "ior");
    if (v.size() > 2) throw InputError({"--ior", 0, o.ior}, "give n or n,k");
    eta = v.size() == 2 ? std::complex<double>(v[0], v[1]) : std::complex<double>(v[0], 0.0);
    if (eta.real() <= 0.0 || eta.imag() < 0.0) throw InputError({"--ior", 0, o.ior}, "need n > 0 and k >= 0");
    what = "n = " + o.ior;
  }
  const double c = std::cos(theta);
  const bool conductor = eta.imag() > 0.0;
  const FresnelResult f =
      conductor ? fresnel_conductor(c, o.outside, eta) : fresnel_dielectric(c, o.outside, eta.real());
  Json j;
  j["R_s"] = f.Rs;
  j["R_p"] = f.Rp;
  j["R"] = f.R;
  j["T"] = f.T;
  j["tir"] = f.total_internal_reflection;
  if (!conductor) j["R_schlick"] = fresnel_schlick(c, o.outside, eta.real());
  j["ior"] = {eta.real(), eta.imag()};
  j["outside_ior"] = o.outside;
  j["angle_deg"] = o.angle_deg;
  j["T_meaning"] = conductor ? "absorbed by the conductor (1 - R)" : "transmitted (1 - R)";
  if (o.common.json) return print_json(j);
  std::cout << "Fresnel, " << what << " (outside " << fmt(o.outside) << "), " << fmt(o.angle_deg) << " deg:\n"
            << "  R_s = " << fmt(f.Rs, 8) << "  R_p = " << fmt(f.Rp, 8) << "  R = " << fmt(f.R, 8)
            << "  T = " << fmt(f.T, 8) << (f.total_internal_reflection ? "  (total internal reflection)" : "") << "\n";
  if (!conductor) std::cout << "  Schlick: R = " << fmt(fresnel_schlick(c, o.outside, eta.real()), 8) << "\n";
}

// The conventions of the vector commands, echoed in their JSON and --help.
constexpr const char* kDirectionConvention =
    "--direction d: the way the light travels, towards the surface; reflected and refracted: the "
    "ways it travels afterwards. The normal is turned to face the incoming light (d . n < 0) if "
    "given the other way (normal_flipped).";
constexpr const char* kViewConvention =
    "--view V: from the surface towards the viewer; reflected R = 2 (N . V) N - V points away "
    "from the surface (the lecture's form; the mirror direction of V).";

// (+ 0.0 prints a flipped normal's -0 as 0.)
Json vec_json(const Vec3& v) { return Json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

std::string vec_text(const Vec3& v) { return "(" + fmt(v.x(), 8) + ", " + fmt(v.y(), 8) + ", " + fmt(v.z(), 8) + ")"; }

void check_ior(double n, const char* option) {
  if (!(n > 0.0) || !std::isfinite(n)) throw InputError({option, 0, std::to_string(n)}, "an index must be > 0");
}

// The Fresnel reflectances of a dielectric interface for the incidence cosine (JSON fields).
void add_fresnel(Json& j, double cos_i, double n_in, double n_out) {
  const FresnelResult f = fresnel_dielectric(cos_i, n_in, n_out);
  j["R_s"] = f.Rs;
  j["R_p"] = f.Rp;
  j["R"] = f.R;
  j["T"] = f.T;
}

struct ReflectOptions {
  CommonOptions common;
  std::string direction, view, normal = "0,0,1";
  double n_in = std::nan(""), n_out = std::nan("");
};

void run_reflect(const ReflectOptions& o) {
  if (o.direction.empty() == o.view.empty())
    throw InputError({"--direction", 0, ""},
                     "give exactly one of --direction (travel) and --view (towards the viewer)");
  Vec3 n = parse_unit_vector(o.normal, "normal");
  Json j;
  Vec3 r;
  double cos_i = 0.0;
  bool flipped = false;
  if (!o.direction.empty()) {
    const Vec3 d = parse_unit_vector(o.direction, "direction");
    if (d.dot(n) > 0.0) {
      n = -n;
      flipped = true;
    }
    cos_i = -d.dot(n);
    r = d - 2.0 * d.dot(n) * n;  // r = d - 2 (d . n) n
    j["direction"] = vec_json(d);
    j["convention"] = kDirectionConvention;
  } else {
    const Vec3 v = parse_unit_vector(o.view, "view");
    if (v.dot(n) < 0.0) {
      n = -n;
      flipped = true;
    }
    cos_i = v.dot(n);
    r = 2.0 * n.dot(v) * n - v;  // R = 2 (N . V) N - V
    j["view"] = vec_json(v);
    j["convention"] = kViewConvention;
  }
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  r.normalize();
  j["normal"] = vec_json(n);
  j["normal_flipped"] = flipped;
  j["reflected"] = vec_json(r);
  j["angle_of_incidence_deg"] = std::acos(cos_i) / kDeg;
  j["angle_of_reflection_deg"] = std::acos(cos_i) / kDeg;
  const bool fresnel = !std::isnan(o.n_in) || !std::isnan(o.n_out);
  if (fresnel) {
    check_ior(o.n_in, "--ior-in");
    check_ior(o.n_out, "--ior-out");
    add_fresnel(j, cos_i, o.n_in, o.n_out);
    j["ior_in"] = o.n_in;
    j["ior_out"] = o.n_out;
  }
  if (o.common.json) return print_json(j);
  std::cout << "reflected " << vec_text(r) << " at " << fmt(std::acos(cos_i) / kDeg, 8) << " deg from the normal "
            << vec_text(n) << (flipped ? " (normal turned to face the light)" : "") << "\n";
  if (fresnel)
    std::cout << "  Fresnel R = " << fmt(j["R"].get<double>(), 8) << ", T = " << fmt(j["T"].get<double>(), 8) << "\n";
  std::cout << "  " << j["convention"].get<std::string>() << "\n";
}

struct RefractOptions {
  CommonOptions common;
  double n_in = std::nan(""), n_out = std::nan(""), angle_deg = std::nan("");
  std::string direction, normal = "0,0,1";
};

// Snell's law in vector form (the library's refract, optics/optics.h, with wi = -d): for a unit
// d travelling towards the surface and the unit normal n facing it (c = -d . n > 0),
// eta = n_in / n_out and k = 1 - eta^2 (1 - c^2), t = eta d + (eta c - sqrt(k)) n, or total
// internal reflection when k < 0. Given an angle alone, the plane of incidence is x-z with the
// normal +z: d = (sin theta, 0, -cos theta).
void run_refract(const RefractOptions& o) {
  check_ior(o.n_in, "--ior-in");
  check_ior(o.n_out, "--ior-out");
  if (o.direction.empty() == std::isnan(o.angle_deg))
    throw InputError({"--direction", 0, ""}, "give exactly one of --direction (with --normal) and --angle-deg");
  Vec3 d, n = parse_unit_vector(o.normal, "normal");
  bool flipped = false;
  if (!o.direction.empty()) {
    d = parse_unit_vector(o.direction, "direction");
    if (d.dot(n) > 0.0) {
      n = -n;
      flipped = true;
    }
  } else {
    const double theta = check_angle(o.angle_deg);
    d = Vec3(std::sin(theta), 0.0, -std::cos(theta));
    n = Vec3(0.0, 0.0, 1.0);
  }
  const double cos_i = std::clamp(-d.dot(n), 0.0, 1.0);
  const Refraction t = refract(-d, n, o.n_in, o.n_out);
  const Vec3 r = (d - 2.0 * d.dot(n) * n).normalized();
  Json j;
  j["tir"] = t.total_internal_reflection;
  j["direction"] = vec_json(d);
  j["normal"] = vec_json(n);
  j["normal_flipped"] = flipped;
  j["reflected"] = vec_json(r);
  j["refracted"] = t.total_internal_reflection ? Json(nullptr) : vec_json(t.direction);
  j["angle_in_deg"] = std::acos(cos_i) / kDeg;
  if (!t.total_internal_reflection) j["angle_out_deg"] = std::acos(std::clamp(t.cos_t, 0.0, 1.0)) / kDeg;
  if (auto c = critical_angle(o.n_in, o.n_out)) j["critical_angle_deg"] = *c / kDeg;
  j["brewster_angle_deg"] = brewster_angle(o.n_in, o.n_out) / kDeg;
  j["ior_in"] = o.n_in;
  j["ior_out"] = o.n_out;
  add_fresnel(j, cos_i, o.n_in, o.n_out);
  j["convention"] = kDirectionConvention;
  if (o.common.json) return print_json(j);
  if (t.total_internal_reflection)
    std::cout << "total internal reflection (critical angle " << fmt(*critical_angle(o.n_in, o.n_out) / kDeg, 8)
              << " deg): reflected " << vec_text(r) << "\n";
  else
    std::cout << "refracted at " << fmt(j["angle_out_deg"].get<double>(), 10) << " deg: " << vec_text(t.direction)
              << "; reflected " << vec_text(r) << "\n";
  std::cout << "  Fresnel R = " << fmt(j["R"].get<double>(), 8) << ", T = " << fmt(j["T"].get<double>(), 8) << "\n";
}

}  // namespace

void register_optics(CLI::App& app) {
  auto* op = app.add_subcommand("optics", "Reflection and refraction as vectors, Fresnel reflectance");
  op->require_subcommand(1);
  auto fo = std::make_shared<FresnelOptions>();
  auto* fr = op->add_subcommand("fresnel", "Fresnel reflectance of a dielectric or conductor");
  fr->add_option("--ior", fo->ior, "n (dielectric) or n,k (conductor) of the far side");
  fr->add_option("--material", fo->material, "Au | Ag | Cu | Al (Rakic 1998) | BK7 | N-BK7 | fused-silica (Sellmeier)");
  fr->add_option("--wavelength-nm", fo->wavelength_nm, "Wavelength for --material [nm]")->capture_default_str();
  fr->add_option("--angle-deg", fo->angle_deg, "Angle of incidence [deg]")->required();
  fr->add_option("--outside-ior", fo->outside, "Index of the incident medium")->capture_default_str();
  add_json_flag(*fr, fo->common);
  fr->callback([fo] { run_fresnel(*fo); });
  auto ro = std::make_shared<RefractOptions>();
  auto* rf = op->add_subcommand(
      "refract",
      "Snell's law: the refracted direction (vector form) or total internal reflection, with Fresnel R and T");
  rf->add_option("--ior-in", ro->n_in, "Index of the medium the light comes from")->required();
  rf->add_option("--ior-out", ro->n_out, "Index of the medium it enters")->required();
  rf->add_option("--direction", ro->direction,
                 "x,y,z: the way the light travels, towards the surface (the vector form; any length)");
  rf->add_option("--normal", ro->normal, "x,y,z: the surface normal (turned to face the light)")->capture_default_str();
  rf->add_option("--angle-deg", ro->angle_deg,
                 "Angle of incidence [deg] instead of --direction (plane of incidence x-z, normal +z)");
  add_json_flag(*rf, ro->common);
  rf->callback([ro] { run_refract(*ro); });
  auto lo = std::make_shared<ReflectOptions>();
  auto* rl = op->add_subcommand("reflect", "The mirror direction: r = d - 2 (d . n) n, or R = 2 (N . V) N - V");
  rl->add_option("--direction", lo->direction, "x,y,z: the way the light travels, towards the surface (any length)");
  rl->add_option("--view", lo->view, "x,y,z: from the surface towards the viewer (the lecture's V; any length)");
  rl->add_option("--normal", lo->normal, "x,y,z: the surface normal (turned to face the light or the viewer)")
      ->capture_default_str();
  rl->add_option("--ior-in", lo->n_in, "Index of the medium the light comes from (with --ior-out: Fresnel R and T)");
  rl->add_option("--ior-out", lo->n_out, "Index of the medium beyond the surface");
  add_json_flag(*rl, lo->common);
  rl->callback([lo] { run_reflect(*lo); });
}

}  // namespace spectrad::cli
