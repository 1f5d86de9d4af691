#pragma once
// Complex refractive indices of metals from the Lorentz-Drude model of Rakic et al. 1998
// (spectra/metals_rakic1998.csv, embedded at build time):
//
//   eps(w) = 1 - f0 wp^2 / (w (w - i G0)) + sum_j fj wp^2 / (wj^2 - w^2 + i w Gj)   (Rakic),
//   hbar w = h c / lambda [eV],   n + i k = sqrt(eps),  k >= 0
//
// (Rakic 1998 eqs. 2-3, written there for exp(+i w t) fields where absorption gives
// Im eps < 0; spectrad returns the complex conjugate, the n + i k, k >= 0 convention.)
#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct LorentzDrudeMetal {
  struct Oscillator {
    double f = 0.0, gamma_eV = 0.0, omega_eV = 0.0;  ///< term 0 is the Drude term (omega = 0)
  };
  std::string name;
  double omega_p_eV = 0.0;
  std::vector<Oscillator> terms;
  double min_nm = 0.0, max_nm = 0.0;

  /// Relative permittivity at a vacuum wavelength [nm]; InputError outside [min_nm, max_nm].
  std::complex<double> permittivity(double wavelength_nm) const;
  /// n + i k.
  std::complex<double> index(double wavelength_nm) const;
  /// n and k tabulated on `grid` as spectra (for spectral Fresnel); Extrapolation::Error.
  std::pair<Spectrum, Spectrum> index_spectra(const WavelengthGrid& grid) const;
  /// n and k every 5 nm over the whole fitted range (nodes on the multiples of 5 nm inside
  /// [min_nm, max_nm]), Extrapolation::Error: what a material's "metal" means. A wavelength
  /// outside the fit is refused, naming the range, never held at an end value.
  std::pair<Spectrum, Spectrum> index_spectra() const;
};

/// Photon energy [eV] of a vacuum wavelength [nm]: h c / (e lambda).
double photon_energy_eV(double wavelength_nm);

const std::vector<LorentzDrudeMetal>& metal_catalogue();
/// "Au", "Ag", "Cu", "Al"; InputError otherwise.
const LorentzDrudeMetal& metal(std::string_view name);
bool is_metal(std::string_view name);

/// A metal's reflectance at normal incidence from air, ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2)
/// (Born & Wolf, Principles of Optics, Sec. 14.2), tabulated at 1 nm over the part of
/// 360-830 nm the model covers: what "Au" means where a spectrum is expected (a named metal
/// works wherever a spectrum does: the CLI, scenes' colour parameters, shade).
Spectrum metal_reflectance_spectrum(const LorentzDrudeMetal& m);

/// A spectrum by name wherever one is expected: a catalogue metal as its normal-incidence
/// reflectance (metal_reflectance_spectrum), else the catalogue's name or a file
/// (spectrum/catalog.h resolve_spectrum, `field` naming where it was given, `files` the
/// extrapolation of spectra read from files). The one such lookup: the command line, Python
/// and the scene reader call it.
Spectrum spectrum_or_metal(const std::string& name, const std::string& field = "spectrum",
                           Extrapolation files = Extrapolation::Error);

std::vector<LorentzDrudeMetal> parse_metal_catalogue(std::string_view text, const std::string& source);

}  // namespace spectrad
