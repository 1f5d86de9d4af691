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
  // The units of pixel (x, y), each closed in both models; each model's time added to ts, tr [s].
  void add(int x, int y, const std::vector<Unit>& units, PairPixel& p, ModelRenderer::Scratch& sc, Counters& cs,
           Counters& cr, double& ts, double& tr) const {
    for (const Unit& u : units) {
      // The cross term needs only the replicates' means, so each model takes its samples
      // of the replicate in one run (one integrator's data in cache at a time).
      const auto t1 = Clock::now();
      ms.add_unit(fs, x, y, u, 0, u.size, p.s, sc, cs);
      const auto t2 = Clock::now();
      mr.add_unit(fr, x, y, u, 0, u.size, p.r, sc, cr);
      ts += std::chrono::duration<double>(t2 - t1).count();
      tr += since(t2);
      close_pair_unit(fs, fr, p.s, p.r, p.cross);
    }
  }
};

}  // namespace

void close_pair_unit(const Film& fs, const Film& fr, Film::Pixel& s, Film::Pixel& r, Eigen::Matrix3d& cross) {
  // The pairwise update of film.h for the co-moment: each replicate mean against its model's
  // mean over the replicates closed before (the pair's replicates hold the same samples).
  const int m = s.rep_taken, n0 = s.closed;
  const bool update = m > 0 && n0 > 0 && r.closed == n0 && r.rep_taken == m;
  Eigen::Vector3d ds = Eigen::Vector3d::Zero(), dr = Eigen::Vector3d::Zero();
  if (update) {
    ds = s.rep_sum / m - s.sum / n0;
    dr = r.rep_sum / m - r.sum / n0;
  }
  fs.end_replicate(s);
  fr.end_replicate(r);
  if (update) cross.noalias() += (m * (n0 / static_cast<double>(n0 + m))) * ds * dr.transpose();
}

Eigen::Matrix3d cross_covariance(const Film::Pixel& s, const Film::Pixel& r, const Eigen::Matrix3d& cross,
                                 const Eigen::Matrix3d& N) {
  const double n = s.taken;
  const int R = s.replicates;
  if (R < 2 || r.replicates != R || r.taken != s.taken) return Eigen::Matrix3d::Zero();
  return cross / ((R - 1.0) * n) * N.transpose();
}

void adaptive_units(int need, int pilot_spp, std::vector<Unit>& out) {
  // Round r adds up to pilot_spp 2^r samples, in replicates of the size replicates_for gives
  // the final count (render_pair's main stage).
  const int reps_total = replicates_for(need);
  const int size = (need + reps_total - 1) / reps_total;
  int taken = 0;
  for (int r = 0; taken < need; ++r) {
    const long long chunk = static_cast<long long>(pilot_spp) << std::min(r, 30);
    const int k = static_cast<int>(std::min<long long>(chunk, need - taken));
    const int reps = (k + size - 1) / size;
    for (int rep = 0; rep < reps; ++rep)
      out.push_back(Unit{kMainPass + static_cast<std::uint64_t>(r), rep, replicate_size(k, reps, rep)});
    taken += k;
  }
}

void check_adaptive_options(const AdaptiveOptions& a) {
  auto bad = [](const std::string& f, const std::string& m) { throw InputError({"adaptive options", 0, f}, m); };
  if (!(a.target_noise > 0.0) || !std::isfinite(a.target_noise)) bad("target_noise", "must be a positive number");
  if (a.pilot_spp < 4) bad("pilot_spp", "must be >= 4 (the pilot estimates a covariance)");
  if (a.min_spp < 16) bad("min_spp", "must be >= 16 (two replicates of 8 samples give a covariance, renderer.h)");
  if (a.max_spp < a.min_spp) bad("max_spp", "must be >= min_spp");
  if (!(a.time_limit_s >= 0.0) || !std::isfinite(a.time_limit_s)) bad("time_limit", "must be >= 0 seconds");
}

