#include "job_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"

namespace spectrad::cli {
namespace {

const char* type_of(api::Kind k) {
  switch (k) {
    case api::Kind::Number: return "NUMBER";
    case api::Kind::Direction: return "X,Y,Z";
    case api::Kind::Numbers: return "A,B,...";
    case api::Kind::Text: return "TEXT";
    case api::Kind::Spectrum: return "NUMBER|NAME";
    case api::Kind::Names: return "NAME...";
    case api::Kind::Choice: return "NAME";
    case api::Kind::Flag: return "";
    case api::Kind::Points: return "X,Y";
  }
  return "";
}

std::string help_of(const api::ParamSpec& p) {
  std::string h = p.help;
  if (!h.empty() && h.find(',') != 1)  // "x,y,z: ..." stays as written
    h[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(h[0])));
  if (!p.unit.empty() && p.unit != "1") h += " [" + p.unit + "]";
  if (const std::string r = p.range.describe(); !r.empty() && p.kind != api::Kind::Direction) h += "; " + r;
  if (p.kind == api::Kind::Choice) h += ": " + api::join_choices(p.choices);
  if (p.required) h += " (required)";
  if (const std::string d = api::value_text(p.default_value); !d.empty()) h += " (default " + d + ")";
  return h;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Progress on stderr, shown once a stage has taken more than a second: a bar redrawn in place
// (at most every 0.2 s) on a terminal; elsewhere (a log, a pipe) a line at every tenth, so a
// log of `make demo` holds a dozen lines rather than a thousand carriage-return frames.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}
  void operator()(const std::string& stage, int done, int total) {
    if (stage != stage_) {  // a new stage: its own clock and bar
      stage_ = stage;
      t0_ = Clock::now();
      last_ = -1.0;
      last_tenth_ = -1;
    }
    const double now = since(t0_);
    if (quiet_ || now < 1.0) return;
    const int percent = 100 * done / std::max(total, 1);
    if (!tty_) {
      const int tenth = percent / 10;
      if (tenth <= last_tenth_) return;
      last_tenth_ = tenth;
      std::cerr << stage_ << " " << percent << "% " << fmt(now, 3) << " s" << remaining(done, total, now) << "\n"
                << std::flush;
      return;
    }
    if (done < total && now - last_ < 0.2) return;
    last_ = now;
    const int width = 30, fill = total > 0 ? width * done / total : width;
    std::cerr << "\r" << stage_ << " [" << std::string(static_cast<std::size_t>(fill), '#')
              << std::string(static_cast<std::size_t>(width - fill), '.') << "] " << percent << "% " << fmt(now, 3)
              << " s" << remaining(done, total, now) << (done == total ? "\n" : "") << std::flush;
  }

 private:
  // The time left at the rate so far (the share done per second since the start), once 2 % is done.
  static std::string remaining(int done, int total, double now) {
    const double f = static_cast<double>(done) / std::max(total, 1);
    if (f < 0.02 || f >= 1.0) return "";
    return ", ~" + fmt(now * (1.0 - f) / f, 2) + " s left";
  }
  bool quiet_, tty_;
  std::string stage_;
  Clock::time_point t0_ = Clock::now();
  double last_ = -1.0;
  int last_tenth_ = -1;
};

std::atomic<bool> g_interrupted{false};
CapturedJob* g_capture = nullptr;
extern "C" void on_signal(int) { g_interrupted = true; }

// SIGINT and SIGTERM set g_interrupted while a long job runs; the previous handlers come back after.
class CancelOnSignals {
 public:
  CancelOnSignals() : int_(std::signal(SIGINT, on_signal)), term_(std::signal(SIGTERM, on_signal)) {
    g_interrupted = false;
  }
  ~CancelOnSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  CancelOnSignals(const CancelOnSignals&) = delete;
  CancelOnSignals& operator=(const CancelOnSignals&) = delete;

 private:
  void (*int_)(int);
  void (*term_)(int);
};

struct Given {
  CLI::Option* option;
  std::string name;  // the parameter's name
  std::string flag;  // the spelling this option stands for
  bool deprecated;
};

struct JobState {
  bool json = false, quiet = false;
  std::vector<std::string> texts;               // one per text option, in `given`'s order
  std::vector<std::vector<std::string>> lists;  // one per Names option, in `given`'s order
  std::vector<Given> given;
};

}  // namespace

void capture_jobs(CapturedJob* into) { g_capture = into; }

std::string flag_of(const std::string& name) {
  std::string f = name;
  std::replace(f.begin(), f.end(), '_', '-');
  return "--" + f;
}

