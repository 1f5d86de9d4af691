// The library's jobs (spectrad/api/job.h) in Python: spectrad.jobs(), spectrad.run(name, **kw)
// and one function per job (spectrad.optics_refract(...)), each returning the job's report as
// the dict the command line prints as JSON (the same keys, the same doubles). Keywords are the
// parameters' names; values: numbers, sequences of numbers (or numpy arrays), strings, bools,
// None (= not given).
#include <string>

#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/api/job.h"
#include "spectrad/api/sweep.h"
#include "spectrad/api/vocabularies.h"

namespace spectrad::python {

py::object to_python(const api::Report& j) {
  switch (j.type()) {
    case api::Report::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    case api::Report::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return l;
    }
    case api::Report::value_t::boolean: return py::bool_(j.get<bool>());
    case api::Report::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case api::Report::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case api::Report::value_t::number_float: return py::float_(j.get<double>());
    case api::Report::value_t::string: return py::str(j.get<std::string>());
    default: return py::none();
  }
}

api::Value to_value(const py::handle& o, const std::string& job, const std::string& name) {
  if (o.is_none()) return std::monostate{};
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  // A list of names (strings): a Names parameter's.
  if ((py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) && py::len(o) > 0 &&
      py::isinstance<py::str>(o.cast<py::sequence>()[0])) {
    std::vector<std::string> names;
    for (const auto& x : o.cast<py::sequence>()) {
      if (!py::isinstance<py::str>(x)) throw InputError({job, 0, name}, "a list of names must hold strings only");
      names.push_back(x.cast<std::string>());
    }
    return names;
  }
  if (py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o)) return o.cast<double>();
  // Groups of numbers (a list of pairs, or an (n, k) array): a Points parameter's.
  if (py::isinstance<py::array>(o) || py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    try {
      const Array a = o.cast<Array>();
      if (a.ndim() == 2) {
        std::vector<std::vector<double>> groups(static_cast<std::size_t>(a.shape(0)));
        for (py::ssize_t i = 0; i < a.shape(0); ++i)
          groups[static_cast<std::size_t>(i)].assign(a.data() + i * a.shape(1), a.data() + (i + 1) * a.shape(1));
        return groups;
      }
    } catch (const py::cast_error&) {
    }
  }
  if (py::isinstance<py::array>(o) || py::isinstance<py::sequence>(o)) {
    try {
      const Array a = o.cast<Array>();
      if (a.ndim() == 0) return a.data()[0];
      if (a.ndim() != 1) throw InputError({job, 0, name}, "must be a number or a 1-D sequence of numbers");
      return std::vector<double>(a.data(), a.data() + a.size());
    } catch (const py::cast_error&) {
    }
  }
  if (PyNumber_Check(o.ptr()) != 0) return o.cast<double>();  // numpy scalars
  throw InputError({job, 0, name}, "must be a number, numbers, text or a bool, not " +
                                       std::string(py::str(o.get_type().attr("__name__"))));
}

void warn_deprecated(const std::string& job, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) {
    std::string message = job;
    message += ": ";
    message += w;
    if (PyErr_WarnEx(PyExc_DeprecationWarning, message.c_str(), 2) != 0) throw py::error_already_set();
  }
}

api::RunContext interruptible(std::atomic<bool>& cancel, const py::object& progress) {
  api::RunContext context;
  context.cancel = &cancel;
  context.progress = [&cancel, progress](const std::string& /*stage*/, int done, int total) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C: the job stops at the next tile (render::Cancelled)
      PyErr_Clear();
      cancel = true;
      return;
    }
    if (!progress.is_none()) progress(done, total);
  };
  return context;
}

