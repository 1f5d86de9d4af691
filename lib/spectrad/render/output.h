#pragma once
// The renderer's EXR image: layers and attributes.
//
// Layers (float32): spectral.R/G/B - the spectral render's XYZ converted to the working
// space through OCIO (the config's reference XYZ -> the working space's colour space);
// rgb.R/G/B - the RGB model's channels as rendered; XYZ.X/Y/Z - the spectral render's XYZ;
// rgbXYZ.X/Y/Z - the RGB render's XYZ (N c); deltaE2000 - per pixel; deltaE2000Noise - the
// RMS Delta E2000 of the difference's noise; significance - the z-score of Hotelling's test
// that the models agree (render/compare.h); spp.spectral, spp.rgb - each pixel's camera
// samples per model (they differ per pixel when adaptive). Absent models leave
// their layers out. With spectral channels, also S0.<lambda>nm (Fichet, Pacanowski &
// Wilkie 2021, JCGT 10(3): "S0." then the wavelength with a comma as the decimal
// separator, then "nm"), the mean spectral radiance per bin at the bin centre, with the
// layout's attributes spectralLayoutVersion = "1.0" and emissiveUnits = "W.m^-2.sr^-1"
// (the values are per nm: spectrad.spectralUnits says so).
// Units: radiance layers are absolute (Y in cd m^-2).
#include <map>
#include <string>

#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/io/exr.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"

namespace spectrad::render {

/// The channel name of the Fichet et al. 2021 layout for an emissive, unpolarised
/// wavelength, e.g. 555.5 -> "S0.555,500000nm".
std::string spectral_channel_name(double nm);

/// Builds the EXR image. `spectral` or `rgb` may be null (one model only); `cmp` null
/// leaves deltaE2000 out. `attributes` are added as string attributes.
io::ExrImage make_exr(const scene::Scene& scene, const Image* spectral, const Image* rgb, const Comparison* cmp,
                      const OcioPipeline& ocio, const std::map<std::string, std::string>& attributes,
                      double lambda_min = 360.0, double lambda_max = 830.0);

}  // namespace spectrad::render
