#include "spectrad/color/tristimulus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad {
namespace {

constexpr double kMinLo = 380.0, kMinHi = 780.0;  // CIE 15:2004 Sec. 7.1

// Integrals of (product of `spectra`) x {x-bar, y-bar, z-bar} over [lo, hi].
XYZ integrate_xyz(std::initializer_list<const Spectrum*> spectra, std::pair<double, double> range, const Observer& obs,
                  TristimulusOptions opt) {
  const auto [lo, hi] = range;
  opt.method = resolve_method(opt.method, spectra, obs);
  XYZ r;
  const Spectrum* cmf[3] = {&obs.x, &obs.y, &obs.z};
  double* out[3] = {&r.X, &r.Y, &r.Z};
  std::vector<const Spectrum*> f(spectra.begin(), spectra.end());
  f.push_back(nullptr);
  for (int c = 0; c < 3; ++c) {
    f.back() = cmf[c];
    if (opt.method == TristimulusMethod::Exact) {
      *out[c] = integrate_product(f, lo, hi);
    } else {
      *out[c] = sum_product_on_grid(f, WavelengthGrid::regular(lo, hi, obs.y.grid().step()));
    }
  }
  return r;
}

}  // namespace

TristimulusMethod resolve_method(TristimulusMethod m, std::initializer_list<const Spectrum*> spectra,
                                 const Observer& obs) {
  if (m != TristimulusMethod::Auto) return m;
  const double step = obs.y.grid().step(), origin = obs.y.grid().front();
  for (const Spectrum* s : spectra) {
    if (!s->is_tabulated()) {
      // Constants (the perfect diffuser) are exact under either rule; other analytic
      // spectra are integrated exactly.
      if (s->domain_min() == -std::numeric_limits<double>::infinity() &&
          s->domain_max() == std::numeric_limits<double>::infinity())
        continue;
      return TristimulusMethod::Exact;
    }
    for (double x : s->grid().nm()) {
      const double k = (x - origin) / step;
      if (std::abs(k - std::round(k)) > 1e-9) return TristimulusMethod::Exact;
    }
  }
  return TristimulusMethod::Cie15Sum;
}

const char* to_string(TristimulusMethod m) {
  switch (m) {
    case TristimulusMethod::Auto: return "auto";
    case TristimulusMethod::Exact: return "exact";
    case TristimulusMethod::Cie15Sum: return "cie15-sum";
  }
  return "?";
}

std::pair<double, double> tristimulus_range(std::initializer_list<const Spectrum*> spectra, const Observer& obs) {
  double lo = obs.min_nm(), hi = obs.max_nm();
  for (const Spectrum* s : spectra)
    if (s->extrapolation() == Extrapolation::Error) {
      lo = std::max(lo, s->domain_min());
      hi = std::min(hi, s->domain_max());
    }
  if (lo > kMinLo + 1e-9 || hi < kMinHi - 1e-9) {
    for (const Spectrum* s : spectra)
      if (s->extrapolation() == Extrapolation::Error &&
          (s->domain_min() > kMinLo + 1e-9 || s->domain_max() < kMinHi - 1e-9)) {
        std::ostringstream m;
        m << "spectrum '" << s->name() << "' covers " << s->domain_min() << "-" << s->domain_max()
          << " nm; colorimetry needs at least 380-780 nm (CIE 15:2004 Sec. 7.1)";
        throw InputError({s->info().source, 0, s->name()}, m.str());
      }
  }
  return {lo, hi};
}

XYZ emissive_xyz(const Spectrum& L, const Observer& obs, TristimulusOptions opt) {
  XYZ r = integrate_xyz({&L}, tristimulus_range({&L}, obs), obs, opt);
  return {r.X * constants::kKm, r.Y * constants::kKm, r.Z * constants::kKm};
}

XYZ emission_xyz_relative(const Spectrum& spd, const Observer& obs, double white_Y, TristimulusOptions opt) {
  XYZ r = integrate_xyz({&spd}, tristimulus_range({&spd}, obs), obs, opt);
  if (!(r.Y > 0.0)) throw InputError({spd.info().source, 0, spd.name()}, "emission has no luminance (Y <= 0)");
  const double k = white_Y / r.Y;
  return {r.X * k, white_Y, r.Z * k};
}

XYZ reflectance_xyz(const Spectrum& R, const Spectrum& S, const Observer& obs, TristimulusOptions opt) {
  // Sample and normalisation over the same range, so the perfect diffuser gives Y = 100.
  const auto range = tristimulus_range({&R, &S}, obs);
  const XYZ w = integrate_xyz({&S}, range, obs, opt);
  if (!(w.Y > 0.0)) throw InputError({S.info().source, 0, S.name()}, "illuminant has no luminance (Y <= 0)");
  const XYZ r = integrate_xyz({&S, &R}, range, obs, opt);
  const double k = 100.0 / w.Y;
  return {r.X * k, r.Y * k, r.Z * k};
}

XYZ white_point(const Spectrum& S, const Observer& obs, TristimulusOptions opt) {
  const auto range = tristimulus_range({&S}, obs);
  const XYZ w = integrate_xyz({&S}, range, obs, opt);
  if (!(w.Y > 0.0)) throw InputError({S.info().source, 0, S.name()}, "illuminant has no luminance (Y <= 0)");
  const double k = 100.0 / w.Y;
  return {w.X * k, 100.0, w.Z * k};
}

}  // namespace spectrad
