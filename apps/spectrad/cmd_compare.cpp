// spectrad compare: the render's RGB-vs-spectral measurement for any two linear EXRs.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/error.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/png.h"
#include "spectrad/io/text.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/preview.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::cli {
namespace {

struct Options {
  CommonOptions common;
  std::string a, b, a2, b2, layer_a, layer_b, white, out, regions = "4x4";
  double white_y = 0.0, delta_e_scale = 0.0;
  int pool = 2;
  bool force = false, no_png = false;
};

render::LinearImage load(const std::string& path, const std::string& layer) {
  return render::linear_image(io::read_exr(path), layer, path);
}

// Two independent renders of one side: their mean, and per pixel the covariance of that
// mean pooled over a (2 pool + 1)^2 window: each pixel's (x1 - x2)(x1 - x2)^T / 4 is an
// unbiased one-degree-of-freedom estimate; the window's mean has (2 pool + 1)^2 (the noise
// taken as varying slowly across the window).
render::Image paired_side(const render::LinearImage& x1, const render::LinearImage& x2, int pool) {
  const int w = x1.width, h = x1.height;
  const std::size_t n = x1.xyz.size();
  render::Image im;
  im.width = w;
  im.height = h;
  im.xyz.resize(n);
  std::vector<Eigen::Matrix3d> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a(x1.xyz[i].X, x1.xyz[i].Y, x1.xyz[i].Z), b(x2.xyz[i].X, x2.xyz[i].Y, x2.xyz[i].Z);
    const Eigen::Vector3d m = 0.5 * (a + b), e = a - b;
    im.xyz[i] = XYZ{m[0], m[1], m[2]};
    d[i] = e * e.transpose() / 4.0;
  }
  im.xyz_cov.resize(n);
  im.replicate_map.resize(n);
  im.spp_map.assign(n, 2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      int k = 0;
      for (int v = std::max(0, y - pool); v <= std::min(h - 1, y + pool); ++v)
        for (int u = std::max(0, x - pool); u <= std::min(w - 1, x + pool); ++u, ++k)
          C += d[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u)];
      C /= k;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      im.xyz_cov[i] = {static_cast<float>(C(0, 0)), static_cast<float>(C(0, 1)), static_cast<float>(C(0, 2)),
                       static_cast<float>(C(1, 1)), static_cast<float>(C(1, 2)), static_cast<float>(C(2, 2))};
      im.replicate_map[i] = k + 1;  // k degrees of freedom
    }
  return im;
}

