#include "spectrad/radiometry/photometry.h"

#include <algorithm>
#include <cmath>

#include "spectrad/color/observer.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad {

QuantityUnits units_of(RadiometricQuantity q) {
  switch (q) {
    case RadiometricQuantity::Energy: return {"J", "J nm^-1", "lm s", "photons"};
    case RadiometricQuantity::Flux: return {"W", "W nm^-1", "lm", "photons s^-1"};
    case RadiometricQuantity::Irradiance: return {"W m^-2", "W m^-2 nm^-1", "lx", "photons s^-1 m^-2"};
    case RadiometricQuantity::Exitance: return {"W m^-2", "W m^-2 nm^-1", "lm m^-2", "photons s^-1 m^-2"};
    case RadiometricQuantity::Intensity: return {"W sr^-1", "W sr^-1 nm^-1", "cd", "photons s^-1 sr^-1"};
    case RadiometricQuantity::Radiance:
      return {"W m^-2 sr^-1", "W m^-2 sr^-1 nm^-1", "cd m^-2", "photons s^-1 m^-2 sr^-1"};
  }
  return {"", "", "", ""};
}

double km_reference_wavelength_vacuum_nm() { return constants::kSpeedOfLight / 540e12 * 1e9; }

double standard_air_refractive_index(double vacuum_nm) {
  // Edlen's formula for standard dry air (15 C, 101.325 kPa) with the coefficients of
  // K. P. Birch and M. J. Downs, Metrologia 30, 155-162 (1993), eq. (2);
  // sigma = vacuum wavenumber in 1/um.
  const double s2 = std::pow(1e3 / vacuum_nm, 2);
  return 1.0 + 1e-8 * (8342.54 + 2406147.0 / (130.0 - s2) + 15998.0 / (38.9 - s2));
}

double km_reference_wavelength_air_nm() {
  const double vac = km_reference_wavelength_vacuum_nm();
  return vac / standard_air_refractive_index(vac);
}

double km_for_v_peak() { return constants::kKm / observer(ObserverId::Cie1931_2).y(km_reference_wavelength_air_nm()); }

double radiometric_total(const Spectrum& s, double lo, double hi) {
  const double a = std::max(lo, s.domain_min()), b = std::min(hi, s.domain_max());
  if (!(b > a)) return 0.0;
  return integrate(s, a, b);
}

double photometric_total(const Spectrum& s) {
  // K_m times the integral of s y-bar over the CMF table: Y of the one tristimulus path,
  // integrated exactly (no CIE summation: a photometric total is not a colorimetric table).
  return TristimulusWeights::emission({&s}, observer(ObserverId::Cie1931_2), TristimulusMethod::Exact).apply(s).Y;
}

double photon_energy_J(double nm) { return constants::kPlanck * constants::kSpeedOfLight / (nm * 1e-9); }

double photon_total(const Spectrum& s, double lo, double hi) {
  const Spectrum per_photon = Spectrum::analytic([](double nm) { return 1.0 / photon_energy_J(nm); }, 1e-6, 1e12,
                                                 Extrapolation::Zero, {"1/(hc/lambda)", "", "J^-1", ""});
  const Spectrum* f[] = {&s, &per_photon};
  const double a = std::max(lo, s.domain_min()), b = std::min(hi, s.domain_max());
  if (!(b > a)) return 0.0;
  return integrate_product(f, a, b);
}

}  // namespace spectrad
