#pragma once
// The film: per-pixel accumulation of camera samples into the image.
//
// A sample's radiance L at the slots of its set becomes XYZ: for wavelengths,
// sum_j L_j cmf_km_j w_j (cmf_km the CMFs times K_m at the slot, w_j its estimator weight,
// render/wavelengths.h); for the RGB model, N L with N the working space's RGB -> XYZ matrix.
// Output radiance is absolute: XYZ with Y in cd m^-2. Samples whose XYZ is NaN or infinite
// are counted and dropped. The film keeps the odd-numbered samples' mean beside the full
// mean (the even and odd halves are independent estimates of the pixel, for the noise
// estimate of render/compare.h), and optionally the spectral radiance in equal bins.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/render/options.h"
#include "spectrad/spectrum/sampled.h"

namespace spectrad::render {

/// Numerical counters of a render (they must be zero in a correct render).
struct Counters {
  long long nan = 0;       ///< camera samples whose estimate was NaN (discarded)
  long long inf = 0;       ///< camera samples whose estimate was infinite (discarded)
  long long zero_pdf = 0;  ///< BRDF samples reported valid with a zero density
  long long samples = 0;   ///< camera samples taken
  long long rays = 0;      ///< rays traced (camera, bounce and shadow)
  Counters& operator+=(const Counters& o);
};

struct Image {
  int width = 0, height = 0;
  int spp = 0;
  ColorModel model = ColorModel::Spectral;
  std::vector<XYZ> xyz;  ///< absolute, Y in cd m^-2, row-major from the top left
  /// The mean of the odd-numbered samples only (spp >= 2), for the noise estimate: the
  /// even and odd halves are independent estimates of the same pixel.
  std::vector<XYZ> xyz_odd;
  /// RGB model only: the linear working-space channels (K_m-scaled like xyz).
  std::vector<Eigen::Vector3d> rgb;
  /// spectral_bins > 0 (not the RGB model): per pixel, bins values of mean spectral radiance
  /// [W m^-2 sr^-1 nm^-1] in each bin; an unbiased estimate (each wavelength sample adds
  /// L w / bin width to its bin, w the slot's estimator weight 1 / (p N)).
  int bin_count = 0;
  std::vector<float> bins;
  Counters counters;
  double seconds = 0.0;
  int threads_used = 0;
  std::vector<std::string> plan;  ///< what the plan skipped or kept, and why
};

class Film {
 public:
  /// An image of `width` x `height` for options `o`; `rgb_to_xyz` is the working space's
  /// native matrix (the RGB model's channels to XYZ).
  Film(int width, int height, const RenderOptions& o, const Eigen::Matrix3d& rgb_to_xyz);

  /// One pixel's running sums (a worker keeps one and resets it per pixel).
  struct Pixel {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), odd = Eigen::Vector3d::Zero();
    std::vector<double> bins;
  };
  Pixel pixel() const;
  void reset(Pixel& px) const;
  /// Camera sample k of the pixel: radiance L at the slots of `l` (cmf_km per slot for
  /// wavelengths; unused for the RGB model).
  void add(Pixel& px, int k, const SampledSpectrum& L, const SampledWavelengths& l,
           const std::vector<Eigen::Vector3d>& cmf_km, Counters& c) const;
  /// Stores the pixel's means (distinct pixels may be written from different threads).
  void write(int x, int y, const Pixel& px);
  Image& image() { return img_; }

 private:
  Image img_;
  Eigen::Matrix3d N_;
  int spp_, bins_;
  double lambda_min_, bin_width_;
};

}  // namespace spectrad::render