std::function<void(api::Args&)> ocio_from_environment(const std::string& name) {
  return [name](api::Args& args) {
    for (const api::Arg& a : args)
      if (a.name == name) return;
    if (const char* env = std::getenv("OCIO"); env && *env) args.push_back({name, std::string(env)});
  };
}

CLI::App* add_job_command(CLI::App& parent, const api::Job& job, const TextPrinter& print_text, const JobHooks& hooks) {
  const std::string word = job.name.substr(job.name.rfind(' ') + 1);
  CLI::App* cmd = parent.add_subcommand(word, job.summary);
  auto state = std::make_shared<JobState>();
  std::size_t options = 0;
  for (const api::ParamSpec& p : job.params) options += 1 + p.deprecated_names.size();
  state->texts.reserve(options);  // the options hold pointers into them
  state->lists.reserve(options);
  for (const api::ParamSpec& p : job.params) {
    auto add = [&](const std::string& name, bool deprecated) {
      CLI::Option* o = nullptr;
      // --rho-d, and the parameter's own spelling --rho_d (a scene file's key) as well.
      std::string names = p.positional && !deprecated
                              ? name
                              : flag_of(name) + (name.find('_') != std::string::npos ? ",--" + name : "");
      if (p.short_name != '\0' && !deprecated) names.insert(0, std::string{'-', p.short_name, ','});
      if (!deprecated)
        for (const std::string& other : p.aliases) names += "," + flag_of(other);
      if (p.kind == api::Kind::Flag) {
        o = cmd->add_flag(names)->description(help_of(p));
      } else if (p.kind == api::Kind::Names) {
        state->lists.emplace_back();
        o = cmd->add_option(names, state->lists.back(), help_of(p))->type_name(type_of(p.kind))->delimiter(',');
      } else if (p.kind == api::Kind::Points || (p.kind == api::Kind::Text && p.repeatable)) {
        // each value whole: --probe 3,4 --probe 5,6; --light dir:0,0,1:1,1,1 --light ...
        state->lists.emplace_back();
        o = cmd->add_option(names, state->lists.back(), help_of(p))->type_name(type_of(p.kind));
      } else {
        state->texts.emplace_back();
        o = cmd->add_option(names, state->texts.back(), help_of(p))
                ->type_name(p.kind == api::Kind::Number && p.integer ? "INTEGER" : type_of(p.kind));
      }
      if (deprecated) o->group("");  // hidden from --help
      state->given.push_back({o, p.name, flag_of(name), deprecated});
    };
    add(p.name, false);
    for (const std::string& old : p.deprecated_names) add(old, true);
  }
  cmd->add_flag("--json", state->json, "Machine-readable JSON on stdout (numbers at full precision)");
  if (job.long_running()) cmd->add_flag("--quiet", state->quiet, "No progress on stderr");
  const api::Job* j = &job;
  cmd->callback([state, j, print_text, hooks] {
    api::Args args;
    std::size_t text = 0, list = 0;
    for (const Given& g : state->given) {
      const api::Kind kind = j->param(g.name).kind;
      const bool flag = kind == api::Kind::Flag;
      const api::ParamSpec& spec = j->param(g.name);
      const std::vector<std::string>* names =
          kind == api::Kind::Names || kind == api::Kind::Points || (kind == api::Kind::Text && spec.repeatable)
              ? &state->lists[list++]
              : nullptr;
      const std::string* value = flag || names ? nullptr : &state->texts[text++];
      if (g.option->count() == 0) continue;
      if (g.deprecated)
        std::cerr << "spectrad: warning: " << g.flag << " is deprecated: use " << flag_of(g.name) << " (removed in "
                  << api::kDeprecatedRemovedIn << ")\n";
      args.push_back({g.name, flag ? api::Value(true) : names ? api::Value(*names) : api::Value(*value)});
    }
    if (hooks.instead && hooks.instead()) return;
    if (hooks.prepare) hooks.prepare(args);
    if (g_capture) {
      *g_capture = CapturedJob{j, std::move(args)};
      return;
    }
    api::Report r;
    if (j->long_running()) {
      const CancelOnSignals signals;
      Progress bar(state->quiet);
      api::RunContext context;
      context.progress = [&bar](const std::string& stage, int done, int total) { bar(stage, done, total); };
      context.cancel = &g_interrupted;
      context.note = [quiet = state->quiet](const std::string& line) {
        if (!quiet) std::cerr << line << "\n";
      };
      r = j->run(args, nullptr, context);
    } else {
      r = j->run(args);
    }
    if (hooks.amend) hooks.amend(r);
    if (state->json)
      print_json(r);
    else
      print_text(r);
    if (hooks.after) hooks.after(r);
  });
  return cmd;
}

}  // namespace spectrad::cli
