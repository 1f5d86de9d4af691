#pragma once
// spectrad diverge --image (Python: diverge_image): the RGB model against the spectral truth
// for every pixel of a spectral reflectance image (color/diverge.h diverge_pixels), under each
// illuminant: the two XYZ images, their linear working-space RGB and the CIEDE2000 map, with the
// map's statistics in the report and, with `output`, all of them in one layered OpenEXR
// (written to a temporary and renamed).
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/color/diverge.h"
#include "spectrad/texture/image.h"
#include "spectrad/texture/texture.h"

namespace spectrad::api {

struct DivergeImageRequest {
  std::optional<std::string> path;      ///< a spectral OpenEXR (T.<lambda>nm channels) ...
  std::optional<texture::Image> image;  ///< ... or the image itself (the Python module's array)
  std::vector<Spectrum> illuminants;
  RgbSpace space = RgbSpace::LinRec709;
  ObserverId observer = ObserverId::Cie1931_2;
  texture::SpectralRgb rgb = texture::SpectralRgb::Spectra;  ///< the RGB model: the spectra's, or the stored R, G, B
  std::optional<std::string> output;                         ///< the EXR of the maps
  bool force = false;
};

struct DivergeImageResult {
  int width = 0, height = 0;
  std::vector<double> nm;
  std::vector<std::string> illuminants;
  std::vector<PixelDivergence> maps;                         ///< one per illuminant, row-major from the top row
  Eigen::Matrix3d xyz_to_rgb = Eigen::Matrix3d::Identity();  ///< the working space's native inverse
  Report report;
};

/// InputError (field "image", "output", ...) for an image without spectral channels, an
/// existing output without `force`, or anything read_image refuses.
DivergeImageResult diverge_image(const DivergeImageRequest& q);

/// The request from the diverge job's bound arguments (its image, illuminant, space, observer,
/// image_rgb, output and force; the default illuminants when none is given), for front ends that
/// want the images themselves (the Python module); InputError when `samples` or `chart` is given
/// too.
DivergeImageRequest diverge_image_request(const Bound& b);

}  // namespace spectrad::api
