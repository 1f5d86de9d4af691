// spectrad: the command-line tool. Thin: each subcommand parses options, calls the
// library and prints. Exit codes: 0 success, 2 bad usage or bad input (message on
// stderr naming what is wrong), 1 internal failure, 130 interrupted (SIGINT/SIGTERM).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "job_command.h"
#include "plot.h"
#include "spectrad/api/job.h"
#include "spectrad/api/sweep.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/render/renderer.h"

namespace {

// An argument where a subcommand belongs that names none: "'frobnicate' is not a subcommand of
// spectrad; use one of: ..." (CLI11 itself says "A subcommand is required", which misleads).
// Walks argv down the known subcommands until the first option; at the end of the words, a
// command that needs a subcommand says which it has. Empty otherwise.
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  std::string path = "spectrad";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return {};
    const std::vector<CLI::App*> subs = at->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty()) return {};  // a command's positional arguments
    CLI::App* next = nullptr;
    std::string names;
    for (CLI::App* s : subs) {
      if (s->get_name() == word) next = s;
      names += (names.empty() ? "" : ", ") + s->get_name();
    }
    if (!next) {
      std::string m = "'";
      m += word;
      m += "' is not a subcommand of ";
      m += path;
      m += "; use one of: ";
      m += names;
      return m;
    }
    at = next;
    path += " " + word;
  }
  const std::vector<CLI::App*> subs = at->get_subcommands([](CLI::App*) { return true; });
  if (subs.empty()) return {};
  std::string names;
  for (CLI::App* s : subs) names += (names.empty() ? "" : ", ") + s->get_name();
  return path + " needs a subcommand: " + names;
}

int run(int argc, char** argv) {
  CLI::App app{"spectrad: spectral radiometry and colorimetry, and where RGB diverges from the spectrum"};
  try {
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("spectrad ") + spectrad::api::version());
    spectrad::cli::register_color(app);
    spectrad::cli::register_diverge(app);
    spectrad::cli::register_radiometry(app);
    spectrad::cli::register_optics(app);
    spectrad::cli::register_spectrum(app);
    spectrad::cli::register_brdf(app);
    spectrad::cli::register_shade(app);
    spectrad::cli::register_render(app);
    spectrad::cli::register_compare(app);
    spectrad::cli::register_convert(app);
    spectrad::cli::register_bench(app);
    spectrad::cli::register_stress(app);
    spectrad::cli::register_list(app);
    app.add_subcommand("sweep",
                       "Run a subcommand over a grid of its numeric options in one process: spectrad sweep "
                       "NAME=START:STOP:N ... [--json] -- SUBCOMMAND ARGS (a CSV or JSON table of its scalar fields)")
        ->allow_extras();
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string m = unknown_subcommand(app, argc, argv); !m.empty()) {
      std::cerr << "spectrad: error: " << m << "\n";
      return 2;
    }
    app.exit(e);
    return 2;
  } catch (const spectrad::render::Cancelled& e) {
    std::cerr << "spectrad: " << e.what() << "\n";
    return 130;
  } catch (const spectrad::InputError& e) {
    std::cerr << "spectrad: error: " << spectrad::cli::input_error_message(e, app) << "\n";
    return 2;
  } catch (const spectrad::RangeError& e) {  // a spectrum asked outside its domain: the input's wavelength
    std::cerr << "spectrad: error: " << e.what() << "\n";
    return 2;
  } catch (const spectrad::Error& e) {
    std::cerr << "spectrad: internal error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "spectrad: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "spectrad: internal error: an exception that is not a std::exception\n";
    return 1;
  }
  return 0;
}

// `spectrad sweep NAME=START:STOP:N [NAME=...] [--json] -- SUBCOMMAND ARGS...`: the subcommand
// run in this process at every point of the grid (the first NAME varies slowest), each with
// --NAME VALUE and --json appended, its standard output captured and its top-level scalar
// JSON fields tabulated: CSV (the swept values, then the fields in the order first seen) or
// JSON rows. A point whose run fails ends the sweep with that run's exit code and message.
using spectrad::api::SweepAxis;

