#include "spectrad/render/options.h"

#include <string>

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

ColorModel parse_color_model(std::string_view name, const std::string& field) {
  if (name == "rgb") return ColorModel::Rgb;
  if (name == "bands") return ColorModel::Bands;
  if (name == "spectral") return ColorModel::Spectral;
  throw InputError({"render options", 0, field},
                   "'" + std::string(name) + "' is not a colour model (rgb, bands, spectral)");
}

const char* to_string(ColorModel m) {
  switch (m) {
    case ColorModel::Rgb: return "rgb";
    case ColorModel::Bands: return "bands";
    case ColorModel::Spectral: return "spectral";
  }
  return "?";
}

WavelengthDensity parse_wavelength_density(std::string_view name, const std::string& field) {
  if (name == "visible") return WavelengthDensity::Visible;
  if (name == "scene") return WavelengthDensity::Scene;
  throw InputError({"render options", 0, field},
                   "'" + std::string(name) + "' is not a wavelength density (visible, scene)");
}

const char* to_string(WavelengthDensity d) { return d == WavelengthDensity::Visible ? "visible" : "scene"; }

Dispersion parse_dispersion(std::string_view name, const std::string& field) {
  if (name == "split") return Dispersion::Split;
  if (name == "terminate") return Dispersion::Terminate;
  throw InputError({"render options", 0, field},
                   "'" + std::string(name) + "' is not a dispersion rule (split, terminate)");
}

const char* to_string(Dispersion d) { return d == Dispersion::Split ? "split" : "terminate"; }

numeric::SamplerKind parse_sampler(std::string_view name, const std::string& field) {
  if (name == "independent") return numeric::SamplerKind::Independent;
  if (name == "sobol") return numeric::SamplerKind::Sobol;
  if (name == "zsobol") return numeric::SamplerKind::ZSobol;
  throw InputError({"render options", 0, field},
                   "'" + std::string(name) + "' is not a sampler (sobol, zsobol, independent)");
}

const char* to_string(numeric::SamplerKind k) {
  switch (k) {
    case numeric::SamplerKind::Sobol: return "sobol";
    case numeric::SamplerKind::ZSobol: return "zsobol";
    case numeric::SamplerKind::Independent: return "independent";
  }
  return "?";
}

}  // namespace spectrad::render
