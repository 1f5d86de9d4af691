#include "spectrad/api/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <type_traits>
#include <variant>

#include "spectrad/error.h"

namespace spectrad::api {
namespace {

constexpr const char* kSweep = "sweep";
constexpr std::size_t kMaxPoints = 100000;

[[noreturn]] void refuse(const std::string& why) { throw InputError({kSweep, 0, "axis"}, why); }

// The shortest text that reads back to the same double ("120", "0.1", "1e-300"): params.h's.
std::string exact_text(double v) { return value_text(Value(v)); }

// A whole token as a finite double.
std::optional<double> finite(const std::string& t) {
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (*end != 0 || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The parameter an axis sets: its name as given, or with '-' read as '_' (the command line's
// spelling); nullptr for none.
const ParamSpec* parameter_of(const Job& job, const std::string& axis) {
  std::string snake = axis;
  std::replace(snake.begin(), snake.end(), '-', '_');
  for (const ParamSpec& p : job.params) {
    if (p.name == axis || p.name == snake) return &p;
    for (const auto* names : {&p.aliases, &p.deprecated_names})
      for (const std::string& n : *names)
        if (n == axis || n == snake) return &p;
  }
  return nullptr;
}

// Writes `value` where {name} stands in the text arguments; true if it stood anywhere.
bool substitute(Args& args, const std::string& name, double value) {
  const std::string mark = "{" + name + "}", text = exact_text(value);
  bool placed = false;
  const auto put = [&](std::string& s) {
    for (auto at = s.find(mark); at != std::string::npos; at = s.find(mark, at + text.size())) {
      s.replace(at, mark.size(), text);
      placed = true;
    }
  };
  for (Arg& a : args) {
    if (auto* s = std::get_if<std::string>(&a.value)) put(*s);
    if (auto* l = std::get_if<std::vector<std::string>>(&a.value))
      for (std::string& s : *l) put(s);
  }
  return placed;
}

}  // namespace

std::vector<double> sweep_values(double start, double stop, long n) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k)
    v.push_back(n == 1 ? start : start + (stop - start) * static_cast<double>(k) / static_cast<double>(n - 1));
  return v;
}

SweepAxis parse_sweep_axis(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0) refuse("'" + a + "' is not NAME=START:STOP:N or NAME=v1,v2,...");
  SweepAxis ax{a.substr(0, eq), {}};
  const std::string rest = a.substr(eq + 1);
  const auto c1 = rest.find(':');
  if (c1 == std::string::npos) {  // NAME=v1,v2,...
    std::size_t start = 0;
    while (start <= rest.size()) {
      const auto comma = std::min(rest.find(',', start), rest.size());
      const std::string t = rest.substr(start, comma - start);
      const auto v = finite(t);
      if (!v)
        refuse(std::string("'").append(a).append("': '").append(t).append(
            "' is not a number (NAME=v1,v2,... or NAME=START:STOP:N)"));
      ax.values.push_back(*v);
      start = comma + 1;
    }
    if (ax.values.size() > kMaxPoints) refuse("'" + a + "': more than 100000 values");
    return ax;
  }
  const auto c2 = rest.find(':', c1 + 1);
  if (c2 == std::string::npos) refuse("'" + a + "' is not NAME=START:STOP:N or NAME=v1,v2,...");
  const auto start = finite(rest.substr(0, c1)), stop = finite(rest.substr(c1 + 1, c2 - c1 - 1));
  const auto n = finite(rest.substr(c2 + 1));
  if (!start || !stop || !n || *n != std::floor(*n) || *n < 1 || *n > static_cast<double>(kMaxPoints))
    refuse("'" + a + "': START and STOP must be numbers and N an integer in [1, 100000]");
  ax.values = sweep_values(*start, *stop, static_cast<long>(*n));
  return ax;
}

namespace {

Report value_json(const Value& v) {
  return std::visit(
      [](const auto& x) -> Report {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return nullptr;
        else
          return Report(x);
      },
      v);
}

// What every shard of one sweep shares: the version, the job, the axes and their values, the
// other arguments (in the order given).
Report sweep_identity(const SweepRequest& q) {
  Report axes = Report::array(), args = Report::array();
  for (const SweepAxis& ax : q.axes) axes.push_back({{"name", ax.name}, {"values", ax.values}});
  for (const Arg& a : q.args) args.push_back({{"name", a.name}, {"value", value_json(a.value)}});
  return {{"version", version()}, {"job", q.job}, {"axes", axes}, {"args", args}};
}

}  // namespace

Report sweep(const SweepRequest& q, const RunContext& context) {
  const Job& job = api::job(q.job);
  if (q.axes.empty()) refuse("no axis to sweep: give NAME=START:STOP:N or NAME=v1,v2,...");
  std::size_t points = 1;
  for (const SweepAxis& ax : q.axes) {
    if (ax.values.empty()) refuse("'" + ax.name + "' has no values");
    for (double v : ax.values)
      if (!std::isfinite(v)) refuse("'" + ax.name + "': " + exact_text(v) + " is not a finite number");
    points *= ax.values.size();
    if (points > kMaxPoints) refuse("more than 100000 points");
  }
  std::vector<std::string> fields;
  Report rows = Report::array();
  const bool sharded = q.shard.count > 1;
  const auto [first, last] = render::shard_range(static_cast<int>(points), q.shard);
  for (auto p = static_cast<std::size_t>(first); p < static_cast<std::size_t>(last); ++p) {
    Args args = q.args;
    Report row = Report::object();
    if (sharded) row["point"] = p;
    std::string where;
    std::size_t rest = p;
    std::vector<std::size_t> index(q.axes.size());
    for (std::size_t a = q.axes.size(); a-- > 0;) {  // the first axis slowest
      index[a] = rest % q.axes[a].values.size();
      rest /= q.axes[a].values.size();
    }
    for (std::size_t a = 0; a < q.axes.size(); ++a) {
      const SweepAxis& ax = q.axes[a];
      const double v = ax.values[index[a]];
      if (!substitute(args, ax.name, v)) {
        const ParamSpec* spec = parameter_of(job, ax.name);
        if (!spec)
          refuse("'" + ax.name + "' is not a parameter of " + job.name + ", and {" + ax.name +
                 "} stands in none of its arguments");
        args.erase(
            std::remove_if(args.begin(), args.end(), [&](const Arg& x) { return parameter_of(job, x.name) == spec; }),
            args.end());
        args.push_back({spec->name, v});
      }
      row[ax.name] = v;
      where += (where.empty() ? "" : ", ") + ax.name + "=" + exact_text(v);
    }
    Report out;
    try {
      out = job.run(args, nullptr, context);
    } catch (const InputError& e) {
      throw InputError(e.where(), "at " + where + ": " + e.reason());
    }
    for (auto it = out.begin(); it != out.end(); ++it) {
      if (!it.value().is_primitive() || it.value().is_null() || row.contains(it.key())) continue;  // scalars
      row[it.key()] = it.value();
      if (std::find(fields.begin(), fields.end(), it.key()) == fields.end()) fields.push_back(it.key());
    }
    rows.push_back(std::move(row));
  }
  Report axes = Report::array();
  for (const SweepAxis& ax : q.axes) axes.push_back(ax.name);
  Report r{{"job", job.name}, {"axes", axes}, {"fields", fields}, {"rows", rows}};
  if (sharded) {
    r["shard"] = render::to_string(q.shard);
    r["points"] = points;
    r["identity"] = sweep_identity(q);
  }
  return r;
}

Report merge_sweeps(const std::vector<std::pair<std::string, Report>>& parts) {
  if (parts.empty()) throw InputError({kSweep, 0, "parts"}, "give the shards' reports");
  struct Part {
    const std::string* name;
    const Report* r;
    render::Shard shard;
  };
  std::vector<Part> ps;
  for (const auto& [name, r] : parts) {
    for (const char* key : {"shard", "points", "identity", "rows", "fields", "job", "axes"})
      if (!r.is_object() || !r.contains(key))
        throw InputError({name, 0, key}, "missing: not a sweep shard's report (sweep with `shard`)");
    if (!r.at("shard").is_string()) throw InputError({name, 0, "shard"}, "is not K/N");
    ps.push_back({&name, &r, render::parse_shard(r.at("shard").get<std::string>(), name, "shard")});
  }
  const Part& a = ps.front();
  std::map<int, const Part*> by;
  for (const Part& p : ps) {
    if (*p.r->find("identity") != a.r->at("identity"))
      throw InputError({*p.name, 0, "identity"}, "is another sweep's (" + *a.name +
                                                     " has another job, axes, "
                                                     "arguments or version)");
    if (p.shard.count != a.shard.count)
      throw InputError({*p.name, 0, "shard"}, "is shard " + render::to_string(p.shard) + " where " + *a.name +
                                                  " is of " + std::to_string(a.shard.count));
    if (by.count(p.shard.index))
      throw InputError({*p.name, 0, "shard"},
                       "shard " + render::to_string(p.shard) + " again (" + *by[p.shard.index]->name + " is it too)");
    by[p.shard.index] = &p;
  }
  if (static_cast<int>(by.size()) != a.shard.count) {
    std::string missing;
    for (int s = 0; s < a.shard.count && missing.size() < 200; ++s)
      if (!by.count(s)) missing += (missing.empty() ? "" : ", ") + std::to_string(s);
    throw InputError({kSweep, 0, "parts"}, "shard(s) " + missing + " of " + std::to_string(a.shard.count) +
                                               " missing (" + std::to_string(by.size()) + " given)");
  }
  // Rows in grid order, each shard's the points its range holds; the fields in the order first seen.
  const auto points = a.r->at("points").get<std::size_t>();
  Report rows = Report::array();
  std::vector<std::string> fields;
  for (const auto& [index, p] : by) {
    const auto [lo, hi] = render::shard_range(static_cast<int>(points), p->shard);
    const Report& rs = p->r->at("rows");
    if (!rs.is_array() || rs.size() != static_cast<std::size_t>(hi - lo))
      throw InputError({*p->name, 0, "rows"}, "has " + std::to_string(rs.is_array() ? rs.size() : 0) +
                                                  " rows where shard " + render::to_string(p->shard) + " of " +
                                                  std::to_string(points) + " points has " + std::to_string(hi - lo));
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const Report& row = rs[k];
      if (!row.is_object() || !row.contains("point") || row.at("point") != lo + static_cast<int>(k))
        throw InputError({*p->name, 0, "rows"}, "row " + std::to_string(k) + " is not point " +
                                                    std::to_string(lo + static_cast<int>(k)) + " of the grid");
      Report out = row;
      out.erase("point");
      rows.push_back(std::move(out));
    }
    for (const auto& f : p->r->at("fields"))
      if (std::find(fields.begin(), fields.end(), f.get<std::string>()) == fields.end())
        fields.push_back(f.get<std::string>());
  }
  return {{"job", a.r->at("job")}, {"axes", a.r->at("axes")}, {"fields", fields}, {"rows", rows}};
}

}  // namespace spectrad::api
