#include "spectrad/api/brdf_model.h"

#include <algorithm>

#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"

namespace spectrad::api {
namespace {

// The registry's parameters, one per distinct name, in registration order, each described by
// the first model that has it (with the models that share it).
struct Shared {
  const brdf::ParamSpec* first;
  std::vector<std::string> models;
};

const std::vector<Shared>& shared_params() {
  static const std::vector<Shared> all = [] {
    std::vector<Shared> out;
    for (const brdf::ModelSpec& m : brdf::models())
      for (const brdf::ParamSpec& p : m.params) {
        auto it = std::find_if(out.begin(), out.end(), [&](const Shared& s) { return s.first->name == p.name; });
        if (it == out.end())
          out.push_back({&p, {m.name}});
        else
          it->models.push_back(m.name);
      }
    return out;
  }();
  return all;
}

ParamSpec api_param(const Shared& s) {
  const brdf::ParamSpec& p = *s.first;
  std::string models;
  for (const std::string& m : s.models) models += (models.empty() ? "" : ", ") + m;
  std::string help = p.meaning + " (" + models + (p.default_value ? "; default " + *p.default_value : "") + ")";
  ParamSpec a;
  switch (p.kind) {
    case brdf::ParamKind::Number:
      a = param(p.name, Kind::Number, p.unit, help);
      // The range is the model's (checked when it is built: models sharing a name may differ).
      break;
    case brdf::ParamKind::Colour:
    case brdf::ParamKind::Index: a = param(p.name, Kind::Spectrum, p.unit, help); break;
    case brdf::ParamKind::Metal:
    case brdf::ParamKind::Choice:
      a = param(p.name, Kind::Choice, "", help);
      a.choices = p.choices;
      break;
    case brdf::ParamKind::File: a = param(p.name, Kind::Text, "", help); break;
    case brdf::ParamKind::Fresnel:
      a = param(p.name, Kind::Choice, "", help + "; auto: from metal, eta and k, f0 or ior");
      a.choices = brdf::fresnel_kind_names().names();
      a.choices.insert(a.choices.begin(), "auto");
      break;
  }
  for (const std::string& old : p.deprecated_names) a.deprecated_names.push_back(old);
  return a;
}

brdf::ModelValue typed_default(const brdf::ParamSpec& p) {
  if (p.kind == brdf::ParamKind::Number || p.kind == brdf::ParamKind::Colour || p.kind == brdf::ParamKind::Index)
    if (const auto v = parse_finite_double(*p.default_value)) return *v;
  return *p.default_value;
}

brdf::ModelValue model_value(const std::variant<double, std::string>& v) {
  if (const double* x = std::get_if<double>(&v)) return *x;
  return std::get<std::string>(v);
}

}  // namespace

std::vector<ParamSpec> brdf_model_params(const std::string& model_param) {
  std::string names;
  for (const brdf::ModelSpec& m : brdf::models()) names += (names.empty() ? "" : " | ") + m.name;
  const bool own = model_param == "model";
  ParamSpec model = param(model_param, Kind::Text, "",
                          (own ? "the model: " : "the detector's BRDF model, for the flux it reflects: ") + names +
                              " (merl:FILE and table:FILE are shorthands for file)");
  if (own) model.default_value = std::string("lambert");
  std::vector<ParamSpec> out{model};
  for (const Shared& s : shared_params()) out.push_back(api_param(s));
  out.push_back(param("ior", Kind::Numbers, "1", "shorthand: n (a dielectric's eta) or n,k (a conductor's)"));
  out.push_back(param("material", Kind::Text, "",
                      "shorthand: a metal (Au, Ag, Cu, Al: metal) or a glass (N-BK7, BK7, fused-silica: eta)"));
  // The registry has no f0 of its own: Schlick's F0 is given as the shorthand.
  out.push_back(param("f0", Kind::Spectrum, "1", "Schlick's reflectance at normal incidence (fresnel schlick)"));
  return out;
}

BrdfModelRequest brdf_model_request(const Bound& b, const std::string& model_param) {
  BrdfModelRequest r;
  if (auto m = b.text(model_param)) r.model = *m;
  for (const Shared& s : shared_params()) {
    const std::string& name = s.first->name;
    if (!b.given(name)) continue;
    switch (s.first->kind) {
      case brdf::ParamKind::Number: r.values[name] = *b.number(name); break;
      case brdf::ParamKind::Colour:
      case brdf::ParamKind::Index: r.values[name] = model_value(*b.spectrum(name)); break;
      case brdf::ParamKind::Metal:
      case brdf::ParamKind::Choice:
      case brdf::ParamKind::Fresnel: r.values[name] = *b.choice(name); break;
      case brdf::ParamKind::File: r.values[name] = *b.text(name); break;
    }
  }
  if (b.given("ior")) r.ior = *b.numbers("ior");
  if (b.given("material")) r.material = *b.text("material");
  if (b.given("f0")) r.f0 = model_value(*b.spectrum("f0"));
  return r;
}

ResolvedBrdf resolve(const BrdfModelRequest& q, const std::string& job) {
  std::string name = q.model;
  std::map<std::string, brdf::ModelValue> v = q.values;
  for (const char* prefix : {"merl:", "table:"})
    if (name.rfind(prefix, 0) == 0) {
      v["file"] = name.substr(std::string(prefix).size());
      name = std::string(prefix).substr(0, std::string(prefix).size() - 1);
    }
  const brdf::ModelSpec& spec = brdf::model(name);
  if (q.material && q.ior) throw InputError({job, 0, "material"}, "material and ior exclude each other");
  if (q.material) {
    if (is_metal(*q.material)) {
      v["metal"] = *q.material;
    } else {
      (void)glass(*q.material);  // InputError for a name that is neither
      v["eta"] = *q.material;
    }
  }
  if (q.ior) {
    const std::vector<double>& n = *q.ior;
    if (n.empty() || n.size() > 2 || !(n[0] > 0.0) || !std::isfinite(n[0]) ||
        (n.size() == 2 && !(n[1] >= 0.0 && std::isfinite(n[1]))))
      throw InputError({job, 0, "ior"}, "give n > 0 or n,k with k >= 0 (finite)");
    v["eta"] = n[0];
    if (n.size() == 2 && n[1] > 0.0) v["k"] = n[1];
  }
  if (q.f0) v["f0"] = *q.f0;
  if (spec.param("fresnel") != nullptr) {
    auto it = v.find("fresnel");
    const std::string type = it == v.end() ? "auto" : std::get<std::string>(it->second);
    std::string resolved = type;
    if (type == "auto") {
      resolved = v.count("metal") || v.count("k") ? "conductor"
                 : v.count("f0")                  ? "schlick"
                 : v.count("eta")                 ? "dielectric"
                                                  : "none";
    } else if (type == "schlick" && !v.count("f0") && v.count("eta")) {
      // Schlick from an index: F0 = ((n - 1) / (n + 1))^2 (Schlick 1994, eq. 24).
      const double* n = std::get_if<double>(&v["eta"]);
      if (!n) throw InputError({job, 0, "ior"}, "Schlick's F0 from an index needs a number");
      v["f0"] = ((*n - 1) / (*n + 1)) * ((*n - 1) / (*n + 1));
    }
    v["fresnel"] = resolved;
    if (resolved == "none")
      for (const char* field : {"eta", "k", "metal", "f0"}) v.erase(field);
  }
  return {&spec, v};
}

brdf::BuiltModel build(const ResolvedBrdf& r, bool rgb) { return brdf::build_from_values(*r.spec, r.values, rgb); }

Report parameters_json(const ResolvedBrdf& r) {
  Report values = Report::object(), defaulted = Report::array();
  std::map<std::string, brdf::ModelValue> all = r.values;
  for (const brdf::ParamSpec& p : r.spec->params)
    if (!all.count(p.name) && p.default_value) {
      all[p.name] = typed_default(p);
      defaulted.push_back(p.name);
    }
  for (const auto& [name, v] : all) {
    if (const double* x = std::get_if<double>(&v))
      values[name] = *x;
    else
      values[name] = std::get<std::string>(v);
  }
  return {{"model_parameters", values}, {"defaulted_parameters", defaulted}};
}

}  // namespace spectrad::api
