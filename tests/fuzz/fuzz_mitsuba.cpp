// Mitsuba 3 scene files (scene/import.h): any text is imported, strictly and leniently, and the
// JSON it gives read by the scene reader. Any input ends in a scene or an InputError.
#include <cstdlib>
#include <string>

#include "fuzz_common.h"
#include "spectrad/scene/import.h"
#include "spectrad/scene/scene.h"

SPECTRAD_FUZZ_TARGET(mitsuba) {
  const std::string text(spectrad::fuzz::as_text(data, size));
  for (const bool lenient : {false, true}) {
    try {
      const auto im = spectrad::scene::import_mitsuba_text(text, "fuzz.xml", lenient);
      if (im.json_text.empty()) std::abort();
      try {
        (void)spectrad::scene::parse_scene(im.json_text, "fuzz.xml", ".");
      } catch (const spectrad::InputError& e) {
        (void)spectrad::scene::imported_error(im, e);
      }
    } catch (const spectrad::InputError&) {
    }
  }
}
