#include "spectrad/color/rgb_model.h"

#include <Eigen/LU>

#include "spectrad/color/color_space.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad {
namespace {
Eigen::Vector3d v3(const XYZ& c) { return {c.X, c.Y, c.Z}; }
}  // namespace

Spectrum rgb_model_reference_white(RgbSpace space) {
  if (space == RgbSpace::AcesCg) {
    // The ACES white is the chromaticity of CIE daylight at 6000 K nominal (SMPTE ST 2065-1).
    Spectrum d = daylight_spectrum(6000.0 * constants::kC2Cie / constants::kC2Daylight1967, true);
    SpectrumInfo i = d.info();
    i.name = "D60";
    return d.with_info(i);
  }
  return resolve_spectrum("D65");
}

Eigen::Vector3d rgb_model_reflectance(const Spectrum& R, RgbSpace space, ObserverId id) {
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(space).inverse();
  // Reflectance and white by the same weights, so a constant R = k gives exactly k.
  const TristimulusWeights w = TristimulusWeights::reflectance(rgb_model_reference_white(space), {&R}, observer(id));
  return (Ninv * v3(w.apply(R))).cwiseQuotient(Ninv * v3(w.white()));
}

Eigen::Vector3d rgb_model_light(const Spectrum& L, RgbSpace space, ObserverId id) {
  return rgb_to_native_xyz_matrix(space).inverse() * v3(white_point(L, observer(id))) / 100.0;
}

std::string rgb_model_definition(RgbSpace space) {
  return std::string("RGB model in ") + to_string(space) +
         ": reflectance = linear RGB of the reflectance under the space's reference white (" +
         rgb_model_reference_white(space).name() +
         "), normalised so the perfect diffuser is (1,1,1); light = linear RGB of its emission "
         "(Y = 1); reflected = channel-wise product. Native RGB<->XYZ matrix, no chromatic "
         "adaptation. Delta E 2000 in CIELAB relative to the illuminant's own white.";
}

}  // namespace spectrad
