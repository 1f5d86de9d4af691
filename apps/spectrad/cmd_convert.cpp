// spectrad convert: the library's convert job (api/convert_job.h) as a subcommand. Without -o the
// JSON scene goes to standard output (spectrad convert scene.pbrt > scene.json), the report to
// standard error.
#include <iostream>

#include "cli_common.h"
#include "job_command.h"
#include "spectrad/api/convert_job.h"

namespace spectrad::cli {

void print_import(const Json& imp) {
  const std::size_t skipped = imp["skipped"].size(), notes = imp["notes"].size();
  std::cerr << "imported " << imp["format"].get<std::string>() << " scene: " << skipped << " item(s) skipped, " << notes
            << " note(s) (the summary's \"import\")\n";
  for (const auto& s : imp["skipped"])
    std::cerr << "  skipped " << s["file"].get<std::string>() << ":" << s["line"] << " " << s["item"].get<std::string>()
              << ": " << s["reason"].get<std::string>() << "\n";
}

namespace {

void print_convert(const Json& r) {
  print_import(r["import"]);
  if (r.contains("json")) {
    std::cout << api::layout_json(r["json"]) << "\n";
    return;
  }
  std::cerr << "wrote " << r["output"].get<std::string>() << ": " << r["shapes"] << " shape(s), " << r["materials"]
            << " material(s), " << r["lights"] << " light(s)\n";
}

}  // namespace

void register_convert(CLI::App& app) { add_job_command(app, api::job("convert"), print_convert); }

}  // namespace spectrad::cli
