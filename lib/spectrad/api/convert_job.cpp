#include "spectrad/api/convert_job.h"

#include <filesystem>

#include "spectrad/api/detail/import_report.h"
#include "spectrad/api/params.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/scene/scene.h"

namespace spectrad::api {
namespace {

constexpr const char* kJob = "convert";
namespace fs = std::filesystem;

// Every string of the scene that names a file beside the imported scene (a mesh, a texture, a
// spectrum file), rewritten relative to the output's folder.
void rebase(Report& j, const fs::path& from, const fs::path& to) {
  if (j.is_object()) {
    for (auto& [key, value] : j.items())
      if (key != "name" && key != "type" && key != "material" && key != "description") rebase(value, from, to);
  } else if (j.is_array()) {
    for (Report& v : j) rebase(v, from, to);
  } else if (j.is_string()) {
    const fs::path p(j.get<std::string>());
    std::error_code ec;
    if (p.empty() || p.is_absolute() || !fs::is_regular_file(from / p, ec)) return;
    const fs::path abs = fs::absolute(from / p, ec).lexically_normal();
    const fs::path rel = abs.lexically_relative(fs::absolute(to, ec).lexically_normal());
    j = rel.empty() ? abs.string() : rel.string();
  }
}

// JSON laid out as the project's scenes are: a value on one line when it fits in 120 columns,
// else one member per line.
std::string layout(const Report& v, std::size_t indent, std::size_t prefix) {
  std::string one = v.dump();
  if ((!v.is_object() && !v.is_array()) || v.empty() || indent + prefix + one.size() + 1 <= 120) {
    if (!v.is_object() && !v.is_array()) return one;
    // nlohmann's compact form has no spaces after ',' and ':'; add them.
    std::string out;
    for (const auto& [k, x] : v.items()) {
      if (!out.empty()) out += ", ";
      out += v.is_object() ? Report(k).dump() + ": " + layout(x, 0, 0) : layout(x, 0, 0);
    }
    return (v.is_object() ? "{" : "[") + out + (v.is_object() ? "}" : "]");
  }
  const std::string pad(indent + 2, ' ');
  std::string out = v.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (const auto& [k, x] : v.items()) {
    if (!first) out += ",\n";
    first = false;
    const std::string key = v.is_object() ? Report(k).dump() + ": " : "";
    out += pad + key + layout(x, indent + 2, key.size());
  }
  return out + "\n" + std::string(indent, ' ') + (v.is_object() ? "}" : "]");
}

}  // namespace

std::string layout_json(const Report& j) { return layout(j, 0, 0); }

Report convert(const ConvertRequest& q) {
  if (q.output) {
    if (fs::path(*q.output).extension() != ".json")
      throw InputError({kJob, 0, "output"}, "'" + *q.output + "' must end in .json");
    std::error_code ec;
    if (!q.force && fs::exists(*q.output, ec))
      throw InputError({kJob, 0, "output"}, "'" + *q.output + "' exists (`force` replaces it)");
  }
  if (!scene::is_imported_scene(q.scene))
    throw InputError({kJob, 0, "scene"}, "'" + q.scene + "' is not a format spectrad imports (.pbrt)");
  const scene::ImportedScene im = scene::import_scene(q.scene, q.lenient);
  // The scene reader reads it first: what is written loads.
  scene::Scene sc;
  try {
    sc = scene::parse_scene(im.json_text, q.scene, im.base_dir);
  } catch (const InputError& e) {
    throw scene::imported_error(im, e);
  }
  Report doc = Report::parse(im.json_text);
  const fs::path out_dir = q.output ? fs::path(*q.output).parent_path() : fs::current_path();
  rebase(doc, im.base_dir, out_dir.empty() ? fs::path(".") : out_dir);
  Report r = {{"scene", q.scene},
              {"import", import_json(im.report)},
              {"shapes", sc.objects.size()},
              {"materials", sc.materials.size()},
              {"lights", sc.lights.size() + sc.area_lights.size()}};
  if (q.output) {
    io::write_file_atomically(
        *q.output, [&](std::ostream& out) { out << layout(doc, 0, 0) << "\n"; }, true);
    r["output"] = *q.output;
  } else {
    r["json"] = doc;
  }
  return r;
}

Job make_convert_job() {
  static const std::vector<ParamSpec> params = [] {
    ParamSpec scene = param("scene", Kind::Text, "", "the scene file to convert: pbrt-v4 (.pbrt)");
    scene.required = true;
    scene.positional = true;
    ParamSpec output =
        param("output", Kind::Text, "", "the spectrad JSON scene to write (.json); without it the report holds it");
    output.short_name = 'o';
    return std::vector<ParamSpec>{
        scene, output, param("lenient", Kind::Flag, "", "leave out what the import does not support, each item listed"),
        param("force", Kind::Flag, "", "replace an existing output")};
  }();
  return {kJob,
          "Another renderer's scene (pbrt-v4) as spectrad's JSON scene, with what the import skipped or assumed",
          params,
          [](const Bound& b) {
            return convert({*b.text("scene"), b.text("output"), b.flag("lenient"), b.flag("force")});
          },
          {{{"scene", std::string("s.pbrt")}}, {{"scene", std::string("s.pbrt")}, {"output", std::string("s.json")}}}};
}

}  // namespace spectrad::api
