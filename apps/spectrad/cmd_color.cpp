// spectrad color xyz | delta-e | cct | cri | upsample: the library's colour jobs (spectrad/api/color_jobs.h)
// with their text output; and ocio-config
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "job_command.h"

namespace spectrad::cli {
namespace {

double num(const Json& j, const char* key) { return j.at(key).get<double>(); }

std::string triple(const Json& j, const char* a, const char* b, const char* c, int digits = 6) {
  return fmt(num(j, a), digits) + " " + fmt(num(j, b), digits) + " " + fmt(num(j, c), digits);
}

// A file of several spectra: one line (or CSV row) each.
void print_xyz_batch(const Json& j, bool csv) {
  const bool reflective = j["mode"] == "reflectance";
  if (csv) {
    std::cout << (reflective ? "name,X,Y,Z,x,y,L,a,b\n" : "name,X,Y,Z,x,y\n");
    for (const Json& r : j["spectra"]) {
      std::cout << r["name"].get<std::string>();
      for (const char* k : {"X", "Y", "Z", "x", "y", "L", "a", "b"})
        if (r.contains(k)) std::cout << "," << fmt(num(r, k), 17);
      std::cout << "\n";
    }
    return;
  }
  const std::string how = reflective ? "under " + j["illuminant"].get<std::string>()
                          : j["normalisation"].get<std::string>().rfind("absolute", 0) == 0
                              ? "emissive, absolute"
                              : "emissive, relative Y = 100";
  std::cout << j["count"].get<std::size_t>() << " spectra of " << j["file"].get<std::string>() << " ("
            << j["observer"].get<std::string>() << ", " << how << ", " << j["method"].get<std::string>() << ")\n";
  for (const Json& r : j["spectra"]) {
    std::cout << "  " << r["name"].get<std::string>() << ": X Y Z = " << triple(r, "X", "Y", "Z")
              << ", x y = " << fmt(num(r, "x")) << " " << fmt(num(r, "y"));
    if (reflective) std::cout << ", L* a* b* = " << triple(r, "L", "a", "b");
    std::cout << "\n";
  }
}

void print_xyz(const Json& j, bool csv) {
  if (j.contains("spectra")) return print_xyz_batch(j, csv);
  if (csv) throw InputError({"--csv", 0, j["spectrum"].get<std::string>()}, "is for a file of several spectra");
  if (j["mode"] == "emissive") {
    const bool absolute = j["normalisation"].get<std::string>().rfind("absolute", 0) == 0;
    std::cout << j["spectrum"].get<std::string>() << " (" << j["observer"].get<std::string>() << ", emissive, "
              << (absolute ? "absolute" : "relative Y = 100") << ")\n"
              << "  X Y Z = " << triple(j, "X", "Y", "Z") << "\n"
              << "  x y   = " << fmt(num(j, "x")) << " " << fmt(num(j, "y")) << "\n";
    return;
  }
  const Json& lin = j["rgb_linear"];
  const Json& srgb = j["srgb"];
  std::cout << j["spectrum"].get<std::string>() << " under " << j["illuminant"].get<std::string>() << " ("
            << j["observer"].get<std::string>() << ")\n"
            << "  X Y Z   = " << triple(j, "X", "Y", "Z") << "\n"
            << "  x y     = " << fmt(num(j, "x")) << " " << fmt(num(j, "y")) << "\n"
            << "  L* a* b* = " << triple(j, "L", "a", "b") << "\n"
            << "  linear Rec.709 = " << fmt(lin[0].get<double>(), 5) << " " << fmt(lin[1].get<double>(), 5) << " "
            << fmt(lin[2].get<double>(), 5) << "   sRGB = " << fmt(srgb[0].get<double>(), 5) << " "
            << fmt(srgb[1].get<double>(), 5) << " " << fmt(srgb[2].get<double>(), 5)
            << "  (adaptation: " << j["adaptation"].get<std::string>() << ")\n";
}

void print_delta_e(const Json& j) {
  if (j["delta_e"].is_array()) {
    for (const Json& d : j["delta_e"]) std::cout << fmt(d.get<double>(), 8) << "\n";
    return;
  }
  std::cout << "Delta E " << j["formula"].get<std::string>() << " = " << fmt(num(j, "delta_e"), 8) << "\n";
}

void print_cct(const Json& j) {
  std::cout << j["spectrum"].get<std::string>() << ": CCT = " << fmt(num(j, "cct_K"), 7)
            << " K, Duv = " << fmt(num(j, "duv"), 4) << " (" << j["method"].get<std::string>() << ")"
            << (j["meaningful"].get<bool>() ? "" : "  [|Duv| > 0.05: CCT not meaningful, CIE 15:2004 Sec. 9.5]")
            << "\n";
}

void print_cri(const Json& j) {
  std::cout << j["spectrum"].get<std::string>() << ": Ra = " << fmt(num(j, "Ra"), 4) << "  (CCT "
            << fmt(num(j, "cct_K"), 6) << " K, reference " << j["reference"].get<std::string>()
            << ", DC = " << fmt(num(j, "dc"), 3)
            << (j["dc_ok"].get<bool>() ? "" : " >= 5.4e-3: result not meaningful per CIE 13.3") << ")\n";
  for (std::size_t i = 0; i < j["R"].size(); ++i)
    std::cout << "  R" << (i + 1) << " = " << fmt(j["R"][i].get<double>(), 4) << "\n";
}

void print_upsample(const Json& j) {
  const Json& rgb = j["rgb"];
  std::cout << "Upsampled linear Rec. 709 RGB (" << fmt(rgb[0].get<double>()) << ", " << fmt(rgb[1].get<double>())
            << ", " << fmt(rgb[2].get<double>()) << ") with " << j["method"].get<std::string>()
            << " (reflectance per bin):\n";
  for (const Json& b : j["bins"]) {
    const double lo = num(b, "from_nm"), hi = num(b, "to_nm");
    std::cout << "  " << fmt(lo, 4) << (hi > lo ? "-" + fmt(hi, 4) : std::string()) << " nm  "
              << fmt(num(b, "reflectance")) << "\n";
  }
  const Json& rt = j["round_trip"];
  std::cout << "Round trip through the RGB model (D65, " << rt["observer"].get<std::string>() << "): ("
            << fmt(rt["rgb"][0].get<double>()) << ", " << fmt(rt["rgb"][1].get<double>()) << ", "
            << fmt(rt["rgb"][2].get<double>()) << "), max |error| " << fmt(num(rt, "max_abs_error"), 4)
            << ", Delta E 2000 " << fmt(num(rt, "delta_e2000"), 4) << "\n";
}

struct OcioOptions {
  std::string out;
  bool force = false;
};

void run_ocio_config(const OcioOptions& o) {
  const std::string text = OcioPipeline::builtin().serialize();
  if (o.out.empty()) {
    std::cout << text;
    return;
  }
  write_file_atomically(o.out, text, o.force);
}

}  // namespace

void register_color(CLI::App& app) {
  auto* color = app.add_subcommand("color", "Colorimetry: XYZ, colour differences, CCT, colour rendering");
  color->require_subcommand(1);

  auto csv = std::make_shared<bool>(false);
  CLI::App* xyz = add_job_command(*color, api::job("color xyz"), [csv](const Json& j) { print_xyz(j, *csv); },
                                  {ocio_from_environment("ocio_config"), {}, {}});
  xyz->add_flag("--csv", *csv,
                "A file of several spectra: print one CSV row per spectrum (name,X,Y,Z,x,y[,L,a,b]) instead of text");
  add_job_command(*color, api::job("color delta-e"), print_delta_e);
  add_job_command(*color, api::job("color cct"), print_cct);
  add_job_command(*color, api::job("color cri"), print_cri);
  add_job_command(*color, api::job("color upsample"), print_upsample);

  auto oo = std::make_shared<OcioOptions>();
  auto* ocio = color->add_subcommand("ocio-config", "Print or write the built-in OpenColorIO config");
  ocio->add_option("-o,--output", oo->out, "Write to this file (atomically)");
  ocio->add_flag("--force", oo->force, "Replace an existing file");
  ocio->callback([oo] { run_ocio_config(*oo); });
}

}  // namespace spectrad::cli
