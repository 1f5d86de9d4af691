// The scene reader's values: spectral parameters and emissions from their JSON forms
// (json_values.h).
#include "spectrad/scene/detail/json_values.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "spectrad/color/rgb_model.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/io/text.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::scene::json_values {

using constants::kPi;

void Context::read(const std::string& file) const {
  if (files_read && std::find(files_read->begin(), files_read->end(), file) == files_read->end())
    files_read->push_back(file);
}

std::string scene_file(const Context& c, const std::string& file) {
  std::string path =
      std::filesystem::path(file).is_absolute() ? file : (std::filesystem::path(c.base_dir) / file).string();
  c.read(path);
  return path;
}

Spectrum named_spectrum(const Context& c, const std::string& name, const std::string& path) {
  std::string n = name;
  const std::string file = name.substr(0, name.rfind('#'));
  if (!file.empty() && !std::filesystem::path(file).is_absolute()) {
    const auto candidate = std::filesystem::path(c.base_dir) / name;
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::path(c.base_dir) / file, ec)) n = candidate.string();
  }
  std::error_code ec;
  if (!file.empty() && std::filesystem::is_regular_file(n.substr(0, n.rfind('#')), ec))
    c.read(n.substr(0, n.rfind('#')));
  try {
    return spectrum_or_metal(n, path, c.files);
  } catch (const InputError& e) {
    throw InputError({c.source, 0, path}, e.what());
  }
}

namespace {

std::string rgb_text(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "rgb(%.6g,%.6g,%.6g)", v[0], v[1], v[2]);
  return buf;
}

Eigen::Vector3d rgb_triple(const json& v, const std::string& path, const std::string& source) {
  if (!v.is_array() || v.size() != 3) throw InputError({source, 0, path}, "must be an array of 3 numbers");
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number() || !std::isfinite(v[k].get<double>()) || v[k].get<double>() < 0.0)
      throw InputError({source, 0, path}, "must be 3 finite numbers >= 0");
    out[k] = v[k].get<double>();
  }
  return out;
}

enum class Role { Reflectance, Index, Emission };

