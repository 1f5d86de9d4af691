#include "spectrad/api/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "spectrad/error.h"
#include "spectrad/io/text.h"

namespace spectrad::api {
namespace {

[[noreturn]] void refuse(const ParamSpec& spec, const std::string& job, const std::string& why) {
  throw InputError({job, 0, spec.name}, why);
}

// A number as printed in messages: shortest round trip up to 17 digits.
std::string number_text(double v) {
  char buf[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// A number from text: the whole token must parse; NaN and infinities parse here (the check
// refuses them with the words it uses for every front end).
double parse_number(const ParamSpec& spec, const std::string& text, const std::string& job) {
  const std::string t = text::trim(text);
  if (auto v = parse_finite_double(t)) return *v;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (!t.empty() && end == t.c_str() + t.size() && !std::isfinite(v)) return v;
  refuse(spec, job, "'" + text + "' is not a number");
}

std::vector<double> parse_list(const ParamSpec& spec, const std::string& text, const std::string& job) {
  std::vector<double> out;
  for (const std::string& cell : text::split_cells(text)) out.push_back(parse_number(spec, cell, job));
  return out;
}

}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Number: return "number";
    case Kind::Direction: return "3-vector";
    case Kind::Numbers: return "numbers";
    case Kind::Text: return "text";
    case Kind::Spectrum: return "spectrum";
    case Kind::Names: return "names";
    case Kind::Choice: return "choice";
    case Kind::Flag: return "flag";
    case Kind::Points: return "points";
  }
  return "?";
}

ParamSpec param(std::string name, Kind kind, std::string unit, std::string help) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.unit = std::move(unit);
  p.help = std::move(help);
  return p;
}

const ParamSpec& find_param(const std::vector<ParamSpec>& params, std::string_view name) {
  for (const ParamSpec& p : params)
    if (p.name == name) return p;
  throw Error("no parameter '" + std::string(name) + "'");
}

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  std::string s;
  if (std::isfinite(lo)) s += (lo_open ? "> " : ">= ") + number_text(lo);
  if (std::isfinite(hi)) s += (s.empty() ? "" : ", ") + std::string(hi_open ? "< " : "<= ") + number_text(hi);
  return s;
}

std::optional<std::pair<int, int>> parse_int_pair(const std::string& text, double lo, double hi, bool comma) {
  const auto cut = text.find_first_of(comma ? "x," : "x");
  if (cut == std::string::npos) return std::nullopt;
  const std::optional<double> a = parse_finite_double(text.substr(0, cut)),
                              b = parse_finite_double(text.substr(cut + 1));
  if (!a || !b) return std::nullopt;
  for (double v : {*a, *b})
    if (!(v >= lo && v <= hi && v == std::floor(v))) return std::nullopt;
  return std::pair{static_cast<int>(*a), static_cast<int>(*b)};
}

std::string value_text(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* d = std::get_if<double>(&v)) return number_text(*d);
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  if (const auto* s = std::get_if<std::vector<std::string>>(&v)) return join(*s, ",");
  const auto numbers = [](const std::vector<double>& n) {
    std::vector<std::string> parts;
    parts.reserve(n.size());
    for (double x : n) parts.push_back(number_text(x));
    return join(parts, ",");
  };
  if (const auto* n = std::get_if<std::vector<double>>(&v)) return numbers(*n);
  if (const auto* g = std::get_if<std::vector<std::vector<double>>>(&v)) {
    std::vector<std::string> groups;
    groups.reserve(g->size());
    for (const auto& n : *g) groups.push_back(numbers(n));
    return join(groups, " ");
  }
  return "";
}

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string s;
  for (const std::string& c : items) {
    if (!s.empty()) s += separator;
    s += c;
  }
  return s;
}

std::string join_choices(const std::vector<std::string>& choices) { return join(choices, " | "); }

double to_number(const ParamSpec& spec, const Value& v, const std::string& job) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* t = std::get_if<std::string>(&v)) return parse_number(spec, *t, job);
  refuse(spec, job, "must be a number");
}

std::vector<double> to_numbers(const ParamSpec& spec, const Value& v, const std::string& job) {
  std::vector<double> out;
  if (const auto* n = std::get_if<std::vector<double>>(&v))
    out = *n;
  else if (const auto* t = std::get_if<std::string>(&v))
    out = parse_list(spec, *t, job);
  else if (const auto* d = std::get_if<double>(&v))
    out = {*d};
  else
    refuse(spec, job, "must be numbers");
  const std::size_t want = spec.kind == Kind::Direction ? 3 : spec.count;
  if (want != 0 && out.size() != want)
    refuse(spec, job, "needs " + std::to_string(want) + " numbers, not " + std::to_string(out.size()));
  return out;
}

Vec3 to_vector3(const ParamSpec& spec, const Value& v, const std::string& job) {
  const std::vector<double> n = to_numbers(spec, v, job);
  if (n.size() != 3) refuse(spec, job, "needs 3 numbers, not " + std::to_string(n.size()));
  return {n[0], n[1], n[2]};
}

std::string to_text(const ParamSpec& spec, const Value& v, const std::string& job) {
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  refuse(spec, job, "must be text");
}

