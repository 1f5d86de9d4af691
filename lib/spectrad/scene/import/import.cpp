// Scene import (scene/import.h): the formats by extension, and errors of the scene reader moved
// to the imported file's lines.
#include <filesystem>

#include "spectrad/scene/import.h"

namespace spectrad::scene {

namespace pbrt {
ImportedScene import(const std::string& path, bool lenient);  // pbrt_import.cpp
ImportedScene import_text(const std::string& text, const std::string& path, bool lenient);
}  // namespace pbrt
namespace mitsuba {
ImportedScene import(const std::string& path, bool lenient);  // mitsuba_import.cpp
ImportedScene import_text(const std::string& text, const std::string& path, bool lenient);
}  // namespace mitsuba

namespace {
std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}
}  // namespace

bool is_imported_scene(const std::string& path) { return extension(path) == ".pbrt" || extension(path) == ".xml"; }

ImportedScene import_pbrt(const std::string& path, bool lenient) { return pbrt::import(path, lenient); }
ImportedScene import_mitsuba(const std::string& path, bool lenient) { return mitsuba::import(path, lenient); }
ImportedScene import_mitsuba_text(const std::string& text, const std::string& path, bool lenient) {
  return mitsuba::import_text(text, path, lenient);
}
ImportedScene import_pbrt_text(const std::string& text, const std::string& path, bool lenient) {
  return pbrt::import_text(text, path, lenient);
}

ImportedScene import_scene(const std::string& path, bool lenient) {
  const std::string e = extension(path);
  if (e == ".pbrt") return import_pbrt(path, lenient);
  if (e == ".xml") return import_mitsuba(path, lenient);
  throw InputError({path, 0, "scene"}, "not a scene format spectrad imports (.pbrt, Mitsuba 3 .xml)");
}

InputError imported_error(const ImportedScene& s, const InputError& e) {
  const std::string& field = e.where().field;
  const std::pair<std::string, InputLocation>* best = nullptr;
  for (const auto& o : s.origins) {
    const std::string& k = o.first;
    const bool prefix = field.compare(0, k.size(), k) == 0 &&
                        (field.size() == k.size() || field[k.size()] == '.' || field[k.size()] == '[');
    if (prefix && (best == nullptr || k.size() > best->first.size())) best = &o;
  }
  if (best == nullptr)
    return InputError({e.where().source, e.where().line, "the imported scene's " + field}, e.reason());
  const InputLocation& at = best->second;
  return InputError({at.source, at.line, at.field + " (spectrad: " + field + ")"}, e.reason());
}

}  // namespace spectrad::scene
