#include "spectrad/render/adaptive.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "spectrad/color/color_space.h"
#include "spectrad/color/difference.h"
#include "spectrad/numeric/statistics.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/renderer.h"

namespace spectrad::render {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
// Passes of the pixels' generators: 0 is the fixed count's (render()'s), 1 the pilot's,
// and the main stage's round r uses 2 + r.
constexpr std::uint64_t kPilotPass = 1, kMainPass = 2;

// One pixel's running sums in both models and their cross products.
struct PairPixel {
  Film::Pixel s, r;
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();  ///< sum over replicates of n_r m_s,r m_r,r^T
};

// The two models and their films.
struct Pair {
  const ModelRenderer& ms;
  const ModelRenderer& mr;
  Film& fs;
  Film& fr;
  // `count` pairs of pixel (x, y) from pass `pass` in `reps` replicates (sizes as
  // ModelRenderer::add_samples); each model's time added to ts, tr [s].
  void add(int x, int y, int count, int reps, std::uint64_t pass, PairPixel& p, ModelRenderer::Scratch& sc,
           Counters& cs, Counters& cr, double& ts, double& tr) const {
    for (int rep = 0; rep < reps; ++rep) {
      // The cross term needs only the replicates' means, so each model takes its samples
      // of the replicate in one run (one integrator's data in cache at a time).
      const int m = replicate_size(count, reps, rep);
      ModelRenderer::Stream a = ms.stream(x, y, pass, rep, m), b = mr.stream(x, y, pass, rep, m);
      const auto t1 = Clock::now();
      for (int k = 0; k < m; ++k) ms.add_sample(fs, x, y, a, p.s, sc, cs);
      const auto t2 = Clock::now();
      for (int k = 0; k < m; ++k) mr.add_sample(fr, x, y, b, p.r, sc, cr);
      ts += std::chrono::duration<double>(t2 - t1).count();
      tr += since(t2);
      const Eigen::Vector3d ma = fs.end_replicate(p.s), mb = fr.end_replicate(p.r);
      p.cross.noalias() += m * ma * mb.transpose();
    }
  }
};

// The cross-covariance of the two means in XYZ, the replicate estimator of film.h over the
// pairs' replicates: (sum n_r m_s,r m_r,r^T - N m_s m_r^T) / ((R - 1) N), the RGB side
// through N. The replicates must be closed.
Eigen::Matrix3d cross_covariance(const PairPixel& p, const Eigen::Matrix3d& N) {
  const double n = p.s.taken;
  const int R = p.s.replicates;
  if (R < 2 || p.r.replicates != R || p.r.taken != p.s.taken) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d ms = p.s.sum / n, mr = p.r.sum / n;
  return (p.cross - n * ms * mr.transpose()) / ((R - 1.0) * n) * N.transpose();
}

}  // namespace

void check_adaptive_options(const AdaptiveOptions& a) {
  auto bad = [](const std::string& f, const std::string& m) { throw InputError({"adaptive options", 0, f}, m); };
  if (!(a.target_noise > 0.0) || !std::isfinite(a.target_noise)) bad("target_noise", "must be a positive number");
  if (a.pilot_spp < 4) bad("pilot_spp", "must be >= 4 (the pilot estimates a covariance)");
  if (a.min_spp < 16) bad("min_spp", "must be >= 16 (two replicates of 8 samples give a covariance, renderer.h)");
  if (a.max_spp < a.min_spp) bad("max_spp", "must be >= min_spp");
  if (!(a.time_limit_s >= 0.0) || !std::isfinite(a.time_limit_s)) bad("time_limit", "must be >= 0 seconds");
}