std::string sweep_value(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

constexpr const char* kSweepUsage =
    "usage: spectrad sweep NAME=START:STOP:N|NAME=v1,v2,... [...] [--json] [--shard K/N] -- SUBCOMMAND ARGS...\n"
    "       spectrad sweep --merge SHARD.json... [--json] [--plot OUT.svg]\n"
    "  runs the job SUBCOMMAND (any subcommand but list, bench, stress and the brdf listings) for N values\n"
    "  from START to STOP (evenly spaced; N = 1: START) or the listed values, at every point of the grid\n"
    "  (the first NAME slowest), in this process: {NAME} in ARGS takes the value (e.g. --position\n"
    "  0,0,{d}), else NAME is the parameter it sets (--NAME); prints the runs' scalar report fields as\n"
    "  CSV (or JSON rows with --json)\n"
    "  --plot OUT.svg|OUT.png  also plot the numeric fields against the first NAME (--y F1,F2: which;\n"
    "                          default: those that vary); --force replaces an existing plot\n"
    "  --shard K/N             only shard K of N of the grid's points (in grid order), printed as JSON\n"
    "                          with what --merge needs (docs/distributed.md)\n"
    "  --merge SHARD.json...   join the shards' JSON (every shard once, any order) into the sweep's table\n";

int sweep_usage(const std::string& why) {
  std::cerr << "spectrad: error: sweep: " << why << "\n" << kSweepUsage;
  return 2;
}

// sweep --plot: the numeric fields against the first axis, one line per field and per value of
// the other axes. --y picks the fields; by default every numeric field that varies and is not
// an echo of the first axis.
void sweep_plot(const std::vector<SweepAxis>& axes, const std::vector<std::string>& keys,
                const std::vector<nlohmann::ordered_json>& rows, const std::string& path, const std::string& y,
                bool force) {
  std::vector<std::string> fields;
  if (!y.empty()) {
    std::size_t start = 0;
    while (start <= y.size()) {
      const std::size_t comma = std::min(y.find(',', start), y.size());
      fields.push_back(y.substr(start, comma - start));
      start = comma + 1;
    }
    for (const auto& f : fields) {
      const bool numeric =
          std::find(keys.begin(), keys.end(), f) != keys.end() &&
          std::all_of(rows.begin(), rows.end(), [&](const auto& r) { return r.contains(f) && r[f].is_number(); });
      if (!numeric) throw spectrad::InputError({"--y", 0, f}, "not a numeric field of the runs' JSON");
    }
  } else {
    for (const auto& k : keys) {
      const bool numeric =
          std::all_of(rows.begin(), rows.end(), [&](const auto& r) { return r.contains(k) && r[k].is_number(); });
      if (!numeric) continue;
      const bool varies = std::any_of(rows.begin(), rows.end(), [&](const auto& r) { return r[k] != rows[0][k]; });
      const bool echo = std::all_of(rows.begin(), rows.end(), [&](const auto& r) {
        return r[k].template get<double>() == r[axes[0].name].template get<double>();
      });
      if (varies && !echo) fields.push_back(k);
    }
    if (fields.empty())
      throw spectrad::InputError({"--plot", 0, path}, "no numeric field varies over the sweep: nothing to plot");
  }
  // Rows in grid order: the first axis varies slowest, so each value of the others is one line.
  const std::size_t per = rows.size() / axes[0].values.size();
  std::vector<spectrad::cli::PlotSeries> series;
  for (const auto& f : fields)
    for (std::size_t other = 0; other < per; ++other) {
      spectrad::cli::PlotSeries s;
      s.name = f;
      for (std::size_t a = 1; a < axes.size(); ++a)
        s.name += (a == 1 ? " (" : ", ") + axes[a].name + "=" + sweep_value(rows[other][axes[a].name].get<double>()) +
                  (a + 1 == axes.size() ? ")" : "");
      for (std::size_t k = 0; k < axes[0].values.size(); ++k) {
        const auto& r = rows[k * per + other];
        s.x.push_back(r[axes[0].name].get<double>());
        s.y.push_back(r[f].get<double>());
      }
      series.push_back(std::move(s));
    }
  const std::string y_label = fields.size() == 1 ? fields[0] : "value";
  spectrad::cli::write_plot(path, spectrad::cli::svg_line_plot(series, axes[0].name, y_label, 0.0, false), force,
                            "--plot");
}

// The sweep's table (CSV, or JSON rows with --json) and its plot; `command` is echoed in the JSON.
int print_sweep(const nlohmann::ordered_json& report, const std::vector<SweepAxis>& axes,
                const std::vector<std::string>& command, bool json, const std::string& plot,
                const std::string& y_fields, bool force);

std::vector<SweepAxis> axes_of(const nlohmann::ordered_json& identity) {
  std::vector<SweepAxis> axes;
  for (const auto& a : identity.at("axes"))
    axes.push_back({a.at("name").get<std::string>(), a.at("values").get<std::vector<double>>()});
  return axes;
}

// spectrad sweep --merge FILES...: the shards' reports joined (api::merge_sweeps).
int merge_sweep_files(const std::vector<std::string>& files, bool json, const std::string& plot,
                      const std::string& y_fields, bool force) {
  std::vector<std::pair<std::string, nlohmann::ordered_json>> parts;
  try {
    for (const auto& f : files) {
      nlohmann::ordered_json j;
      try {
        j = nlohmann::ordered_json::parse(spectrad::read_text_file(f));
      } catch (const nlohmann::ordered_json::exception& e) {
        throw spectrad::InputError({f, 0, "json"}, std::string("is not JSON: ") + e.what());
      }
      parts.emplace_back(f, std::move(j));
    }
    const nlohmann::ordered_json merged = spectrad::api::merge_sweeps(parts);
    std::vector<std::string> command;
    if (parts[0].second.contains("command")) command = parts[0].second["command"].get<std::vector<std::string>>();
    return print_sweep(merged, axes_of(parts[0].second.at("identity")), command, json, plot, y_fields, force);
  } catch (const spectrad::InputError& e) {
    std::cerr << "spectrad: error: " << e.what() << "\n";
    return 2;
  }
}

int run_sweep(int argc, char** argv) {
  std::vector<SweepAxis> axes;
  bool json = false, force = false, merge = false;
  std::string plot, y_fields, shard_text;
  std::vector<std::string> merge_files;
  int i = 2;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a == "--merge") {
      merge = true;
      continue;
    }
    if (a == "--shard") {
      if (i + 1 >= argc) return sweep_usage("--shard needs K/N");
      shard_text = argv[++i];
      continue;
    }
    if (a == "--json") {
      json = true;
      continue;
    }
    if (a == "--force") {
      force = true;
      continue;
    }
    if (a == "--plot" || a == "--y") {
      if (i + 1 >= argc) return sweep_usage(a + " needs a value");
      (a == "--plot" ? plot : y_fields) = argv[++i];
      continue;
    }
    if (a == "-h" || a == "--help") {
      std::cout << "Run a job over a grid of its numeric parameters, in one process\n" << kSweepUsage;
      return 0;
    }
    if (merge) {
      merge_files.push_back(a);
      continue;
    }
    try {
      axes.push_back(spectrad::api::parse_sweep_axis(a));
    } catch (const spectrad::InputError& e) {
      return sweep_usage(e.reason());
    }
  }
  if (merge) {
    if (i < argc) return sweep_usage("--merge joins shards' JSON files: no subcommand after --");
    if (!shard_text.empty()) return sweep_usage("--merge joins the shards: not with --shard");
    if (merge_files.empty()) return sweep_usage("--merge needs the shards' JSON files");
    return merge_sweep_files(merge_files, json, plot, y_fields, force);
  }
  spectrad::render::Shard shard;
  if (!shard_text.empty()) {
    try {
      shard = spectrad::render::parse_shard(shard_text, "sweep", "--shard");
    } catch (const spectrad::InputError& e) {
      return sweep_usage(e.reason());
    }
    if (!plot.empty()) return sweep_usage("a shard holds part of the grid: plot the merged sweep (--merge ... --plot)");
  }
  if (axes.empty()) return sweep_usage("no NAME=START:STOP:N to sweep");
  if (i >= argc - 1) return sweep_usage("no subcommand after --");
  std::vector<std::string> command(argv + i + 1, argv + argc);
  // Only a job is swept (its report has the fields): a subcommand that is none is refused before
  // it would run.
  const auto is_job = [&](const spectrad::api::Job& j) {
    std::string words;
    for (const std::string& w : command) {
      words += (words.empty() ? "" : " ") + w;
      if (words == j.name) return true;
    }
    return false;
  };
  if (std::none_of(spectrad::api::jobs().begin(), spectrad::api::jobs().end(), is_job)) {
    std::string jobs;
    for (const auto& j : spectrad::api::jobs()) jobs += (jobs.empty() ? "" : ", ") + j.name;
    return sweep_usage("'" + command.front() + "' is not a job; sweep runs one of: " + jobs);
  }
  // The command as its subcommand reads it (options, defaults, $OCIO), not run: the library's
  // sweep then runs the job at every point with the axes' values as numbers (api/sweep.h).
  std::vector<std::string> args{"spectrad"};
  args.insert(args.end(), command.begin(), command.end());
  std::vector<char*> cargv;
  cargv.reserve(args.size());
  for (auto& s : args) cargv.push_back(s.data());
  spectrad::cli::CapturedJob captured;
  spectrad::cli::capture_jobs(&captured);
  const int rc = run(static_cast<int>(cargv.size()), cargv.data());
  spectrad::cli::capture_jobs(nullptr);
  if (rc != 0) return rc;
  if (!captured.job) return 0;  // --help, or the default scene printed: nothing to sweep
  nlohmann::ordered_json report;
  try {
    report = spectrad::api::sweep({captured.job->name, axes, captured.args, shard});
  } catch (const spectrad::InputError& e) {
    std::cerr << "spectrad: error: " << e.what() << "\n";
    return 2;
  }
  if (shard.count > 1) {  // the part: JSON with what the merge checks
    nlohmann::ordered_json j;
    j["command"] = command;
    for (const char* k : {"job", "axes", "fields", "rows", "shard", "points", "identity"}) j[k] = report[k];
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  return print_sweep(report, axes, command, json, plot, y_fields, force);
}

