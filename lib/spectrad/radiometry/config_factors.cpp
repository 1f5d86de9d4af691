#include "spectrad/radiometry/config_factors.h"

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"

namespace spectrad::config_factors {
namespace {
using constants::kPi;

void positive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError({"configuration factor", 0, field}, "must be finite and > 0");
}
}  // namespace

double coaxial_disks(double r1, double r2, double h) {
  positive(r1, "r1");
  positive(r2, "r2");
  positive(h, "h");
  const double R1 = r1 / h, R2 = r2 / h;
  const double X = 1.0 + (1.0 + R2 * R2) / (R1 * R1);
  const double q = 4.0 * (R2 / R1) * (R2 / R1);
  // X - sqrt(X^2 - q) cancels when q << X^2 (far apart): the conjugate form q / (X + sqrt(.)).
  return 0.5 * q / (X + std::sqrt(X * X - q));
}

double opposed_rectangles(double a, double b, double c) {
  positive(a, "a");
  positive(b, "b");
  positive(c, "c");
  const double X = a / c, Y = b / c;
  // Far apart the bracket cancels to O(X^2 Y^2): there, its series, from expanding
  // c^2 / (pi r^4) in rho^2 / c^2 over the two rectangles (E[dx^2] = a^2 / 6, E[dx^4] = a^4 / 15
  // for the difference of two uniform points): F = (X Y / pi)(1 - (X^2 + Y^2) / 3
  // + (X^4 + Y^4) / 5 + X^2 Y^2 / 6 + O(X^6)).
  if (std::max(X, Y) < 1e-2) {
    const double X2 = X * X, Y2 = Y * Y;
    return X * Y / kPi * (1.0 - (X2 + Y2) / 3.0 + (X2 * X2 + Y2 * Y2) / 5.0 + X2 * Y2 / 6.0);
  }
  // The bracket's terms cancel to O(X^3 Y^2) where a side is short: in long double (3 more
  // digits), which keeps F to ~1e-11 relative down to the series' range (tested against a
  // 40-digit evaluation).
  using LD = long double;
  const LD x = X, y = Y, sx = std::sqrt(1.0L + x * x), sy = std::sqrt(1.0L + y * y);
  const LD bracket = 0.5L * std::log((1.0L + x * x) * (1.0L + y * y) / (1.0L + x * x + y * y)) +
                     x * sy * std::atan(x / sy) + y * sx * std::atan(y / sx) - x * std::atan(x) - y * std::atan(y);
  return static_cast<double>(2.0L / (static_cast<LD>(kPi) * x * y) * bracket);
}

double perpendicular_rectangles(double l, double w, double h) {
  positive(l, "l");
  positive(w, "w");
  positive(h, "h");
  const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, s = std::sqrt(H2 + W2);
  const double log_term = std::log((1.0 + W2) * (1.0 + H2) / (1.0 + W2 + H2)) +
                          W2 * std::log(W2 * (1.0 + W2 + H2) / ((1.0 + W2) * (W2 + H2))) +
                          H2 * std::log(H2 * (1.0 + H2 + W2) / ((1.0 + H2) * (H2 + W2)));
  return (W * std::atan(1.0 / W) + H * std::atan(1.0 / H) - s * std::atan(1.0 / s) + 0.25 * log_term) / (kPi * W);
}

double sphere_to_coaxial_disk(double h, double r) {
  positive(h, "h");
  positive(r, "r");
  const double t = r / h;
  // 1 - 1/sqrt(1 + t^2) = t^2 / (sqrt(1 + t^2) (1 + sqrt(1 + t^2))), without cancellation.
  const double s = std::sqrt(1.0 + t * t);
  return 0.5 * t * t / (s * (1.0 + s));
}

}  // namespace spectrad::config_factors