namespace {

// One render of both models: the models, the progress of the whole render and the counters.
class PairRun {
 public:
  PairRun(const scene::Scene& s, const RenderOptions& so, const RenderOptions& ro)
      : s_(s),
        so_(so),
        ms(s, so),
        mr(s, ro),
        w(s.camera.width),
        h(s.camera.height),
        n(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)),
        N(rgb_to_native_xyz_matrix(s.space)) {
    if (so.model == ColorModel::Rgb || ro.model != ColorModel::Rgb)
      throw InputError({"render options", 0, "model"}, "a pair needs a spectral (or bands) model and the RGB model");
    if (so.seed != ro.seed) throw InputError({"render options", 0, "seed"}, "a pair's two models share their seed");
  }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; }
  void cancelled() const {
    if (so_.cancel && so_.cancel->load()) throw Cancelled("render cancelled; no output was written");
  }
  // Progress of the whole render in sample pairs (a pixel's pair is one unit): the share of
  // work_total done, reported as (done, kProgressUnits), never decreasing (render_pair).
  void report(double done) {
    if (!so_.progress) return;
    const int k = static_cast<int>(std::floor(kProgressUnits * std::clamp(done / work_total, 0.0, 1.0)));
    if (k <= reported_) return;
    reported_ = k;
    so_.progress(k, kProgressUnits);
  }
  using UnitsOf = std::function<void(std::size_t, std::vector<Unit>&)>;
  // One pass over the image, `work` pairs: pixel i's units (units_of) into acc[i], or, with acc
  // null, into a reset pixel written at once (its cross-covariance into `cross`). Returns the
  // threads used.
  int pass_over(Film& fs, Film& fr, const UnitsOf& units_of, std::vector<PairPixel>* acc,
                std::vector<std::array<float, 9>>* cross, const std::function<bool()>& stop, double work) {
    const Pair pair{ms, mr, fs, fr};
    const double base = work_done;
    std::function<void(int, int)> progress;
    if (so_.progress) progress = [this, base, work](int d, int t) { report(base + work * d / std::max(t, 1)); };
    const int threads = for_each_tile(
        w, h, so_.tile, so_.threads,
        [&](int x0, int y0, int x1, int y1) {
          Counters a, b;
          ModelRenderer::Scratch sc;
          PairPixel local{fs.pixel(), fr.pixel()};
          std::vector<Unit> units;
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
              units.clear();
              units_of(i, units);
              pair.add(x, y, units, p, sc, a, b, ts, tr);
              if (!acc) {
                fs.write(x, y, p.s);
                fr.write(x, y, p.r);
                (*cross)[i] = floats_of(cross_covariance(p.s, p.r, p.cross, N));
              }
            }
          std::lock_guard<std::mutex> g(mu_);
          cs += a;
          cr += b;
          sec_s += ts;
          sec_r += tr;
        },
        progress, so_.cancel, stop);
    cancelled();
    return threads;
  }

  static constexpr int kProgressUnits = 10000;
  const scene::Scene& s_;
  const RenderOptions& so_;
  const ModelRenderer ms, mr;
  const int w, h;
  const std::size_t n;
  const Eigen::Matrix3d N;
  Counters cs, cr;
  double sec_s = 0, sec_r = 0;
  double work_done = 0.0, work_total = 1.0;

 private:
  std::mutex mu_;
  int reported_ = -1;
};

// The pilot (render_pair's adaptive stage 1) on `run`; until it has set each pixel's count the
// progress total counts the most the main stage can take (n x max_spp), so the share shown
// is never more than the share done.
AdaptivePlan run_pilot(PairRun& run, const AdaptiveOptions& a) {
  check_adaptive_options(a);
  const auto t_pilot = Clock::now();
  AdaptivePlan plan;
  plan.options = a;
  const std::size_t n = run.n;
  const int w = run.w, h = run.h;
  // Replicates of one pair each (i.i.d. pairs: pilot_spp - 1 degrees of freedom, and no
  // stratification, so its noise is if anything above the main stage's).
  Film ps = run.ms.make_film(), pr = run.mr.make_film();
  const double pilot_work = static_cast<double>(n) * a.pilot_spp;
  run.work_total = pilot_work + static_cast<double>(n) * a.max_spp;
  std::vector<std::array<float, 9>> cross(n);
  plan.threads = run.pass_over(
      ps, pr,
      [&](std::size_t, std::vector<Unit>& u) {
        for (int rep = 0; rep < a.pilot_spp; ++rep) u.push_back(Unit{kPilotPass, rep, 1});
      },
      nullptr, &cross, {}, pilot_work);
  run.work_done = pilot_work;
  const std::vector<int> ids = object_ids(run.s_);
  plan.white = scene_white(run.s_, ps.image(), &ids);
  // Per-pair noise^2 of each pixel from its pilot, then the larger of it and its 5 x 5
  // neighbourhood's mean (a 16-pair variance of heavy-tailed radiance is mostly too low;
  // neighbours' pilots are independent of the pixel's main samples, so this keeps it
  // unbiased while fireflies seen anywhere nearby raise the count).
  std::vector<double> s2(n);
  const Image &is = ps.image(), &ir = pr.image();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3d X = matrix_of(cross[i]);
    const DifferenceTest t = test_difference(is.xyz[i], pixel_covariance(is, i), a.pilot_spp, ir.xyz[i],
                                             pixel_covariance(ir, i), a.pilot_spp, plan.white, &X);
    s2[i] = t.noise * t.noise * static_cast<double>(a.pilot_spp);
  }
  // The one-sided 90 % upper confidence bound of a variance from m = pilot_spp samples,
  // (m - 1) / chi2_{0.10}(m - 1) times the estimate (normal theory, e.g. Casella & Berger
  // Sec. 9.2): 1.75 for 16 pairs. Radiance is not normal, and its sample variance is
  // mostly below the true one, which the bound partly offsets.
  const double dof = a.pilot_spp - 1.0, ucb = dof / numeric::chi2_lower_quantile(0.10, dof);
  plan.need.resize(n);
  constexpr int kPool = 2;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sum = 0;
      int cnt = 0;
      for (int v = std::max(0, y - kPool); v <= std::min(h - 1, y + kPool); ++v)
        for (int u = std::max(0, x - kPool); u <= std::min(w - 1, x + kPool); ++u, ++cnt) sum += s2[run.index(u, v)];
      const std::size_t i = run.index(x, y);
      const double want = std::ceil(ucb * std::max(s2[i], sum / cnt) / (a.target_noise * a.target_noise));
      plan.need[i] = static_cast<int>(std::clamp(std::isfinite(want) ? want : static_cast<double>(a.max_spp),
                                                 static_cast<double>(a.min_spp), static_cast<double>(a.max_spp)));
      plan.pixels_at_max += plan.need[i] == a.max_spp;
    }
  plan.spectral = run.cs;
  plan.rgb = run.cr;
  plan.seconds = since(t_pilot);
  return plan;
}

}  // namespace

