#pragma once
// spectrad radiometry photons (Python: radiometry_photons, photon_energy, photons): the energy of
// a photon, E = h c / lambda (h, c exact since the SI of 2019), and photon rates: a power P at one
// wavelength carries P / E photons/s; a spectral power Phi_lambda [W/nm] carries
// integral Phi_lambda lambda / (h c) d lambda photons/s (radiometry/photometry.h photon_total).
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"

namespace spectrad::api {

struct PhotonsRequest {
  std::optional<double> wavelength_nm;  ///< a vacuum wavelength [nm] (> 0) ...
  std::optional<std::string> spectrum;  ///< ... or a spectrum (name or file) as W/nm: exactly one
  std::optional<double> power_W;        ///< a power [W] at the wavelength, or the total a relative SPD is scaled to
  std::optional<std::vector<double>> range_nm;  ///< lo, hi [nm]: the band (default: the spectrum's domain)
  double step_nm = 5.0;                         ///< the per-nm table's step for an analytic spectrum [nm]
};

/// One row of a spectrum's per-nm table.
struct PhotonsPerNm {
  double wavelength_nm, W_per_nm, photons_per_s_per_nm;
};

struct PhotonsReport {
  // At one wavelength:
  std::optional<double> wavelength_nm, frequency_THz, photon_energy_J, photon_energy_eV;
  // Of a spectrum:
  std::string spectrum, units;
  double lo_nm = 0.0, hi_nm = 0.0;
  std::vector<PhotonsPerNm> per_nm;
  // Both (a spectrum always has them; a wavelength with a power):
  std::optional<double> power_W, photons_per_s, micromol_photons_per_s, mean_photon_energy_eV;
};

PhotonsReport photons(const PhotonsRequest& r);
Report to_json(const PhotonsReport& r);

/// E = h c / lambda [J] of a checked vacuum wavelength [nm] (the job's rule for wavelength_nm:
/// finite, > 0): Python's vectorised photon_energy.
double photon_energy_J_checked(double wavelength_nm);

}  // namespace spectrad::api
