#pragma once
// The RGB model's side of scene parameters.
//
// In the RGB model the transport code runs on three pseudo-wavelengths 0, 1, 2 (the R, G
// and B channels of the working space): a parameter's RGB value becomes a "spectrum" that
// is constant per channel (channel_spectrum), so one BRDF implementation serves both
// models. Measured BRDFs (MERL, spectral tables) have no parameters to project; their RGB
// model (make_rgb_projected) projects each evaluation f(wi, wo, lambda) with the RGB model
// of reflectances (render/diverge.h), evaluated on 10 nm bands over 360-830 nm.
#include <Eigen/Core>

#include "spectrad/brdf/brdf.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"

namespace spectrad::scene {

/// The three channel wavelengths of the RGB model.
const brdf::Wavelengths& rgb_channels();
/// f(x) = rgb[x] at x = 0, 1, 2 (nearest channel between them).
Spectrum channel_spectrum(const Eigen::Vector3d& rgb);
/// The RGB model of a spectral BRDF, evaluated at rgb_channels().
brdf::BrdfPtr make_rgb_projected(brdf::BrdfPtr spectral, RgbSpace space, ObserverId obs);

}  // namespace spectrad::scene
