// spectrad stress: the numerical stability sweep (lib/spectrad/validate/stress.h).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/error.h"
#include "spectrad/validate/stress.h"

namespace spectrad::cli {

namespace {

struct Options {
  CommonOptions common;
  bool quick = false, list = false, verbose = false;
  std::string family;
  std::uint64_t seed = stress::Options{}.seed;
};

Json family_json(const stress::Family& f) {
  return Json{{"name", f.name},
              {"cases", f.cases},
              {"failures", f.failures},
              {"nan", f.nan},
              {"inf", f.inf},
              {"energy_violations", f.energy_violations},
              {"documented_energy_violations", f.documented_energy_violations},
              {"reciprocity_errors", f.reciprocity_errors},
              {"integrator_failures", f.integrator_failures},
              {"clear_errors", f.clear_errors},
              {"worst_rel_error", f.worst_rel_error},
              {"tolerance", f.tolerance},
              {"examples", f.examples}};
}

void run(const Options& o) {
  if (o.list) {
    for (const auto& n : stress::family_names()) std::cout << n << "\n";
    return;
  }
  stress::Options so;
  so.quick = o.quick;
  so.family = o.family;
  so.seed = o.seed;
  const stress::Report r = stress::run(so);
  if (o.common.json) {
    Json fam = Json::array();
    for (const auto& f : r.families) fam.push_back(family_json(f));
    print_json(Json{{"cases", r.cases},
                    {"failures", r.failures},
                    {"nan", r.nan},
                    {"inf", r.inf},
                    {"quick", o.quick},
                    {"seed", o.seed},
                    {"timing_s", r.seconds},
                    {"families", fam}});
  } else {
    std::cout << "family                                   cases  failures  NaN  Inf  worst rel. error\n";
    for (const auto& f : r.families) {
      if (!o.verbose && f.failures == 0 && f.documented_energy_violations == 0 && f.clear_errors == 0 &&
          f.name.rfind("brdf.", 0) == 0)
        continue;  // the clean BRDF families are summed below
      std::string n = f.name;
      n.resize(std::max<std::size_t>(n.size(), 40), ' ');
      std::cout << n << " " << f.cases << "  " << f.failures << "  " << f.nan << "  " << f.inf << "  "
                << fmt(f.worst_rel_error, 3);
      if (f.documented_energy_violations)
        std::cout << "  (documented energy > 1: " << f.documented_energy_violations << ")";
      if (f.clear_errors) std::cout << "  (clear errors: " << f.clear_errors << ")";
      std::cout << "\n";
      for (const auto& e : f.examples) std::cout << "    " << e << "\n";
    }
    long clean = 0, clean_cases = 0;
    for (const auto& f : r.families)
      if (f.name.rfind("brdf.", 0) == 0 && f.failures == 0 && f.documented_energy_violations == 0 &&
          f.clear_errors == 0) {
        ++clean;
        clean_cases += f.cases;
      }
    if (!o.verbose && clean)
      std::cout << "(" << clean << " BRDF families without findings, " << clean_cases
                << " cases; --verbose lists them)\n";
    std::cout << r.cases << " cases, " << r.failures << " failures, " << r.nan << " NaN, " << r.inf << " Inf in "
              << fmt(r.seconds, 3) << " s\n";
  }
  if (r.failures > 0)
    throw Error("stress: " + std::to_string(r.failures) + " of " + std::to_string(r.cases) + " cases failed");
}

}  // namespace

void register_stress(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "stress", "Numerical stability sweep: grazing angles, sharp lobes, extreme indices and radiances");
  cmd->add_flag("--quick", o->quick, "The CI sweep (>= 1e4 cases, seconds)");
  cmd->add_option("--family", o->family, "Only families whose name starts with this (see --list)");
  cmd->add_flag("--list", o->list, "List the families and exit");
  cmd->add_option("--seed", o->seed, "Seed of the random direction pairs")->capture_default_str();
  cmd->add_flag("-v,--verbose", o->verbose, "List every family, also those without findings");
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
