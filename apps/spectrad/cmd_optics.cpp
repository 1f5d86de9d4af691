// spectrad optics fresnel | refract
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

struct RefractOptions {
  CommonOptions common;
  double n_in = std::nan(""), n_out = std::nan(""), angle_deg = std::nan("");
};

void run_refract(const RefractOptions& o) {
  const double theta = check_angle(o.angle_deg);
  const SnellAngle s = snell(theta, o.n_in, o.n_out);
  Json j;
  j["tir"] = s.total_internal_reflection;
  if (!s.total_internal_reflection) j["angle_out_deg"] = s.theta_t_rad / kDeg;
  if (auto c = critical_angle(o.n_in, o.n_out)) j["critical_angle_deg"] = *c / kDeg;
  j["brewster_angle_deg"] = brewster_angle(o.n_in, o.n_out) / kDeg;
  if (o.common.json) return print_json(j);
  if (s.total_internal_reflection)
    std::cout << "total internal reflection (critical angle " << fmt(*critical_angle(o.n_in, o.n_out) / kDeg, 8)
              << " deg)\n";
  else
    std::cout << "refracted at " << fmt(s.theta_t_rad / kDeg, 10) << " deg\n";
}

}  // namespace

void register_optics(CLI::App& app) {
  auto* op = app.add_subcommand("optics", "Fresnel reflectance and Snell refraction");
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
  auto* rf = op->add_subcommand("refract", "Snell's law: refraction angle or total internal reflection");
  rf->add_option("--ior-in", ro->n_in, "Index of the incident medium")->required();
  rf->add_option("--ior-out", ro->n_out, "Index of the far medium")->required();
  rf->add_option("--angle-deg", ro->angle_deg, "Angle of incidence [deg]")->required();
  add_json_flag(*rf, ro->common);
  rf->callback([ro] { run_refract(*ro); });
}

}  // namespace spectrad::cli
