#pragma once
// spectrad spectrum show | diverge (Python: spectrum_show, diverge): spectra's values with their
// quantity, unit, sampling and provenance; and the RGB (3-sample) model against the spectral
// truth for reflectances under illuminants (color/diverge.h: CIEDE2000 per pair, by illuminant
// and overall).
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/color/adaptation.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/texture/texture.h"

namespace spectrad::api {

struct SpectrumShowRequest {
  std::vector<std::string> spectra;             ///< names or files (a metal's name: its reflectance)
  std::optional<std::vector<double>> range_nm;  ///< lo, hi (default: each table's own; analytic: 360-830 nm)
  double step_nm = 5.0;                         ///< analytic spectra: every step [nm]
  bool normalise = false;                       ///< each divided by its peak |value|
};

/// The report: spectra [{name, quantity, unit, source, domain_nm, tabulated, sampling,
/// extrapolation, min, max, values: [[nm, value], ...]}] and y_label (the quantity they share).
Report spectrum_show(const SpectrumShowRequest& r);

struct DivergeRequest {
  std::optional<std::vector<std::string>> illuminants;  ///< default D65, A, F2, F7, F11
  std::optional<std::vector<std::string>> samples;      ///< default TCS01..TCS14; a file gives all of its spectra
  /// Instead of samples: "colorchecker" (the 24 patches, spectra/colorchecker_n_ohta1997.csv) or
  /// a spectral OpenEXR of a chart (texture::chart_patch_spectra: 6 x 4 patches).
  std::optional<std::string> chart;
  /// Instead of samples: every pixel of a spectral OpenEXR (api/diverge_image.h), its RGB model
  /// `image_rgb`; `output` the EXR of its maps.
  std::optional<std::string> image;
  texture::SpectralRgb image_rgb = texture::SpectralRgb::Spectra;
  std::optional<std::string> output;
  bool force = false;
  RgbSpace space = RgbSpace::LinRec709;
  ObserverId observer = ObserverId::Cie1931_2;
  AdaptationMethod adapt = AdaptationMethod::None;  ///< the display colours' adaptation to D65
  bool double_precision = false;                    ///< display colours by the double path, not OCIO
  std::optional<std::string> ocio_config;           ///< a .ocio file (default: the built-in config)
  Extrapolation extrapolate = Extrapolation::Error;
};
Report diverge(const DivergeRequest& r);

}  // namespace spectrad::api
