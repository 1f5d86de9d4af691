// Scene JSON (scene/scene_json.cpp), with files resolved against an empty folder.
#include <filesystem>

#include "fuzz_common.h"
#include "spectrad/scene/scene.h"

SPECTRAD_FUZZ_TARGET(scene) {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("spectrad-fuzz-scene-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  (void)spectrad::scene::parse_scene(spectrad::fuzz::as_text(data, size), "fuzz.json", dir);
}
