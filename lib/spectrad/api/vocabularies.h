#pragma once
// Every vocabulary the front ends offer, gathered: `spectrad list [NAME]` prints them (and
// `--json`), Python's `spectrad.vocabularies()` returns them, the jobs' choice parameters take
// their names from them (choice_param) and docs/vocabularies.md is checked against them by a
// test. Each vocabulary is declared once, next to its enum (spectrad/vocabulary.h); the
// BRDF models (brdf/registry.h) and the named spectra (spectrum/catalog.h) are listed too.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "spectrad/api/params.h"
#include "spectrad/vocabulary.h"

namespace spectrad::api {

/// Every vocabulary, in the order the docs list them.
const std::vector<VocabularyInfo>& vocabularies();
/// The vocabulary called `name`; InputError naming the choices otherwise.
const VocabularyInfo& vocabulary(std::string_view name);

/// A vocabulary as its report: {name, description, terms: [{name, description, aliases}]}
/// (`spectrad list NAME --json`, Python's spectrad.vocabularies()).
nlohmann::ordered_json to_json(const VocabularyInfo& v);

/// A Choice parameter whose choices (and aliases) are `v`'s terms.
ParamSpec choice_param(std::string name, const VocabularyInfo& v, std::string help, std::string default_name);

/// The scene schema's "light" definition (docs/scene.schema.json $defs.light), from the light
/// types' registry (scene/light_types.h): every key with its kind of value, range and meaning,
/// and per type the keys it needs (`spectrad light list --schema`; scripts/registry_docs.py
/// writes it into the schema and the registry-docs test compares).
nlohmann::ordered_json light_schema();
template <class E>
ParamSpec choice_param(std::string name, const Vocabulary<E>& v, std::string help, E default_value) {
  return choice_param(std::move(name), v.info(), std::move(help), v.name_of(default_value));
}

}  // namespace spectrad::api
