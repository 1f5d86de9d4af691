// spectrad bench, the renderer's sections: the BVH on a large mesh, cost per colour model
// and equal-noise ratios, and the samplers' variance against samples per pixel.
#include <array>
#include <chrono>
#include <cmath>

#include "cmd_bench.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/geometry/bvh.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"

namespace spectrad::cli {

// The BVH on a generated mesh: a jittered sphere of `rings` x `segs` quads as triangles
// (about 2 rings segs triangles), build time, rays per second and tests per ray for random
// rays from inside (every ray hits), with each lever on and off (SAH build, near child
// first).
Json bvh_bench(bool quick) {
  using constants::kPi;
  const int rings = quick ? 150 : 500, segs = quick ? 300 : 1000;
  std::vector<geometry::Vec3> v;
  numeric::Rng jit(7);
  v.reserve(static_cast<std::size_t>(rings + 1) * static_cast<std::size_t>(segs));
  for (int i = 0; i <= rings; ++i)
    for (int k = 0; k < segs; ++k) {
      const double th = kPi * i / rings, ph = 2 * kPi * k / segs, r = 1.0 + 0.01 * (jit.uniform() - 0.5);
      v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  std::vector<geometry::Shape> tris;
  auto at = [&](int i, int k) {
    return v[static_cast<std::size_t>(i) * static_cast<std::size_t>(segs) + static_cast<std::size_t>(k % segs)];
  };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segs; ++k) {
      for (const auto& t : {std::array<geometry::Vec3, 3>{at(i, k), at(i + 1, k), at(i + 1, k + 1)},
                            std::array<geometry::Vec3, 3>{at(i, k), at(i + 1, k + 1), at(i, k + 1)}})
        if ((t[1] - t[0]).cross(t[2] - t[0]).norm() > 0.0) tris.push_back(geometry::make_triangle(t[0], t[1], t[2]));
    }
  Json rows = Json::array();
  const int rays = quick ? 20000 : 200000;
  for (const bool sah : {false, true})
    for (const bool near : {false, true}) {
      const auto t0 = std::chrono::steady_clock::now();
      const geometry::Accelerator acc(&tris, geometry::BvhOptions{sah, near});
      const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      numeric::Rng rng(11);
      geometry::TraversalStats st;
      long long hits = 0;
      const auto t1 = std::chrono::steady_clock::now();
      for (int r = 0; r < rays; ++r) {
        geometry::Ray ray;
        ray.o = geometry::Vec3(0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5));
        const Eigen::Vector2d u = rng.uv();
        const double z = 1 - 2 * u[0], rr = std::sqrt(std::max(0.0, 1 - z * z));
        ray.d = geometry::Vec3(rr * std::cos(2 * kPi * u[1]), rr * std::sin(2 * kPi * u[1]), z);
        hits += acc.intersect(ray, st).has_value();
      }
      const double trace_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      rows.push_back(Json{{"sah", sah},
                          {"near_first", near},
                          {"triangles", tris.size()},
                          {"nodes", acc.node_count()},
                          {"build_s", build_s},
                          {"rays_per_s", rays / trace_s},
                          {"box_tests_per_ray", static_cast<double>(st.box_tests) / rays},
                          {"triangle_tests_per_ray", static_cast<double>(st.primitive_tests) / rays},
                          {"hit_fraction", static_cast<double>(hits) / rays}});
    }
  return Json{{"rows", rows}};
}

