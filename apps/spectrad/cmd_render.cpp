// spectrad render: the library's render job (api/render_job.h) as a subcommand, and its report
// as text: the RGB-vs-spectral summary, per material first (what is systematic), then per pixel.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "job_command.h"
#include "spectrad/scene/scene.h"

namespace spectrad::cli {
namespace {

double num(const Json& j) { return j.get<double>(); }

void print_plan(const Json& r) {
  std::cout << "plan for " << r["scene"].get<std::string>() << ":\n";
  for (const auto& n : r["plan"]) std::cout << "  " << n.get<std::string>() << "\n";
}

void print_comparison(const Json& r) {
  const bool noise = r.contains("noise_delta_e2000");
  std::cout << "RGB vs spectral, CIEDE2000 (white: " << r["white"]["source"].get<std::string>() << ")\n";
  // What is systematic first: the materials' mean colours, where the noise averages out.
  std::cout << "  systematic, per material (Delta E of the mean colours"
            << (noise ? ", 95 % interval, z = significance in sigmas" : "") << "):\n";
  for (const auto& m : r["per_material"]) {
    std::string name = m["material"].get<std::string>();
    name.resize(std::max<std::size_t>(name.size(), 18), ' ');
    std::cout << "    " << name << " " << fmt(num(m["delta_e2000_of_mean"]), 3);
    if (noise)
      std::cout << "  [" << fmt(num(m["delta_e2000_of_mean_ci95"][0]), 3) << ", "
                << fmt(num(m["delta_e2000_of_mean_ci95"][1]), 3) << "]  z " << fmt(num(m["delta_e2000_of_mean_z"]), 3);
    std::cout << "  (" << m["pixels"] << " px)\n";
  }
  const Json& s = r["delta_e2000"];
  std::cout << "  per pixel: mean " << fmt(num(s["mean"]), 4) << "  p95 " << fmt(num(s["p95"]), 4) << "  max "
            << fmt(num(s["max"]), 4) << "  >1: " << fmt(100 * num(s["frac_gt_1"]), 3)
            << " %  >2.3: " << fmt(100 * num(s["frac_gt_2_3"]), 3) << " %\n";
  if (noise) {
    const Json& n = r["noise_delta_e2000"];
    std::cout << "  noise (RMS Delta E of the difference): mean " << fmt(num(n["combined"]["mean"]), 4) << "  p95 "
              << fmt(num(n["combined"]["p95"]), 4) << " (spectral " << fmt(num(n["spectral"]["mean"]), 3) << ", rgb "
              << fmt(num(n["rgb"]["mean"]), 3) << "); noise share of the per-pixel Delta E^2 "
              << fmt(100 * num(n["share"]), 3) << " %\n";
  }
  if (r.contains("significance")) {
    const Json& g = r["significance"];
    std::cout << "  significant pixels (false-discovery rate 5 %): " << g["significant_pixels"] << " of "
              << r["width"].get<long long>() * r["height"].get<long long>() << "\n";
  }
  if (r.contains("adaptive") && noise) {
    const Json& a = r["adaptive"];
    std::cout << "  adaptive: target noise " << fmt(num(a["target_noise"])) << ", "
              << fmt(100 * num(r["noise_delta_e2000"]["frac_above_target"]), 3)
              << " % of pixels above it; spp spectral mean " << fmt(num(a["spp"]["spectral"]["mean"]), 4) << " max "
              << a["spp"]["spectral"]["max"] << ", rgb mean " << fmt(num(a["spp"]["rgb"]["mean"]), 4) << " max "
              << a["spp"]["rgb"]["max"] << "; at max spp " << a["pixels_at_max_spp"] << ", at time limit "
              << a["pixels_at_time_limit"] << " px\n";
  }
}

void print_part(const Json& r) {
  if (r.contains("parts")) {  // merge --partial
    std::cout << "pooled " << r["parts"].size() << " parts (shards " << r["shards"].get<std::string>() << ") in "
              << fmt(num(r["timing_s"]["read_and_pool"]), 3) << " s\nwrote: " << r["part"].get<std::string>() << "\n";
    return;
  }
  const Json& c = r["counters"];
  if (r.contains("pilot")) {
    std::cout << "pilot of " << r["scene"].get<std::string>() << "  " << r["width"] << "x" << r["height"]
              << ", target noise " << fmt(num(r["target_noise"])) << ": planned spp mean "
              << fmt(num(r["planned_spp"]["mean"]), 4) << " max " << r["planned_spp"]["max"] << ", at max spp "
              << r["pixels_at_max_spp"] << " px; " << fmt(num(r["timing_s"]["total"]), 3)
              << " s\nwrote: " << r["pilot"].get<std::string>() << "\n";
    return;
  }
  std::cout << "shard " << r["shard"].get<std::string>() << " of " << r["scene"].get<std::string>() << "  "
            << r["width"] << "x" << r["height"] << " (" << r["plan"].get<std::string>() << "): " << r["samples"]
            << " samples, " << fmt(num(r["timing_s"]["total"]), 3) << " s; counters: nan " << c["nan"] << ", inf "
            << c["inf"] << ", zero_pdf " << c["zero_pdf"] << "\nwrote: " << r["part"].get<std::string>() << "\n";
}

void print_render(const Json& r) {
  if (r.contains("part") || r.contains("pilot")) return print_part(r);
  if (!r.contains("width")) return print_plan(r);  // the dry run
  std::cout << "scene: " << r["scene"].get<std::string>() << "  " << r["width"] << "x" << r["height"] << ", "
            << (r["spp"].is_null() ? std::string("adaptive") : r["spp"].dump()) << " spp, " << r["bounces"]
            << " bounces, " << r["spectral_model"].get<std::string>() << " with " << r["wavelengths"]
            << " wavelengths, " << r["space"].get<std::string>() << ", " << r["observer"].get<std::string>() << "\n";
  if (r.contains("import")) print_import(r["import"]);
  if (r.contains("per_material")) print_comparison(r);
  for (const auto& p : r["probes"])
    std::cout << "probe (" << p["x"] << ", " << p["y"] << ") " << p["object"].get<std::string>() << ": "
              << (p.contains("XYZ") ? "XYZ " + p["XYZ"].dump() : std::string())
              << (p.contains("rgb_rgb") ? "  rgb " + p["rgb_rgb"].dump() : std::string()) << "\n";
  const Json& c = r["counters"];
  std::cout << "timing: render " << fmt(num(r["timing_s"]["render"]), 3) << " s, total "
            << fmt(num(r["timing_s"]["total"]), 3) << " s; counters: nan " << c["nan"] << ", inf " << c["inf"]
            << ", zero_pdf " << c["zero_pdf"] << "\n";
  if (r.contains("merge")) {
    const Json& m = r["merge"];
    std::cout << "merged " << m["shards"] << " shards: their render time "
              << fmt(num(m["timing_s"]["render_summed"]), 3) << " s in all, read and pooled in "
              << fmt(num(m["timing_s"]["read_and_pool"]), 3) << " s\n";
  }
  std::cout << "wrote:";
  for (const auto& p : r["outputs"]) std::cout << " " << p.get<std::string>();
  std::cout << "\n";
}

}  // namespace

void register_render(CLI::App& app) {
  auto dump = std::make_shared<bool>(false);
  JobHooks hooks;
  hooks.instead = [dump] {
    if (*dump) std::cout << scene::default_scene_json();
    return *dump;
  };
  hooks.prepare = ocio_from_environment("ocio_config");
  CLI::App* cmd = add_job_command(app, api::job("render"), print_render, hooks);
  cmd->add_flag("--print-default-scene", *dump, "Print the built-in default scene's JSON and exit");
  JobHooks merge_hooks;
  merge_hooks.prepare = ocio_from_environment("ocio_config");
  add_job_command(app, api::job("merge"), print_render, merge_hooks);
}

}  // namespace spectrad::cli