namespace {

py::object run_job(const api::Job& job, const py::kwargs& kw) {
  api::Args args;
  for (const auto& [k, v] : kw) {
    const std::string name = k.cast<std::string>();
    args.push_back({name, to_value(v, job.name, name)});
  }
  std::vector<std::string> warnings;
  api::Report r;
  if (job.long_running()) {
    // Without the GIL (other Python threads run meanwhile); Ctrl-C cancels between tiles.
    std::atomic<bool> cancel{false};
    api::RunContext context = interruptible(cancel);
    py::gil_scoped_release release;
    r = job.run(args, &warnings, context);
  } else {
    r = job.run(args, &warnings);
  }
  warn_deprecated(job.name, warnings);
  return to_python(r);
}

py::object value_python(const api::Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return py::bool_(*b);
  if (const auto* d = std::get_if<double>(&v)) return py::float_(*d);
  if (const auto* t = std::get_if<std::string>(&v)) return py::str(*t);
  if (const auto* n = std::get_if<std::vector<double>>(&v)) return py::cast(*n);
  if (const auto* s = std::get_if<std::vector<std::string>>(&v)) return py::cast(*s);
  if (const auto* g = std::get_if<std::vector<std::vector<double>>>(&v)) return py::cast(*g);
  return py::none();
}

py::dict param_dict(const api::ParamSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["kind"] = api::kind_name(p.kind);
  d["unit"] = p.unit;
  d["help"] = p.help;
  d["required"] = p.required;
  d["default"] = std::holds_alternative<std::monostate>(p.default_value)
                     ? py::object(py::none())
                     : py::object(py::str(api::value_text(p.default_value)));
  d["range"] = p.range.describe();
  d["count"] = p.count;
  d["choices"] = p.choices;
  d["deprecated_names"] = p.deprecated_names;
  d["budget"] = p.budget;
  d["positional"] = p.positional;
  d["integer"] = p.integer;
  d["repeatable"] = p.repeatable;
  d["aliases"] = p.aliases;
  return d;
}

// The docstring of a job's function, from its parameters.
std::string job_doc(const api::Job& job) {
  return job.summary + " (the job '" + job.name + "'; the command line's `spectrad " + job.name +
         " --json` prints the same report).\n\nKeyword arguments:\n" + job_params_doc(job) +
         "\nReturns the report as a dict. Bad input raises ValueError naming the parameter.";
}

}  // namespace

std::string job_params_doc(const api::Job& job) {
  std::string s;
  for (const api::ParamSpec& p : job.params) {
    s += "  " + p.name + " (" + api::kind_name(p.kind);
    if (!p.unit.empty() && p.unit != "1") s += ", " + p.unit;
    s += std::string(p.required ? ", required" : "") + "): " + p.help;
    if (const std::string r = p.range.describe(); !r.empty() && p.kind != api::Kind::Direction) s += "; " + r;
    if (p.kind == api::Kind::Choice) s += "; one of " + api::join_choices(p.choices);
    if (const std::string d = api::value_text(p.default_value); !d.empty()) s += " (default " + d + ")";
    s += "\n";
  }
  return s;
}