// The spectral function of a parameter (before scaling), from any of its JSON forms.
// `rgb_given` is set when the user gave RGB (then the RGB model value is that RGB).
Spectrum parameter_spectrum(const Context& c, const json& v, const std::string& path, Role role,
                            std::optional<Eigen::Vector3d>& rgb_given, std::string& desc, double& upsample_de,
                            bool extra_keys = false) {
  if (v.is_number()) {
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw InputError({c.source, 0, path}, "must be finite");
    if (role != Role::Index && d < 0.0) throw InputError({c.source, 0, path}, "must be >= 0");
    desc = "constant " + std::to_string(d);
    return constant_spectrum(d);
  }
  if (v.is_string()) {
    const std::string name = v.get<std::string>();
    desc = name;
    if (role == Role::Index && !name.empty()) {
      for (const auto& g : glass_catalogue())
        if (g.name == name || (name == "BK7" && g.name == "N-BK7")) {
          const SellmeierGlass gl = glass(name);
          return Spectrum::analytic([gl](double nm) { return gl.index(nm); }, gl.min_nm, gl.max_nm,
                                    Extrapolation::Clamp, {name, "refractive index", "1", gl.source});
        }
    }
    return named_spectrum(c, name, path);
  }
  if (v.is_array()) {
    // Inline samples [[nm, value], ...]: piecewise linear, as a file's (its extrapolation rule).
    if (v.size() < 2) throw InputError({c.source, 0, path}, "inline samples need at least two [nm, value] pairs");
    std::vector<double> nm, val;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const json& e = v[i];
      const std::string ip = path + "[" + std::to_string(i) + "]";
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number() ||
          !std::isfinite(e[0].get<double>()) || !std::isfinite(e[1].get<double>()))
        throw InputError({c.source, 0, ip}, "must be [wavelength_nm, value], two finite numbers");
      if (!nm.empty() && !(e[0].get<double>() > nm.back()))
        throw InputError({c.source, 0, ip}, "wavelengths must increase");
      if (role != Role::Index && e[1].get<double>() < 0.0) throw InputError({c.source, 0, ip}, "must be >= 0");
      nm.push_back(e[0].get<double>());
      val.push_back(e[1].get<double>());
    }
    if (!(nm.front() > 0.0)) throw InputError({c.source, 0, path + "[0]"}, "wavelengths must be > 0 nm");
    desc = "inline samples " + std::to_string(nm.front()) + "-" + std::to_string(nm.back()) + " nm";
    return Spectrum(WavelengthGrid::irregular(nm), val, c.files, {"inline", "", "", "the scene's samples"});
  }
  if (!v.is_object()) throw InputError({c.source, 0, path}, "must be a number, a spectrum name or file, or an object");
  Obj o(v, path, c.source);
  int forms = 0;
  for (const char* k : {"spectrum", "rgb", "blackbody_K", "constant"}) forms += o.has(k) ? 1 : 0;
  if (forms != 1) o.fail("needs exactly one of spectrum, rgb, blackbody_K, constant");
  Spectrum s;
  if (o.has("spectrum")) {
    s = parameter_spectrum(c, o.raw("spectrum"), o.at("spectrum"), role, rgb_given, desc, upsample_de);
  } else if (o.has("constant")) {
    const double d = o.num("constant");
    if (role != Role::Index && d < 0.0) o.fail("must be >= 0", "constant");
    s = constant_spectrum(d);
    desc = "constant " + std::to_string(d);
  } else if (o.has("blackbody_K")) {
    const double T = o.positive("blackbody_K");
    s = blackbody_spectrum(T);
    desc = "blackbody " + std::to_string(T) + " K";
  } else {
    Eigen::Vector3d rgb = rgb_triple(o.raw("rgb"), o.at("rgb"), c.source);
    const UpsampleMethod m =
        o.has("upsampling") ? parse_upsample_method(o.str("upsampling"), o.at("upsampling")) : c.upsampling;
    if (role == Role::Index) o.fail("an index of refraction cannot be given as RGB", "rgb");
    if (role == Role::Reflectance) {
      if (m == UpsampleMethod::JakobHanika2019 && rgb.maxCoeff() > 1.0)
        o.fail("RGB reflectance must be in [0, 1] for jakob-hanika2019", "rgb");
      s = upsample_rgb(rgb, m, o.at("rgb"), c.space);
      upsample_de = round_trip(rgb, s, c.observer, c.space).delta_e2000;
      rgb_given = rgb;
    } else {
      // An RGB emission: the upsampled reflectance of rgb / max times the working space's
      // white illuminant (D65, or D60 for ACEScg), normalised so the spectral light's RGB
      // model is rgb (Mitsuba 3's treatment of RGB emitters; an emission of 1.0 is the
      // space's white, not D65 in every space: Mitsuba 3 #1579).
      const double mx = rgb.maxCoeff();
      if (!(mx > 0.0)) o.fail("must not be black", "rgb");
      const Spectrum refl = upsample_rgb(rgb / mx, m, o.at("rgb"), c.space);
      const Spectrum white = rgb_model_reference_white(c.space);
      const XYZ w_xyz = emissive_xyz(white, observer(c.observer));
      const Eigen::Vector3d unit =
          rgb_to_native_xyz_matrix(c.space).inverse() * Eigen::Vector3d(w_xyz.X, w_xyz.Y, w_xyz.Z);
      const double k = mx / unit[1];  // the RGB model of the space's white is (Y, Y, Y)
      s = Spectrum::analytic([refl, white, k](double nm) { return k * refl(nm) * white(nm); }, 300.0, kVisibleMaxNm,
                             Extrapolation::Zero, {"rgb emission", "spectral radiance", "", "upsampled"});
      upsample_de = round_trip(rgb / mx, refl, c.observer, c.space).delta_e2000;
      rgb_given = rgb;
    }
    desc = rgb_text(rgb) + " via " + to_string(m);
  }
  if (role != Role::Emission && o.has("scale")) {
    const double k = o.positive("scale");
    s = s.scaled(k);
    if (rgb_given) *rgb_given *= k;
    desc += " x " + std::to_string(k);
  }
  if (!extra_keys) o.done();  // else the caller checks the remaining keys
  return s;
}