// The renderer: time per sample of the default scene (96 x 72, 8 spp) per colour model,
// and 1 vs 2 threads for the spectral model with 8 wavelengths.
Json render_bench(bool quick) {
  scene::Scene sc = scene::default_scene();
  sc.camera.width = quick ? 64 : 160;
  sc.camera.height = quick ? 48 : 120;
  Json rows = Json::array();
  auto run = [&](render::ColorModel m, int wl, int threads) {
    render::RenderOptions o;
    o.model = m;
    o.spp = quick ? 4 : 16;
    o.wavelengths = wl;
    o.bounces = sc.defaults.bounces;
    o.threads = threads;
    const render::Image im = render::render(sc, o);
    const double per_sample = im.seconds / static_cast<double>(im.counters.samples);
    rows.push_back(Json{{"model", render::to_string(m)},
                        {"wavelengths", m == render::ColorModel::Rgb ? 3 : wl},
                        {"threads", im.threads_used},
                        {"samples", im.counters.samples},
                        {"time_s", im.seconds},
                        {"time_per_sample_s", per_sample}});
    return per_sample;
  };
  const double rgb = run(render::ColorModel::Rgb, 3, 0);
  const double s4 = run(render::ColorModel::Spectral, 4, 0);
  const double s8 = run(render::ColorModel::Spectral, 8, 0);
  const double s8_1 = run(render::ColorModel::Spectral, 8, 1);

  // Equal colour noise: each model against its own converged render (a different seed and
  // 16x the largest budget), mean CIEDE2000 over the pixels at the scene white; time to a
  // mean Delta E of 1 from the 1/sqrt(time) law at the largest budget.
  scene::Scene small = scene::default_scene();
  small.camera.width = 32;
  small.camera.height = 24;
  const std::vector<int> budgets = quick ? std::vector<int>{4, 16} : std::vector<int>{4, 16, 64};
  const int ref_spp = 16 * budgets.back();
  Json noise = Json::array();
  Json to_one = Json::object();
  struct M {
    render::ColorModel m;
    int wl;
    const char* name;
  };
  XYZ white{};
  for (const M& m : {M{render::ColorModel::Spectral, 16, "spectral16"}, M{render::ColorModel::Spectral, 8, "spectral8"},
                     M{render::ColorModel::Spectral, 4, "spectral4"}, M{render::ColorModel::Rgb, 3, "rgb"}}) {
    render::RenderOptions o;
    o.model = m.m;
    o.wavelengths = m.wl;
    o.bounces = small.defaults.bounces;
    o.spp = ref_spp;
    o.seed = 1000003;
    const render::Image ref = render::render(small, o);
    if (white.Y == 0.0) white = render::scene_white(small, ref);
    double last_t = 0.0, last_de = 0.0;
    for (int spp : budgets) {
      o.spp = spp;
      o.seed = 7;
      const render::Image im = render::render(small, o);
      double sum = 0.0;
      for (std::size_t i = 0; i < im.xyz.size(); ++i)
        sum += delta_e_2000(to_Lab(im.xyz[i], white), to_Lab(ref.xyz[i], white));
      const double de = sum / static_cast<double>(im.xyz.size());
      noise.push_back(Json{{"model", m.name}, {"spp", spp}, {"time_s", im.seconds}, {"delta_e_vs_reference", de}});
      last_t = im.seconds;
      last_de = de;
    }
    to_one[m.name] = last_t * last_de * last_de;  // t(dE = 1) = t (dE / 1)^2
  }
  return Json{{"rows", rows},
              {"spectral4_over_rgb", s4 / rgb},
              {"spectral8_over_rgb", s8 / rgb},
              {"speedup_1_to_2_threads", s8_1 / s8},
              {"equal_noise", noise},
              {"time_to_mean_delta_e_1_s", to_one},
              {"equal_noise_spectral8_over_rgb", to_one["spectral8"].get<double>() / to_one["rgb"].get<double>()}};
}

