#include "spectrad/color/coordinates.h"

#include <cmath>
#include <limits>

#include "spectrad/numeric/constants.h"

namespace spectrad {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDelta = 6.0 / 29.0;  // CIE 15:2004 eq. 8.4: (24/116)

double lab_f(double t) {
  return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3.0 * kDelta * kDelta) + 4.0 / 29.0;
}
double lab_f_inv(double f) { return f > kDelta ? f * f * f : 3.0 * kDelta * kDelta * (f - 4.0 / 29.0); }
}  // namespace

xyY to_xyY(const XYZ& c) {
  const double s = c.X + c.Y + c.Z;
  if (s == 0.0) return {kNaN, kNaN, c.Y};
  return {c.X / s, c.Y / s, c.Y};
}

XYZ to_XYZ(const xyY& c) {
  if (c.y == 0.0) return {0.0, 0.0, 0.0};
  return {c.x * c.Y / c.y, c.Y, (1.0 - c.x - c.y) * c.Y / c.y};
}

UV1960 to_uv1960(const XYZ& c) {
  const double d = c.X + 15.0 * c.Y + 3.0 * c.Z;
  if (d == 0.0) return {kNaN, kNaN};
  return {4.0 * c.X / d, 6.0 * c.Y / d};
}
UV1960 to_uv1960(const xyY& c) {
  const double d = -2.0 * c.x + 12.0 * c.y + 3.0;
  return {4.0 * c.x / d, 6.0 * c.y / d};
}
UV1976 to_uv1976(const XYZ& c) {
  const double d = c.X + 15.0 * c.Y + 3.0 * c.Z;
  if (d == 0.0) return {kNaN, kNaN};
  return {4.0 * c.X / d, 9.0 * c.Y / d};
}
xyY uv1960_to_xy(const UV1960& uv, double Y) {
  const double d = 2.0 * uv.u - 8.0 * uv.v + 4.0;
  return {3.0 * uv.u / d, 2.0 * uv.v / d, Y};
}

Lab to_Lab(const XYZ& c, const XYZ& w) {
  const double fx = lab_f(c.X / w.X), fy = lab_f(c.Y / w.Y), fz = lab_f(c.Z / w.Z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

XYZ Lab_to_XYZ(const Lab& c, const XYZ& w) {
  const double fy = (c.L + 16.0) / 116.0;
  const double fx = fy + c.a / 500.0, fz = fy - c.b / 200.0;
  return {w.X * lab_f_inv(fx), w.Y * lab_f_inv(fy), w.Z * lab_f_inv(fz)};
}

Luv to_Luv(const XYZ& c, const XYZ& w) {
  const double L = 116.0 * lab_f(c.Y / w.Y) - 16.0;
  if (c.X + 15.0 * c.Y + 3.0 * c.Z == 0.0) return {L, 0.0, 0.0};  // black: u* = v* = 0 (L* = 0)
  const UV1976 p = to_uv1976(c), pw = to_uv1976(w);
  return {L, 13.0 * L * (p.u - pw.u), 13.0 * L * (p.v - pw.v)};
}

LCh to_LCh(const Lab& c) {
  double h = std::atan2(c.b, c.a) * 180.0 / constants::kPi;
  if (h < 0.0) h += 360.0;
  return {c.L, std::hypot(c.a, c.b), h};
}
Lab to_Lab(const LCh& c) {
  const double r = c.h * constants::kDegree;
  return {c.L, c.C * std::cos(r), c.C * std::sin(r)};
}

}  // namespace spectrad