AdaptivePlan adaptive_plan(const scene::Scene& s, const RenderOptions& so, const RenderOptions& ro,
                           const AdaptiveOptions& adaptive) {
  PairRun run(s, so, ro);
  AdaptivePlan plan = run_pilot(run, adaptive);
  run.report(run.work_total);
  return plan;
}

PairResult render_pair(const scene::Scene& s, const RenderOptions& so, const RenderOptions& ro,
                       const std::optional<AdaptiveOptions>& adaptive) {
  if (adaptive) check_adaptive_options(*adaptive);
  const auto t0 = Clock::now();
  PairRun run(s, so, ro);
  const std::size_t n = run.n;
  PairResult res;
  res.cross.assign(n, std::array<float, 9>{});
  Film fs = run.ms.make_film(), fr = run.mr.make_film();
  int threads = 0;
  if (!adaptive) {
    run.work_total = static_cast<double>(n) * so.spp;
    threads = run.pass_over(
        fs, fr, [&](std::size_t, std::vector<Unit>& u) { fixed_units(so.spp, 0, u); }, nullptr, &res.cross, {},
        run.work_total);
  } else {
    const AdaptiveOptions& a = *adaptive;
    const AdaptivePlan plan = run_pilot(run, a);
    threads = plan.threads;
    res.white = plan.white;
    res.pilot_seconds = plan.seconds;
    res.pixels_at_max = plan.pixels_at_max;
    const std::vector<int>& need = plan.need;
    // Main stage: fresh pairs in rounds (adaptive_units: round r is pass kMainPass + r).
    run.work_total = run.work_done;
    for (const int k : need) run.work_total += k;
    std::vector<PairPixel> acc(n, PairPixel{fs.pixel(), fr.pixel()});
    const auto t_main = Clock::now();
    auto stop = [&] { return a.time_limit_s > 0.0 && since(t0) > a.time_limit_s; };
    for (int r = 0;; ++r) {
      const std::uint64_t pass = kMainPass + static_cast<std::uint64_t>(r);
      std::vector<std::vector<Unit>> round(n);
      double round_work = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<Unit> all;
        adaptive_units(need[i], a.pilot_spp, all);
        for (const Unit& u : all)
          if (u.pass == pass) {
            round[i].push_back(u);
            round_work += u.size;
          }
      }
      if (round_work == 0.0 || (r > 0 && stop())) break;
      ++res.rounds;
      run.pass_over(
          fs, fr, [&](std::size_t i, std::vector<Unit>& u) { u = round[i]; }, &acc, nullptr,
          r > 0 ? std::function<bool()>(stop) : std::function<bool()>(), round_work);
      run.work_done += round_work;
    }
    res.main_seconds = since(t_main);
    for (int y = 0; y < run.h; ++y)
      for (int x = 0; x < run.w; ++x) {
        const std::size_t i = run.index(x, y);
        fs.write(x, y, acc[i].s);
        fr.write(x, y, acc[i].r);
        res.cross[i] = floats_of(cross_covariance(acc[i].s, acc[i].r, acc[i].cross, run.N));
        res.pixels_at_time_limit += acc[i].s.taken < need[i];
      }
  }
  run.report(run.work_total);  // the whole render (also when a time limit ended it early)
  res.spectral = std::move(fs.image());
  res.rgb = std::move(fr.image());
  for (Image* im : {&res.spectral, &res.rgb}) {
    im->spp = im->spp_map.empty() ? 0 : *std::max_element(im->spp_map.begin(), im->spp_map.end());
    im->threads_used = threads;
  }
  res.spectral.counters = run.cs;
  res.rgb.counters = run.cr;
  // Wall-clock seconds of each model: the run's, split by the models' summed thread times.
  const double wall = since(t0), tot = std::max(1e-12, run.sec_s + run.sec_r);
  res.spectral.seconds = wall * run.sec_s / tot;
  res.rgb.seconds = wall * run.sec_r / tot;
  return res;
}

}  // namespace spectrad::render
