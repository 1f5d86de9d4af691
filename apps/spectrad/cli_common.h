#pragma once
// Shared pieces of the spectrad subcommands: output, JSON, the OCIO pipeline choice.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/error.h"
#include "spectrad/render/compare.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::cli {

using Json = nlohmann::ordered_json;

/// Options every subcommand shares.
struct CommonOptions {
  bool json = false;
};

/// Adds --json to a subcommand.
void add_json_flag(CLI::App& cmd, CommonOptions& o);

/// Prints `j` on stdout (full precision). Throws spectrad::Error if it holds a NaN or an
/// infinity: no NaN is ever written silently.
void print_json(const Json& j);

/// Throws if `j` contains a non-finite number, naming its JSON path.
void require_finite(const Json& j, const std::string& path = "$");

/// The OCIO pipeline to use: the config in $OCIO when set (the environment is read here,
/// in the application, never in the library), otherwise the built-in one.
OcioPipeline pipeline_from_environment();

/// Writes `text` to `path` atomically: a temporary file in the same folder, then a
/// rename. Refuses to replace an existing file unless `force`.
void write_file_atomically(const std::string& path, const std::string& text, bool force);

/// The message for an input error: the library's fields mapped to the flags of the
/// subcommand that ran (e.g. field 'samples' -> --samples), else the library's message.
std::string input_error_message(const InputError& e, const CLI::App& app);

/// Formats a double for human-readable output with `digits` significant digits.
std::string fmt(double v, int digits = 6);

/// A Delta E statistics block of the render and compare summaries: mean, p95, max,
/// frac_gt_1, frac_gt_2_3.
Json stats_json(const render::DeltaEStats& s);

/// Parses "a,b,c,..." into exactly `count` finite numbers (InputError naming `option`).
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option);

/// A spectrum by name or file (spectrum/catalog.h resolve_spectrum), or a metal of the
/// Lorentz-Drude catalogue (Au, Ag, Cu, Al, ...: optics/metals.h) as its reflectance at normal
/// incidence, ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2), at 1 nm over 360-830 nm: a named metal works
/// wherever a spectrum does.
Spectrum spectrum_by_name(const std::string& name, const std::string& option,
                          Extrapolation files = Extrapolation::Error);

void register_color(CLI::App& app);
void register_diverge(CLI::App& app);
void register_radiometry(CLI::App& app);
void register_optics(CLI::App& app);
void register_spectrum(CLI::App& app);
void register_brdf(CLI::App& app);
void register_shade(CLI::App& app);
void register_render(CLI::App& app);
void register_compare(CLI::App& app);
void register_convert(CLI::App& app);
/// An imported scene's report (render, convert): its format and every skipped item.
void print_import(const Json& imp);
void register_bench(CLI::App& app);
void register_stress(CLI::App& app);
void register_list(CLI::App& app);

}  // namespace spectrad::cli
