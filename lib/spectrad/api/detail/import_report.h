#pragma once
// Internal to api/ (not installed): an imported scene's report (scene/import.h) in the reports of
// `render` and `convert`.
#include "spectrad/api/job.h"
#include "spectrad/scene/import.h"

namespace spectrad::api {

inline Report import_json(const scene::ImportReport& r) {
  const auto items = [](const std::vector<scene::ImportItem>& v) {
    Report a = Report::array();
    for (const scene::ImportItem& i : v)
      a.push_back({{"file", i.file}, {"line", i.line}, {"item", i.item}, {"reason", i.reason}});
    return a;
  };
  return {{"format", r.format}, {"source", r.source}, {"skipped", items(r.skipped)}, {"notes", items(r.notes)}};
}

}  // namespace spectrad::api
