// spectrad: the command-line tool. Thin: each subcommand parses options, calls the
// library and prints. Exit codes: 0 success, 2 bad usage or bad input (message on
// stderr naming what is wrong), 1 internal failure, 130 interrupted (SIGINT/SIGTERM).
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "spectrad/error.h"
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
    if (!next) return "'" + word + "' is not a subcommand of " + path + "; use one of: " + names;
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
    app.set_version_flag("--version", "spectrad 0.1.0");
    spectrad::cli::register_color(app);
    spectrad::cli::register_diverge(app);
    spectrad::cli::register_radiometry(app);
    spectrad::cli::register_optics(app);
    spectrad::cli::register_spectrum(app);
    spectrad::cli::register_brdf(app);
    spectrad::cli::register_shade(app);
    spectrad::cli::register_render(app);
    spectrad::cli::register_compare(app);
    spectrad::cli::register_bench(app);
    spectrad::cli::register_stress(app);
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

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    return 1;  // only if reporting an error itself failed (e.g. writing to a closed stderr)
  }
}