// The samplers (numeric/sampler.h; issue 14 item 7): variance of a pixel's mean against
// samples per pixel on the Cornell box (scenes/examples/cornell-box.json, 32 x 32 pixels)
// with its lamp's spectrum set to CIE A and to F11 (same luminous flux), per sampler and
// colour model. The variance is each pixel's from its independent replicates (render/film.h;
// valid for the scrambled sequences, whose replicates are independent randomisations),
// averaged over the pixels and divided by the squared mean, for Y and for X + Y + Z (the
// trace of the covariance over the squared mean of X + Y + Z). Independent samples give
// variance x N constant (slope -1 in log-log); the fitted slope and the ratio between the
// two largest budgets (4 for 1/N) say how much faster a sampler converges.
Json sampler_bench(bool quick) {
  const std::vector<int> budgets = quick ? std::vector<int>{16, 64, 256} : std::vector<int>{16, 64, 256, 1024};
  Json rows = Json::array(), fits = Json::array();
  for (const char* lamp : {"A", "F11"}) {
    Json sj = Json::parse(scene::cornell_box_scene_json());
    for (auto& sh : sj["shapes"])
      if (sh.value("name", "") == "lamp") sh["emission"] = Json{{"spectrum", lamp}, {"flux_lm", 2000}};
    sj["camera"]["width"] = 32;
    sj["camera"]["height"] = 32;
    const scene::Scene sc = scene::parse_scene(sj.dump(), std::string("<builtin:cornell-box, lamp ") + lamp + ">");
    for (const auto sampler : {numeric::SamplerKind::Independent, numeric::SamplerKind::Sobol})
      for (const auto model : {render::ColorModel::Spectral, render::ColorModel::Rgb}) {
        std::vector<double> log_n, log_v;
        std::vector<double> var_y;
        for (int spp : budgets) {
          render::RenderOptions o;
          o.model = model;
          o.wavelengths = 8;
          o.bounces = sc.defaults.bounces;
          o.spp = spp;
          o.seed = 11;
          o.sampler = sampler;
          const render::Image im = render::render(sc, o);
          double vy = 0, vt = 0, my = 0, mt = 0;
          for (std::size_t i = 0; i < im.xyz.size(); ++i) {
            const auto& c = im.xyz_cov[i];
            vy += static_cast<double>(c[3]);
            vt += static_cast<double>(c[0]) + static_cast<double>(c[3]) + static_cast<double>(c[5]);
            my += im.xyz[i].Y;
            mt += im.xyz[i].X + im.xyz[i].Y + im.xyz[i].Z;
          }
          const auto np = static_cast<double>(im.xyz.size());
          const double rel_y = (vy / np) / ((my / np) * (my / np)), rel_t = (vt / np) / ((mt / np) * (mt / np));
          rows.push_back(Json{{"lamp", lamp},
                              {"sampler", render::to_string(sampler)},
                              {"model", model == render::ColorModel::Rgb ? "rgb" : "spectral8"},
                              {"spp", spp},
                              {"time_s", im.seconds},
                              {"relative_variance_Y", rel_y},
                              {"relative_variance_XYZ", rel_t},
                              {"variance_times_spp_Y", rel_y * spp}});
          log_n.push_back(std::log(static_cast<double>(spp)));
          log_v.push_back(std::log(rel_y));
          var_y.push_back(rel_y);
        }
        // Least-squares slope of log variance against log N.
        const auto k = static_cast<double>(log_n.size());
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t i = 0; i < log_n.size(); ++i) {
          sx += log_n[i];
          sy += log_v[i];
          sxx += log_n[i] * log_n[i];
          sxy += log_n[i] * log_v[i];
        }
        const std::size_t last = var_y.size() - 1;
        fits.push_back(Json{{"lamp", lamp},
                            {"sampler", render::to_string(sampler)},
                            {"model", model == render::ColorModel::Rgb ? "rgb" : "spectral8"},
                            {"slope_log_variance_Y", (k * sxy - sx * sy) / (k * sxx - sx * sx)},
                            {"variance_ratio_last_two_budgets", var_y[last - 1] / var_y[last]},
                            {"spp_last", budgets.back()},
                            {"relative_variance_Y_last", var_y[last]}});
      }
  }
  // Sobol' against independent at the largest budget, per lamp and model.
  Json gain = Json::object();
  for (const auto& a : fits)
    for (const auto& b : fits)
      if (a["lamp"] == b["lamp"] && a["model"] == b["model"] && a["sampler"] == "independent" && b["sampler"] == "sobol")
        gain[a["lamp"].get<std::string>() + "_" + a["model"].get<std::string>()] =
            a["relative_variance_Y_last"].get<double>() / b["relative_variance_Y_last"].get<double>();
  return Json{{"rows", rows}, {"fits", fits}, {"variance_independent_over_sobol", gain}};
}

}  // namespace spectrad::cli
