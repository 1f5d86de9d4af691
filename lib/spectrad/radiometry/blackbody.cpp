#include "spectrad/radiometry/blackbody.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "spectrad/color/cct.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad {
namespace {

using constants::kPi;

void check_temperature(double T) {
  if (!(T > 0.0) || !std::isfinite(T))
    throw InputError({"blackbody", 0, "temperature_K"}, "temperature must be finite and > 0 K");
}

// Fraction of blackbody exitance below wavelength lambda: F(x) with x = c2 / (lambda T).
// For x >= 0.5 the series in e^{-nx} converges fast; below, the Bernoulli-number
// expansion of integral_0^x t^3 / (e^t - 1) dt = sum B_n x^(n+3) / (n! (n+3)):
// F = 1 - (15/pi^4) x^3 (1/3 - x/8 + x^2/60 - x^4/5040 + x^6/272160 - x^8/13305600
//     + x^10/622702080), truncation < 1e-15 for x < 0.5.
double fraction_below(double x) {
  if (x <= 0.0) return 1.0;  // lambda = inf
  if (!std::isfinite(x)) return 0.0;
  const double c = 15.0 / std::pow(kPi, 4);
  if (x >= 0.5) {
    double s = 0.0;
    for (int n = 1; n <= 200; ++n) {
      const double dn = n;
      const double term =
          std::exp(-dn * x) / dn * (x * x * x + 3.0 * x * x / dn + 6.0 * x / (dn * dn) + 6.0 / (dn * dn * dn));
      s += term;
      if (term < 1e-18 * s) break;
    }
    return c * s;
  }
  const double x2 = x * x;
  return 1.0 - c * x * x2 *
                   (1.0 / 3.0 - x / 8.0 + x2 / 60.0 - x2 * x2 / 5040.0 + x2 * x2 * x2 / 272160.0 -
                    x2 * x2 * x2 * x2 / 13305600.0 + x2 * x2 * x2 * x2 * x2 / 622702080.0);
}

double x_of(double nm, double T) { return constants::kC2 / (nm * 1e-9 * T); }

}  // namespace

double stefan_boltzmann_constant() {
  const double k = constants::kBoltzmann, h = constants::kPlanck, c = constants::kSpeedOfLight;
  return 2.0 * std::pow(kPi, 5) * std::pow(k, 4) / (15.0 * h * h * h * c * c);
}

double wien_displacement_constant() {
  double x = 5.0;
  for (int i = 0; i < 50; ++i) {  // Newton on g(x) = x - 5 (1 - e^-x)
    const double g = x - 5.0 * (1.0 - std::exp(-x)), dg = 1.0 - 5.0 * std::exp(-x);
    const double dx = g / dg;
    x -= dx;
    if (std::abs(dx) < 1e-16) break;
  }
  return constants::kC2 / x;
}

double blackbody_exitance(double T) {
  check_temperature(T);
  return stefan_boltzmann_constant() * T * T * T * T;
}

double blackbody_peak_nm(double T) {
  check_temperature(T);
  return wien_displacement_constant() / T * 1e9;
}

double blackbody_band_exitance(double T, double lo, double hi) {
  check_temperature(T);
  if (!(lo >= 0.0) || !(hi >= lo)) throw InputError({"blackbody", 0, "band"}, "need 0 <= lo <= hi");
  const double Flo = lo == 0.0 ? 0.0 : fraction_below(x_of(lo, T));
  const double Fhi = std::isinf(hi) ? 1.0 : fraction_below(x_of(hi, T));
  return blackbody_exitance(T) * (Fhi - Flo);
}

BlackbodyIntegral blackbody_exitance_by_integration(double T, double lo, double hi) {
  check_temperature(T);
  BlackbodyIntegral r;
  const auto& rule = numeric::gauss_legendre(16);
  const int panels = 400;
  const double la = std::log(lo), lb = std::log(hi);
  numeric::CompensatedSum sum;
  for (int p = 0; p < panels; ++p) {
    const double a = std::exp(la + (lb - la) * p / panels), b = std::exp(la + (lb - la) * (p + 1) / panels);
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const double nm = 0.5 * (a + b) + 0.5 * (b - a) * rule.nodes[k];
      sum.add(0.5 * (b - a) * rule.weights[k] * kPi * planck_radiance_per_nm(nm, T));
    }
  }
  r.in_band = sum.value();
  r.tail_below = blackbody_band_exitance(T, 0.0, lo);
  r.tail_above = blackbody_band_exitance(T, hi, std::numeric_limits<double>::infinity());
  return r;
}

double blackbody_luminous_efficacy(double T) {
  check_temperature(T);
  const Observer& o = observer(ObserverId::Cie1931_2);
  const Spectrum L = blackbody_spectrum(T);
  const Spectrum* f[] = {&L, &o.y};
  return constants::kKm * kPi * integrate_product(f, o.min_nm(), o.max_nm()) / blackbody_exitance(T);
}

xyY blackbody_chromaticity(double T) {
  check_temperature(T);
  return uv1960_to_xy(planckian_uv(T));
}

}  // namespace spectrad