bool to_flag(const ParamSpec& spec, const Value& v, const std::string& job) {
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* t = std::get_if<std::string>(&v)) {
    if (*t == "true" || *t == "1") return true;
    if (*t == "false" || *t == "0") return false;
  }
  refuse(spec, job, "must be true or false");
}

std::vector<std::string> to_names(const ParamSpec& spec, const Value& v, const std::string& job) {
  std::vector<std::string> out;
  const auto split = [&](const std::string& t) {
    for (const std::string& cell : text::split_cells(t)) out.push_back(cell);
  };
  if (const auto* t = std::get_if<std::string>(&v))
    split(*t);
  else if (const auto* l = std::get_if<std::vector<std::string>>(&v))
    for (const std::string& item : *l) split(item);
  else if (!std::holds_alternative<std::vector<double>>(v) || !std::get<std::vector<double>>(v).empty())
    refuse(spec, job, "must be one or more names, none empty");  // (an empty Python list reads as no numbers)
  if (out.empty() || std::any_of(out.begin(), out.end(), [](const std::string& n) { return n.empty(); }))
    refuse(spec, job, "must be one or more names, none empty");
  return out;
}

std::vector<std::string> to_texts(const ParamSpec& spec, const Value& v, const std::string& job) {
  std::vector<std::string> out;
  if (const auto* t = std::get_if<std::string>(&v))
    out.push_back(*t);
  else if (const auto* l = std::get_if<std::vector<std::string>>(&v))
    out = *l;
  else
    refuse(spec, job, "must be text, or a list of texts");
  if (out.empty() || std::any_of(out.begin(), out.end(), [](const std::string& s) { return s.empty(); }))
    refuse(spec, job, "must be one or more texts, none empty");
  return out;
}

std::vector<std::vector<double>> to_points(const ParamSpec& spec, const Value& v, const std::string& job) {
  std::vector<std::vector<double>> out;
  if (const auto* g = std::get_if<std::vector<std::vector<double>>>(&v))
    out = *g;
  else if (const auto* l = std::get_if<std::vector<std::string>>(&v))
    for (const std::string& t : *l) out.push_back(parse_list(spec, t, job));
  else if (const auto* t = std::get_if<std::string>(&v))
    out.push_back(parse_list(spec, *t, job));
  else if (const auto* n = std::get_if<std::vector<double>>(&v))
    out.push_back(*n);
  else
    refuse(spec, job, "must be one or more groups of " + std::to_string(spec.count) + " numbers");
  if (out.empty()) refuse(spec, job, "must be one or more groups of " + std::to_string(spec.count) + " numbers");
  for (const auto& p : out) check_numbers(spec, p, job);
  return out;
}

std::variant<double, std::string> to_spectrum(const ParamSpec& spec, const Value& v, const std::string& job) {
  if (const auto* d = std::get_if<double>(&v)) return check_number(spec, *d, job);
  if (const auto* t = std::get_if<std::string>(&v)) {
    const std::string s = text::trim(*t);
    if (auto x = parse_finite_double(s)) return check_number(spec, *x, job);
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size()) return check_number(spec, x, job);  // nan, inf: refused
    if (s.empty()) refuse(spec, job, "must be a number or a spectrum's name or file");
    return s;
  }
  refuse(spec, job, "must be a number or a spectrum's name or file");
}

double check_number(const ParamSpec& spec, double v, const std::string& job) {
  if (!std::isfinite(v)) refuse(spec, job, number_text(v) + " is not a finite number");
  if (!spec.range.contains(v))
    refuse(spec, job,
           number_text(v) + (spec.unit.empty() || spec.unit == "1" ? "" : " " + spec.unit) + " is out of range: need " +
               spec.range.describe());
  if (spec.integer && v != std::floor(v)) refuse(spec, job, number_text(v) + " is not an integer");
  return v;
}

std::int64_t check_integer(const ParamSpec& spec, double v, const std::string& job) {
  check_number(spec, v, job);
  if (v != std::floor(v)) refuse(spec, job, number_text(v) + " is not an integer");
  return static_cast<std::int64_t>(v);
}

void check_numbers(const ParamSpec& spec, const std::vector<double>& v, const std::string& job) {
  if (spec.count != 0 && v.size() != spec.count)
    refuse(spec, job, "needs " + std::to_string(spec.count) + " numbers, not " + std::to_string(v.size()));
  for (double x : v) check_number(spec, x, job);
}

Vec3 check_direction(const ParamSpec& spec, const Vec3& v, const std::string& job) {
  if (!v.allFinite()) refuse(spec, job, "a direction must be finite");
  // Scaled by its largest component first, so that neither 1e-300 nor 1e300 under- or
  // overflows the norm.
  const double largest = v.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) refuse(spec, job, "must be non-zero: a zero vector has no direction");
  const Vec3 u = v / largest;
  return u / u.norm();
}

std::size_t check_choice(const ParamSpec& spec, const std::string& v, const std::string& job) {
  for (std::size_t i = 0; i < spec.choices.size(); ++i)
    if (spec.choices[i] == v) return i;
  for (const auto& [alias, choice] : spec.choice_aliases)
    if (alias == v) return check_choice(spec, choice, job);
  refuse(spec, job, "'" + v + "': choose one of " + join_choices(spec.choices));
}

}  // namespace spectrad::api
