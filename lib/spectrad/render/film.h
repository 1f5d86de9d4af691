#pragma once
// The film: per-pixel accumulation of camera samples into the image.
//
// A sample's radiance L at the slots of its set becomes XYZ: for wavelengths,
// sum_j L_j cmf_km_j w_j (cmf_km the CMFs times K_m at the slot, w_j its estimator weight,
// render/wavelengths.h); for the RGB model, N L with N the working space's RGB -> XYZ matrix.
// Output radiance is absolute: XYZ with Y in cd m^-2. Samples whose XYZ is NaN or infinite
// are counted and dropped (they count as zero in the mean, which divides by the samples
// taken). Beside the mean the film keeps the covariance of the mean of each pixel's XYZ,
// for the noise and significance of render/compare.h, from independent replicates: a
// pixel's samples come in R groups, each drawn from its own random stream (its own
// rotation of the stratified wavelength sequence, render/wavelengths.h), so the R group
// means are independent while the samples within a group are not (stratification makes
// a group's mean better than i.i.d. samples would). With group sizes n_r, means m_r and
// N = sum n_r, the covariance of the mean is
//   C = sum_r n_r (m_r - m)(m_r - m)^T / ((R - 1) N)
// (the randomised-QMC replicate estimator, e.g. Owen, "Monte Carlo theory, methods and
// examples", 2013, Sec. 17.2, weighted by group size), with R - 1 degrees of freedom; the sum
// is accumulated as each replicate closes by the pairwise update of Chan, Golub & LeVeque
// (1979, "Updating formulae and a pairwise algorithm for computing sample variances"):
// n_r (N_0 / (N_0 + n_r)) d d^T with d = m_r minus the mean of the N_0 samples closed before,
// so a noise far below the mean (a pixel whose colour is integrated exactly) loses no digits to
// the cancellation of sum n_r m_r m_r^T - N m m^T;
// an i.i.d. formula over the samples would overstate the noise of a stratified pixel (by
// 9x in variance on a grey box under D65 at 32 samples, measured). Optionally the spectral
// radiance in equal bins.
#include <array>
#include <string>
#include <utility>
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
  int spp = 0;  ///< samples per pixel (the largest count when adaptive: spp_map holds each pixel's)
  ColorModel model = ColorModel::Spectral;
  std::vector<XYZ> xyz;  ///< absolute, Y in cd m^-2, row-major from the top left
  /// Per pixel, the covariance of the mean XYZ [(cd m^-2)^2] from the replicates (header
  /// comment; upper triangle: XX, XY, XZ, YY, YZ, ZZ); zero with fewer than two replicates.
  std::vector<std::array<float, 6>> xyz_cov;
  /// Per pixel, the camera samples taken and the replicates they came in.
  std::vector<int> spp_map, replicate_map;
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

/// A 3 x 3 matrix stored row-major in floats (the pair's cross-covariances,
/// render/adaptive.h), and back.
Eigen::Matrix3d matrix_of(const std::array<float, 9>& f);
std::array<float, 9> floats_of(const Eigen::Matrix3d& m);

class Film {
 public:
  /// An image of `width` x `height` for options `o`; `rgb_to_xyz` is the working space's
  /// native matrix (the RGB model's channels to XYZ).
  Film(int width, int height, const RenderOptions& o, const Eigen::Matrix3d& rgb_to_xyz);

  /// One pixel's running sums (a worker keeps one and resets it per pixel).
  struct Pixel {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();      ///< of the closed replicates
    int taken = 0;                                      ///< camera samples taken (dropped ones included)
    Eigen::Vector3d rep_sum = Eigen::Vector3d::Zero();  ///< the open replicate's sum
    int rep_taken = 0;
    /// The closed replicates' centred second moment, sum n_r (m_r - m)(m_r - m)^T (header).
    Eigen::Matrix3d rep_m2 = Eigen::Matrix3d::Zero();
    int closed = 0;      ///< samples in the closed replicates
    int replicates = 0;  ///< closed replicates
    std::vector<double> bins;
  };
  Pixel pixel() const;
  void reset(Pixel& px) const;
  /// One camera sample of the pixel: radiance L at the slots of `l` (cmf_km per slot for
  /// wavelengths; unused for the RGB model). Returns the value added (XYZ, or the RGB
  /// model's channels), zero for a dropped sample. `exact`: XYZ (K_m-scaled) the path
  /// integrated over wavelength itself (PathIntegrator::radiance), added to the slots' sum.
  Eigen::Vector3d add(Pixel& px, const SampledSpectrum& L, const SampledWavelengths& l,
                      const std::vector<Eigen::Vector3d>& cmf_km, Counters& c,
                      const Eigen::Vector3d& exact = Eigen::Vector3d::Zero()) const;
  /// Closes the pixel's open replicate; returns its mean (zero if it was empty).
  Eigen::Vector3d end_replicate(Pixel& px) const;
  /// The open replicate's sum and samples taken, which it clears without closing (a shard's
  /// share of a replicate, render/shard.h).
  std::pair<Eigen::Vector3d, int> take_open(Pixel& px) const;
  /// Opens a replicate holding `sum` over `taken` samples (pooled shards' shares; the pixel's
  /// count grows by `taken`): closing it is what closing the samples added one by one does.
  void open(Pixel& px, const Eigen::Vector3d& sum, int taken) const;
  /// Stores the pixel's means and covariance (an open replicate counts as closed; distinct
  /// pixels may be written from different threads).
  void write(int x, int y, Pixel px);
  Image& image() { return img_; }

 private:
  Image img_;
  Eigen::Matrix3d N_;
  int bins_;
  double lambda_min_, bin_width_;
};

}  // namespace spectrad::render
