#include "spectrad/brdf/registry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spectrad/brdf/detail/model_specs.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::brdf {

const char* to_string(ParamKind k) {
  switch (k) {
    case ParamKind::Colour: return "colour";
    case ParamKind::Index: return "index";
    case ParamKind::Metal: return "metal";
    case ParamKind::Number: return "number";
    case ParamKind::Choice: return "choice";
    case ParamKind::File: return "file";
    case ParamKind::Fresnel: return "fresnel";
  }
  return "?";
}

const std::vector<ModelSpec>& models() {
  // The registration: one line per model.
  static const std::vector<ModelSpec> all = {
      specs::lambert(),    specs::oren_nayar(), specs::phong_classic(), specs::phong_normalized(), specs::blinn_phong(),
      specs::ward(),       specs::ggx(),        specs::beckmann(),      specs::conductor(),        specs::mirror(),
      specs::dielectric(), specs::merl(),       specs::table(),
  };
  return all;
}

const ModelSpec& model(std::string_view name) {
  std::string known;
  for (const ModelSpec& m : models()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw InputError({"brdf", 0, "model"}, "unknown model '" + std::string(name) + "' (" + known + ")");
}

const ParamSpec* ModelSpec::param(std::string_view n) const {
  for (const ParamSpec& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

ModelArgs::ModelArgs(const ModelSpec& spec, bool rgb_model, RgbSpace space, ObserverId observer)
    : spec_(spec), rgb_(rgb_model), space_(space), observer_(observer) {}

const ParamSpec& ModelArgs::spec_of(const std::string& name) const {
  const ParamSpec* p = spec_.param(name);
  if (!p) {
    std::string known;
    for (const ParamSpec& q : spec_.params) known += (known.empty() ? "" : ", ") + q.name;
    throw InputError({"brdf " + spec_.name, 0, name},
                     "is not a parameter of " + spec_.name + (known.empty() ? "" : " (" + known + ")"));
  }
  return *p;
}

namespace {
[[noreturn]] void wrong_kind(const ModelSpec& m, const ParamSpec& p, const char* want) {
  throw InputError({"brdf " + m.name, 0, p.name},
                   std::string("is a ") + to_string(p.kind) + " parameter, not a " + want);
}
}  // namespace

void ModelArgs::set(const std::string& name, DualParam value) {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Colour && p.kind != ParamKind::Index) wrong_kind(spec_, p, "spectrum");
  params_[name] = std::move(value);
}

void ModelArgs::set(const std::string& name, double v) {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Number) wrong_kind(spec_, p, "number");
  const bool below = p.min_exclusive ? !(v > p.min) : !(v >= p.min);
  if (!std::isfinite(v) || below || !(v <= p.max)) {  // the message only when it is needed (textures set per hit)
    std::ostringstream m;
    if (!std::isfinite(v))
      m << "must be finite";
    else if (below)
      m << "must be " << (p.min_exclusive ? "> " : ">= ") << p.min;
    else
      m << "must be <= " << p.max;
    throw InputError({"brdf " + spec_.name, 0, name}, m.str());
  }
  numbers_[name] = v;
}

void ModelArgs::set(const std::string& name, std::string text) {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Choice && p.kind != ParamKind::Metal && p.kind != ParamKind::File)
    wrong_kind(spec_, p, "name");
  if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), text) == p.choices.end()) {
    std::string known;
    for (const auto& c : p.choices) known += (known.empty() ? "" : ", ") + c;
    throw InputError({"brdf " + spec_.name, 0, name}, "'" + text + "' is not one of " + known);
  }
  texts_[name] = std::move(text);
}

void ModelArgs::set(const std::string& name, FresnelArgs value) {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Fresnel) wrong_kind(spec_, p, "Fresnel factor");
  const std::string where = "brdf " + spec_.name;
  using K = FresnelSpec::Kind;
  const K t = value.type;
  if (t == K::Schlick && !value.f0) throw InputError({where, 0, "f0"}, "a Schlick Fresnel factor needs f0");
  if (t == K::Dielectric && !value.eta) throw InputError({where, 0, "eta"}, "a dielectric Fresnel factor needs eta");
  if (t == K::Conductor && value.metal.empty() && !(value.eta && value.k))
    throw InputError({where, 0, "metal"}, "a conductor's Fresnel factor needs metal, or eta and k");
  // A field of a factor that is none would be ignored: `ggx alpha=0.3 metal=Au` gave an
  // untinted lobe.
  if (t == K::None) {
    const char* field = !value.metal.empty() ? "metal" : value.eta ? "eta" : value.k ? "k" : value.f0 ? "f0" : nullptr;
    if (field)
      throw InputError({where, 0, field}, "belongs to the Fresnel factor '" + name +
                                              "', which is none: give its type (conductor for metal, eta and k; "
                                              "dielectric for eta; schlick for f0)");
  }
  if (!value.metal.empty() && !is_metal(value.metal))
    throw InputError({where, 0, "metal"}, "'" + value.metal + "' is not a known metal");
  fresnels_[name] = std::move(value);
}

