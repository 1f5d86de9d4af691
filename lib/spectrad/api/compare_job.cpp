#include "spectrad/api/compare_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "spectrad/api/detail/comparison_report.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/png.h"
#include "spectrad/io/text.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/preview.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api {
namespace {

constexpr const char* kJob = "compare";

[[noreturn]] void refuse(const char* field, const std::string& why) { throw InputError({kJob, 0, field}, why); }

const std::vector<ParamSpec>& compare_params() {
  static const std::vector<ParamSpec> p = [] {
    auto text = [](const char* name, const char* help) { return param(name, Kind::Text, "", help); };
    ParamSpec a = text("a", "the first image (the reference), a linear EXR");
    ParamSpec b = text("b", "the second image, a linear EXR of the same size");
    a.required = b.required = a.positional = b.positional = true;
    ParamSpec white_y = param("white_y", Kind::Number, "cd m^-2",
                              "the white's luminance (default: the 99th "
                              "percentile of a's Y)");
    white_y.range = Range::positive();
    ParamSpec pool = param("pool", Kind::Number, "px", "with pairs: the covariance window's half-width");
    pool.range = Range::closed(1, 16);
    pool.integer = true;
    pool.default_value = 2.0;
    ParamSpec regions = text("regions", "the per-region table's grid, COLSxROWS (integers in [1, 64])");
    regions.default_value = std::string("4x4");
    ParamSpec output = text("output", "the EXR (default <a>-vs-<b>.exr); the PNGs and the summary go beside it");
    output.short_name = 'o';
    ParamSpec scale = param("delta_e_scale", Kind::Number, "1", "the maps' full scale (0: the fixed default, 10)");
    scale.range = Range::non_negative();
    scale.default_value = 0.0;
    return std::vector<ParamSpec>{
        a,
        b,
        text("layer_a", "a's layer (X/Y/Z or R/G/B channels under this prefix; default: the only one)"),
        text("layer_b", "b's layer"),
        text("a2", "an independent second render of a (with b2: the noise and the significance)"),
        text("b2", "an independent second render of b"),
        text("white",
             "the Lab white: an illuminant (its chromaticity) or absolute X,Y,Z (default: the white of a's "
             "primaries, D65 for XYZ)"),
        white_y,
        regions,
        pool,
        output,
        scale,
        param("no_png", Kind::Flag, "", "do not write the PNG maps"),
        param("force", Kind::Flag, "", "replace existing outputs"),
    };
  }();
  return p;
}

const ParamSpec& spec(std::string_view name) { return find_param(compare_params(), name); }

// An image's layer; a layer that is not there (or a choice to make) is the request's layer field.
render::LinearImage load(const std::string& path, const std::string& layer, const char* field,
                         const char* layer_field) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) refuse(field, "'" + path + "': no such file");
  const io::ExrImage exr = io::read_exr(path);
  try {
    return render::linear_image(exr, layer, path);
  } catch (const InputError& e) {
    if (e.where().field != "layer") throw;
    refuse(layer_field, path + ": " + e.reason());
  }
}

void validate(const CompareRequest& q) {
  if (q.a2.has_value() != q.b2.has_value()) refuse(q.a2 ? "b2" : "a2", "the significance needs both `a2` and `b2`");
  if (q.white && q.white_xyz) refuse("white", "give an illuminant or X,Y,Z, not both");
  if (q.white_xyz && !(q.white_xyz->Y > 0.0 && std::isfinite(q.white_xyz->X) && std::isfinite(q.white_xyz->Y) &&
                       std::isfinite(q.white_xyz->Z)))
    refuse("white", "X,Y,Z must be finite with Y > 0");
  if (q.white_y) check_number(spec("white_y"), *q.white_y, kJob);
  for (int v : {q.region_cols, q.region_rows})
    if (v < 1 || v > 64) refuse("regions", "must be COLSxROWS with integers in [1, 64]");
  check_integer(spec("pool"), q.pool, kJob);
  check_number(spec("delta_e_scale"), q.delta_e_scale, kJob);
}

}  // namespace