Eigen::Vector3d project_reflectance(const Context& c, const Spectrum& s) {
  return rgb_model_reflectance(s, c.space, c.observer);
}

// The value of a parameter given as a number (a number, {"constant": c} or {"spectrum": c},
// times any "scale"); nullopt for every other form. Called after parameter_spectrum has
// validated `v`.
std::optional<double> constant_value(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (!v.is_object()) return std::nullopt;
  std::optional<double> c;
  if (v.contains("constant"))
    c = v.at("constant").get<double>();
  else if (v.contains("spectrum"))
    c = constant_value(v.at("spectrum"));
  if (c && v.contains("scale")) *c *= v.at("scale").get<double>();
  return c;
}

}  // namespace

ParamPair reflectance_param(const Context& c, const json& v, const std::string& path) {
  ParamPair p;
  std::optional<Eigen::Vector3d> given;
  p.spectral = parameter_spectrum(c, v, path, Role::Reflectance, given, p.description, p.upsample_delta_e2000);
  p.constant = constant_value(v);
  p.rgb = p.constant ? Eigen::Vector3d::Constant(*p.constant)
          : given    ? *given
                     : at_path(c, path, [&] { return project_reflectance(c, p.spectral); });
  return p;
}

ParamPair index_param(const Context& c, const json& v, const std::string& path) {
  ParamPair p;
  std::optional<Eigen::Vector3d> given;
  p.spectral = parameter_spectrum(c, v, path, Role::Index, given, p.description, p.upsample_delta_e2000);
  p.constant = constant_value(v);
  p.rgb = p.constant ? Eigen::Vector3d::Constant(*p.constant)
                     : at_path(c, path, [&] { return project_reflectance(c, p.spectral); });
  return p;
}

// ---- emission --------------------------------------------------------------------------

