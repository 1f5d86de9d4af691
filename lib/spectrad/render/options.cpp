#include "spectrad/render/options.h"

#include <string>

#include "spectrad/io/text.h"

namespace spectrad::render {

void check_options(const RenderOptions& o) {
  auto bad = [](const std::string& f, const std::string& m) { throw InputError({"render options", 0, f}, m); };
  if (o.spp < 1) bad("spp", "must be >= 1");
  if (o.bounces < 0) bad("bounces", "must be >= 0");
  if (o.wavelengths < 1 || o.wavelengths > 1000) bad("wavelengths", "must be in [1, 1000]");
  if (!(o.lambda_min >= 300.0 && o.lambda_max <= 900.0 && o.lambda_min < o.lambda_max))
    bad("lambda", "range must lie in [300, 900] nm with min < max");
  if (o.threads < 0) bad("threads", "must be >= 0");
  if (o.tile < 1) bad("tile", "must be >= 1");
  if (o.split_children < 1) bad("split_children", "must be >= 1");
}

const Vocabulary<ColorModel>& color_model_names() {
  static constexpr Entry<ColorModel> kTerms[] = {
      {ColorModel::Rgb, {"rgb", "three samples: the working space's R, G, B (the graphics model)", ""}},
      {ColorModel::Bands, {"bands", "N fixed bands of equal width, deterministic in wavelength", ""}},
      {ColorModel::Spectral, {"spectral", "hero-wavelength sampling (Wilkie et al. 2014)", ""}},
  };
  static constexpr Vocabulary<ColorModel> kVocabulary("color-model", "a colour model",
                                                      "how the renderer carries colour", kTerms);
  return kVocabulary;
}

ColorModel parse_color_model(std::string_view name, const std::string& field) {
  return color_model_names().parse(name, "render options", field);
}

const char* to_string(ColorModel m) { return color_model_names().name_of(m); }

const Vocabulary<WavelengthDensity>& wavelength_density_names() {
  static constexpr Entry<WavelengthDensity> kTerms[] = {
      {WavelengthDensity::Visible, {"visible", "Radziszewski et al. 2009's sech^2 density over the visible", ""}},
      {WavelengthDensity::Scene,
       {"scene", "0.8 of the scene's emission times the CMFs' sum, 0.2 of visible (samples where the power is)", ""}},
  };
  static constexpr Vocabulary<WavelengthDensity> kVocabulary(
      "wavelength-density", "a wavelength density", "the density hero wavelengths are drawn from [1/nm]", kTerms);
  return kVocabulary;
}

WavelengthDensity parse_wavelength_density(std::string_view name, const std::string& field) {
  return wavelength_density_names().parse(name, "render options", field);
}

const char* to_string(WavelengthDensity d) { return wavelength_density_names().name_of(d); }

const Vocabulary<Dispersion>& dispersion_names() {
  static constexpr Entry<Dispersion> kTerms[] = {
      {Dispersion::Split, {"split", "one single-wavelength path per slot from the dispersive surface on", ""}},
      {Dispersion::Terminate,
       {"terminate", "the hero slot alone, weighted by the slot count (Wilkie et al. 2014, as pbrt-v4)", ""}},
  };
  static constexpr Vocabulary<Dispersion> kVocabulary("dispersion", "a dispersion rule",
                                                      "a spectral path at a dispersive surface", kTerms);
  return kVocabulary;
}

Dispersion parse_dispersion(std::string_view name, const std::string& field) {
  return dispersion_names().parse(name, "render options", field);
}

const char* to_string(Dispersion d) { return dispersion_names().name_of(d); }

const Vocabulary<DirectColour>& direct_colour_names() {
  static constexpr Entry<DirectColour> kTerms[] = {
      {DirectColour::Exact,
       {"exact", "the first vertex's direct light integrated over wavelength exactly (Lambertian, one-colour lights)",
        ""}},
      {DirectColour::Sampled, {"sampled", "the first vertex's direct light at the hero wavelengths too", ""}},
  };
  static constexpr Vocabulary<DirectColour> kVocabulary(
      "direct-colour", "a direct-colour rule", "the spectral model's direct light at the first vertex", kTerms);
  return kVocabulary;
}

DirectColour parse_direct_colour(std::string_view name, const std::string& field) {
  return direct_colour_names().parse(name, "render options", field);
}

const char* to_string(DirectColour d) { return direct_colour_names().name_of(d); }

const Vocabulary<numeric::SamplerKind>& sampler_names() {
  using numeric::SamplerKind;
  static constexpr Entry<SamplerKind> kTerms[] = {
      {SamplerKind::Sobol, {"sobol", "padded Owen-scrambled Sobol' points per pixel (Burley 2020, as pbrt-v4)", ""}},
      {SamplerKind::ZSobol, {"zsobol", "one Sobol' sequence over the image in Morton order (Ahmed & Wonka 2020)", ""}},
      {SamplerKind::Independent, {"independent", "independent uniform numbers (SplitMix64)", ""}},
  };
  static constexpr Vocabulary<SamplerKind> kVocabulary("sampler", "a sampler", "the renderer's sample sequences",
                                                       kTerms);
  return kVocabulary;
}

numeric::SamplerKind parse_sampler(std::string_view name, const std::string& field) {
  return sampler_names().parse(name, "render options", field);
}

const char* to_string(numeric::SamplerKind k) { return sampler_names().name_of(k); }

std::string describe_wavelength_sampling(ColorModel spectral_model, const RenderOptions& o) {
  const std::string range = "[" + short_number(o.lambda_min) + ", " + short_number(o.lambda_max) + "] nm";
  if (spectral_model != ColorModel::Spectral) return std::to_string(o.wavelengths) + " equal bands on " + range;
  std::string about;
  for (const auto& e : wavelength_density_names().entries())
    if (e.value == o.density) about = std::string(e.term.description);
  return std::to_string(o.wavelengths) + " hero wavelengths per sample, density " + to_string(o.density) + " (" +
         about + ") on " + range;
}

}  // namespace spectrad::render
