#include "spectrad/color/delta_e.h"

#include <algorithm>
#include <cmath>

#include "spectrad/numeric/constants.h"

namespace spectrad {
namespace {

/// Whether |h2' - h1'| <= 180 (Sharma et al. 2005 eqs. 10 and 14), from the hue difference
/// d = h2' - h1' [deg] and the cross product a1' b2 - a2' b1 = C1' C2' sin(h2' - h1'). The angles
/// decide, except within 1e-9 deg of the tie |d| = 180, where their rounding (about 6e-14 deg)
/// would: there the cross product's sign does (d near +180: within iff sin d >= 0; near -180:
/// iff sin d <= 0), and its zero, the exact antipodes of Sharma's pair 13 (a1' = -a2',
/// b1 = -b2), is the tie, on the <= side. The vectorised kernel decides alike
/// (color/detail/color_kernels_impl.h).
bool hues_within_180(double d, double cross) {
  if (std::abs(std::abs(d) - 180.0) >= 1e-9) return std::abs(d) <= 180.0;
  return d >= 0.0 ? cross >= 0.0 : cross <= 0.0;
}

}  // namespace

double delta_e_76(const Lab& a, const Lab& b) {
  const double dL = a.L - b.L, da = a.a - b.a, db = a.b - b.b;
  return std::sqrt(dL * dL + da * da + db * db);
}

double delta_e_94(const Lab& r, const Lab& s, DeltaE94Params p) {
  const double C1 = std::hypot(r.a, r.b), C2 = std::hypot(s.a, s.b);
  const double dL = r.L - s.L, dC = C1 - C2;
  const double da = r.a - s.a, db = r.b - s.b;
  const double dH2 = std::max(0.0, da * da + db * db - dC * dC);  // CIE 116 eq. 3
  const double SL = 1.0, SC = 1.0 + p.K1 * C1, SH = 1.0 + p.K2 * C1;
  const double tL = dL / (p.kL * SL), tC = dC / (p.kC * SC);
  return std::sqrt(tL * tL + tC * tC + dH2 / ((p.kH * SH) * (p.kH * SH)));
}

double delta_e_2000(const Lab& c1, const Lab& c2, DeltaE2000Params p) {
  // Sharma et al. 2005, eqs. (2)-(22). Written for speed without changing the formula (the
  // batch path, color/batch.h): x^7 by multiplication, 25^7 exactly, sqrt(a^2 + b^2) for
  // hypot (CIELAB values are far from overflow), and T's four cosines of multiples of the mean
  // hue from one sine and cosine by the multiple-angle identities.
  constexpr double k25_7 = 6103515625.0;  // 25^7
  const auto pow7 = [](double x) {
    const double x2 = x * x, x4 = x2 * x2;
    return x4 * x2 * x;
  };
  const double C1ab = std::sqrt(c1.a * c1.a + c1.b * c1.b), C2ab = std::sqrt(c2.a * c2.a + c2.b * c2.b);
  const double Cbar = 0.5 * (C1ab + C2ab);
  const double Cbar7 = pow7(Cbar);
  const double G = 0.5 * (1.0 - std::sqrt(Cbar7 / (Cbar7 + k25_7)));
  const double a1 = (1.0 + G) * c1.a, a2 = (1.0 + G) * c2.a;
  const double C1 = std::sqrt(a1 * a1 + c1.b * c1.b), C2 = std::sqrt(a2 * a2 + c2.b * c2.b);
  auto hue = [](double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    double h = std::atan2(b, a) / constants::kDegree;
    return h < 0.0 ? h + 360.0 : h;
  };
  const double h1 = hue(c1.b, a1), h2 = hue(c2.b, a2);

  const double dL = c2.L - c1.L, dC = C2 - C1;
  const bool within = hues_within_180(h2 - h1, a1 * c2.b - a2 * c1.b);
  double dh = 0.0;
  if (C1 * C2 != 0.0) {
    dh = h2 - h1;
    if (!within) dh += dh > 0.0 ? -360.0 : 360.0;
  }
  const double dH = 2.0 * std::sqrt(C1 * C2) * std::sin(0.5 * dh * constants::kDegree);

  const double Lbar = 0.5 * (c1.L + c2.L), Cb = 0.5 * (C1 + C2);
  double hbar = h1 + h2;
  if (C1 * C2 != 0.0) {
    if (within)
      hbar *= 0.5;
    else if (h1 + h2 < 360.0)
      hbar = 0.5 * (h1 + h2 + 360.0);
    else
      hbar = 0.5 * (h1 + h2 - 360.0);
  }
  // T = 1 - 0.17 cos(h - 30) + 0.24 cos(2h) + 0.32 cos(3h + 6) - 0.20 cos(4h - 63), h in degrees.
  const double c = std::cos(hbar * constants::kDegree), s = std::sin(hbar * constants::kDegree);
  const double c2h = 2.0 * c * c - 1.0, s2h = 2.0 * s * c;
  const double c3h = c * (4.0 * c * c - 3.0), s3h = s * (3.0 - 4.0 * s * s);
  const double c4h = 2.0 * c2h * c2h - 1.0, s4h = 2.0 * s2h * c2h;
  static const double cos30 = std::cos(30.0 * constants::kDegree), sin30 = std::sin(30.0 * constants::kDegree);
  static const double cos6 = std::cos(6.0 * constants::kDegree), sin6 = std::sin(6.0 * constants::kDegree);
  static const double cos63 = std::cos(63.0 * constants::kDegree), sin63 = std::sin(63.0 * constants::kDegree);
  const double T = 1.0 - 0.17 * (c * cos30 + s * sin30) + 0.24 * c2h + 0.32 * (c3h * cos6 - s3h * sin6) -
                   0.20 * (c4h * cos63 + s4h * sin63);
  const double dtheta = 30.0 * std::exp(-((hbar - 275.0) / 25.0) * ((hbar - 275.0) / 25.0));
  const double Cb7 = pow7(Cb);
  const double RC = 2.0 * std::sqrt(Cb7 / (Cb7 + k25_7));
  const double L50 = (Lbar - 50.0) * (Lbar - 50.0);
  const double SL = 1.0 + 0.015 * L50 / std::sqrt(20.0 + L50);
  const double SC = 1.0 + 0.045 * Cb, SH = 1.0 + 0.015 * Cb * T;
  const double RT = -std::sin(2.0 * dtheta * constants::kDegree) * RC;
  const double tL = dL / (p.kL * SL), tC = dC / (p.kC * SC), tH = dH / (p.kH * SH);
  return std::sqrt(tL * tL + tC * tC + tH * tH + RT * tC * tH);
}

}  // namespace spectrad
