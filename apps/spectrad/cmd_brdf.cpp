// spectrad brdf albedo | eval | check
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/check.h"
#include "spectrad/brdf/merl.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/brdf/table.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"

namespace spectrad::cli {
namespace {

using namespace spectrad::brdf;
constexpr double kDeg = warp::kPi / 180.0;

struct ModelOptions {
  std::string model = "lambert", albedo = "0.8", kd = "0.5", ks = "0.5", ior, material, fresnel = "auto",
              masking = "height-correlated";
  double exponent = 20.0, alpha = 0.3, alpha_x = std::nan(""), alpha_y = std::nan(""), sigma_deg = 20.0;
};

// A number or a spectrum name/file.
Spectrum param(const std::string& text, const std::string& option) {
  if (auto v = parse_finite_double(text)) return constant_spectrum(*v, {text, "", "1", "--" + option});
  return resolve_spectrum(text, option);
}

void add_model_options(CLI::App& cmd, ModelOptions& m) {
  cmd.add_option("--model", m.model,
                 "lambert | phong-classic | phong-normalized | blinn-phong | ward | oren-nayar | ggx | beckmann | "
                 "mirror | dielectric")
      ->capture_default_str();
  cmd.add_option("--albedo", m.albedo, "Lambert/mirror reflectance: a number or a spectrum (e.g. TCS09)")
      ->capture_default_str();
  cmd.add_option("--kd", m.kd, "Diffuse coefficient (number or spectrum)")->capture_default_str();
  cmd.add_option("--ks", m.ks, "Specular coefficient (number or spectrum)")->capture_default_str();
  cmd.add_option("--exponent", m.exponent, "Phong / Blinn-Phong exponent")->capture_default_str();
  cmd.add_option("--alpha", m.alpha, "Microfacet roughness")->capture_default_str();
  cmd.add_option("--alpha-x", m.alpha_x, "Anisotropic roughness along x");
  cmd.add_option("--alpha-y", m.alpha_y, "Anisotropic roughness along y");
  cmd.add_option("--ior", m.ior, "n (dielectric) or n,k (conductor) for Fresnel");
  cmd.add_option("--material", m.material, "Au | Ag | Cu | Al | BK7 | fused-silica (spectral Fresnel)");
  cmd.add_option("--fresnel", m.fresnel, "none | dielectric | conductor | schlick | auto (from --ior/--material)")
      ->capture_default_str();
  cmd.add_option("--masking", m.masking, "height-correlated | separable")->capture_default_str();
  cmd.add_option("--sigma", m.sigma_deg, "Oren-Nayar facet slope deviation [deg]")->capture_default_str();
}

FresnelSpec make_fresnel_from_index(const ModelOptions& m);

FresnelSpec make_fresnel(const ModelOptions& m) {
  if (m.fresnel != "auto" && m.fresnel != "none" && m.fresnel != "dielectric" && m.fresnel != "conductor" &&
      m.fresnel != "schlick")
    throw InputError({"--fresnel", 0, m.fresnel}, "use auto, none, dielectric, conductor or schlick");
  if (m.fresnel == "none") return FresnelSpec::none();
  if (!m.material.empty() && !m.ior.empty())
    throw InputError({"--material", 0, ""}, "--material and --ior exclude each other");
  const FresnelSpec f = make_fresnel_from_index(m);
  using K = FresnelSpec::Kind;
  if (m.fresnel == "dielectric" && f.kind != K::Dielectric)
    throw InputError({"--fresnel", 0, "dielectric"}, "needs a real index (--ior N or a glass --material)");
  if (m.fresnel == "conductor" && f.kind != K::Conductor)
    throw InputError({"--fresnel", 0, "conductor"},
                     "needs a complex index (--ior n,k with k > 0 or a metal --material)");
  return f;
}

FresnelSpec make_fresnel_from_index(const ModelOptions& m) {
  if (!m.material.empty()) {
    if (is_metal(m.material)) {
      const auto [n, k] = metal(m.material).index_spectra(WavelengthGrid::regular(300, 1000, 5));
      return FresnelSpec::conductor(n, k);
    }
    const SellmeierGlass& gl = glass(m.material);
    const WavelengthGrid gg = WavelengthGrid::regular(std::max(300.0, gl.min_nm), std::min(1000.0, gl.max_nm), 5);
    std::vector<double> v;
    for (double x : gg.nm()) v.push_back(gl.index(x));
    return FresnelSpec::dielectric(
        Spectrum(gg, v, Extrapolation::Error, {gl.name, "refractive index", "1", gl.source}));
  }
  if (!m.ior.empty()) {
    const std::size_t commas = std::count(m.ior.begin(), m.ior.end(), ',');
    const auto v = parse_numbers(m.ior, commas + 1, "ior");
    if (v.size() > 2 || v[0] <= 0.0 || (v.size() == 2 && v[1] < 0.0))
      throw InputError({"--ior", 0, m.ior}, "give n > 0 or n,k with k >= 0");
    if (v.size() == 2 && v[1] > 0.0) return FresnelSpec::conductor(constant_spectrum(v[0]), constant_spectrum(v[1]));
    if (m.fresnel == "schlick") {
      const double r0 = ((v[0] - 1) / (v[0] + 1)) * ((v[0] - 1) / (v[0] + 1));
      return FresnelSpec::schlick(constant_spectrum(r0));
    }
    return FresnelSpec::dielectric(constant_spectrum(v[0]));
  }
  if (m.fresnel != "auto") throw InputError({"--fresnel", 0, m.fresnel}, "needs --ior or --material");
  return FresnelSpec::none();
}

BrdfPtr make_model(const ModelOptions& m) {
  if (m.model.rfind("merl:", 0) == 0) return make_merl(m.model.substr(5));
  if (m.model.rfind("table:", 0) == 0) return read_brdf_table(m.model.substr(6));
  if (m.model == "lambert") return make_lambert(param(m.albedo, "albedo"));
  if (m.model == "phong-classic") return make_phong_classic(param(m.kd, "kd"), param(m.ks, "ks"), m.exponent);
  if (m.model == "phong-normalized") return make_phong_normalized(param(m.kd, "kd"), param(m.ks, "ks"), m.exponent);
  if (m.model == "blinn-phong") return make_blinn_phong(param(m.kd, "kd"), param(m.ks, "ks"), m.exponent);
  if (m.model == "mirror") return make_mirror(param(m.albedo, "albedo"));
  if (m.model == "ward")
    return make_ward(param(m.kd, "kd"), param(m.ks, "ks"), std::isnan(m.alpha_x) ? m.alpha : m.alpha_x,
                     std::isnan(m.alpha_y) ? m.alpha : m.alpha_y);
  if (m.model == "oren-nayar") return make_oren_nayar(param(m.albedo, "albedo"), m.sigma_deg * kDeg);
  if (m.model == "dielectric") {
    const FresnelSpec f = make_fresnel(m);
    if (f.kind != FresnelSpec::Kind::Dielectric)
      throw InputError({"--ior", 0, ""}, "a smooth dielectric needs --ior N or a glass --material");
    return make_smooth_dielectric(f.eta);
  }
  if (m.model == "ggx" || m.model == "beckmann") {
    MicrofacetParams p;
    p.distribution = m.model == "ggx" ? Distribution::GGX : Distribution::Beckmann;
    p.alpha_x = std::isnan(m.alpha_x) ? m.alpha : m.alpha_x;
    p.alpha_y = std::isnan(m.alpha_y) ? m.alpha : m.alpha_y;
    if (m.masking == "height-correlated")
      p.masking = Masking::HeightCorrelated;
    else if (m.masking == "separable")
      p.masking = Masking::Separable;
    else
      throw InputError({"--masking", 0, m.masking}, "use height-correlated or separable");
    p.fresnel = make_fresnel(m);
    return make_microfacet(p);
  }
  throw InputError({"--model", 0, m.model}, "unknown model");
}

Vec3 direction(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 2, option);
  if (!(v[0] >= 0.0 && v[0] <= 90.0)) throw InputError({"--" + option, 0, text}, "theta must be in [0, 90] degrees");
  return warp::spherical(std::cos(v[0] * kDeg), v[1] * kDeg);
}

SampledWavelengths wavelengths(double single) {
  if (!std::isnan(single)) {
    if (!(single > 0.0)) throw InputError({"--wavelength-nm", 0, std::to_string(single)}, "must be > 0");
    return SampledWavelengths::single(single);
  }
  SampledWavelengths l;
  for (double x = 400.0; x <= 700.0; x += 20.0) l.add(x, 1.0);
  return l;
}

Json values(const SampledSpectrum& v, bool single) {
  if (single) return v[0];
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

struct AlbedoOptions {
  CommonOptions common;
  ModelOptions model;
  double theta_o = 0.0, wavelength = std::nan("");
  std::string method = "gauss";
  int samples = 4096, gauss_n = 64;
  std::uint64_t seed = 1;
  double tol = 1e-6;
  bool hemispherical = false, incident = false;
};

void run_albedo(const AlbedoOptions& o) {
  if (!(o.theta_o >= 0.0 && o.theta_o <= 90.0))
    throw InputError({"--theta-o-deg", 0, std::to_string(o.theta_o)}, "must be in [0, 90]");
  if (o.incident && o.hemispherical)
    throw InputError({"--incident", 0, ""}, "give either --incident or --hemispherical");
  const BrdfPtr f = o.incident ? make_transposed(make_model(o.model)) : make_model(o.model);
  const SampledWavelengths l = wavelengths(o.wavelength);
  integrators::Options io;
  io.method = integrators::parse_method(o.method);
  io.samples = o.samples;
  io.gauss_n = o.gauss_n;
  io.seed = o.seed;
  io.tolerance = o.tol;
  const auto e = o.hemispherical
                     ? integrators::hemispherical_albedo(*f, l, io)
                     : integrators::directional_albedo(*f, warp::spherical(std::cos(o.theta_o * kDeg), 0.0), l, io);
  const bool single = l.size() == 1;
  Json j;
  j["model"] = f->name();
  j["method"] = e.method;
  j["theta_o_deg"] = o.theta_o;
  if (!single)
    j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  else
    j["wavelength_nm"] = l.nm(0);
  j["albedo"] = values(e.value, single);
  j["error_estimate"] = values(e.error, single);
  j["evaluations"] = e.evaluations;
  j["invalid_samples"] = e.invalid_samples;
  j["counters"] = Json{{"invalid", e.invalid_samples}, {"nan", e.nan_samples}, {"inf", e.inf_samples}};
  if (e.effective_samples > 0.0) j["effective_samples"] = e.effective_samples;
  if (e.variance.size()) j["variance"] = values(e.variance, single);
  j["seed"] = o.seed;
  j["kind"] = o.hemispherical ? "hemispherical-hemispherical" : o.incident ? "directional-incident" : "directional";
  if (o.model.model.rfind("merl:", 0) == 0) j["rgb_to_spectral"] = merl_promotion();
  if (!o.hemispherical)
    if (auto a = f->albedo(warp::spherical(std::cos(o.theta_o * kDeg), 0.0), l)) j["closed_form"] = values(*a, single);
  if (o.common.json) return print_json(j);
  std::cout << f->name() << " albedo at theta_o = " << fmt(o.theta_o) << " deg (" << e.method << ", " << e.evaluations
            << " evaluations)\n";
  for (std::size_t i = 0; i < l.size(); ++i)
    std::cout << "  " << fmt(l.nm(i)) << " nm: " << fmt(e.value[static_cast<Eigen::Index>(i)], 8) << " +- "
              << fmt(e.error[static_cast<Eigen::Index>(i)], 2) << "\n";
}

struct EvalOptions {
  CommonOptions common;
  ModelOptions model;
  std::string wi, wo;
  double wavelength = std::nan("");
};

void run_eval(const EvalOptions& o) {
  const BrdfPtr f = make_model(o.model);
  const SampledWavelengths l = wavelengths(o.wavelength);
  const SampledSpectrum v = f->eval(direction(o.wi, "wi"), direction(o.wo, "wo"), l);
  Json j;
  j["model"] = f->name();
  j["f"] = values(v, l.size() == 1);
  j["unit"] = "1/sr";
  if (l.size() > 1) j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  if (o.common.json) return print_json(j);
  for (std::size_t i = 0; i < l.size(); ++i)
    std::cout << fmt(l.nm(i)) << " nm: f = " << fmt(v[static_cast<Eigen::Index>(i)], 8) << " 1/sr\n";
}

struct CheckCliOptions {
  CommonOptions common;
  ModelOptions model;
  std::uint64_t seed = 12345;
  int samples = 200000;
};

int run_check(const CheckCliOptions& o) {
  const BrdfPtr f = make_model(o.model);
  CheckOptions co;
  co.seed = o.seed;
  co.chi2_samples = o.samples;
  const auto r = check_brdf(*f, co);
  Json j;
  j["model"] = f->name();
  j["flags"] = describe_flags(f->flags());
  Json checks = Json::array();
  bool unexpected = false;
  for (const auto& c : r) {
    checks.push_back(
        {{"name", c.name}, {"passed", c.passed}, {"expected", c.expected}, {"figure", c.figure}, {"detail", c.detail}});
    if (c.expected && !c.passed) unexpected = true;
  }
  j["checks"] = checks;
  j["unexpected_failures"] = unexpected;
  if (o.common.json) {
    Json clean = j;
    for (auto& c : clean["checks"])
      if (!std::isfinite(c["figure"].get<double>())) c["figure"] = nullptr;
    std::cout << clean.dump(2) << "\n";
  } else {
    std::cout << f->name() << " (" << describe_flags(f->flags()) << ")\n";
    for (const auto& c : r)
      std::cout << "  " << (c.passed ? "pass" : (c.expected ? "FAIL" : "fail (expected: the model does not claim it)"))
                << "  " << c.name << "  " << fmt(c.figure, 4) << "  " << c.detail << "\n";
  }
  return unexpected ? 1 : 0;
}

struct TabulateOptions {
  ModelOptions model;
  std::string format = "merl", out, resolution = "32,32,33", wavelengths = "400,450,500,550,600,650,700,750";
  bool force = false;
};

void run_tabulate(const TabulateOptions& o) {
  if (o.format != "merl" && o.format != "table") throw InputError({"--format", 0, o.format}, "use merl or table");
  std::error_code ec;
  if (std::filesystem::exists(o.out, ec) && !o.force)
    throw InputError({o.out, 0, "-o"}, "exists; pass --force to replace it");
  const BrdfPtr f = make_model(o.model);
  if (o.format == "merl") {
    write_merl(*f, o.out);
    std::cout << "wrote " << o.out << " (MERL 90 x 90 x 180, " << f->name() << " at 650/550/440 nm)\n";
    return;
  }
  const auto res = parse_numbers(o.resolution, 3, "resolution");
  TableResolution r;
  r.theta_h = static_cast<int>(res[0]);
  r.theta_d = static_cast<int>(res[1]);
  r.phi_d = static_cast<int>(res[2]);
  const std::size_t commas = std::count(o.wavelengths.begin(), o.wavelengths.end(), ',');
  r.wavelengths_nm = parse_numbers(o.wavelengths, commas + 1, "wavelengths");
  write_brdf_table(*f, o.out, r, "spectrad brdf tabulate --model " + o.model.model);
  std::cout << "wrote " << o.out << " (spectrad-brdf-table 1, " << f->name() << ")\n";
}

}  // namespace

void register_brdf(CLI::App& app) {
  auto* b =
      app.add_subcommand("brdf", "BRDF evaluation, directional albedo by several integrators, consistency checks");
  b->require_subcommand(1);

  auto ao = std::make_shared<AlbedoOptions>();
  auto* al = b->add_subcommand("albedo", "Directional albedo with the method's own error estimate");
  add_model_options(*al, ao->model);
  al->add_option("--theta-o-deg", ao->theta_o, "Viewing angle [deg]")->capture_default_str();
  al->add_option("--wavelength-nm", ao->wavelength, "One wavelength (default: 400-700 nm every 20 nm)");
  al->add_option("--method", ao->method,
                 "gauss | adaptive | lobe | mc-uniform | mc-cosine | mc-brdf | mis | qmc-sobol | qmc-halton")
      ->capture_default_str();
  al->add_option("--tol", ao->tol, "adaptive: target absolute error")->capture_default_str();
  al->add_flag("--hemispherical", ao->hemispherical, "Hemispherical-hemispherical albedo instead of directional");
  al->add_flag("--incident", ao->incident,
               "The reflected fraction of light arriving from --theta-o-deg (integral over the outgoing directions); "
               "differs from the directional albedo only for non-reciprocal models");
  al->add_option("--samples", ao->samples, "MC / QMC samples")->capture_default_str();
  al->add_option("--gauss-n", ao->gauss_n, "Gauss-Legendre nodes in cos(theta)")->capture_default_str();
  al->add_option("--seed", ao->seed, "Random seed")->capture_default_str();
  add_json_flag(*al, ao->common);
  al->callback([ao] { run_albedo(*ao); });

  auto eo = std::make_shared<EvalOptions>();
  auto* ev = b->add_subcommand("eval", "f_r(wi, wo) [1/sr]");
  add_model_options(*ev, eo->model);
  ev->add_option("--wi", eo->wi, "theta,phi [deg]")->required();
  ev->add_option("--wo", eo->wo, "theta,phi [deg]")->required();
  ev->add_option("--wavelength-nm", eo->wavelength, "One wavelength");
  add_json_flag(*ev, eo->common);
  ev->callback([eo] { run_eval(*eo); });

  auto co = std::make_shared<CheckCliOptions>();
  auto* ch = b->add_subcommand("check", "Consistency harness: chi2, weight identity, reciprocity, energy, furnace");
  add_model_options(*ch, co->model);
  ch->add_option("--seed", co->seed, "Seed of the chi2 test")->capture_default_str();
  ch->add_option("--samples", co->samples, "chi2 samples per viewing angle")->capture_default_str();
  add_json_flag(*ch, co->common);
  ch->callback([co] {
    if (run_check(*co) != 0) throw Error("a check the model claims to pass failed (see the report)");
  });

  auto to = std::make_shared<TabulateOptions>();
  auto* tb = b->add_subcommand("tabulate", "Write a model as a MERL .binary file or a spectral BRDF table");
  add_model_options(*tb, to->model);
  tb->add_option("--format", to->format, "merl | table")->capture_default_str();
  tb->add_option("--resolution", to->resolution, "table: theta_h,theta_d,phi_d nodes")->capture_default_str();
  tb->add_option("--wavelengths", to->wavelengths, "table: wavelengths [nm]")->capture_default_str();
  tb->add_option("-o,--output", to->out, "Output file")->required();
  tb->add_flag("--force", to->force, "Replace an existing file");
  tb->callback([to] { run_tabulate(*to); });
}

}  // namespace spectrad::cli