void run(const Options& o) {
  // Outputs first, so an existing file is found before any work.
  std::string exr = o.out;
  if (exr.empty())
    exr = std::filesystem::path(o.a).stem().string() + "-vs-" + std::filesystem::path(o.b).stem().string() + ".exr";
  if (std::filesystem::path(exr).extension() != ".exr") throw InputError({"-o", 0, exr}, "the output must end in .exr");
  const bool paired = !o.a2.empty() || !o.b2.empty();
  if (paired && (o.a2.empty() || o.b2.empty()))
    throw InputError({"--a2", 0, o.a2.empty() ? "--b2" : "--a2"}, "the significance needs both --a2 and --b2");
  const std::string stem = exr.substr(0, exr.size() - 4);
  std::vector<std::string> outputs{exr};
  if (!o.no_png) {
    outputs.push_back(stem + "-deltaE.png");
    if (paired) outputs.push_back(stem + "-significant.png");
  }
  outputs.push_back(stem + "-summary.json");
  for (const auto& p : outputs)
    if (!o.force && std::filesystem::exists(p)) throw InputError({"-o", 0, p}, "exists; pass --force to replace it");
  const auto cut = o.regions.find('x');
  const auto gc = parse_finite_double(o.regions.substr(0, cut)),
             gr = cut == std::string::npos ? std::nullopt : parse_finite_double(o.regions.substr(cut + 1));
  if (!gc || !gr || *gc < 1 || *gr < 1 || *gc > 64 || *gr > 64 || *gc != std::floor(*gc) || *gr != std::floor(*gr))
    throw InputError({"--regions", 0, o.regions}, "must be COLSxROWS with integers in [1, 64]");
  if (!(o.delta_e_scale >= 0.0) || !std::isfinite(o.delta_e_scale))
    throw InputError({"--delta-e-scale", 0, fmt(o.delta_e_scale)}, "must be a positive number");

  const render::LinearImage A = load(o.a, o.layer_a), B = load(o.b, o.layer_b);
  auto same_size = [&](const render::LinearImage& im, const std::string& path) {
    if (im.width != A.width || im.height != A.height)
      throw InputError({path, 0, "dataWindow"}, std::to_string(im.width) + " x " + std::to_string(im.height) +
                                                    " pixels, but " + o.a + " has " + std::to_string(A.width) + " x " +
                                                    std::to_string(A.height));
  };
  same_size(B, o.b);
  render::Image ia, ib;
  if (paired) {
    const render::LinearImage A2 = load(o.a2, o.layer_a), B2 = load(o.b2, o.layer_b);
    same_size(A2, o.a2);
    same_size(B2, o.b2);
    ia = paired_side(A, A2, o.pool);
    ib = paired_side(B, B2, o.pool);
  } else {
    ia.xyz = A.xyz;
    ib.xyz = B.xyz;
  }
  ia.width = ib.width = A.width;
  ia.height = ib.height = A.height;

  // The Lab white: --white (a catalogue illuminant's chromaticity, or absolute X,Y,Z), else
  // the white of A's RGB primaries (D65 for XYZ); its Y from --white-y, else the 99th
  // percentile of A's Y (as render does).
  XYZ white{};
  std::string source;
  Chromaticity wc = A.white;
  bool absolute = false;
  if (!o.white.empty()) {
    if (o.white.find(',') != std::string::npos) {
      const auto v = parse_numbers(o.white, 3, "--white");
      if (!(v[1] > 0.0)) throw InputError({"--white", 0, o.white}, "Y must be > 0");
      white = XYZ{v[0], v[1], v[2]};
      absolute = true;
      source = "--white " + o.white;
    } else {
      const XYZ w = emissive_xyz(resolve_spectrum(o.white, "--white"), observer(ObserverId::Cie1931_2));
      const xyY c = to_xyY(w);
      wc = Chromaticity{c.x, c.y};
      source = "chromaticity of " + o.white;
    }
  } else {
    source = A.rgb ? "chromaticity of the white of " + o.a + "'s primaries" : "chromaticity of D65";
  }
  if (!absolute) {
    double Y = o.white_y;
    if (Y > 0.0) {
      source += ", Y from --white-y";
    } else {
      std::vector<double> ys;
      ys.reserve(A.xyz.size());
      for (const XYZ& c : A.xyz) ys.push_back(c.Y);
      const auto k = static_cast<std::size_t>(std::max(0.0, std::ceil(0.99 * static_cast<double>(ys.size())) - 1.0));
      std::nth_element(ys.begin(), ys.begin() + static_cast<long>(k), ys.end());
      Y = ys[k] > 0.0 ? ys[k] : 1.0;
      source += ", Y from the 99th percentile of " + o.a + "'s Y";
    }
    white = XYZ{wc.x / wc.y * Y, Y, (1.0 - wc.x - wc.y) / wc.y * Y};
  }

  // Regions: a grid of COLS x ROWS tiles.
  const int cols = static_cast<int>(*gc), rows = static_cast<int>(*gr);
  std::vector<std::string> names;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) names.push_back("r" + std::to_string(r) + "c" + std::to_string(c));
  std::vector<int> group(A.xyz.size());
  for (int y = 0; y < A.height; ++y)
    for (int x = 0; x < A.width; ++x)
      group[static_cast<std::size_t>(y) * static_cast<std::size_t>(A.width) + static_cast<std::size_t>(x)] =
          std::min(rows - 1, y * rows / A.height) * cols + std::min(cols - 1, x * cols / A.width);
  const render::Comparison cmp = render::compare_images(ia, ib, white, group, names);

  io::ExrImage e;
  e.width = A.width;
  e.height = A.height;
  e.channels["deltaE2000"] = cmp.delta_e2000;
  if (!cmp.noise_map.empty()) e.channels["deltaE2000Noise"] = cmp.noise_map;
  if (!cmp.significance_map.empty()) e.channels["significance"] = cmp.significance_map;
  e.attributes["spectrad.compare"] = o.a + " (" + (A.layer.empty() ? "unprefixed" : A.layer) + ") vs " + o.b + " (" +
                                     (B.layer.empty() ? "unprefixed" : B.layer) + ")";
  e.attributes["spectrad.deltaEWhite"] = fmt(white.X, 9) + " " + fmt(white.Y, 9) + " " + fmt(white.Z, 9);
  io::write_exr(exr, e, true);
  if (!o.no_png) {
    render::DeltaEMapStyle style;
    style.scale_max = o.delta_e_scale;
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
  Json j{{"a", o.a},
         {"b", o.b},
         {"layer_a", A.layer},
         {"layer_b", B.layer},
         {"width", A.width},
         {"height", A.height},
         {"white", Json{{"XYZ", Json::array({white.X, white.Y, white.Z})}, {"source", source}}},
         {"delta_e2000", stats_json(cmp.stats)}};
  Json regions = Json::array();
  for (const auto& r : cmp.per_material) {
    Json row = stats_json(r.stats);
    row["region"] = r.material;
    row["pixels"] = r.stats.pixels;
    row["delta_e2000_of_mean"] = r.delta_e2000_of_mean;
    if (cmp.noise) {
      row["delta_e2000_of_mean_ci95"] = Json::array({r.ci_low, r.ci_high});
      row["delta_e2000_of_mean_z"] = r.z;
      row["noise_share"] = r.noise_share;
    }
    regions.push_back(row);
  }
  j["per_region"] = regions;
  if (cmp.noise)
    j["noise_delta_e2000"] = Json{{"a", stats_json(cmp.noise->spectral)},
                                  {"b", stats_json(cmp.noise->rgb)},
                                  {"combined", stats_json(cmp.noise->combined)},
                                  {"share", cmp.noise->share}};
  if (cmp.significance)
    j["significance"] = Json{{"alpha", cmp.significance->alpha},
                             {"frac_pixels_at_alpha", cmp.significance->frac_at_alpha},
                             {"fdr_q", cmp.significance->fdr_q},
                             {"p_threshold", cmp.significance->p_threshold},
                             {"significant_pixels", cmp.significance->significant},
                             {"pooled_window", 2 * o.pool + 1}};
  j["outputs"] = outputs;
  require_finite(j);
  write_file_atomically(outputs.back(), j.dump(1) + "\n", true);
  if (o.common.json) {
    print_json(j);
    return;
  }
  const auto& s = cmp.stats;
  std::cout << "A vs B, CIEDE2000 (white: " << source << ")\n"
            << "  per pixel: mean " << fmt(s.mean, 4) << "  p95 " << fmt(s.p95, 4) << "  max " << fmt(s.max, 4)
            << "  >1: " << fmt(100 * s.frac_gt_1, 3) << " %  >2.3: " << fmt(100 * s.frac_gt_2_3, 3) << " %\n";
  if (cmp.noise)
    std::cout << "  noise (from the pairs): mean " << fmt(cmp.noise->combined.mean, 4) << "  p95 "
              << fmt(cmp.noise->combined.p95, 4) << "; significant pixels (FDR 5 %): " << cmp.significance->significant
              << " of " << cmp.delta_e2000.size() << "\n";
  std::cout << "  per region (Delta E of the mean colours):\n";
  for (const auto& r : cmp.per_material)
    std::cout << "    " << r.material << "  " << fmt(r.delta_e2000_of_mean, 4) << "  (per pixel mean "
              << fmt(r.stats.mean, 4) << ")\n";
  std::cout << "wrote:";
  for (const auto& p : outputs) std::cout << " " << p;
  std::cout << "\n";
}

}  // namespace

