#pragma once
// The renderer's options and colour models (render/renderer.h describes the transport).
//
// Colour models (the same transport code, different parameter instances and wavelength sets):
//   rgb       the working space's R, G, B channels (SampledWavelengths::rgb()); materials and
//             lights use their RGB-model values (scene/scene.h, docs/conventions.md).
//   bands     N fixed bands of equal width over [lambda_min, lambda_max]; radiance at the
//             band centre, weighted with K_m times the band's CMF integral. Deterministic
//             in wavelength.
//   spectral  hero-wavelength sampling (Wilkie et al. 2014), render/wavelengths.h.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "spectrad/error.h"
#include "spectrad/numeric/sampler.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/vocabulary.h"

namespace spectrad::render {

enum class ColorModel { Rgb, Bands, Spectral };
/// The hero-wavelength density (render/wavelengths.h): Visible = the sech^2 density of
/// Radziszewski et al. 2009; Scene = a mixture, 0.8 of a 1 nm piecewise-constant density
/// proportional to the sum of the scene's emission spectra (each normalised to unit
/// luminance) times x-bar + y-bar + z-bar, and 0.2 of Visible (so every wavelength keeps a
/// positive density). Line spectra such as the CIE F series then get their samples where
/// their power is.
enum class WavelengthDensity { Visible, Scene };
const Vocabulary<WavelengthDensity>& wavelength_density_names();
WavelengthDensity parse_wavelength_density(std::string_view name, const std::string& field = "density");
const char* to_string(WavelengthDensity d);
/// A path at a dispersive surface (render/detail/path.h), spectral models only: Split follows one
/// single-wavelength path per slot from there on (sharing the random numbers), Terminate
/// keeps the hero slot alone, weighted by the slot count (Wilkie et al. 2014, as pbrt-v4).
enum class Dispersion { Split, Terminate };
const Vocabulary<Dispersion>& dispersion_names();
Dispersion parse_dispersion(std::string_view name, const std::string& field = "dispersion");
const char* to_string(Dispersion d);
/// The spectral model's direct light at the camera's first vertex (render/detail/path.h):
/// Exact integrates the light's colour over wavelength in closed form where the surface is
/// Lambertian and the light of one colour (only the geometry is sampled, as in the RGB model);
/// Sampled carries it at the hero wavelengths like every other term (earlier releases'
/// estimator; for studying wavelength noise).
enum class DirectColour { Exact, Sampled };
const Vocabulary<DirectColour>& direct_colour_names();
DirectColour parse_direct_colour(std::string_view name, const std::string& field = "direct_colour");
const char* to_string(DirectColour d);
/// "independent" | "sobol" | "zsobol" (numeric/sampler.h); InputError naming `field` otherwise.
const Vocabulary<numeric::SamplerKind>& sampler_names();
numeric::SamplerKind parse_sampler(std::string_view name, const std::string& field = "sampler");
const char* to_string(numeric::SamplerKind k);
const Vocabulary<ColorModel>& color_model_names();
ColorModel parse_color_model(std::string_view name, const std::string& field = "model");
const char* to_string(ColorModel m);

struct RenderOptions;
/// How a render samples wavelengths, as its outputs record it (the EXR attribute
/// spectrad.wavelengthSampling): "4 hero wavelengths per sample, density scene (...) on
/// [360, 830] nm", or for bands "16 equal bands on [360, 830] nm".
std::string describe_wavelength_sampling(ColorModel spectral_model, const RenderOptions& o);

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
  double lambda_min = kVisibleMinNm, lambda_max = kVisibleMaxNm;
  WavelengthDensity density = WavelengthDensity::Scene;
  std::uint64_t seed = 1;
  /// The camera-sample streams' numbers (numeric/sampler.h).
  numeric::SamplerKind sampler = numeric::SamplerKind::Sobol;
  Dispersion dispersion = Dispersion::Split;
  /// A path at a fluorescent surface (render/detail/path.h), where each slot's light comes
  /// from other wavelengths: Split follows one single-wavelength path per slot (per group of
  /// adjacent slots beyond split_children), Terminate one slot chosen uniformly (weighted by
  /// the slot count; the default: docs/fluorescence.md measured it 25 % more efficient where the
  /// rules differ). The RGB model's 3 x 3 matrix splits the same way into its channels.
  Dispersion fluorescence = Dispersion::Terminate;
  /// Split with more slots than this: one child per group of adjacent slots, the slot it
  /// follows drawn uniformly in its group and weighted by the group's size (render/detail/path.h).
  int split_children = 8;
  DirectColour direct_colour = DirectColour::Exact;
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

/// InputError (context "render options", the field) for an option out of range.
void check_options(const RenderOptions& o);

}  // namespace spectrad::render