bool ModelArgs::given(const std::string& name) const {
  return params_.count(name) || numbers_.count(name) || texts_.count(name) || fresnels_.count(name);
}

void ModelArgs::check() const {
  auto in_a_group = [&](const std::string& n) {
    for (const auto& one : spec_.alternatives)
      for (const auto& g : one.groups)
        if (std::find(g.begin(), g.end(), n) != g.end()) return true;
    return false;
  };
  for (const ParamSpec& p : spec_.params)
    if (!p.default_value && !given(p.name) && !in_a_group(p.name))
      throw InputError({"brdf " + spec_.name, 0, p.name}, "is required");
  for (const auto& one : spec_.alternatives) {
    std::string text;
    int complete = 0, touched = 0;
    for (const auto& g : one.groups) {
      const auto n = std::count_if(g.begin(), g.end(), [&](const std::string& m) { return given(m); });
      complete += n == static_cast<std::ptrdiff_t>(g.size()) ? 1 : 0;
      touched += n > 0 ? 1 : 0;
      std::string names;
      for (const auto& m : g) names += (names.empty() ? "" : " and ") + m;
      text += (text.empty() ? "" : ", or ") + names;
    }
    if (complete != 1 || touched != 1)
      throw InputError({"brdf " + spec_.name, 0, one.groups.front().front()}, "give " + text + " (one of them)");
  }
}

Param ModelArgs::param(const std::string& name) const {
  // A given value is copied once (textured materials build their model at every hit).
  if (const auto it = params_.find(name); it != params_.end()) {
    const ParamSpec& p = spec_of(name);
    if (p.kind != ParamKind::Colour && p.kind != ParamKind::Index) wrong_kind(spec_, p, "spectrum");
    return it->second.in(rgb_);
  }
  return dual(name).in(rgb_);
}

DualParam ModelArgs::dual(const std::string& name) const {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Colour && p.kind != ParamKind::Index) wrong_kind(spec_, p, "spectrum");
  if (const auto it = params_.find(name); it != params_.end()) return it->second;
  if (!p.default_value) throw InputError({"brdf " + spec_.name, 0, name}, "is required");
  const auto v = parse_finite_double(*p.default_value);
  if (!v) throw Error("brdf registry: default of " + spec_.name + "." + name + " is not a number");
  return {Param(*v), Param(*v)};
}

double ModelArgs::number(const std::string& name) const {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Number) wrong_kind(spec_, p, "number");
  if (const auto it = numbers_.find(name); it != numbers_.end()) return it->second;
  if (!p.default_value) throw InputError({"brdf " + spec_.name, 0, name}, "is required");
  const auto v = parse_finite_double(*p.default_value);
  if (!v) throw Error("brdf registry: default of " + spec_.name + "." + name + " is not a number");
  return *v;
}

std::string ModelArgs::text(const std::string& name) const {
  const ParamSpec& p = spec_of(name);
  if (const auto it = texts_.find(name); it != texts_.end()) return it->second;
  if (!p.default_value) throw InputError({"brdf " + spec_.name, 0, name}, "is required");
  return *p.default_value;
}

DualParam ModelArgs::dual_of(const Spectrum& s) const {
  return {Param(s), Param::rgb(rgb_model_reflectance(s, space_, observer_))};
}

std::pair<DualParam, DualParam> ModelArgs::metal(const std::string& name) const {
  const std::string m = texts_.count(name) ? texts_.at(name) : name;
  // n and k every 5 nm over the range of Rakic et al. 1998's fit; refused beyond it.
  const auto [n, k] = spectrad::metal(m).index_spectra();
  return {dual_of(n), dual_of(k)};
}

FresnelSpec ModelArgs::fresnel(const std::string& name) const {
  const ParamSpec& p = spec_of(name);
  if (p.kind != ParamKind::Fresnel) wrong_kind(spec_, p, "Fresnel factor");
  const auto it = fresnels_.find(name);
  if (it == fresnels_.end()) return FresnelSpec::none();
  const FresnelArgs& f = it->second;
  if (f.type == FresnelSpec::Kind::Schlick) return FresnelSpec::schlick(f.f0->in(rgb_));
  if (f.type == FresnelSpec::Kind::Dielectric) return FresnelSpec::dielectric(f.eta->in(rgb_));
  if (f.type == FresnelSpec::Kind::Conductor) {
    if (!f.metal.empty()) {
      const auto [n, k] = spectrad::metal(f.metal).index_spectra();
      return FresnelSpec::conductor(dual_of(n).in(rgb_), dual_of(k).in(rgb_));
    }
    return FresnelSpec::conductor(f.eta->in(rgb_), f.k->in(rgb_));
  }
  return FresnelSpec::none();
}

