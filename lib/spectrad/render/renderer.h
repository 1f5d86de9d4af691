#pragma once
// The renderer: one light-transport code path, three colour models.
//
// Transport (Veach 1997; Pharr, Jakob & Humphreys, pbrt 4th ed. ch. 13): a unidirectional
// path tracer from a pinhole camera. At every non-delta vertex, next-event estimation:
// delta lights (point, spot, directional) exactly, by one shadow ray each; every area
// light and the environment by one light sample each, combined with the BRDF sample by
// the power heuristic (beta = 2, Veach 1997 eq. 9.13). Russian roulette from the third
// vertex with survival probability min(0.95, max_lambda beta). bounces = 0 is direct
// lighting only (plus emitters seen directly); bounces = n follows n reflections.
//
// Colour models (the same transport code, different parameter instances and wavelengths):
//   rgb       3 pseudo-wavelengths = the working space's R, G, B channels; materials and
//             lights use their RGB-model values (scene/scene.h, docs/conventions.md).
//   bands     N fixed bands of equal width over [lambda_min, lambda_max]; radiance at the
//             band centre, weighted with K_m times the band's CMF integral. Deterministic
//             in wavelength.
//   spectral  hero-wavelength sampling (Wilkie et al. 2014): N wavelengths per camera
//             sample, stratified in u (u_j = (j + u) / N, u from a rotated golden-ratio
//             sequence over the pixel's samples) and mapped through the
//             visible-wavelength density p(lambda) proportional to sech^2(0.0072 (lambda - 538))
//             (Radziszewski et al. 2009, as pbrt-v4 SampleVisibleWavelengths), normalised
//             on [lambda_min, lambda_max] in closed form (the tanh antiderivative), so
//             XYZ = K_m / N sum_j L(lambda_j) cmf(lambda_j) / p(lambda_j) is unbiased.
// Through a dispersive interface the secondary wavelengths are terminated and the hero's
// weight multiplied by N (pbrt-v4 TerminateSecondary); in the bands model the band that
// leads is rotated per sample so every band is followed equally often.
//
// Output radiance is absolute: XYZ with Y in cd m^-2 (K_m times the CMF integral of the
// spectral radiance in W m^-2 sr^-1 nm^-1). Determinism: every pixel's random numbers come
// from a generator seeded by (seed, pixel), so the image does not depend on the thread
// count or scheduling; both models use the same seeds, so their camera rays coincide.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "spectrad/color/types.h"
#include "spectrad/error.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

enum class ColorModel { Rgb, Bands, Spectral };
/// The hero-wavelength density: Visible = the sech^2 density above; Scene = a mixture,
/// 0.8 of a 1 nm piecewise-constant density proportional to the sum of the scene's
/// emission spectra (each normalised to unit luminance) times x-bar + y-bar + z-bar, and
/// 0.2 of Visible (so every wavelength keeps a positive density). Line spectra such as
/// the CIE F series then get their samples where their power is.
enum class WavelengthDensity { Visible, Scene };
WavelengthDensity parse_wavelength_density(std::string_view name, const std::string& option = "density");
const char* to_string(WavelengthDensity d);
ColorModel parse_color_model(std::string_view name, const std::string& option = "model");
const char* to_string(ColorModel m);

/// Thrown when RenderOptions::cancel is set during a render.
class Cancelled : public Error {
 public:
  using Error::Error;
};

struct RenderOptions {
  ColorModel model = ColorModel::Spectral;
  int spp = 16;
  int bounces = 4;
  int wavelengths = 4;  ///< per sample (spectral) or in total (bands)
  double lambda_min = 360.0, lambda_max = 830.0;
  WavelengthDensity density = WavelengthDensity::Scene;
  std::uint64_t seed = 1;
  int threads = 0;     ///< 0: all hardware threads
  int tile = 16;       ///< tile edge [pixels]
  bool jitter = true;  ///< false: every camera ray through the pixel centre (tests, hand checks)
  /// Apply the plan (render/plan.h): skip shadow rays, environment sampling and
  /// wavelengths a scene does not need. false: the full computation (for comparisons).
  bool use_plan = true;
  /// > 0: also estimate the mean spectral radiance in this many equal bins over
  /// [lambda_min, lambda_max] per pixel (Image::bins), for spectral EXR channels.
  int spectral_bins = 0;
  /// Called from worker threads (serialised) with (tiles done, tiles total).
  std::function<void(int, int)> progress;
  const std::atomic<bool>* cancel = nullptr;
};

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
  /// L / (p N) / bin width to its bin, p the wavelength density).
  int bin_count = 0;
  std::vector<float> bins;
  Counters counters;
  double seconds = 0.0;
  int threads_used = 0;
  std::vector<std::string> plan;  ///< what the plan skipped or kept, and why
};

Image render(const scene::Scene& scene, const RenderOptions& options);

/// The scene object seen through each pixel's centre (-1 = nothing), for per-object reports.
std::vector<int> object_ids(const scene::Scene& scene);

/// A pixel's spectral radiance [W m^-2 sr^-1 nm^-1] at `nm` (all wavelengths carried on
/// every path, no hero sampling), averaged over `spp` camera samples with the render's
/// per-pixel seeds: the input of a hand calculation (--probe).
std::vector<double> probe_spectrum(const scene::Scene& scene, int x, int y, const std::vector<double>& nm,
                                   const RenderOptions& options);

/// The hero-wavelength count for a target colour error (--target-delta-e): the smallest
/// N in 1, 2, 4, ..., 256 whose wavelength-sampling error on a pilot pixel — a white
/// reflector under the scene's emission mix, spp samples of N wavelengths with the
/// renderer's own estimator (density, stratification) — has a mean CIEDE2000 (32 trials,
/// at the pilot's own white) at most the target. Spiky emission (line spectra) needs more
/// wavelengths than smooth emission. It bounds the wavelength part of the error only: path
/// noise (light positions, bounces) is the same in every colour model.
struct WavelengthChoice {
  int wavelengths = 0;
  double target_delta_e = 0, predicted_delta_e = 0;
  std::vector<std::pair<int, double>> tried;  ///< (N, mean Delta E)
};
WavelengthChoice choose_wavelength_count(const scene::Scene& scene, const RenderOptions& options,
                                         double target_delta_e);

/// The visible-wavelength density and its sampling on [lo, hi] (header comment).
double visible_wavelength_pdf(double nm, double lo = 360.0, double hi = 830.0);
double sample_visible_wavelength(double u, double lo = 360.0, double hi = 830.0);

}  // namespace spectrad::render