ParamPair emission_param(const Context& c, const json& v, const std::string& path, const EmissionGeometry& g) {
  ParamPair p;
  std::optional<Eigen::Vector3d> given;
  const bool is_obj = v.is_object();
  // {"lines": [[nm, value], ...]} alone, or with a continuum form beside it.
  const bool lines_only = is_obj && v.contains("lines") && !v.contains("spectrum") && !v.contains("rgb") &&
                          !v.contains("blackbody_K") && !v.contains("constant");
  Spectrum s =
      lines_only ? constant_spectrum(0.0)
                 : parameter_spectrum(c, v, path, Role::Emission, given, p.description, p.upsample_delta_e2000, is_obj);
  if (is_obj && v.contains("lines")) {
    const json& ls = v.at("lines");
    const std::string lp = path + ".lines";
    if (!ls.is_array() || ls.empty())
      throw InputError({c.source, 0, lp}, "must be a non-empty array of [nm, value] pairs");
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const std::string ip = lp + "[" + std::to_string(i) + "]";
      if (!ls[i].is_array() || ls[i].size() != 2 || !ls[i][0].is_number() || !ls[i][1].is_number())
        throw InputError({c.source, 0, ip}, "must be [wavelength_nm, value]");
      const double nm = ls[i][0].get<double>(), val = ls[i][1].get<double>();
      if (!(nm >= 300.0 && nm <= 900.0)) throw InputError({c.source, 0, ip}, "wavelength must be in [300, 900] nm");
      if (!(val >= 0.0) || !std::isfinite(val)) throw InputError({c.source, 0, ip}, "value must be finite and >= 0");
      p.lines.emplace_back(nm, val);
    }
    p.description += (p.description.empty() ? "" : " + ") + std::to_string(ls.size()) + " line(s)";
  }
  if (is_obj) {
    Obj o(v, path, c.source);
    for (const char* k : {"spectrum", "rgb", "blackbody_K", "constant", "upsampling", "lines"}) o.mark(k);
    struct Norm {
      const char* key;
      bool photometric;
      double geometric;  ///< total = geometric * integral of the spectrum
    };
    std::vector<Norm> allowed;
    switch (g.kind) {
      case EmitterGeometry::Point:
        allowed = {{"power_W", false, 4.0 * kPi},
                   {"flux_lm", true, 4.0 * kPi},
                   {"intensity_W_sr", false, 1.0},
                   {"intensity_cd", true, 1.0}};
        break;
      case EmitterGeometry::Spot:
        allowed = {{"power_W", false, g.spot_solid_factor},
                   {"flux_lm", true, g.spot_solid_factor},
                   {"intensity_W_sr", false, 1.0},
                   {"intensity_cd", true, 1.0}};
        break;
      case EmitterGeometry::Directional:
        allowed = {{"irradiance_W_m2", false, 1.0}, {"illuminance_lx", true, 1.0}};
        break;
      case EmitterGeometry::Environment:
        allowed = {{"radiance_W_m2_sr", false, 1.0}, {"luminance_cd_m2", true, 1.0}};
        break;
      case EmitterGeometry::Area:
        allowed = {{"power_W", false, kPi * g.area},
                   {"flux_lm", true, kPi * g.area},
                   {"radiance_W_m2_sr", false, 1.0},
                   {"luminance_cd_m2", true, 1.0}};
        break;
    }
    int count = o.has("scale") ? 1 : 0;
    double factor = o.has("scale") ? o.positive("scale") : 1.0;
    for (const Norm& n : allowed) {
      if (!o.has(n.key)) continue;
      ++count;
      const double target = o.positive(n.key);
      double line_total = 0.0;
      for (const auto& [nm, val] : p.lines)
        line_total += n.photometric ? constants::kKm * observer(ObserverId::Cie1931_2).y(nm) * val : val;
      const double total =
          n.geometric *
          ((lines_only ? 0.0 : (n.photometric ? photometric_total(s) : radiometric_total(s, 300.0, 1e6))) + line_total);
      if (!(total > 0.0))
        o.fail("the spectrum has no " + std::string(n.photometric ? "luminous" : "radiant") + " power to scale", n.key);
      factor = target / total;
      p.description += std::string(", ") + n.key + " " + std::to_string(target);
    }
    if (count > 1) o.fail("give at most one of scale and the photometric/radiometric totals");
    o.done();
    s = s.scaled(factor);
    for (auto& line : p.lines) line.second *= factor;
  }
  // The light's RGB-model colour by exact integration of the piecewise-linear spectrum:
  // the same integral the spectral renderer estimates (the CIE 5 nm summation would differ
  // by up to 1e-3 relative for line spectra such as F11, a quadrature convention, not an
  // RGB-vs-spectral divergence; docs/conventions.md).
  const XYZ xyz = emissive_xyz(s, observer(c.observer), {TristimulusMethod::Exact});
  Eigen::Vector3d X(xyz.X, xyz.Y, xyz.Z);
  const Observer& ob = observer(c.observer);
  for (const auto& [nm, val] : p.lines) {
    const XYZ cmf = ob.at(nm);
    X += constants::kKm * val * Eigen::Vector3d(cmf.X, cmf.Y, cmf.Z);
  }
  p.rgb = rgb_to_native_xyz_matrix(c.space).inverse() * X;
  p.spectral = s;
  return p;
}

}  // namespace spectrad::scene::json_values
