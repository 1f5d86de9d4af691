// spectrad optics fresnel | refract | reflect: the library's optics jobs (spectrad/api/optics_jobs.h)
// with their text output.
#include <iostream>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

double num(const Json& j, const char* key) { return j.at(key).get<double>(); }

std::string vec_text(const Json& v) {
  return "(" + fmt(v[0].get<double>(), 8) + ", " + fmt(v[1].get<double>(), 8) + ", " + fmt(v[2].get<double>(), 8) + ")";
}

void print_fresnel(const Json& j) {
  const bool conductor = j["ior"][1].get<double>() > 0.0;
  std::cout << "Fresnel, "
            << (j.contains("material")
                    ? j["material"].get<std::string>() + " at " + fmt(num(j, "wavelength_nm")) + " nm: "
                    : std::string())
            << "n = " << fmt(j["ior"][0].get<double>(), 8)
            << (conductor ? " + " + fmt(j["ior"][1].get<double>(), 8) + " i" : std::string()) << " (outside "
            << fmt(num(j, "outside_ior")) << "), " << fmt(num(j, "angle_deg")) << " deg:\n"
            << "  R_s = " << fmt(num(j, "R_s"), 8) << "  R_p = " << fmt(num(j, "R_p"), 8)
            << "  R = " << fmt(num(j, "R"), 8) << "  T = " << fmt(num(j, "T"), 8)
            << (j["tir"].get<bool>() ? "  (total internal reflection)" : "") << "\n";
  if (j.contains("R_schlick")) std::cout << "  Schlick: R = " << fmt(num(j, "R_schlick"), 8) << "\n";
}

void print_reflect(const Json& j) {
  std::cout << "reflected " << vec_text(j["reflected"]) << " at " << fmt(num(j, "angle_of_incidence_deg"), 8)
            << " deg from the normal " << vec_text(j["normal"])
            << (j["normal_flipped"].get<bool>() ? " (normal turned to face the light)" : "") << "\n";
  if (j.contains("R")) std::cout << "  Fresnel R = " << fmt(num(j, "R"), 8) << ", T = " << fmt(num(j, "T"), 8) << "\n";
  std::cout << "  " << j["convention"].get<std::string>() << "\n";
}

void print_refract(const Json& j) {
  if (j["tir"].get<bool>())
    std::cout << "total internal reflection (critical angle " << fmt(num(j, "critical_angle_deg"), 8)
              << " deg): reflected " << vec_text(j["reflected"]) << "\n";
  else
    std::cout << "refracted at " << fmt(num(j, "angle_out_deg"), 10) << " deg: " << vec_text(j["refracted"])
              << "; reflected " << vec_text(j["reflected"]) << "\n";
  std::cout << "  Fresnel R = " << fmt(num(j, "R"), 8) << ", T = " << fmt(num(j, "T"), 8) << "\n";
}

}  // namespace

void register_optics(CLI::App& app) {
  auto* op = app.add_subcommand("optics", "Reflection and refraction as vectors, Fresnel reflectance");
  op->require_subcommand(1);
  add_job_command(*op, api::job("optics fresnel"), print_fresnel);
  add_job_command(*op, api::job("optics refract"), print_refract);
  add_job_command(*op, api::job("optics reflect"), print_reflect);
}

}  // namespace spectrad::cli