int print_sweep(const nlohmann::ordered_json& report, const std::vector<SweepAxis>& axes,
                const std::vector<std::string>& command, bool json, const std::string& plot,
                const std::string& y_fields, bool force) {
  std::vector<std::string> keys = report["fields"].get<std::vector<std::string>>();
  std::vector<nlohmann::ordered_json> rows(report["rows"].begin(), report["rows"].end());
  if (!plot.empty()) try {
      sweep_plot(axes, keys, rows, plot, y_fields, force);
    } catch (const spectrad::InputError& e) {
      std::cerr << "spectrad: error: sweep: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "spectrad: internal error: sweep: " << e.what() << "\n";
      return 1;
    }
  if (json) {
    nlohmann::ordered_json j;
    j["command"] = command;
    j["job"] = report["job"];
    j["axes"] = report["axes"];
    j["fields"] = report["fields"];
    j["rows"] = rows;
    if (!plot.empty()) j["plot"] = plot;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  auto cell = [](const nlohmann::ordered_json& v) {
    if (v.is_string()) {
      std::string s = v.get<std::string>(), q = "\"";
      for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    }
    if (v.is_number_float()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
      return std::string(buf);
    }
    return v.dump();
  };
  std::string header;
  for (const auto& ax : axes) header += (header.empty() ? "" : ",") + ax.name;
  for (const auto& k : keys) header += "," + k;
  std::cout << header << "\n";
  for (const auto& row : rows) {
    std::string line;
    for (const auto& ax : axes) line += (line.empty() ? "" : ",") + cell(row[ax.name]);
    for (const auto& k : keys) line += "," + (row.contains(k) ? cell(row[k]) : std::string());
    std::cout << line << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::string(argv[1]) == "sweep") return run_sweep(argc, argv);
    return run(argc, argv);
  } catch (...) {
    return 1;  // only if reporting an error itself failed (e.g. writing to a closed stderr)
  }
}
