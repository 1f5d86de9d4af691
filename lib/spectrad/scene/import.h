#pragma once
// Scenes written for other renderers, read as they are (issue 31, docs/scene-import.md): pbrt-v4's
// text format (.pbrt) and Mitsuba 3's XML (.xml). Each importer maps a documented subset onto a
// spectrad JSON scene (docs/scene-format.md), which the one scene reader (parse_scene) then reads:
// `spectrad render scene.pbrt` and `spectrad convert scene.pbrt -o scene.json` see the same scene.
//
// Nothing is dropped silently. Outside the subset the import stops with an InputError naming the
// file, the line and the directive, plugin or parameter; with `lenient` it goes on without the
// item and lists it (ImportReport::skipped). What is mapped with a stated approximation (a named
// metal's data set, a pixel filter spectrad does not have) is listed in ImportReport::notes.
#include <string>
#include <utility>
#include <vector>

#include "spectrad/error.h"

namespace spectrad::scene {

/// One item of an import's report: where it is and what happened to it.
struct ImportItem {
  std::string file;
  int line = 0;
  std::string item;    ///< e.g. `Shape "cylinder"`, `Camera "perspective" lensradius`
  std::string reason;  ///< why it was skipped, or what the mapping assumed
};

struct ImportReport {
  std::string format;               ///< "pbrt-v4" or "mitsuba3"
  std::string source;               ///< the scene file
  std::vector<ImportItem> skipped;  ///< lenient only: left out of the render
  std::vector<ImportItem> notes;    ///< mapped, with an approximation or convention stated
};

struct ImportedScene {
  std::string json_text;  ///< the spectrad scene (docs/scene-format.md), its file names relative to base_dir
  std::string base_dir;   ///< the folder the imported scene's relative file names resolve against
  ImportReport report;
  /// Where each top-level JSON entry came from ("shapes[3]" -> file:line of the directive), so
  /// that an error the scene reader finds in a mapped value names the imported file's line.
  std::vector<std::pair<std::string, InputLocation>> origins;
  /// The files the import read besides the scene file (includes), for the render's identity.
  std::vector<std::string> files;
};

/// Whether `path` is a format an importer reads (by extension: .pbrt, .xml for Mitsuba 3).
bool is_imported_scene(const std::string& path);

/// Reads a pbrt-v4 or Mitsuba 3 scene file (by extension) into a spectrad scene.
ImportedScene import_scene(const std::string& path, bool lenient);
ImportedScene import_pbrt(const std::string& path, bool lenient);
/// The same for a pbrt-v4 text in memory, read as if it were the file `path` (its includes and
/// files resolve against path's folder): the fuzz target's entry.
ImportedScene import_pbrt_text(const std::string& text, const std::string& path, bool lenient);
ImportedScene import_mitsuba(const std::string& path, bool lenient);
ImportedScene import_mitsuba_text(const std::string& text, const std::string& path, bool lenient);

/// An error the scene reader raised on an imported scene's JSON, moved to the imported file's
/// line when its JSON path is one of `s.origins` (else unchanged).
InputError imported_error(const ImportedScene& s, const InputError& e);

}  // namespace spectrad::scene