PairResult render_pair(const scene::Scene& s, const RenderOptions& so, const RenderOptions& ro,
                       const std::optional<AdaptiveOptions>& adaptive) {
  if (adaptive) check_adaptive_options(*adaptive);
  if (so.model == ColorModel::Rgb || ro.model != ColorModel::Rgb)
    throw InputError({"render options", 0, "model"}, "a pair needs a spectral (or bands) model and the RGB model");
  if (so.seed != ro.seed) throw InputError({"render options", 0, "seed"}, "a pair's two models share their seed");
  const auto t0 = Clock::now();
  const ModelRenderer ms(s, so), mr(s, ro);
  const int w = s.camera.width, h = s.camera.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(s.space);
  auto cancelled = [&] {
    if (so.cancel && so.cancel->load()) throw Cancelled("render cancelled; no output was written");
  };
  std::mutex mu;
  Counters cs, cr;
  double sec_s = 0, sec_r = 0;
  PairResult res;
  res.cross.assign(n, std::array<float, 9>{});
  auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; };

  // One pass over the image: count(i) = (pairs, replicates) for pixel i from pass `pass`,
  // into acc (or, with acc null, into a reset pixel written at once). Returns the threads
  // used.
  // Progress of the whole render in sample pairs (a pixel's pair is one unit). A fixed count:
  // one pass. Adaptive: the pilot, then every round; until the pilot has set each pixel's count
  // the total is the pilot plus the most the main stage can take (n x max_spp), so the share
  // shown is never more than the share done; then the exact sum of the counts. Reported as
  // (done, kProgressUnits) over the whole render, never decreasing, 100 % at the end.
  constexpr int kProgressUnits = 10000;
  double work_done = 0.0, work_total = 1.0;
  int reported = -1;
  auto report = [&](double done) {
    if (!so.progress) return;
    const int k = static_cast<int>(std::floor(kProgressUnits * std::clamp(done / work_total, 0.0, 1.0)));
    if (k <= reported) return;
    reported = k;
    so.progress(k, kProgressUnits);
  };
  // The progress callback of one pass of `work` pairs (tiles done of tiles: its share).
  auto pass_progress = [&](double work) -> std::function<void(int, int)> {
    if (!so.progress) return {};
    const double base = work_done;
    return [&report, base, work](int d, int t) { report(base + work * d / std::max(t, 1)); };
  };
  auto pass_over = [&](Film& fs, Film& fr, const std::function<std::pair<int, int>(std::size_t)>& count,
                       std::uint64_t pass, std::vector<PairPixel>* acc, const std::function<bool()>& stop,
                       double work) {
    const Pair pair{ms, mr, fs, fr};
    return for_each_tile(
        w, h, so.tile, so.threads,
        [&](int x0, int y0, int x1, int y1) {
          Counters a, b;
          ModelRenderer::Scratch sc;
          PairPixel local{fs.pixel(), fr.pixel()};
          double ts = 0, tr = 0;
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
              const std::size_t i = index(x, y);
              PairPixel& p = acc ? (*acc)[i] : local;
              if (!acc) {
                fs.reset(p.s);
                fr.reset(p.r);
                p.cross.setZero();
              }
              const auto [k, reps] = count(i);
              if (k > 0) pair.add(x, y, k, reps, pass, p, sc, a, b, ts, tr);
              if (!acc) {
                fs.write(x, y, p.s);
                fr.write(x, y, p.r);
                res.cross[i] = floats_of(cross_covariance(p, N));
              }
            }
          std::lock_guard<std::mutex> g(mu);
          cs += a;
          cr += b;
          sec_s += ts;
          sec_r += tr;
        },
        pass_progress(work), so.cancel, stop);
  };

  Film fs = ms.make_film(), fr = mr.make_film();
  int threads = 0;
  if (!adaptive) {
    work_total = static_cast<double>(n) * so.spp;
    threads = pass_over(
        fs, fr,
        [&](std::size_t) {
          return std::pair{so.spp, replicates_for(so.spp)};
        },
        0, nullptr, {}, work_total);
    cancelled();
  } else {
    const AdaptiveOptions& a = *adaptive;
    // Pilot: replicates of one pair each (i.i.d. pairs: pilot_spp - 1 degrees of freedom,
    // and no stratification, so its noise is if anything above the main stage's).
    Film ps = ms.make_film(), pr = mr.make_film();
    const auto t_pilot = Clock::now();
    const double pilot_work = static_cast<double>(n) * a.pilot_spp;
    work_total = pilot_work + static_cast<double>(n) * a.max_spp;
    threads = pass_over(
        ps, pr,
        [&](std::size_t) {
          return std::pair{a.pilot_spp, a.pilot_spp};
        },
        kPilotPass, nullptr, {}, pilot_work);
    cancelled();
    work_done = pilot_work;
    res.pilot_seconds = since(t_pilot);
    const std::vector<int> ids = object_ids(s);
    res.white = scene_white(s, ps.image(), &ids);
    // Per-pair noise^2 of each pixel from its pilot, then the larger of it and its 5 x 5
    // neighbourhood's mean (a 16-pair variance of heavy-tailed radiance is mostly too low;
    // neighbours' pilots are independent of the pixel's main samples, so this keeps it
    // unbiased while fireflies seen anywhere nearby raise the count).
    std::vector<double> s2(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Image &is = ps.image(), &ir = pr.image();
      const Eigen::Matrix3d X = matrix_of(res.cross[i]);
      const DifferenceTest t = test_difference(is.xyz[i], pixel_covariance(is, i), a.pilot_spp, ir.xyz[i],
                                               pixel_covariance(ir, i), a.pilot_spp, res.white, &X);
      s2[i] = t.noise * t.noise * static_cast<double>(a.pilot_spp);
    }
    // The one-sided 90 % upper confidence bound of a variance from m = pilot_spp samples,
    // (m - 1) / chi2_{0.10}(m - 1) times the estimate (normal theory, e.g. Casella & Berger
    // Sec. 9.2): 1.75 for 16 pairs. Radiance is not normal, and its sample variance is
    // mostly below the true one, which the bound partly offsets.
    const double dof = a.pilot_spp - 1.0, ucb = dof / numeric::chi2_lower_quantile(0.10, dof);
    std::vector<int> need(n);
    constexpr int kPool = 2;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double sum = 0;
        int cnt = 0;
        for (int v = std::max(0, y - kPool); v <= std::min(h - 1, y + kPool); ++v)
          for (int u = std::max(0, x - kPool); u <= std::min(w - 1, x + kPool); ++u, ++cnt) sum += s2[index(u, v)];
        const std::size_t i = index(x, y);
        const double want = std::ceil(ucb * std::max(s2[i], sum / cnt) / (a.target_noise * a.target_noise));
        need[i] = static_cast<int>(std::clamp(std::isfinite(want) ? want : static_cast<double>(a.max_spp),
                                              static_cast<double>(a.min_spp), static_cast<double>(a.max_spp)));
        res.pixels_at_max += need[i] == a.max_spp;
      }
    // Main stage.
    work_total = pilot_work;
    for (const int k : need) work_total += k;
    std::vector<PairPixel> acc(n, PairPixel{fs.pixel(), fr.pixel()});
    const auto t_main = Clock::now();
    auto stop = [&] { return a.time_limit_s > 0.0 && since(t0) > a.time_limit_s; };
    for (int r = 0;; ++r) {
      const long long chunk = static_cast<long long>(a.pilot_spp) << std::min(r, 30);
      bool more = false;
      for (std::size_t i = 0; i < n && !more; ++i) more = acc[i].s.taken < need[i];
      if (!more || (r > 0 && stop())) break;
      ++res.rounds;
      const auto round_count = [&](std::size_t i) {
        return static_cast<int>(std::min<long long>(chunk, std::max(0, need[i] - acc[i].s.taken)));
      };
      double round_work = 0.0;
      for (std::size_t i = 0; i < n; ++i) round_work += round_count(i);
      // Replicates of the size replicates_for gives the pixel's final count.
      pass_over(
          fs, fr,
          [&](std::size_t i) {
            const int k = round_count(i);
            const int reps_total = replicates_for(need[i]);
            const int size = (need[i] + reps_total - 1) / reps_total;
            return std::pair{k, (k + size - 1) / size};
          },
          kMainPass + static_cast<std::uint64_t>(r), &acc,
          r > 0 ? std::function<bool()>(stop) : std::function<bool()>(), round_work);
      cancelled();
      work_done += round_work;
    }
    res.main_seconds = since(t_main);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = index(x, y);
        fs.write(x, y, acc[i].s);
        fr.write(x, y, acc[i].r);
        res.cross[i] = floats_of(cross_covariance(acc[i], N));
        res.pixels_at_time_limit += acc[i].s.taken < need[i];
      }
  }
  report(work_total);  // the whole render (also when a time limit ended it early)
  res.spectral = std::move(fs.image());
  res.rgb = std::move(fr.image());
  for (Image* im : {&res.spectral, &res.rgb}) {
    im->spp = im->spp_map.empty() ? 0 : *std::max_element(im->spp_map.begin(), im->spp_map.end());
    im->threads_used = threads;
  }
  res.spectral.counters = cs;
  res.rgb.counters = cr;
  // Wall-clock seconds of each model: the run's, split by the models' summed thread times.
  const double wall = since(t0), tot = std::max(1e-12, sec_s + sec_r);
  res.spectral.seconds = wall * sec_s / tot;
  res.rgb.seconds = wall * sec_r / tot;
  return res;
}

}  // namespace spectrad::render
