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

/// Adds `job` under `parent` as the subcommand named by the job's last word: one option per
/// parameter (--name with '_' -> '-'; a flag for a flag; deprecated spellings as hidden options
/// that warn on stderr), --json, help texts from the parameters (unit, range, choices, default).
CLI::App* add_job_command(CLI::App& parent, const api::Job& job, const TextPrinter& print_text);

/// The command line's spelling of a parameter: "ior_in" -> "--ior-in".
std::string flag_of(const std::string& name);

}  // namespace spectrad::cli
