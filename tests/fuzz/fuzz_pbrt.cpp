// pbrt-v4 scene files: tokenised and parsed into directives (scene/pbrt_parser.h), every
// directive's parameters holding values of their declared kind only; then imported as a spectrad
// scene (scene/import.h) and read by the scene reader, strictly and leniently. Any input ends in a
// scene or an InputError.
#include <cstdlib>

#include "fuzz_common.h"
#include "spectrad/scene/import.h"
#include "spectrad/scene/pbrt_parser.h"
#include "spectrad/scene/scene.h"

SPECTRAD_FUZZ_TARGET(pbrt) {
  const auto text = spectrad::fuzz::as_text(data, size);
  for (const auto& d : spectrad::scene::pbrt::parse(text, "fuzz.pbrt", "."))
    for (const auto& p : d.params) {
      if (!spectrad::scene::pbrt::known_param_type(p.type)) std::abort();
      if (p.numbers.empty() && p.strings.empty() && p.bools.empty()) std::abort();  // a parameter has a value
    }
  for (const bool lenient : {false, true}) {
    try {
      const auto im = spectrad::scene::import_pbrt_text(std::string(text), "fuzz.pbrt", lenient);
      if (lenient && im.json_text.empty()) std::abort();
      try {
        (void)spectrad::scene::parse_scene(im.json_text, "fuzz.pbrt", ".");
      } catch (const spectrad::InputError& e) {
        (void)spectrad::scene::imported_error(im, e);
      }
    } catch (const spectrad::InputError&) {
    }
  }
}