// ---- text values (the command line, the stress sweep) ----------------------------------

namespace {

// A number, a glass (Index) or a spectrum name or file.
DualParam text_param(const ModelArgs& a, const std::string& text, const std::string& field, bool index) {
  if (const auto v = parse_finite_double(text)) return {Param(*v), Param(*v)};
  if (index) {
    for (const auto& g : glass_catalogue())
      if (g.name == text || (text == "BK7" && g.name == "N-BK7")) {
        const SellmeierGlass gl = glass(text);
        return a.dual_of(Spectrum::analytic([gl](double nm) { return gl.index(nm); }, gl.min_nm, gl.max_nm,
                                            Extrapolation::Clamp, {gl.name, "refractive index", "1", gl.source}));
      }
  }
  if (!index && is_metal(text)) return a.dual_of(metal_reflectance_spectrum(metal(text)));
  return a.dual_of(resolve_spectrum(text, field));
}

// A Colour or Index parameter from a number (a constant) or text (text_param).
DualParam value_param(const ModelArgs& a, const ModelValue& v, const std::string& spec, const std::string& field,
                      bool index) {
  if (const double* x = std::get_if<double>(&v)) {
    if (!std::isfinite(*x)) throw InputError({"brdf " + spec, 0, field}, "must be a finite number, not nan or inf");
    return {Param(*x), Param(*x)};
  }
  return text_param(a, std::get<std::string>(v), field, index);
}

std::string value_text(const ModelValue& v, const std::string& spec, const std::string& field) {
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  throw InputError({"brdf " + spec, 0, field}, "must be a name, not a number");
}

}  // namespace

BuiltModel build_from_values(const ModelSpec& spec, const std::map<std::string, ModelValue>& values, bool rgb_model,
                             RgbSpace space, ObserverId observer) {
  ModelArgs a(spec, rgb_model, space, observer);
  const ParamSpec* fresnel = nullptr;
  for (const ParamSpec& p : spec.params)
    if (p.kind == ParamKind::Fresnel) fresnel = &p;
  FresnelArgs f;
  bool fresnel_given = false;
  for (const auto& [name, value] : values) {
    // A Fresnel parameter's fields, for a model that has no parameter of that name itself.
    if (fresnel && !spec.param(name) && (name == "eta" || name == "k" || name == "f0" || name == "metal")) {
      fresnel_given = true;
      if (name == "metal")
        f.metal = value_text(value, spec.name, name);
      else
        (name == "eta" ? f.eta : name == "k" ? f.k : f.f0) = value_param(a, value, spec.name, name, name != "f0");
      continue;
    }
    const ParamSpec* p = spec.param(name);
    if (!p) throw InputError({"brdf " + spec.name, 0, name}, "is not a parameter of " + spec.name);
    switch (p->kind) {
      case ParamKind::Colour:
      case ParamKind::Index: a.set(name, value_param(a, value, spec.name, name, p->kind == ParamKind::Index)); break;
      case ParamKind::Number: {
        std::optional<double> v;
        if (const double* x = std::get_if<double>(&value))
          v = std::isfinite(*x) ? std::optional<double>(*x) : std::nullopt;
        else
          v = parse_finite_double(std::get<std::string>(value));
        if (!v)
          throw InputError({"brdf " + spec.name, 0, name},
                           "'" +
                               (std::holds_alternative<double>(value) ? std::to_string(std::get<double>(value))
                                                                      : std::get<std::string>(value)) +
                               "' is not a finite number");
        a.set(name, *v);
        break;
      }
      case ParamKind::Choice:
      case ParamKind::Metal:
      case ParamKind::File: a.set(name, value_text(value, spec.name, name)); break;
      case ParamKind::Fresnel:
        f.type = fresnel_kind_names().parse(value_text(value, spec.name, name), "brdf " + spec.name, name);
        fresnel_given = true;
        break;
    }
  }
  if (fresnel_given) a.set(fresnel->name, f);
  a.check();
  return spec.make(a);
}

BuiltModel build_from_text(const ModelSpec& spec, const std::map<std::string, std::string>& values, bool rgb_model,
                           RgbSpace space, ObserverId observer) {
  std::map<std::string, ModelValue> v;
  for (const auto& [name, text] : values) v.emplace(name, text);
  return build_from_values(spec, v, rgb_model, space, observer);
}

}  // namespace spectrad::brdf