void bind_jobs(py::module_& m) {
  m.attr("__version__") = api::version();
  m.def(
      "jobs",
      [] {
        py::list out;
        for (const api::Job& j : api::jobs()) {
          py::dict d;
          d["name"] = j.name;
          d["function"] = j.python_name();
          d["summary"] = j.summary;
          py::list params;
          for (const api::ParamSpec& p : j.params) params.append(param_dict(p));
          d["params"] = params;
          py::list examples;
          for (const api::Args& args : j.examples) {
            py::dict e;
            for (const api::Arg& a : args) e[py::str(a.name)] = value_python(a.value);
            examples.append(e);
          }
          d["examples"] = examples;
          out.append(d);
        }
        return out;
      },
      "The library's jobs (the command line's subcommands that Python offers too): name, function, summary "
      "parameters (name, kind, unit, help, required, default, range, count, choices, deprecated_names) and "
      "examples (valid keyword sets).");
  m.def(
      "vocabularies",
      [](const std::optional<std::string>& name) -> py::object {
        if (name) return to_python(api::to_json(api::vocabulary(*name)));
        py::list out;
        for (const VocabularyInfo& v : api::vocabularies()) out.append(to_python(api::to_json(v)));
        return out;
      },
      py::arg("name") = py::none(),
      "The vocabularies (the command line's `spectrad list`): every name a choice accepts, with its meaning "
      "and its other spellings. With a name, that one: {name, description, terms: [{name, description, "
      "aliases}]}; without, a list of them all.");
  m.def(
      "run", [](const std::string& name, const py::kwargs& kw) { return run_job(api::job(name), kw); }, py::arg("job"),
      "Runs a job by name ('optics refract') with its parameters as keywords; returns its report as a dict "
      "(the JSON `spectrad <job> --json` prints).");
  m.def(
      "sweep",
      [](const std::string& job, const py::dict& axes, const py::object& sweep_shard, const py::kwargs& kw) {
        api::SweepRequest q;
        q.job = api::job(job).name;
        if (!sweep_shard.is_none())
          q.shard = render::parse_shard(py::str(sweep_shard).cast<std::string>(), "sweep", "sweep_shard");
        for (const auto& [k, v] : axes) {
          const std::string name = py::str(k);
          if (py::isinstance<py::str>(v)) {  // "START:STOP:N" or "v1,v2,...", as on the command line
            q.axes.push_back(api::parse_sweep_axis(name + "=" + v.cast<std::string>()));
            continue;
          }
          const api::Value values = to_value(v, "sweep", "axes");
          if (const auto* list = std::get_if<std::vector<double>>(&values))
            q.axes.push_back({name, *list});
          else if (const auto* one = std::get_if<double>(&values))
            q.axes.push_back({name, {*one}});
          else
            throw InputError({"sweep", 0, "axes"}, "'" + name + "': give a sequence of numbers or 'START:STOP:N'");
        }
        for (const auto& [k, v] : kw) {
          const std::string name = k.cast<std::string>();
          q.args.push_back({name, to_value(v, q.job, name)});
        }
        api::Report r;
        {
          py::gil_scoped_release release;
          r = api::sweep(q);
        }
        return to_python(r);
      },
      py::arg("job"), py::arg("axes"), py::kw_only(), py::arg("sweep_shard") = py::none(),
      "Runs a job over a grid of its numeric parameters (the command line's `spectrad sweep`): axes maps a "
      "parameter's name (or a {NAME} written in a text argument, e.g. position='0,0,{d}') to its values, a "
      "sequence of numbers or 'START:STOP:N'; the first axis varies slowest. The other keywords are the job's. "
      "Returns {job, axes, fields, rows}: one row per point, the axes' values and the report's scalar fields. "
      "sweep_shard='K/N': only shard K of N of the points (the command line's --shard), with what "
      "merge_sweeps needs (shard, points, identity, each row's point).");
  m.def(
      "merge_sweeps",
      [](const py::list& parts) {
        std::vector<std::pair<std::string, api::Report>> ps;
        const py::object dumps = py::module_::import("json").attr("dumps");
        for (std::size_t k = 0; k < parts.size(); ++k) {
          const py::object p = parts[k];
          ps.emplace_back("parts[" + std::to_string(k) + "]",
                          api::Report::parse(dumps(p, py::arg("allow_nan") = false).cast<std::string>()));
        }
        return to_python(api::merge_sweeps(ps));
      },
      py::arg("parts"),
      "Joins the shards of one sweep (spectrad.sweep(..., sweep_shard='K/N') reports, any order, every shard "
      "once) into the whole sweep's {job, axes, fields, rows}, rows in grid order. ValueError naming the part "
      "and its field for another sweep's, a repeated or a missing shard.");
  for (const api::Job& j : api::jobs()) {
    // A job with a richer function of its own (spectrad.render: the images too) keeps it.
    if (py::hasattr(m, j.python_name().c_str())) continue;
    const api::Job* job = &j;
    m.def(
        j.python_name().c_str(), [job](const py::kwargs& kw) { return run_job(*job, kw); }, job_doc(j).c_str());
  }
}

}  // namespace spectrad::python
