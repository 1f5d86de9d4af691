// spectrad radiometry solid-angle | irradiance | flux | blackbody | photons: the library's radiometry
// jobs (spectrad/api/) with their text output
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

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

// The irradiance job's text output (spectrad/api/flux_jobs.h).
void print_irradiance(const Json& j) {
  std::cout << j["source"].get<std::string>() << ": E = " << fmt(j["irradiance_W_m2"].get<double>(), 10) << " W/m^2\n";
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

// The flux job's text output (spectrad/api/flux_jobs.h).
void print_flux(const Json& j) {
  const auto num = [](const Json& o, const char* k) { return o.at(k).get<double>(); };
  const Json& d = j["detector"];
  std::cout << j["source"]["kind"].get<std::string>() << " source onto a " << d["kind"].get<std::string>()
            << " detector (" << fmt(num(d, "area_m2"), 8) << " m^2): " << j["method"].get<std::string>() << "\n  "
            << j["formula"].get<std::string>() << "\n"
            << "  G = " << fmt(num(j, "geometric_factor"), 12) << " " << j["geometric_factor_unit"].get<std::string>()
            << " +- " << fmt(num(j, "geometric_factor_error"), 2) << "\n  flux = " << fmt(num(j, "flux_W"), 10)
            << " W +- " << fmt(num(j, "error_estimate_W"), 2) << " W";
  if (j.contains("flux_lm")) std::cout << " (" << fmt(num(j, "flux_lm"), 8) << " lm)";
  std::cout << "\n";
  if (j.contains("fraction_of_source"))
    std::cout << "  of the " << fmt(num(j, "source_flux_W"), 8)
              << " W the source emits: " << fmt(num(j, "fraction_of_source"), 8) << "\n";
  if (j.contains("checks"))
    for (const auto& c : j["checks"])
      std::cout << "  check " << c["method"].get<std::string>() << ": " << fmt(num(c, "flux_W"), 12) << " W +- "
                << fmt(num(c, "error_estimate_W"), 2) << (c["agrees"].get<bool>() ? " (agrees)" : " (DISAGREES)")
                << "\n";
  if (j.contains("reflected"))
    std::cout << "  reflected by " << j["reflected"]["brdf"].get<std::string>() << ": "
              << fmt(num(j["reflected"], "flux_W"), 10) << " W +- " << fmt(num(j["reflected"], "error_estimate_W"), 2)
              << " W\n";
}

}  // namespace

void register_radiometry(CLI::App& app) {
  auto* r = app.add_subcommand(
      "radiometry", "Solid angles, closed-form irradiance, flux onto detectors, blackbody radiation, photons");
  r->require_subcommand(1);

  add_job_command(*r, api::job("radiometry solid-angle"), print_solid_angle);

  add_job_command(*r, api::job("radiometry irradiance"), print_irradiance);
  add_job_command(*r, api::job("radiometry flux"), print_flux);

  add_job_command(*r, api::job("radiometry blackbody"), print_blackbody);

  add_job_command(*r, api::job("radiometry photons"), print_photons);
}

}  // namespace spectrad::cli
