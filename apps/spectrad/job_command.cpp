#include "job_command.h"

#include <algorithm>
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

struct Given {
  CLI::Option* option;
  std::string name;  // the parameter's name
  std::string flag;  // the spelling this option stands for
  bool deprecated;
};

struct JobState {
  bool json = false;
  std::vector<std::string> texts;               // one per text option, in `given`'s order
  std::vector<std::vector<std::string>> lists;  // one per Names option, in `given`'s order
  std::vector<Given> given;
};

}  // namespace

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
      const std::string names = p.positional && !deprecated
                                    ? name
                                    : flag_of(name) + (name.find('_') != std::string::npos ? ",--" + name : "");
      if (p.kind == api::Kind::Flag) {
        o = cmd->add_flag(names)->description(help_of(p));
      } else if (p.kind == api::Kind::Names) {
        state->lists.emplace_back();
        o = cmd->add_option(names, state->lists.back(), help_of(p))->type_name(type_of(p.kind))->delimiter(',');
      } else {
        state->texts.emplace_back();
        o = cmd->add_option(names, state->texts.back(), help_of(p))->type_name(type_of(p.kind));
      }
      if (deprecated) o->group("");  // hidden from --help
      state->given.push_back({o, p.name, flag_of(name), deprecated});
    };
    add(p.name, false);
    for (const std::string& old : p.deprecated_names) add(old, true);
  }
  cmd->add_flag("--json", state->json, "Machine-readable JSON on stdout (numbers at full precision)");
  const api::Job* j = &job;
  cmd->callback([state, j, print_text, hooks] {
    api::Args args;
    std::size_t text = 0, list = 0;
    for (const Given& g : state->given) {
      const api::Kind kind = j->param(g.name).kind;
      const bool flag = kind == api::Kind::Flag;
      const std::vector<std::string>* names = kind == api::Kind::Names ? &state->lists[list++] : nullptr;
      const std::string* value = flag || names ? nullptr : &state->texts[text++];
      if (g.option->count() == 0) continue;
      if (g.deprecated)
        std::cerr << "spectrad: warning: " << g.flag << " is deprecated: use " << flag_of(g.name) << " (removed in "
                  << api::kDeprecatedRemovedIn << ")\n";
      args.push_back({g.name, flag ? api::Value(true) : names ? api::Value(*names) : api::Value(*value)});
    }
    if (hooks.prepare) hooks.prepare(args);
    api::Report r = j->run(args);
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
