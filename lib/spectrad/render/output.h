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

#include "spectrad/color/color_space.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/io/exr.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::render {

/// The channel name of the Fichet et al. 2021 layout for an emissive, unpolarised
/// wavelength, e.g. 555.5 -> "S0.555,500000nm".
std::string spectral_channel_name(double nm);

/// A linear image read back from an EXR layer, as XYZ (render/compare.h's input).
struct LinearImage {
  int width = 0, height = 0;
  std::vector<XYZ> xyz;  ///< row-major, in the file's units
  std::string layer;     ///< the layer read ("" for unprefixed channels)
  bool rgb = false;      ///< RGB channels converted (else X, Y, Z read as they are)
  /// The white of the file's RGB primaries (its chromaticities, Rec. 709 / D65 when it has
  /// none), or D65 for XYZ layers: the default Lab white's chromaticity.
  Chromaticity white{0.3127, 0.3290};
};

/// The XYZ of layer `layer` of `exr` (read from `path`, for messages): channels
/// <layer>.X/.Y/.Z (X, Y, Z for layer ""), else <layer>.R/.G/.B through the file's
/// `chromaticities` (SMPTE RP 177; OpenEXR's default Rec. 709 primaries and D65 white when
/// absent). An empty `layer` picks the unprefixed channels, or the file's only XYZ or RGB
/// layer; InputError naming the layers found when that is ambiguous or none exists.
LinearImage linear_image(const io::ExrImage& exr, const std::string& layer, const std::string& path);

/// Two independent renders of one image (the same size): their mean, and per pixel the
/// covariance of that mean pooled over a (2 pool + 1)^2 window. Each pixel's (x1 - x2)(x1 - x2)^T / 4
/// is an unbiased one-degree-of-freedom estimate of the mean's covariance (Var((x1 + x2) / 2) =
/// Var(x) / 2 and E[(x1 - x2)(x1 - x2)^T] = 2 Var(x)); the window's mean has as many degrees of
/// freedom as pixels (the noise taken as varying slowly across it). replicate_map holds them + 1.
Image paired_image(const LinearImage& x1, const LinearImage& x2, int pool);

/// Builds the EXR image. `spectral` or `rgb` may be null (one model only); `cmp` null
/// leaves deltaE2000 out. `attributes` are added as string attributes.
io::ExrImage make_exr(const scene::Scene& scene, const Image* spectral, const Image* rgb, const Comparison* cmp,
                      const OcioPipeline& ocio, const std::map<std::string, std::string>& attributes,
                      double lambda_min = kVisibleMinNm, double lambda_max = kVisibleMaxNm);

}  // namespace spectrad::render
