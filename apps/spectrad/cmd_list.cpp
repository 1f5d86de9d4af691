// spectrad list [NAME]: the vocabularies (spectrad/api/vocabularies.h): every name a choice
// accepts, with its meaning; --json for the report, --markdown for docs/vocabularies.md.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/api/vocabularies.h"

namespace spectrad::cli {
namespace {

struct ListOptions {
  std::string name;
  bool json = false, markdown = false, schema = false;
};

void print_markdown(const VocabularyInfo& v) {
  std::cout << "### " << v.name << "\n\n" << v.description << ".\n\n| name | also | meaning |\n|---|---|---|\n";
  for (const Term& t : v.terms) {
    std::string also;
    for (std::string_view a : t.alias_list()) also += (also.empty() ? "`" : ", `") + std::string(a) + "`";
    std::cout << "| `" << t.name << "` | " << also << " | " << t.description << " |\n";
  }
  std::cout << "\n";
}

void print_text(const VocabularyInfo& v) {
  std::cout << v.name << ": " << v.description << "\n";
  std::size_t width = 0;
  for (const Term& t : v.terms) width = std::max(width, t.name.size());
  for (const Term& t : v.terms) {
    std::string also;
    for (std::string_view a : t.alias_list()) also += (also.empty() ? " (also " : ", ") + std::string(a);
    std::cout << "  " << t.name << std::string(width + 2 - t.name.size(), ' ') << t.description
              << (also.empty() ? "" : also + ")") << "\n";
  }
}

void run_list(const ListOptions& o) {
  if (o.json && o.markdown) throw InputError({"--json", 0, ""}, "--json and --markdown exclude each other");
  if (o.schema) return print_json(api::light_schema());
  std::vector<const VocabularyInfo*> shown;
  if (o.name.empty())
    for (const VocabularyInfo& v : api::vocabularies()) shown.push_back(&v);
  else
    shown.push_back(&api::vocabulary(o.name));
  if (o.json) {
    Json all = Json::array();
    for (const VocabularyInfo* v : shown) all.push_back(api::to_json(*v));
    return print_json(o.name.empty() ? all : all.front());
  }
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (o.markdown) {
      print_markdown(*shown[i]);
    } else {
      if (i > 0) std::cout << "\n";
      print_text(*shown[i]);
    }
  }
}

}  // namespace

void register_list(CLI::App& app) {
  auto o = std::make_shared<ListOptions>();
  auto* ls = app.add_subcommand("list",
                                "The vocabularies: every name a choice accepts (lights, integrator methods, samplers, "
                                "observers, spectra, ...), with its meaning");
  ls->add_option("name", o->name, "One vocabulary (light, albedo-method, sampler, observer, ...); default: all");
  ls->add_flag("--json", o->json, "Machine-readable JSON on stdout");
  ls->add_flag("--markdown", o->markdown, "Markdown tables (docs/vocabularies.md)");
  ls->callback([o] { run_list(*o); });

  // `spectrad light list`, as `spectrad brdf list` lists the models: the light types.
  auto lo = std::make_shared<ListOptions>();
  lo->name = "light";
  auto* light = app.add_subcommand("light", "The scene's light types");
  light->require_subcommand(1);
  auto* ll = light->add_subcommand("list", "The scene's light types, with their meaning (spectrad list light)");
  ll->add_flag("--json", lo->json, "Machine-readable JSON on stdout");
  ll->add_flag("--markdown", lo->markdown, "A Markdown table");
  ll->add_flag("--schema", lo->schema,
               "The scene schema's definition of a light (docs/scene.schema.json $defs.light), from the registry");
  ll->callback([lo] { run_list(*lo); });
}

}  // namespace spectrad::cli
