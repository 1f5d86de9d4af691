#include "spectrad/color/cri.h"

#include <cmath>

#include "spectrad/color/cct.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad {
namespace {

struct CD {
  double c, d;
};
// CIE 13.3 eq. (7)
CD to_cd(const UV1960& p) { return {(4.0 - p.u - 10.0 * p.v) / p.v, (1.708 * p.v + 0.404 - 1.481 * p.u) / p.v}; }

struct UVW {
  double U, V, W;
};

}  // namespace

Spectrum cri_reference_illuminant(double cct) {
  if (cct < 5000.0) {
    // Tabulated on the test samples' 5 nm lattice, as CIE 13.3 computes it (the CCT is
    // found on the same 5 nm-summed locus, so a Planckian source is its own reference).
    const WavelengthGrid g = WavelengthGrid::regular(kVisibleMinNm, kVisibleMaxNm, 5.0);
    std::vector<double> v(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) v[i] = planck_radiance_per_nm(g[i], cct, constants::kC2Cie);
    return Spectrum(g, std::move(v), Extrapolation::Zero,
                    {"planckian:" + std::to_string(cct), "spectral radiance", "W m^-2 sr^-1 nm^-1",
                     "Planck's law, c2 = 1.4388e-2 m K, sampled at 5 nm"});
  }
  if (cct > 25000.0)
    throw InputError(
        {"cri", 0, "cct"},
        "CCT " + std::to_string(cct) + " K is above 25000 K, where CIE daylight (the CIE 13.3 reference) is undefined");
  return daylight_spectrum(cct, /*round_m=*/false);
}

CriResult colour_rendering_index(const Spectrum& test) {
  const Observer& obs = observer(ObserverId::Cie1931_2);
  CriResult r;
  // CIE 13.3 works with 5 nm data: every tristimulus value here is the CIE 5 nm summation,
  // 1 nm test sources included (mixing methods or intervals between test and reference would
  // itself cost up to 0.3 in Ra).
  const TristimulusOptions sum{TristimulusMethod::Cie15Sum, 5.0};
  const CctResult cct =
      cct_from_uv(to_uv1960(white_point(test, obs, sum)), CctMethod::Ohno2013, TristimulusMethod::Cie15Sum);
  r.cct_K = cct.cct_K;
  r.duv = cct.duv;
  r.daylight_reference = cct.cct_K >= 5000.0;
  const Spectrum ref = cri_reference_illuminant(cct.cct_K);

  const XYZ wk = white_point(test, obs, sum), wr = white_point(ref, obs, sum);
  const UV1960 uk = to_uv1960(wk), ur = to_uv1960(wr);
  r.dc = std::hypot(uk.u - ur.u, uk.v - ur.v);
  r.dc_ok = r.dc < 5.4e-3;
  const CD cdk = to_cd(uk), cdr = to_cd(ur);

  const auto& tcs = cie_test_colour_samples();
  double sum8 = 0.0;
  for (int i = 0; i < 14; ++i) {
    const XYZ xk = reflectance_xyz(tcs.at(i), test, obs, sum);
    const XYZ xr = reflectance_xyz(tcs.at(i), ref, obs, sum);
    const UV1960 pk = to_uv1960(xk), pr = to_uv1960(xr);
    // Adaptive (von Kries) shift of the sample under the test source, CIE 13.3 eq. (6).
    const CD ci = to_cd(pk);
    const double cc = cdr.c / cdk.c * ci.c, dd = cdr.d / cdk.d * ci.d;
    const double den = 16.518 + 1.481 * cc - dd;
    const UV1960 pka{(10.872 + 0.404 * cc - 4.0 * dd) / den, 5.520 / den};
    // Under adaptation the test source's own chromaticity maps onto the reference's.
    auto uvw = [&](const UV1960& p, double Y) {
      const double W = 25.0 * std::cbrt(Y) - 17.0;  // CIE 13.3 eq. (8)
      return UVW{13.0 * W * (p.u - ur.u), 13.0 * W * (p.v - ur.v), W};
    };
    const UVW a = uvw(pka, xk.Y), b = uvw(pr, xr.Y);
    const double dE = std::sqrt((a.U - b.U) * (a.U - b.U) + (a.V - b.V) * (a.V - b.V) + (a.W - b.W) * (a.W - b.W));
    r.R[i] = 100.0 - 4.6 * dE;  // CIE 13.3 eq. (10)
    if (i < 8) sum8 += r.R[i];
  }
  r.Ra = sum8 / 8.0;  // eq. (11)
  return r;
}

}  // namespace spectrad
