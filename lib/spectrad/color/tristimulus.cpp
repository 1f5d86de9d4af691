#include "spectrad/color/tristimulus.h"

namespace spectrad {

XYZ emissive_xyz(const Spectrum& L, const Observer& obs, TristimulusOptions opt) {
  return TristimulusWeights::emission({&L}, obs, opt.method, opt.interval_nm, opt.bandpass).apply(L);
}

XYZ emission_xyz_relative(const Spectrum& spd, const Observer& obs, double white_Y, TristimulusOptions opt) {
  const XYZ r = emissive_xyz(spd, obs, opt);
  if (!(r.Y > 0.0)) throw InputError({spd.info().source, 0, spd.name()}, "emission has no luminance (Y <= 0)");
  const double k = white_Y / r.Y;
  return {r.X * k, white_Y, r.Z * k};
}

XYZ reflectance_xyz(const Spectrum& R, const Spectrum& S, const Observer& obs, TristimulusOptions opt) {
  // Sample and normalisation by the same weights, so the perfect diffuser gives Y = 100.
  return TristimulusWeights::reflectance(S, {&R}, obs, opt.method, opt.interval_nm, opt.bandpass).apply(R);
}

XYZ white_point(const Spectrum& S, const Observer& obs, TristimulusOptions opt) {
  // The ASTM weights of any grid sum to the 1 nm sum of S times the CMFs (the Lagrange
  // coefficients sum to 1, the range's outside is added to its ends): the white is that sum.
  if (opt.method == TristimulusMethod::AstmE308) opt = {TristimulusMethod::Cie15Sum, 1.0};
  return TristimulusWeights::reflectance(S, {}, obs, opt.method, opt.interval_nm).white();
}

}  // namespace spectrad
