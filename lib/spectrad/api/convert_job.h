#pragma once
// spectrad convert (Python: convert): a scene another renderer wrote (pbrt-v4 .pbrt;
// scene/import.h) as spectrad's JSON scene, so that the import is visible and editable. The JSON is
// checked by the scene reader before it is written (atomically), its file names made relative to
// the output's folder. The report lists what the import skipped (lenient) and what it assumed.
#include <optional>
#include <string>

#include "spectrad/api/job.h"

namespace spectrad::api {

struct ConvertRequest {
  std::string scene;                  ///< the scene file (.pbrt)
  std::optional<std::string> output;  ///< the JSON file to write; none: the report carries it
  bool lenient = false;               ///< leave out (and list) what the import does not support
  bool force = false;                 ///< replace an existing output
};

Report convert(const ConvertRequest& q);

/// JSON laid out as the project's scene files are (a value on one line when it fits in 120
/// columns): how convert writes its output.
std::string layout_json(const Report& j);

}  // namespace spectrad::api