CompareRequest compare_request(const Bound& b) {
  CompareRequest q;
  q.a = *b.text("a");
  q.b = *b.text("b");
  q.layer_a = b.text("layer_a").value_or("");
  q.layer_b = b.text("layer_b").value_or("");
  q.a2 = b.text("a2");
  q.b2 = b.text("b2");
  if (const auto w = b.text("white")) {
    if (w->find(',') != std::string::npos) {
      ParamSpec three = spec("white");
      three.kind = Kind::Numbers;
      three.count = 3;
      const std::vector<double> v = to_numbers(three, *w, kJob);
      check_numbers(three, v, kJob);
      q.white_xyz = XYZ{v[0], v[1], v[2]};
      if (!(v[1] > 0.0)) refuse("white", "Y must be > 0");
    } else {
      q.white = *w;
    }
  }
  if (const auto y = b.number("white_y")) q.white_y = check_number(spec("white_y"), *y, kJob);
  const std::string regions = *b.text("regions");
  const auto grid = parse_int_pair(regions, 1, 64);
  if (!grid) refuse("regions", "'" + regions + "': must be COLSxROWS with integers in [1, 64]");
  std::tie(q.region_cols, q.region_rows) = *grid;
  q.pool = static_cast<int>(*b.integer("pool"));
  q.output = b.text("output");
  q.force = b.flag("force");
  q.png = !b.flag("no_png");
  q.delta_e_scale = check_number(spec("delta_e_scale"), *b.number("delta_e_scale"), kJob);
  return q;
}

