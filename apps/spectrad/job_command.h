#pragma once
// A library job (spectrad/api/job.h) as a subcommand: its options come from the job's
// parameters, its output is the job's report (JSON with --json, else the text a printer makes
// of it). The command line keeps only this option table and the printers.
#include <functional>

#include <CLI/CLI.hpp>

#include "spectrad/api/job.h"

namespace spectrad::cli {

/// Prints a report for people (the default output; --json prints the report itself).
using TextPrinter = std::function<void(const api::Report&)>;

/// What a subcommand adds around its job, each optional:
///   prepare  adds to the arguments what the application knows and the library must not read
///            itself (the environment: $OCIO), before the job runs;
///   amend    acts on the report before it is printed (writes a plot the command line offers and
///            records it in the report);
///   after    runs on the report once it is printed (either form): e.g. an exit status from it.
///   instead  runs first; when it returns true the job does not run (an action of the command
///            line's own, such as printing the built-in scene).
struct JobHooks {
  std::function<void(api::Args&)> prepare;
  std::function<void(api::Report&)> amend;
  TextPrinter after;
  std::function<bool()> instead = {};
};

/// Adds `job` under `parent` as the subcommand named by the job's last word: one option per
/// parameter (--name with '_' -> '-'; a flag for a flag; a positional parameter without a
/// name; a Points parameter as a repeatable option; deprecated spellings as hidden options that
/// warn on stderr), --json, help texts from the parameters (unit, range, choices, default). A
/// long-running job (a render) also gets --quiet: its progress is drawn on stderr, and SIGINT or
/// SIGTERM cancel it between tiles (exit 130; the outputs are each complete or absent).
CLI::App* add_job_command(CLI::App& parent, const api::Job& job, const TextPrinter& print_text,
                          const JobHooks& hooks = {});

/// A job's subcommand as parsed, not run: the job and its arguments (the hooks' `prepare` applied).
struct CapturedJob {
  const api::Job* job = nullptr;
  api::Args args;
};

/// While `into` is set (not null), a job's subcommand stores its job and arguments there instead
/// of running (spectrad sweep reads the command it sweeps so); nullptr ends it.
void capture_jobs(CapturedJob* into);

/// A prepare hook: the config in $OCIO as the parameter `name` when it is set and not given.
std::function<void(api::Args&)> ocio_from_environment(const std::string& name);

/// The command line's spelling of a parameter: "ior_in" -> "--ior-in".
std::string flag_of(const std::string& name);

}  // namespace spectrad::cli
