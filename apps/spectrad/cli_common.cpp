#include "cli_common.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"

namespace spectrad::cli {

void add_json_flag(CLI::App& cmd, CommonOptions& o) {
  cmd.add_flag("--json", o.json, "Machine-readable JSON on stdout (numbers at full precision)");
}

void require_finite(const Json& j, const std::string& path) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw Error("internal error: non-finite number at " + path);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(it.value(), path + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
  }
}

void print_json(const Json& j) {
  require_finite(j);
  std::cout << j.dump(2) << "\n";
}

OcioPipeline pipeline_from_environment() {
  if (const char* env = std::getenv("OCIO"); env && *env) return OcioPipeline::from_file(env);
  return OcioPipeline::builtin();
}

void write_file_atomically(const std::string& path, const std::string& text, bool force) {
  std::error_code ec;
  if (!force && std::filesystem::exists(path, ec))
    throw InputError({path, 0, "-o"}, "exists; pass --force to replace it");
  io::write_file_atomically(
      path, [&](std::ostream& out) { out << text; }, force);
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> v;
  for (const auto& cell : text::split_cells(text)) {
    auto x = parse_finite_double(cell);
    if (!x) throw InputError({"--" + option, 0, text}, "'" + cell + "' is not a finite number");
    v.push_back(*x);
  }
  if (v.size() != count)
    throw InputError({"--" + option, 0, text},
                     "expected " + std::to_string(count) + " comma-separated numbers, got " + std::to_string(v.size()));
  return v;
}

Spectrum spectrum_by_name(const std::string& name, const std::string& option, Extrapolation files) {
  return spectrum_or_metal(name, option, files);
}

namespace {
// The subcommand that ran: the deepest one the parse selected.
const CLI::App* selected(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) return selected(*sub);
  return &app;
}
}  // namespace

namespace {

// The subcommand's spelling of a parameter (--ior-in, or a positional's name); empty if it has none.
std::string option_of(const CLI::App& cmd, const std::string& field) {
  std::string flag = field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  for (const std::string& name : {"--" + flag, "--" + field, field})  // the last: a positional
    if (cmd.get_option_no_throw(name) != nullptr) return name;
  return {};
}

// A reason's `parameter` references in the subcommand's spelling: `spp` -> --spp.
std::string with_flags(const std::string& reason, const CLI::App& cmd) {
  std::string out;
  std::size_t i = 0;
  while (i < reason.size()) {
    const std::size_t open = reason.find('`', i), close = open == std::string::npos ? open : reason.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string name = reason.substr(open + 1, close - open - 1);
    const std::string option = option_of(cmd, name);
    out += reason.substr(i, open - i) + (option.empty() ? name : option);
    i = close + 1;
  }
  return out + reason.substr(i);
}

}  // namespace

std::string input_error_message(const InputError& e, const CLI::App& app) {
  // The library names fields ("samples", "gauss_n"), never flags; where the subcommand that
  // ran has an option for the field, the message names that option.
  const InputLocation& w = e.where();
  const CLI::App* cmd = selected(app);
  const std::string reason = with_flags(e.reason(), *cmd);
  const std::string name = w.line > 0 || w.field.empty() ? std::string() : option_of(*cmd, w.field);
  if (name.empty()) return with_flags(e.what(), *cmd);
  // A file the option named comes first; a library context (no path) follows the flag.
  const bool file = w.source.find_first_of("/.") != std::string::npos;
  if (file) return w.source + ": " + reason + " (" + name + ")";
  return name + ": " + reason + (w.source.empty() ? std::string() : " (" + w.source + ")");
}

Json stats_json(const render::DeltaEStats& s) {
  return Json{
      {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}, {"frac_gt_1", s.frac_gt_1}, {"frac_gt_2_3", s.frac_gt_2_3}};
}

std::string fmt(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace spectrad::cli
