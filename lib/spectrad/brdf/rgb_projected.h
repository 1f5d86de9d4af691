#pragma once
// The RGB model of a measured BRDF (MERL, spectral tables): they have no parameters whose
// RGB-model values could replace them, so their RGB instance projects each evaluation.
// f(wi, wo, lambda) is evaluated on 10 nm bands over 360-830 nm and mapped to the working
// space's channels with the RGB model of reflectances (color/rgb_model.h): column j of the
// 3 x 47 projection is the RGB-model reflectance of the box spectrum of band j, so P f is
// the RGB model of f sampled piecewise constant. The instance is evaluated at the RGB
// model's channel set (SampledWavelengths::rgb()); its sampling and pdf are the measured
// model's own.
#include "spectrad/brdf/brdf.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"

namespace spectrad::brdf {

BrdfPtr make_rgb_projected(BrdfPtr spectral, RgbSpace space, ObserverId obs);

}  // namespace spectrad::brdf
