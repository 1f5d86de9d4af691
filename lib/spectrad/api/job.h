#pragma once
// Jobs: what the command line and the Python module offer, declared once.
//
// A job is a name ("optics refract"), one line of summary, its parameters (api/params.h) and
// a function from bound arguments to a report. The command line builds its subcommand's
// options from the parameters (--name, '_' -> '-') and prints the report as JSON; Python's
// `spectrad.run(name, **kwargs)` and the generated `spectrad.optics_refract(...)` take the
// same names as keywords and return the report as a dict. Both call Job::run, so the same
// request gives the same numbers, bit for bit, and the same refusal.
//
// Every job also has a typed C++ entry point (its request and report structs, e.g.
// api/optics_jobs.h), which Job::run fills from the arguments and which validates the request
// itself: a C++ caller, the command line and Python are held to one set of rules.
//
// Reports are JSON values (nlohmann::ordered_json; keys in a fixed order, numbers as doubles
// or integers, vectors as arrays, absent values as null): the command line prints them with
// 17 significant digits, which read back to the same doubles.
#include <atomic>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "spectrad/api/params.h"

namespace spectrad::api {

using Report = nlohmann::ordered_json;

/// The arguments of one call checked against a job's parameters: every name known (or a
/// deprecated spelling of one, recorded in `warnings`), none given twice, every required one
/// present. Getters convert to the parameter's type (params.h) and fall back to its default;
/// std::nullopt when neither was given.
class Bound {
 public:
  Bound(const std::string& job, const std::vector<ParamSpec>& params, const Args& args);
  const std::string& job() const { return job_; }
  bool given(std::string_view name) const;
  std::optional<double> number(std::string_view name) const;
  std::optional<Vec3> vector3(std::string_view name) const;
  std::optional<std::vector<double>> numbers(std::string_view name) const;
  std::optional<std::string> text(std::string_view name) const;
  /// A repeatable Text parameter's values.
  std::optional<std::vector<std::string>> texts(std::string_view name) const;
  /// A Points parameter's groups of numbers.
  std::optional<std::vector<std::vector<double>>> points(std::string_view name) const;
  /// A Number parameter's value as a whole number (integer parameters).
  std::optional<std::int64_t> integer(std::string_view name) const;
  /// A Names parameter's names.
  std::optional<std::vector<std::string>> names(std::string_view name) const;
  /// A Spectrum parameter's value: a number or a name.
  std::optional<std::variant<double, std::string>> spectrum(std::string_view name) const;
  /// A Choice parameter's value as its choice's name (an alias given is mapped to it).
  std::optional<std::string> choice(std::string_view name) const;
  bool flag(std::string_view name) const;
  /// Deprecated spellings used: "'old' is deprecated: use 'new' (removed in V)".
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  const ParamSpec& spec(std::string_view name) const;
  const Value* value(std::string_view name) const;
  std::string job_;
  const std::vector<ParamSpec>* params_;
  std::vector<std::pair<std::size_t, Value>> values_;  // (index into params, value)
  std::vector<std::string> warnings_;
};

/// What a long job (a render) tells while it runs and is told, from the front end that runs it;
/// every member optional. The library never reads the terminal or the signals itself.
struct RunContext {
  /// Progress of a stage ("spectral+rgb", "rgb"): work done of total, never decreasing.
  std::function<void(const std::string& stage, int done, int total)> progress;
  /// Set (by a signal handler, Ctrl-C) to stop the job between tiles: render::Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// A line for people that is not part of the report ("adaptive: a pilot of 16 spp, ...").
  std::function<void(const std::string&)> note;
};

struct Job {
  std::string name;     ///< "group verb": the command line's subcommand path
  std::string summary;  ///< one line
  std::vector<ParamSpec> params;
  std::function<Report(const Bound&)> run_bound;
  /// Valid requests, each a teaching case (the docs show them; the parity test starts from them
  /// and derives its invalid cases from the parameters).
  std::vector<Args> examples;
  /// A long job's entry point instead of run_bound: it reports progress and can be cancelled
  /// (the command line then adds --quiet and stops on Ctrl-C).
  std::function<Report(const Bound&, const RunContext&)> run_in_context = {};

  /// The parameter called `name` (Error if the job has none: a programming error).
  const ParamSpec& param(std::string_view name) const;
  /// Binds `args` and runs the job; deprecation warnings go to `warnings` when given.
  Report run(const Args& args, std::vector<std::string>* warnings = nullptr, const RunContext& context = {}) const;
  bool long_running() const { return static_cast<bool>(run_in_context); }
  /// Python's name for it: "optics refract" -> "optics_refract".
  std::string python_name() const;
};

/// Every job, in the order the docs list them.
const std::vector<Job>& jobs();
/// The job called `name`; InputError naming the choices otherwise.
const Job& job(std::string_view name);

/// The release that drops the deprecated spellings accepted today (CHANGELOG.md's rule: a
/// renamed parameter keeps its old spelling, with a warning, for one minor version).
inline constexpr const char* kDeprecatedRemovedIn = "0.3.0";

/// The version of spectrad (CHANGELOG.md's newest release): "0.2.0".
const char* version();

}  // namespace spectrad::api