void register_compare(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("compare", "Delta E2000 map, statistics and per-region table between two linear EXRs");
  cmd->add_option("a", o->a, "The first image (the reference), a linear EXR")->required();
  cmd->add_option("b", o->b, "The second image")->required();
  cmd->add_option("--layer-a", o->layer_a,
                  "A's layer (X/Y/Z or R/G/B channels under this prefix; default: the only one)");
  cmd->add_option("--layer-b", o->layer_b, "B's layer");
  cmd->add_option("--a2", o->a2, "An independent second render of A (with --b2: noise and significance)");
  cmd->add_option("--b2", o->b2, "An independent second render of B");
  cmd->add_option("--white", o->white,
                  "Lab white: a catalogue illuminant (its chromaticity) or absolute X,Y,Z (default: the white of A's "
                  "primaries, D65 for XYZ)");
  cmd->add_option("--white-y", o->white_y, "The white's luminance (default: the 99th percentile of A's Y)");
  cmd->add_option("--regions", o->regions, "The per-region table's grid, COLSxROWS")->capture_default_str();
  cmd->add_option("--pool", o->pool, "With pairs: the covariance window's half-width [pixels]")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  cmd->add_option("-o,--output", o->out, "EXR output (default <a>-vs-<b>.exr); PNGs and the summary go beside it");
  cmd->add_option("--delta-e-scale", o->delta_e_scale, "The map's full scale (default 10)");
  cmd->add_flag("--no-png", o->no_png, "Do not write the PNG maps");
  cmd->add_flag("--force", o->force, "Replace existing outputs");
  add_json_flag(*cmd, o->common);
  cmd->callback([o] { run(*o); });
}

}  // namespace spectrad::cli