Report compare(const CompareRequest& q) {
  validate(q);
  // The outputs first, so that an existing file is found before any work.
  const std::string exr = q.output ? *q.output
                                   : std::filesystem::path(q.a).stem().string() + "-vs-" +
                                         std::filesystem::path(q.b).stem().string() + ".exr";
  if (std::filesystem::path(exr).extension() != ".exr") refuse("output", "'" + exr + "' must end in .exr");
  const bool paired = q.a2.has_value();
  const std::string stem = exr.substr(0, exr.size() - 4);
  std::vector<std::string> outputs{exr};
  if (q.png) {
    outputs.push_back(stem + "-deltaE.png");
    if (paired) outputs.push_back(stem + "-significant.png");
  }
  outputs.push_back(stem + "-summary.json");
  const render::LinearImage A = load(q.a, q.layer_a, "a", "layer_a"), B = load(q.b, q.layer_b, "b", "layer_b");
  auto same_size = [&](const render::LinearImage& im, const std::string& path) {
    if (im.width != A.width || im.height != A.height)
      throw InputError({path, 0, "dataWindow"}, std::to_string(im.width) + " x " + std::to_string(im.height) +
                                                    " pixels, but " + q.a + " has " + std::to_string(A.width) + " x " +
                                                    std::to_string(A.height));
  };
  same_size(B, q.b);
  render::Image ia, ib;
  if (paired) {
    const render::LinearImage A2 = load(*q.a2, q.layer_a, "a2", "layer_a"),
                              B2 = load(*q.b2, q.layer_b, "b2", "layer_b");
    same_size(A2, *q.a2);
    same_size(B2, *q.b2);
    ia = render::paired_image(A, A2, q.pool);
    ib = render::paired_image(B, B2, q.pool);
  } else {
    ia.xyz = A.xyz;
    ib.xyz = B.xyz;
  }
  ia.width = ib.width = A.width;
  ia.height = ib.height = A.height;
  // The white's name is resolved before the outputs are looked at, so that it is refused first.
  std::optional<Chromaticity> named;
  if (q.white) {
    const xyY c = to_xyY(emissive_xyz(resolve_spectrum(*q.white, "white"), observer(ObserverId::Cie1931_2)));
    named = Chromaticity{c.x, c.y};
  }
  for (const auto& p : outputs) {
    std::error_code ec;
    if (!q.force && std::filesystem::exists(p, ec)) refuse("output", "'" + p + "' exists (`force` replaces it)");
  }

  // The Lab white: an illuminant's chromaticity, or absolute X,Y,Z; else the white of a's RGB
  // primaries (D65 for XYZ). Its Y: white_y, else the 99th percentile of a's Y (as render does).
  XYZ white{};
  std::string source;
  if (q.white_xyz) {
    white = *q.white_xyz;
    source = "X,Y,Z given";
  } else {
    const Chromaticity wc = named ? *named : A.white;
    source = named ? "chromaticity of " + *q.white
                   : (A.rgb ? "chromaticity of the white of " + q.a + "'s primaries" : "chromaticity of D65");
    double Y = 0.0;
    if (q.white_y) {
      Y = *q.white_y;
      source += ", Y given";
    } else {
      std::vector<double> ys;
      ys.reserve(A.xyz.size());
      for (const XYZ& c : A.xyz) ys.push_back(c.Y);
      const auto k = static_cast<std::size_t>(std::max(0.0, std::ceil(0.99 * static_cast<double>(ys.size())) - 1.0));
      std::nth_element(ys.begin(), ys.begin() + static_cast<long>(k), ys.end());
      Y = ys[k] > 0.0 ? ys[k] : 1.0;
      source += ", Y from the 99th percentile of " + q.a + "'s Y";
    }
    white = XYZ{wc.x / wc.y * Y, Y, (1.0 - wc.x - wc.y) / wc.y * Y};
  }

  // Regions: a grid of COLS x ROWS tiles.
  const int cols = q.region_cols, rows = q.region_rows;
  std::vector<std::string> names;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) names.push_back("r" + std::to_string(r) + "c" + std::to_string(c));
  std::vector<int> group(A.xyz.size());
  for (int y = 0; y < A.height; ++y)
    for (int x = 0; x < A.width; ++x)
      group[static_cast<std::size_t>(y) * static_cast<std::size_t>(A.width) + static_cast<std::size_t>(x)] =
          std::min(rows - 1, y * rows / A.height) * cols + std::min(cols - 1, x * cols / A.width);
  const render::Comparison cmp = render::compare_images(ia, ib, white, group, names);

  Report j{{"a", q.a},
           {"b", q.b},
           {"layer_a", A.layer},
           {"layer_b", B.layer},
           {"width", A.width},
           {"height", A.height},
           {"white", {{"XYZ", Report::array({white.X, white.Y, white.Z})}, {"source", source}}},
           {"delta_e2000", detail::stats_json(cmp.stats)},
           {"per_region", detail::group_rows(cmp, "region")}};
  if (cmp.noise) j["noise_delta_e2000"] = detail::noise_json(cmp, "a", "b");
  if (cmp.significance) {
    j["significance"] = detail::significance_json(*cmp.significance);
    j["significance"]["pooled_window"] = 2 * q.pool + 1;
  }
  j["outputs"] = outputs;
  detail::require_finite(j, "the comparison's report");

  io::ExrImage e;
  e.width = A.width;
  e.height = A.height;
  e.channels["deltaE2000"] = cmp.delta_e2000;
  if (!cmp.noise_map.empty()) e.channels["deltaE2000Noise"] = cmp.noise_map;
  if (!cmp.significance_map.empty()) e.channels["significance"] = cmp.significance_map;
  e.attributes["spectrad.compare"] = q.a + " (" + (A.layer.empty() ? "unprefixed" : A.layer) + ") vs " + q.b + " (" +
                                     (B.layer.empty() ? "unprefixed" : B.layer) + ")";
  e.attributes["spectrad.deltaEWhite"] =
      detail::digits9(white.X) + " " + detail::digits9(white.Y) + " " + detail::digits9(white.Z);
  io::write_exr(exr, e, true);
  if (q.png) {
    render::DeltaEMapStyle style;
    style.scale_max = q.delta_e_scale;
    style.title = "CIEDE2000: A VS B";
    const auto m = render::delta_e_map(cmp.delta_e2000, A.width, A.height, style);
    io::write_png(outputs[1], m.width, m.height, m.rgb, true);
    if (paired) {
      style.mask = &cmp.significance->map;
      style.title = "SIGNIFICANT DIVERGENCE (FDR 5 %)";
      const auto ms = render::delta_e_map(cmp.delta_e2000, A.width, A.height, style);
      io::write_png(outputs[2], ms.width, ms.height, ms.rgb, true);
    }
  }
  io::write_file_atomically(
      outputs.back(), [&](std::ostream& out) { out << j.dump(1) << "\n"; }, true);
  return j;
}

Job make_compare_job() {
  using S = std::string;
  return {kJob,
          "Delta E 2000 map, statistics and per-region table between two linear EXRs",
          compare_params(),
          [](const Bound& b) { return compare(compare_request(b)); },
          {{{"a", S("a.exr")}, {"b", S("a.exr")}, {"layer_a", S("XYZ")}, {"layer_b", S("rgbXYZ")}},
           {{"a", S("a.exr")},
            {"b", S("a.exr")},
            {"a2", S("a2.exr")},
            {"b2", S("a2.exr")},
            {"layer_a", S("XYZ")},
            {"layer_b", S("rgbXYZ")},
            {"regions", S("2x2")},
            {"white", S("D65")},
            {"no_png", true}}}};
}

}  // namespace spectrad::api
