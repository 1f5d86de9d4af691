#pragma once
// The BRDF registry: every model declares here, once, its name, its parameters (name, kind,
// unit, default, range, one-line meaning, the edge values the stress sweep tries) and its
// factory. The scene reader (scene/scene_json.cpp), `spectrad brdf` (its options are the
// registry's parameters, with the same names: field `rho_d` is flag `--rho-d` or `--rho_d`),
// the stress sweep (validate/stress) and the docs' parameter tables and the scene schema
// (`spectrad brdf list --markdown | --schema`, checked against docs/ by a test) all come from
// it. Adding a model means its own file with its class, factory and ModelSpec, its tests,
// and one line in registry.cpp.
//
// A model instance is built for one colour model: ModelArgs holds each colour or index
// parameter in both models (DualParam) and hands the factory the one it builds for.
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/fresnel.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/types.h"

namespace spectrad::brdf {

/// How a parameter is given and what it is.
enum class ParamKind {
  Colour,  ///< a reflectance-like spectrum [1]: a number, a spectrum name or file, or RGB
  Index,   ///< a refractive index or extinction coefficient [1]: a number, spectrum or glass name
  Metal,   ///< a metal of the Lorentz-Drude catalogue (optics/metals.h): gives eta and k
  Number,  ///< a real number within [min, max]
  Choice,  ///< one of `choices`
  File,    ///< a file path (measured BRDFs)
  Fresnel  ///< a Fresnel factor: {type, eta, k, f0, metal} (brdf/fresnel.h)
};
const char* to_string(ParamKind k);

struct ParamSpec {
  std::string name;  ///< the same in scene files and on the command line
  ParamKind kind = ParamKind::Number;
  std::string unit;     ///< "1", "deg", ...
  std::string meaning;  ///< one line
  /// The value taken when the parameter is absent (text, as a user writes it); none: required
  /// unless it belongs to one of the model's alternatives.
  std::optional<std::string> default_value;
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  ///< Choice (and Metal: the catalogue's names)
  /// Old spellings the command line still accepts, with a warning, for one minor version
  /// (CHANGELOG.md's deprecation rule).
  std::vector<std::string> deprecated_names;
};

/// A colour or index parameter in both colour models.
struct DualParam {
  Param spectral, rgb;
  const Param& in(bool rgb_model) const { return rgb_model ? rgb : spectral; }
};

/// A Fresnel factor as given: type none | schlick (f0) | dielectric (eta) | conductor (metal,
/// or eta and k).
struct FresnelArgs {
  FresnelSpec::Kind type = FresnelSpec::Kind::None;
  std::optional<DualParam> eta, k, f0;
  std::string metal;
};

class ModelArgs;

/// A model as built: the instance, for transmissive models the one seen from inside (index
/// inverted), and whether its transmission depends on wavelength (dispersion).
struct BuiltModel {
  BrdfPtr outside, inside;
  bool dispersive = false;
};

struct ModelSpec {
  std::string name;
  std::string summary;  ///< one line, with its citation
  std::vector<ParamSpec> params;
  /// Exactly one of `groups` must be given in full, and no member of another group: e.g.
  /// alpha, or alpha_x and alpha_y; metal, or eta and k.
  struct OneOf {
    std::vector<std::vector<std::string>> groups;
  };
  std::vector<OneOf> alternatives;
  std::function<BuiltModel(const ModelArgs&)> make;
  /// Parameter sets (name -> value text) at the model's numerical edges, for the stress
  /// sweep; `quick` ones run in `spectrad stress --quick` too.
  struct EdgeCase {
    std::string suffix;
    std::map<std::string, std::string> values;
    bool quick = true;
  };
  std::vector<EdgeCase> edges;
  bool measured = false;  ///< needs a file: the stress sweep and the examples skip it
  const ParamSpec* param(std::string_view name) const;
};

/// Every model, in registration order.
const std::vector<ModelSpec>& models();
/// The model named `name` (InputError listing the known names otherwise).
const ModelSpec& model(std::string_view name);

/// A model's parameter values for one colour model. Readers set what the user gave (numbers
/// are checked against the spec's range here); factories read them, with the spec's defaults
/// for what was not given. Errors are InputError naming the parameter as the field.
class ModelArgs {
 public:
  ModelArgs(const ModelSpec& spec, bool rgb_model, RgbSpace space = RgbSpace::LinRec709,
            ObserverId observer = ObserverId::Cie1931_2);

  void set(const std::string& name, DualParam value);
  void set(const std::string& name, double value);
  void set(const std::string& name, std::string text);  ///< Choice, Metal, File
  void set(const std::string& name, FresnelArgs value);
  /// InputError for a parameter the model does not have, a missing required one, or an
  /// incomplete alternative.
  void check() const;

  const ModelSpec& spec() const { return spec_; }
  bool rgb_model() const { return rgb_; }
  RgbSpace space() const { return space_; }
  ObserverId observer() const { return observer_; }
  bool given(const std::string& name) const;
  /// A colour or index parameter in the instance's model (the default when not given).
  Param param(const std::string& name) const;
  /// ... in both models (Colour, Index).
  DualParam dual(const std::string& name) const;
  double number(const std::string& name) const;
  std::string text(const std::string& name) const;
  /// The Fresnel factor in the instance's model (FresnelSpec::none() when not given).
  FresnelSpec fresnel(const std::string& name) const;
  /// The metal's n and k as DualParams (RGB model values as for any index).
  std::pair<DualParam, DualParam> metal(const std::string& name) const;
  /// A DualParam from a spectrum: its RGB-model value in this set's space and observer.
  DualParam dual_of(const Spectrum& s) const;

 private:
  const ParamSpec& spec_of(const std::string& name) const;
  const ModelSpec& spec_;
  bool rgb_;
  RgbSpace space_;
  ObserverId observer_;
  std::map<std::string, DualParam> params_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, FresnelArgs> fresnels_;
};

/// A parameter's value as a front end hands it over: a number, or text (a spectrum name or
/// file, a glass, a metal, a choice, a path).
using ModelValue = std::variant<double, std::string>;

/// Builds `spec` from values (name -> number or text): numbers as they are (a Colour or Index
/// number is a constant; non-finite numbers are refused); text as build_from_text reads it. A
/// Fresnel parameter's fields as the separate entries "eta", "k", "f0", "metal" beside its
/// type. InputError names the parameter as the field.
BuiltModel build_from_values(const ModelSpec& spec, const std::map<std::string, ModelValue>& values, bool rgb_model,
                             RgbSpace space = RgbSpace::LinRec709, ObserverId observer = ObserverId::Cie1931_2);

/// Builds `spec` from text values (name -> text, as on the command line or in the stress
/// sweep's edge cases): numbers; Colour and Index as a number or a spectrum name or file
/// (Index also a glass name); a Fresnel parameter's fields as the separate entries "eta",
/// "k", "f0", "metal" beside its type. InputError names the parameter as the field.
BuiltModel build_from_text(const ModelSpec& spec, const std::map<std::string, std::string>& values, bool rgb_model,
                           RgbSpace space = RgbSpace::LinRec709, ObserverId observer = ObserverId::Cie1931_2);

}  // namespace spectrad::brdf
