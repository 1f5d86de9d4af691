// spectrad brdf albedo | eval | check
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "brdf_options.h"
#include "cli_common.h"
#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/merl.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/brdf/table.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/io/text.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/validate/brdf_check.h"

namespace spectrad::cli {
namespace {

// One line per wavelength, except that a run of wavelengths whose lines would read the same is
// one line ("400-700 nm (16 wavelengths): f = 0.15915494 1/sr"): a grey BRDF prints once.
void print_per_wavelength(const SampledWavelengths& l, const std::string& indent,
                          const std::function<std::string(std::size_t)>& line) {
  for (std::size_t i = 0; i < l.size();) {
    const std::string text = line(i);
    std::size_t j = i + 1;
    while (j < l.size() && line(j) == text) ++j;
    std::cout << indent << fmt(l.nm(i));
    if (j - i > 1)
      std::cout << "-" << fmt(l.nm(j - 1)) << " nm (" << j - i << " wavelengths): ";
    else
      std::cout << " nm: ";
    std::cout << text << "\n";
    i = j;
  }
}

using namespace spectrad::brdf;
namespace registry = spectrad::brdf;
constexpr double kDeg = warp::kPi / 180.0;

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
  bool hemispherical = false, incident = false, no_check = false;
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
  io.sampling_check = !o.no_check;
  const auto e = o.hemispherical
                     ? integrators::hemispherical_albedo(*f, l, io)
                     : integrators::directional_albedo(*f, warp::spherical(std::cos(o.theta_o * kDeg), 0.0), l, io);
  const bool single = l.size() == 1;
  Json j;
  j["model"] = f->name();
  {
    const ParametersUsed used = parameters_used(o.model);
    j["model_parameters"] = used.values;
    j["defaulted_parameters"] = used.defaulted;
  }
  j["method"] = e.method;
  j["theta_o_deg"] = o.theta_o;
  if (!single)
    j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  else
    j["wavelength_nm"] = l.nm(0);
  j["albedo"] = values(e.value, single);
  j["error_estimate"] = values(e.error, single);
  j["error_basis"] = e.error_basis;
  j["error_is_bound"] = e.error_is_bound;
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
  print_per_wavelength(l, "  ", [&](std::size_t i) {
    const auto k = static_cast<Eigen::Index>(i);
    return fmt(e.value[k], 8) + " +- " + fmt(e.error[k], 2);
  });
  std::cout << "  error: " << e.error_basis << (e.error_is_bound ? "" : " (not a bound)") << "\n";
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
  {
    const ParametersUsed used = parameters_used(o.model);
    j["model_parameters"] = used.values;
    j["defaulted_parameters"] = used.defaulted;
  }
  j["f"] = values(v, l.size() == 1);
  j["unit"] = "1/sr";
  if (l.size() > 1) j["wavelengths_nm"] = std::vector<double>(l.nm().begin(), l.nm().end());
  if (o.common.json) return print_json(j);
  print_per_wavelength(l, "",
                       [&](std::size_t i) { return "f = " + fmt(v[static_cast<Eigen::Index>(i)], 8) + " 1/sr"; });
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
  {
    const ParametersUsed used = parameters_used(o.model);
    j["model_parameters"] = used.values;
    j["defaulted_parameters"] = used.defaulted;
  }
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

// ---- brdf list: the registry as text, JSON, the docs' tables and the scene schema ----

struct ListOptions {
  CommonOptions common;
  std::string format = "text";
};

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt(v, 17);
}

// The parameters of a model as the docs write them: `name` (default), alternatives as
// `a` or `b` + `c`.
std::string params_markdown(const registry::ModelSpec& m) {
  std::vector<std::string> parts, done;
  for (const auto& p : m.params) {
    if (std::find(done.begin(), done.end(), p.name) != done.end()) continue;
    const registry::ModelSpec::OneOf* one = nullptr;
    for (const auto& o : m.alternatives)
      for (const auto& g : o.groups)
        if (std::find(g.begin(), g.end(), p.name) != g.end()) one = &o;
    if (one) {
      std::string t;
      for (const auto& g : one->groups) {
        std::string gs;
        for (const auto& n : g) {
          gs += (gs.empty() ? "" : " + ") + ("`" + n + "`");
          done.push_back(n);
        }
        t += (t.empty() ? "" : " or ") + gs;
      }
      parts.push_back(t);
      continue;
    }
    parts.push_back("`" + p.name + "`" + (p.default_value ? " (" + *p.default_value + ")" : std::string()));
    done.push_back(p.name);
  }
  std::string out;
  for (const auto& x : parts) out += (out.empty() ? "" : ", ") + x;
  return out;
}

std::string range_text(const registry::ParamSpec& p) {
  if (p.kind == registry::ParamKind::Number) {
    std::string r = std::isinf(p.min) ? "" : (p.min_exclusive ? "> " : ">= ") + number_text(p.min);
    if (!std::isinf(p.max)) r += (r.empty() ? "" : ", ") + ("<= " + number_text(p.max));
    return r;
  }
  std::string c;
  for (const auto& x : p.choices) c += (c.empty() ? "" : ", ") + ("`" + x + "`");
  return c;
}

Json param_schema(const registry::ParamSpec& p) {
  switch (p.kind) {
    case registry::ParamKind::Colour:
    case registry::ParamKind::Index: return Json{{"$ref", "#/$defs/spectrum"}};
    case registry::ParamKind::Metal:
    case registry::ParamKind::Choice: return Json{{"enum", p.choices}};
    case registry::ParamKind::File: return Json{{"type", "string"}};
    case registry::ParamKind::Fresnel: return Json{{"$ref", "#/$defs/fresnel"}};
    case registry::ParamKind::Number: {
      Json j{{"type", "number"}};
      if (!std::isinf(p.min)) j[p.min_exclusive ? "exclusiveMinimum" : "minimum"] = p.min;
      if (!std::isinf(p.max)) j["maximum"] = p.max;
      return j;
    }
  }
  return Json::object();
}

// $defs.material and $defs.fresnel of docs/scene.schema.json (JSON Schema 2020-12): each
// model's keys under an if/then on its type; unevaluatedProperties rejects the others.
Json material_schema() {
  Json types = Json::array(), all_of = Json::array();
  for (const auto& m : registry::models()) {
    types.push_back(m.name);
    Json props = Json::object(), required = Json::array();
    for (const auto& p : m.params) {
      props[p.name] = param_schema(p);
      bool grouped = false;
      for (const auto& o : m.alternatives)
        for (const auto& g : o.groups) grouped = grouped || std::find(g.begin(), g.end(), p.name) != g.end();
      if (!p.default_value && !grouped) required.push_back(p.name);
    }
    Json then{{"properties", props}};
    if (!required.empty()) then["required"] = required;
    Json one_ofs = Json::array();
    for (const auto& o : m.alternatives) {
      Json alts = Json::array();
      for (const auto& g : o.groups) alts.push_back(Json{{"required", g}});
      one_ofs.push_back(Json{{"oneOf", alts}});
    }
    if (!one_ofs.empty()) then["allOf"] = one_ofs;
    all_of.push_back(Json{{"if", {{"properties", {{"type", {{"const", m.name}}}}}}}, {"then", then}});
  }
  Json material{{"type", "object"},
                {"required", {"type"}},
                {"properties", {{"name", {{"type", "string"}}}, {"type", {{"enum", types}}}}},
                {"allOf", all_of},
                {"unevaluatedProperties", false}};
  std::vector<std::string> metals;
  for (const auto& mm : metal_catalogue()) metals.push_back(mm.name);
  Json fresnel{{"type", "object"},
               {"additionalProperties", false},
               {"required", {"type"}},
               {"properties",
                {{"type", {{"enum", {"none", "schlick", "dielectric", "conductor"}}}},
                 {"f0", {{"$ref", "#/$defs/spectrum"}}},
                 {"eta", {{"$ref", "#/$defs/spectrum"}}},
                 {"k", {{"$ref", "#/$defs/spectrum"}}},
                 {"metal", {{"enum", metals}}}}}};
  return Json{{"material", material}, {"fresnel", fresnel}};
}

void run_list(const ListOptions& o) {
  const std::string format = o.common.json ? "json" : o.format;
  if (format == "json") {
    Json j = Json::array();
    for (const auto& m : registry::models()) {
      Json ps = Json::array();
      for (const auto& p : m.params) {
        Json q{{"name", p.name}, {"kind", registry::to_string(p.kind)}, {"unit", p.unit}, {"meaning", p.meaning}};
        q["default"] = p.default_value ? Json(*p.default_value) : Json(nullptr);
        if (p.kind == registry::ParamKind::Number) {
          q["min"] = number_text(p.min);
          q["max"] = number_text(p.max);
          q["min_exclusive"] = p.min_exclusive;
        }
        if (!p.choices.empty()) q["choices"] = p.choices;
        ps.push_back(q);
      }
      Json alts = Json::array();
      for (const auto& a : m.alternatives) alts.push_back(a.groups);
      j.push_back({{"name", m.name},
                   {"summary", m.summary},
                   {"parameters", ps},
                   {"alternatives", alts},
                   {"measured", m.measured}});
    }
    return print_json(Json{{"models", j}});
  }
  if (format == "schema") {
    std::cout << material_schema().dump(1) << "\n";
    return;
  }
  if (format == "markdown") {
    std::cout << "| type | parameters (defaults) | model |\n|---|---|---|\n";
    for (const auto& m : registry::models())
      std::cout << "| `" << m.name << "` | " << params_markdown(m) << " | " << m.summary << " |\n";
    return;
  }
  if (format == "markdown-params") {
    // One row per parameter and meaning/range: a name several models share with the same
    // meaning and range is one row listing them.
    std::cout << "| parameter | kind | unit | range or values | default | meaning | models "
                 "|\n|---|---|---|---|---|---|---|\n";
    struct Row {
      std::string key, text;
      std::vector<std::string> models;
    };
    std::vector<Row> rows;
    for (const auto& m : registry::models())
      for (const auto& p : m.params) {
        std::ostringstream r;
        r << "| `" << p.name << "` | " << registry::to_string(p.kind) << " | " << p.unit << " | " << range_text(p)
          << " | " << (p.default_value ? *p.default_value : "") << " | " << p.meaning << " | ";
        const std::string key = r.str();
        auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& x) { return x.key == key; });
        if (it == rows.end())
          rows.push_back({key, key, {m.name}});
        else
          it->models.push_back(m.name);
      }
    for (const auto& r : rows) {
      std::string users;
      for (const auto& n : r.models) users += (users.empty() ? "" : ", ") + n;
      std::cout << r.text << users << " |\n";
    }
    return;
  }
  if (format != "text")
    throw InputError({"--format", 0, format}, "use text, json, markdown, markdown-params or schema");
  for (const auto& m : registry::models()) {
    std::cout << m.name << ": " << m.summary << "\n";
    for (const auto& p : m.params)
      std::cout << "  " << flag_names(p.name) << "  " << p.meaning
                << (p.default_value ? " (default " + *p.default_value + ")" : std::string()) << "\n";
  }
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
  al->add_option(
        "--method", ao->method,
        "gauss | adaptive | nested | lobe | peak | mc-uniform | mc-cosine | mc-brdf | mis | qmc-sobol | qmc-halton")
      ->capture_default_str();
  al->add_option("--tol", ao->tol, "adaptive, nested: target absolute error")->capture_default_str();
  al->add_flag("--no-check", ao->no_check,
               "Skip the 4096-sample BRDF-sampled cross-check of gauss, adaptive, nested, peak, mc-uniform and "
               "mc-cosine (convergence studies then count only the method's own evaluations; the error estimate "
               "is then not a bound: error_is_bound)");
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
  ev->add_option("--wi", eo->wi, "theta,phi [deg]: towards the light, away from the surface (normal +z)")->required();
  ev->add_option("--wo", eo->wo, "theta,phi [deg]: towards the viewer, away from the surface")->required();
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

  auto lo = std::make_shared<ListOptions>();
  auto* ls = b->add_subcommand("list", "The BRDF registry: every model, its parameters, defaults and ranges");
  ls->add_option("--format", lo->format, "text | json | markdown | markdown-params | schema")->capture_default_str();
  add_json_flag(*ls, lo->common);
  ls->callback([lo] { run_list(*lo); });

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
