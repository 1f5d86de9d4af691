#include "spectrad/spectrum/analytic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad {

double planck_radiance_per_m(double wavelength_nm, double T, double c2) {
  if (std::isnan(wavelength_nm) || std::isnan(T)) return std::numeric_limits<double>::quiet_NaN();
  if (T <= 0.0 || wavelength_nm <= 0.0) return 0.0;
  const double lambda = wavelength_nm * 1e-9;  // m
  const double x = c2 / (lambda * T);
  if (x > 700.0) return 0.0;  // exp overflow; the true value is < 1e-280 of the peak
  const double l5 = lambda * lambda * lambda * lambda * lambda;
  return constants::kC1L / (l5 * std::expm1(x));
}
double planck_radiance_per_m(double wavelength_nm, double T) {
  return planck_radiance_per_m(wavelength_nm, T, constants::kC2);
}
double planck_radiance_per_nm(double wavelength_nm, double T, double c2) {
  return planck_radiance_per_m(wavelength_nm, T, c2) * 1e-9;  // per m -> per nm
}
double planck_radiance_per_nm(double wavelength_nm, double T) {
  return planck_radiance_per_nm(wavelength_nm, T, constants::kC2);
}

Spectrum blackbody_spectrum(double T, double c2) {
  if (!(T > 0.0) || !std::isfinite(T))
    throw InputError({"blackbody", 0, "temperature_K"}, "temperature must be finite and > 0 K");
  std::ostringstream n;
  n << "blackbody:" << T;
  return Spectrum::analytic(
      [T, c2](double nm) { return planck_radiance_per_nm(nm, T, c2); }, 1e-3, 1e9, Extrapolation::Zero,
      {n.str(), "spectral radiance", "W m^-2 sr^-1 nm^-1", "Planck's law, c2 = " + std::to_string(c2) + " m K"});
}
Spectrum blackbody_spectrum(double T) { return blackbody_spectrum(T, constants::kC2); }

Spectrum gaussian_spectrum(double mean, double sigma, double peak, SpectrumInfo info) {
  if (!(sigma > 0.0) || !std::isfinite(mean) || !std::isfinite(peak))
    throw InputError({"gaussian spectrum", 0, "sigma_nm"}, "sigma must be > 0, mean and peak finite");
  if (info.name.empty()) info.name = "gaussian";
  std::vector<double> knots;
  for (int k = -16; k <= 16; ++k) knots.push_back(mean + 0.5 * k * sigma);
  return Spectrum::analytic(
      [=](double nm) {
        const double z = (nm - mean) / sigma;
        return peak * std::exp(-0.5 * z * z);
      },
      0.0, std::numeric_limits<double>::infinity(), Extrapolation::Zero, std::move(info), std::move(knots));
}

Spectrum constant_spectrum(double value, SpectrumInfo info) {
  if (!std::isfinite(value)) throw InputError({"constant spectrum", 0, "value"}, "the value must be finite");
  if (info.name.empty()) info.name = "constant";
  return Spectrum::analytic([value](double) { return value; }, -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), Extrapolation::Zero, std::move(info));
}

Spectrum cie_illuminant_a_formula(const WavelengthGrid& grid) {
  // CIE 15:2004 eq. 3.1 keeps the 1931 constants: c2 = 1.435e-2 m K with T = 2848 K
  // (2856 K on the c2 = 1.4388e-2 scale); the ratio c2 / T is what matters.
  const double T = 2848.0, c2 = 1.435e-2;
  std::vector<double> v(grid.size());
  const double e560 = std::expm1(c2 / (T * 560e-9));
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double l = grid[i];
    v[i] = 100.0 * std::pow(560.0 / l, 5.0) * e560 / std::expm1(c2 / (T * l * 1e-9));
  }
  return Spectrum(grid, std::move(v), Extrapolation::Zero,
                  {"A(formula)", "relative spectral power", "1 (100 at 560 nm)", "CIE 15:2004 eq. 3.1"});
}

