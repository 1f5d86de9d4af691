#include "spectrad/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "spectrad/color/color_space.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/detail/path.h"
#include "spectrad/render/plan.h"

namespace spectrad::render {

ModelRenderer::ModelRenderer(const scene::Scene& s, const RenderOptions& o)
    : s_(s), o_(o), plan_(std::make_unique<Plan>()) {
  check_options(o);
  plan_->lambda_min = o.lambda_min;
  plan_->lambda_max = o.lambda_max;
  if (o.use_plan) *plan_ = make_plan(s, o.lambda_min, o.lambda_max);
  integ_ = std::make_unique<PathIntegrator>(s, o_, o.model == ColorModel::Rgb, *plan_);
  if (o.model != ColorModel::Rgb) {
    RenderOptions eff = o;  // the wavelength range the plan kept
    eff.lambda_min = plan_->lambda_min;
    eff.lambda_max = plan_->lambda_max;
    // Emission lines anywhere in the requested range are exact slots (not pruned with the
    // continuum, which the plan's range is taken from).
    ws_ = std::make_unique<WavelengthSampler>(s, eff, true, std::pair{o.lambda_min, o.lambda_max});
  }
}

ModelRenderer::~ModelRenderer() = default;

Film ModelRenderer::make_film() const {
  Film f(s_.camera.width, s_.camera.height, o_, rgb_to_native_xyz_matrix(s_.space));
  f.image().plan = plan_->notes;
  return f;
}

const std::vector<std::string>& ModelRenderer::plan_notes() const { return plan_->notes; }

ModelRenderer::Stream ModelRenderer::stream(int x, int y, std::uint64_t pass, int replicate, int count) const {
  const auto ux = static_cast<std::uint64_t>(x), uy = static_cast<std::uint64_t>(y);
  // Stream ids: two per (pass, replicate), replicates below 2^20 within a pass.
  const std::uint64_t id = 2 * ((pass << 20) + static_cast<std::uint64_t>(replicate));
  // zsobol: one sequence per pass and replicate for the whole image, the pixel's block at its
  // Morton code (numeric/sampler.h); the other kinds: a stream per pixel.
  Stream st{o_.sampler == numeric::SamplerKind::ZSobol
                ? numeric::PathSampler(o_.sampler, numeric::make_seed(o_.seed, 0, 0, id), count,
                                       numeric::morton2d(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)))
                : numeric::PathSampler(o_.sampler, numeric::make_seed(o_.seed, ux, uy, id), count),
            numeric::make_seed(o_.seed, ux, uy, id + 1),
            {},
            0};
  numeric::Rng lam(st.lam_seed);
  st.off = WavelengthSampler::offsets(lam);
  return st;
}

void fixed_units(int count, std::uint64_t pass, std::vector<Unit>& out) {
  const int reps = replicates_for(count);
  for (int r = 0; r < reps; ++r) out.push_back(Unit{pass, r, replicate_size(count, reps, r)});
}

Eigen::Vector3d ModelRenderer::add_sample(const Film& film, int x, int y, Stream& st, Film::Pixel& px, Scratch& sc,
                                          Counters& c) const {
  ++c.samples;
  st.path.start(static_cast<std::uint32_t>(st.k));
  const Eigen::Vector2d j = o_.jitter ? st.path.get2d(kPixelDim) : Eigen::Vector2d(0.5, 0.5);
  const geometry::Ray ray = s_.camera.ray(x + j[0], y + j[1]);
  if (ws_) {
    // A generator per sample (the bands' rotation), so that any sample can be drawn alone.
    numeric::Rng lam(numeric::make_seed(st.lam_seed, static_cast<std::uint64_t>(st.k), 0, 0));
    ws_->draw(st.off, st.k, lam, sc.l, sc.cmf_km);
  } else
    sc.l = SampledWavelengths::rgb();
  ++st.k;
  Eigen::Vector3d exact;
  const SampledSpectrum L = integ_->radiance(ray, sc.l, st.path, c, &exact);
  return film.add(px, L, sc.l, sc.cmf_km, c, exact);
}

void ModelRenderer::add_unit(const Film& film, int x, int y, const Unit& u, int lo, int hi, Film::Pixel& px,
                             Scratch& sc, Counters& c) const {
  if (lo >= hi) return;
  Stream st = stream(x, y, u.pass, u.replicate, u.size);
  st.k = lo;
  while (st.k < hi) add_sample(film, x, y, st, px, sc, c);
}

void ModelRenderer::add_samples(const Film& film, int x, int y, int count, std::uint64_t pass, Film::Pixel& px,
                                Scratch& sc, Counters& c) const {
  thread_local std::vector<Unit> units;
  units.clear();
  fixed_units(count, pass, units);
  for (const Unit& u : units) {
    add_unit(film, x, y, u, 0, u.size, px, sc, c);
    film.end_replicate(px);
  }
}

int for_each_tile(int width, int height, int tile, int threads, const std::function<void(int, int, int, int)>& fn,
                  const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel,
                  const std::function<bool()>& stop) {
  const int tx = (width + tile - 1) / tile, ty = (height + tile - 1) / tile;
  const int tiles = tx * ty;
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> halted{false};
  std::mutex mu;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int nthreads = std::max(1, std::min(threads > 0 ? threads : static_cast<int>(hw), tiles));
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (;;) {
        if ((cancel && cancel->load()) || halted || (stop && stop())) break;
        const int t = next++;
        if (t >= tiles) break;
        const int x0 = (t % tx) * tile, y0 = (t / tx) * tile;
        fn(x0, y0, std::min(x0 + tile, width), std::min(y0 + tile, height));
        const int d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> g(mu);
          progress(d, tiles);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> g(mu);
      if (!error) error = std::current_exception();
      halted = true;
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < nthreads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return nthreads;
}

Image render(const scene::Scene& s, const RenderOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const ModelRenderer mr(s, o);
  Film film = mr.make_film();
  std::mutex mu;
  Counters total;
  const int threads = for_each_tile(
      s.camera.width, s.camera.height, o.tile, o.threads,
      [&](int x0, int y0, int x1, int y1) {
        Counters c;
        ModelRenderer::Scratch sc;
        Film::Pixel px = film.pixel();
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            film.reset(px);
            mr.add_samples(film, x, y, o.spp, 0, px, sc, c);
            film.write(x, y, px);
          }
        std::lock_guard<std::mutex> g(mu);
        total += c;
      },
      o.progress, o.cancel);
  if (o.cancel && o.cancel->load()) throw Cancelled("render cancelled; no output was written");
  Image& img = film.image();
  img.threads_used = threads;
  img.counters = total;
  img.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(img);
}

}  // namespace spectrad::render
