#pragma once
// The parameters of a job as both front ends hand them over, and their one conversion.
//
// A job (api/job.h) declares its request's fields once, as ParamSpecs: name, kind, unit,
// range, default, one line of help. The command line fills a field from text ("1.5",
// "0,0,1"), Python from a number, a sequence or a string; both arrive here as a Value and are
// converted and checked by the same code, so a value refused by one front end is refused by
// the other with the same words (InputError{source = the job, field = the parameter}).
//
// Conventions fixed here, for every job:
//   - numbers must be finite (NaN and infinities are refused, never passed on) and inside the
//     parameter's range;
//   - a direction is any finite, non-zero 3-vector; it is normalised, d / |d| (a zero vector
//     has no direction and is refused);
//   - a choice is one of the registry's names (the error lists them).
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace spectrad::api {

using Vec3 = Eigen::Vector3d;

/// A value as a front end hands it over: nothing, a flag, a number, text (the command line
/// gives every value as text), numbers (a Python sequence) or names (several texts: a
/// command-line option given several values, a Python list of strings).
/// Groups of numbers (a Python list of pairs) are a Points parameter's.
using Value = std::variant<std::monostate, bool, double, std::string, std::vector<double>, std::vector<std::string>,
                           std::vector<std::vector<double>>>;

enum class Kind {
  Number,     ///< one finite number in the parameter's range
  Direction,  ///< three finite numbers, not all zero; normalised
  Numbers,    ///< `count` finite numbers, each in the range ("a,b" on the command line)
  Text,       ///< a name or a file path
  Spectrum,   ///< a finite number (a constant), or a spectrum's name or file
  Names,      ///< one or more names or files ("a,b" or several values on the command line)
  Choice,     ///< one of `choices`
  Flag,       ///< true or false
  Points,     ///< one or more groups of `count` finite numbers, each in the range (a repeatable "x,y" option)
};

/// The name of a kind as the docs and Python's docstrings show it ("number", "3-vector", ...).
const char* kind_name(Kind k);

/// A closed, open or half-open interval of allowed numbers.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  /// "> 0", ">= 0, <= 90", "" (any finite number).
  std::string describe() const;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
};

struct ParamSpec {
  std::string name;  ///< snake_case field name: Python's keyword; the command line's flag is --name, '_' -> '-'
  Kind kind = Kind::Number;
  std::string unit;     ///< "nm", "W", "deg", "1" (dimensionless); empty for text, choices and flags
  std::string help;     ///< one line, without the unit or the default
  Value default_value;  ///< what the job uses when the argument is not given (monostate: none)
  bool required = false;
  Range range;                       ///< Number and Numbers (each component)
  std::size_t count = 0;             ///< Numbers: how many
  bool positional = false;           ///< the command line takes it without --name (in the parameters' order)
  bool integer = false;              ///< Number: a whole number (integers up to 2^53 travel exactly as doubles)
  char short_name = '\0';            ///< the command line's one-letter spelling as well ('o': -o), if any
  std::vector<std::string> choices;  ///< Choice
  std::vector<std::pair<std::string, std::string>> choice_aliases;  ///< Choice: (other spelling, its choice)
  std::vector<std::string> deprecated_names;                        ///< old spellings, still accepted with a warning
  std::vector<std::string> aliases;  ///< other spellings, accepted without a warning ("color" for "colour")
  /// Text: given several times, each value whole (commas included: a light "dir:0,0,1:1,1,1").
  bool repeatable = false;
  /// A work budget (samples, evaluations): its upper bound is valid but slow to run, so the
  /// examples and the parity test do not try it.
  bool budget = false;
};

/// A parameter with the four fields every one has; the rest are set on the result.
ParamSpec param(std::string name, Kind kind, std::string unit, std::string help);

/// The parameter called `name` (spectrad::Error if there is none: a programming error).
const ParamSpec& find_param(const std::vector<ParamSpec>& params, std::string_view name);

/// The arguments of one call, in the order given: (parameter name, value).
struct Arg {
  std::string name;
  Value value;
};
using Args = std::vector<Arg>;

/// Conversions of a Value to the parameter's type (text is parsed; "nan" and "inf" parse, so
/// that the check below words its refusal the same for both front ends): InputError({job, 0,
/// spec.name}, why) when the value has the wrong type or does not parse.
double to_number(const ParamSpec& spec, const Value& v, const std::string& job);
Vec3 to_vector3(const ParamSpec& spec, const Value& v, const std::string& job);
std::vector<double> to_numbers(const ParamSpec& spec, const Value& v, const std::string& job);
std::string to_text(const ParamSpec& spec, const Value& v, const std::string& job);
bool to_flag(const ParamSpec& spec, const Value& v, const std::string& job);
/// A Names parameter: every name, in order (text is split at commas; empty names refused).
std::vector<std::string> to_names(const ParamSpec& spec, const Value& v, const std::string& job);
/// A repeatable Text parameter: every value, in order (none empty).
std::vector<std::string> to_texts(const ParamSpec& spec, const Value& v, const std::string& job);
/// A Points parameter: each group of spec.count numbers (text "x,y" per group; one group may be
/// given as a flat sequence).
std::vector<std::vector<double>> to_points(const ParamSpec& spec, const Value& v, const std::string& job);
/// A Spectrum parameter: a number (text that reads as one is one; NaN and infinities are
/// refused) or a name.
std::variant<double, std::string> to_spectrum(const ParamSpec& spec, const Value& v, const std::string& job);

/// The one validation of typed values, used by every job's typed entry point (so a C++ caller
/// who fills a request by hand is held to the same rules): a finite number inside the range;
/// each of several numbers so; a direction finite and non-zero, returned normalised; a choice
/// among spec.choices or their aliases (returned as the choice's index). InputError({job, 0, spec.name}, why)
/// otherwise.
double check_number(const ParamSpec& spec, double v, const std::string& job);
/// check_number, then a whole number ("2.5 is not an integer" otherwise).
std::int64_t check_integer(const ParamSpec& spec, double v, const std::string& job);
void check_numbers(const ParamSpec& spec, const std::vector<double>& v, const std::string& job);
Vec3 check_direction(const ParamSpec& spec, const Vec3& v, const std::string& job);
std::size_t check_choice(const ParamSpec& spec, const std::string& v, const std::string& job);

/// Integers travel as doubles: every integer up to 2^53 is exact (the largest seed a job takes).
inline constexpr double kMaxExactInteger = 9007199254740992.0;

/// Two whole numbers in [lo, hi] written "AxB" (a size, a grid), or "A,B" too when `comma`;
/// std::nullopt for anything else (each caller words its refusal).
std::optional<std::pair<int, int>> parse_int_pair(const std::string& text, double lo, double hi, bool comma = false);

/// A value as help and error messages show it: "1.5", "0,0,1", "Au", "true"; "" for none.
std::string value_text(const Value& v);

/// The items with `separator` between them.
std::string join(const std::vector<std::string>& items, const char* separator);
/// "a | b | c".
std::string join_choices(const std::vector<std::string>& choices);

}  // namespace spectrad::api