std::pair<double, double> daylight_chromaticity(double T) {
  if (!(T >= 4000.0 && T <= 25000.0)) {
    std::ostringstream m;
    m << "CIE daylight is defined for 4000 K <= CCT <= 25000 K; got " << T << " K";
    throw InputError({"daylight", 0, "cct"}, m.str());
  }
  const double t = 1.0 / T;
  double x;
  if (T <= 7000.0)
    x = -4.6070e9 * t * t * t + 2.9678e6 * t * t + 0.09911e3 * t + 0.244063;  // eq. 3.3
  else
    x = -2.0064e9 * t * t * t + 1.9018e6 * t * t + 0.24748e3 * t + 0.237040;  // eq. 3.4
  const double y = -3.000 * x * x + 2.870 * x - 0.275;                        // eq. 3.2
  return {x, y};
}

std::pair<double, double> daylight_m_factors(double x, double y) {
  const double d = 0.0241 + 0.2562 * x - 0.7341 * y;  // CIE 15:2004 eq. 3.6
  return {(-1.3515 - 1.7703 * x + 5.9114 * y) / d, (0.0300 - 31.4424 * x + 30.0717 * y) / d};
}

Spectrum daylight_spectrum(double T, bool round_m) {
  const auto [x, y] = daylight_chromaticity(T);
  auto [m1, m2] = daylight_m_factors(x, y);
  if (round_m) {
    m1 = std::round(m1 * 1000.0) / 1000.0;
    m2 = std::round(m2 * 1000.0) / 1000.0;
  }
  const auto& basis = daylight_basis();
  const WavelengthGrid& g = basis[0].grid();
  std::vector<double> v(g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    v[i] = basis[0].values()[i] + m1 * basis[1].values()[i] + m2 * basis[2].values()[i];
  std::ostringstream n;
  n << "D" << T << "K";
  return Spectrum(g, std::move(v), Extrapolation::Clamp,
                  {n.str(), "relative spectral power", "1 (S0 = 100 at 560 nm)",
                   "CIE 15:2004 eqs. 3.2-3.6, basis " + basis[0].info().source});
}

std::optional<Spectrum> lookup_table(const Spectrum& s, double lo_nm, double hi_nm, double rel_tol,
                                     std::size_t max_points) {
  if (s.is_tabulated() || !(hi_nm > lo_nm) || !(rel_tol > 0.0)) return std::nullopt;
  lo_nm = std::max(lo_nm, s.domain_min());
  hi_nm = std::min(hi_nm, s.domain_max());
  if (!(hi_nm > lo_nm)) return std::nullopt;
  // Linear interpolation's error scales as h^2: after a failed check the step shrinks by the
  // square root of the worst error over the tolerance (with a margin), then is checked again.
  double step = 1.0;
  for (int attempt = 0;; ++attempt) {
    const auto segments = static_cast<std::size_t>(std::ceil((hi_nm - lo_nm) / step - 1e-9));
    if (segments + 1 > max_points || attempt > 8) return std::nullopt;
    const double h = (hi_nm - lo_nm) / static_cast<double>(segments);
    std::vector<double> v(segments + 1);
    double peak = 0.0;
    for (std::size_t i = 0; i <= segments; ++i) {
      v[i] = s(lo_nm + h * static_cast<double>(i));
      if (!std::isfinite(v[i])) return std::nullopt;
      peak = std::max(peak, std::abs(v[i]));
    }
    double worst = 0.0;  // the largest error over its tolerance
    for (std::size_t i = 0; i < segments; ++i)
      for (const double t : {0.25, 0.5, 0.75}) {
        const double exact = s(lo_nm + h * (static_cast<double>(i) + t));
        if (!std::isfinite(exact)) return std::nullopt;
        const double interp = v[i] + t * (v[i + 1] - v[i]);
        const double tol = rel_tol * std::max(std::abs(exact), 1e-6 * peak);
        worst = std::max(worst, tol > 0.0 ? std::abs(interp - exact) / tol : (interp == exact ? 0.0 : 1e300));
      }
    if (!(worst <= 1.0)) {
      step = h * std::min(0.5, 0.95 / std::sqrt(std::min(worst, 1e12)));
      continue;
    }
    WavelengthGrid grid = WavelengthGrid::regular(lo_nm, hi_nm, h);
    if (grid.size() != v.size()) return std::nullopt;  // the grid's own rounding of the end
    return Spectrum(std::move(grid), std::move(v), s.extrapolation(), s.info());
  }
}

}  // namespace spectrad
