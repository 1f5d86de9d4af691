#include "spectrad/api/brdf_jobs.h"

#include <cmath>

#include "spectrad/api/vocabularies.h"
#include "spectrad/brdf/merl.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/validate/brdf_check.h"

namespace spectrad::api {
namespace {

constexpr const char* kEval = "brdf eval";
constexpr const char* kAlbedo = "brdf albedo";
constexpr const char* kCheck = "brdf check";

ParamSpec number(const char* name, const char* unit, const char* help, Range r, std::optional<double> d = {}) {
  ParamSpec p = param(name, Kind::Number, unit, help);
  p.range = r;
  if (d) p.default_value = *d;
  return p;
}

ParamSpec budget(ParamSpec p) {
  p.budget = true;
  return p;
}

ParamSpec angles(const char* name, const char* help) {
  ParamSpec p = param(name, Kind::Numbers, "deg", help);
  p.count = 2;
  p.required = true;
  return p;
}

ParamSpec wavelength() {
  return number("wavelength_nm", "nm", "one wavelength (default: 400-700 nm every 20 nm)", Range::positive());
}

// An integer parameter's value (the job refuses a fraction).
std::int64_t integer(const std::vector<ParamSpec>& params, const char* name, double v, const std::string& job) {
  return check_integer(find_param(params, name), v, job);
}

ParamSpec whole(ParamSpec p) {
  p.integer = true;
  return p;
}

std::vector<ParamSpec> with_model(std::vector<ParamSpec> own) {
  std::vector<ParamSpec> p = brdf_model_params();
  p.insert(p.end(), own.begin(), own.end());
  return p;
}

const std::vector<ParamSpec>& eval_params() {
  static const std::vector<ParamSpec> p = with_model({
      angles("wi", "theta,phi: towards the light, away from the surface (normal +z)"),
      angles("wo", "theta,phi: towards the viewer, away from the surface"),
      wavelength(),
  });
  return p;
}

const std::vector<ParamSpec>& albedo_params() {
  static const std::vector<ParamSpec> p = with_model({
      number("theta_o_deg", "deg", "the viewing angle", Range::closed(0.0, 90.0), 0.0),
      wavelength(),
      choice_param("method", integrators::method_names(), "the integrator", integrators::Method::Gauss),
      number("tol", "1", "adaptive, nested: target absolute error", Range::positive(), 1e-6),
      param("no_check", Kind::Flag, "",
            "skip the BRDF-sampled cross-check of the rules and of uniform and cosine sampling (the error is then "
            "not a bound: error_is_bound)"),
      param("hemispherical", Kind::Flag, "", "the hemispherical-hemispherical albedo instead of the directional"),
      param("incident", Kind::Flag, "",
            "the reflected fraction of light arriving from theta_o_deg (the integral over outgoing directions)"),
      whole(budget(number("samples", "1", "MC / QMC samples", Range::closed(2.0, 1e8), 4096.0))),
      whole(number("gauss_n", "1", "Gauss-Legendre nodes in cos(theta)", Range::closed(2.0, 64.0), 64.0)),
      whole(number("seed", "1", "random seed (an integer up to 2^53)", Range::closed(0.0, kMaxExactInteger), 1.0)),
  });
  return p;
}

const std::vector<ParamSpec>& check_params() {
  static const std::vector<ParamSpec> p = with_model({
      whole(number("seed", "1", "seed of the chi2 test (an integer up to 2^53)", Range::closed(0.0, kMaxExactInteger),
                   12345.0)),
      whole(budget(number("samples", "1", "chi2 samples per viewing angle", Range::closed(1000.0, 1e8), 200000.0))),
  });
  return p;
}

Report values(const SampledSpectrum& v, bool single) {
  if (single) return v[0];
  Report a = Report::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

brdf::Vec3 direction(const std::array<double, 2>& deg, const std::string& job, const char* name) {
  if (!std::isfinite(deg[0]) || !std::isfinite(deg[1]))
    throw InputError({job, 0, name}, "theta and phi must be finite numbers [deg]");
  if (!(deg[0] >= 0.0 && deg[0] <= 90.0)) throw InputError({job, 0, name}, "theta must be in [0, 90] deg");
  return warp::spherical(std::cos(deg[0] * constants::kDegree), deg[1] * constants::kDegree);
}

// The model's name and its parameters at the head of every report.
Report model_head(const brdf::Brdf& f, const ResolvedBrdf& m) {
  Report j;
  j["model"] = f.name();
  const Report p = parameters_json(m);
  j["model_parameters"] = p["model_parameters"];
  j["defaulted_parameters"] = p["defaulted_parameters"];
  return j;
}

}  // namespace

Report estimate_json(const integrators::Estimate& e, bool single) {
  Report j;
  j["albedo"] = values(e.value, single);
  j["error_estimate"] = values(e.error, single);
  j["error_basis"] = e.error_basis;
  j["error_is_bound"] = e.error_is_bound;
  j["evaluations"] = e.evaluations;
  j["invalid_samples"] = e.invalid_samples;
  j["counters"] = {{"invalid", e.invalid_samples}, {"nan", e.nan_samples}, {"inf", e.inf_samples}};
  if (e.effective_samples > 0.0) j["effective_samples"] = e.effective_samples;
  if (e.variance.size()) j["variance"] = values(e.variance, single);
  return j;
}

SampledWavelengths brdf_wavelengths(std::optional<double> nm, const std::string& job) {
  if (nm) {
    if (!(*nm > 0.0) || !std::isfinite(*nm)) throw InputError({job, 0, "wavelength_nm"}, "must be finite and > 0");
    return SampledWavelengths::single(*nm);
  }
  SampledWavelengths l;
  for (double x = 400.0; x <= 700.0; x += 20.0) l.add(x, 1.0);
  return l;
}

Report brdf_eval(const BrdfEvalRequest& q) {
  const ResolvedBrdf m = resolve(q.model, kEval);
  const brdf::BrdfPtr f = build(m).outside;
  const SampledWavelengths l = brdf_wavelengths(q.wavelength_nm, kEval);
  const SampledSpectrum v = f->eval(direction(q.wi_deg, kEval, "wi"), direction(q.wo_deg, kEval, "wo"), l);
  Report j = model_head(*f, m);
  j["f"] = values(v, l.size() == 1);
  j["unit"] = "1/sr";
  if (l.size() > 1)
    j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  else
    j["wavelength_nm"] = l.nm(0);
  return j;
}

Report brdf_albedo(const BrdfAlbedoRequest& q) {
  check_number(find_param(albedo_params(), "theta_o_deg"), q.theta_o_deg, kAlbedo);
  check_number(find_param(albedo_params(), "tol"), q.options.tolerance, kAlbedo);
  integer(albedo_params(), "samples", q.options.samples, kAlbedo);
  integer(albedo_params(), "gauss_n", q.options.gauss_n, kAlbedo);
  if (q.incident && q.hemispherical)
    throw InputError({kAlbedo, 0, "incident"}, "give either `incident` or `hemispherical`");
  const ResolvedBrdf m = resolve(q.model, kAlbedo);
  const brdf::BrdfPtr built = build(m).outside;
  const brdf::BrdfPtr f = q.incident ? brdf::make_transposed(built) : built;
  const SampledWavelengths l = brdf_wavelengths(q.wavelength_nm, kAlbedo);
  const brdf::Vec3 wo = warp::spherical(std::cos(q.theta_o_deg * constants::kDegree), 0.0);
  const integrators::Estimate e = q.hemispherical ? integrators::hemispherical_albedo(*f, l, q.options)
                                                  : integrators::directional_albedo(*f, wo, l, q.options);
  const bool single = l.size() == 1;
  Report j = model_head(*f, m);
  j["method"] = e.method;
  j["theta_o_deg"] = q.theta_o_deg;
  if (single)
    j["wavelength_nm"] = l.nm(0);
  else
    j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  j.update(estimate_json(e, single));
  j["seed"] = q.options.seed;
  j["kind"] = q.hemispherical ? "hemispherical-hemispherical" : q.incident ? "directional-incident" : "directional";
  if (m.spec->name == "merl") j["rgb_to_spectral"] = brdf::merl_promotion();
  if (!q.hemispherical)
    if (auto a = f->albedo(wo, l)) j["closed_form"] = values(*a, single);
  return j;
}

Report brdf_check(const BrdfCheckRequest& q) {
  if (q.samples < 1000) throw InputError({kCheck, 0, "samples"}, "must be >= 1000");
  const ResolvedBrdf m = resolve(q.model, kCheck);
  const brdf::BrdfPtr f = build(m).outside;
  brdf::CheckOptions co;
  co.seed = q.seed;
  co.chi2_samples = q.samples;
  const auto results = brdf::check_brdf(*f, co);
  Report j = model_head(*f, m);
  j["flags"] = brdf::describe_flags(f->flags());
  Report checks = Report::array();
  bool unexpected = false;
  for (const auto& c : results) {
    // A figure that is not finite (a check with nothing to measure) is null: no NaN is written.
    checks.push_back({{"name", c.name},
                      {"passed", c.passed},
                      {"expected", c.expected},
                      {"figure", std::isfinite(c.figure) ? Report(c.figure) : Report(nullptr)},
                      {"detail", c.detail}});
    if (c.expected && !c.passed) unexpected = true;
  }
  j["checks"] = checks;
  j["unexpected_failures"] = unexpected;
  return j;
}

namespace {

std::array<double, 2> pair_of(const Bound& b, const char* name) {
  const auto v = *b.numbers(name);
  return {v[0], v[1]};
}

}  // namespace

Job make_brdf_eval_job() {
  using N = std::vector<double>;
  return {kEval,
          "f_r(wi, wo) [1/sr] of a registry model",
          eval_params(),
          [](const Bound& b) {
            return brdf_eval({brdf_model_request(b), pair_of(b, "wi"), pair_of(b, "wo"), b.number("wavelength_nm")});
          },
          {{{"model", std::string("lambert")}, {"albedo", 0.5}, {"wi", N{30, 0}}, {"wo", N{45, 180}}},
           {{"model", std::string("ggx")},
            {"alpha", 0.3},
            {"material", std::string("Au")},
            {"wi", N{30, 0}},
            {"wo", N{30, 180}},
            {"wavelength_nm", 550.0}},
           {{"model", std::string("phong-classic")},
            {"kd", 0.5},
            {"ks", 0.3},
            {"exponent", 20.0},
            {"wi", N{20, 0}},
            {"wo", N{20, 180}}}}};
}

Job make_brdf_albedo_job() {
  return {kAlbedo,
          "Directional albedo of a registry model with the method's own error estimate",
          albedo_params(),
          [](const Bound& b) {
            BrdfAlbedoRequest q;
            q.model = brdf_model_request(b);
            q.theta_o_deg = *b.number("theta_o_deg");
            q.wavelength_nm = b.number("wavelength_nm");
            q.options.method = integrators::parse_method(*b.choice("method"));
            q.options.tolerance = *b.number("tol");
            q.options.sampling_check = !b.flag("no_check");
            q.options.samples = static_cast<int>(integer(albedo_params(), "samples", *b.number("samples"), kAlbedo));
            q.options.gauss_n = static_cast<int>(integer(albedo_params(), "gauss_n", *b.number("gauss_n"), kAlbedo));
            q.options.seed = static_cast<std::uint64_t>(integer(albedo_params(), "seed", *b.number("seed"), kAlbedo));
            q.hemispherical = b.flag("hemispherical");
            q.incident = b.flag("incident");
            return brdf_albedo(q);
          },
          {{{"model", std::string("lambert")}, {"albedo", 0.5}, {"wavelength_nm", 550.0}},
           {{"model", std::string("ggx")},
            {"alpha", 0.2},
            {"metal", std::string("Au")},
            {"theta_o_deg", 60.0},
            {"wavelength_nm", 600.0},
            {"method", std::string("adaptive")}},
           {{"model", std::string("phong-classic")},
            {"kd", 0.5},
            {"ks", 0.5},
            {"exponent", 20.0},
            {"theta_o_deg", 30.0},
            {"wavelength_nm", 550.0},
            {"method", std::string("qmc-sobol")},
            {"samples", 1024.0}}}};
}

Job make_brdf_check_job() {
  return {kCheck,
          "Consistency harness: chi2, weight identity, reciprocity, energy, furnace",
          check_params(),
          [](const Bound& b) {
            BrdfCheckRequest q;
            q.model = brdf_model_request(b);
            q.seed = static_cast<std::uint64_t>(integer(check_params(), "seed", *b.number("seed"), kCheck));
            q.samples = static_cast<int>(integer(check_params(), "samples", *b.number("samples"), kCheck));
            return brdf_check(q);
          },
          {{{"model", std::string("lambert")}, {"albedo", 0.8}, {"samples", 20000.0}},
           {{"model", std::string("oren-nayar")}, {"albedo", 0.5}, {"sigma_deg", 20.0}, {"samples", 20000.0}}}};
}

}  // namespace spectrad::api
