#pragma once
// The 3-sample (RGB) model of computer graphics, defined exactly (docs/conventions.md,
// "The RGB model"; ../design.md Sec. 2).
//
// In working space W with native matrix N (linear RGB -> XYZ in W's own white, SMPTE RP 177)
// and spectral reference white S_W (D65 for the D65 spaces, CIE daylight at the ACES white's
// 6000 K nominal for ACEScg):
//   reflectance  rho = (N^-1 XYZ(R under S_W)) / (N^-1 XYZ(perfect diffuser under S_W))
//                (channel-wise; so R = 1 gives rho = (1, 1, 1) exactly)
//   light        e   = N^-1 XYZ(S) / Y(S)
//   reflected    c   = rho (x) e  (channel-wise product), XYZ_rgb = N c.
// N is the space's native matrix, without chromatic adaptation, so no white balancing
// enters either side. An index of refraction's RGB-model value is taken like a
// reflectance's (a constant index stays that constant in every channel).
#include <string>

#include <Eigen/Core>

#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

/// The spectral reference white S_W of a working space (D65, or D60 for ACEScg).
Spectrum rgb_model_reference_white(RgbSpace space);

/// A reflectance's rho and a light's e (its emission normalised to Y = 1), in `space`.
Eigen::Vector3d rgb_model_reflectance(const Spectrum& reflectance, RgbSpace space,
                                      ObserverId obs = ObserverId::Cie1931_2);
Eigen::Vector3d rgb_model_light(const Spectrum& emission, RgbSpace space, ObserverId obs = ObserverId::Cie1931_2);

/// The definition above in one paragraph, for reports.
std::string rgb_model_definition(RgbSpace space);

}  // namespace spectrad
