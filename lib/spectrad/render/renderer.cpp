#include "spectrad/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "spectrad/color/color_space.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/path.h"
#include "spectrad/render/plan.h"

namespace spectrad::render {

Image render(const scene::Scene& s, const RenderOptions& o) {
  check_options(o);
  const auto t0 = std::chrono::steady_clock::now();
  const bool rgb = o.model == ColorModel::Rgb;
  Film film(s.camera.width, s.camera.height, o, rgb_to_native_xyz_matrix(s.space));
  Plan plan;
  plan.lambda_min = o.lambda_min;
  plan.lambda_max = o.lambda_max;
  if (o.use_plan) plan = make_plan(s, o.lambda_min, o.lambda_max);
  film.image().plan = plan.notes;
  RenderOptions eff = o;  // the wavelength range the plan kept
  eff.lambda_min = plan.lambda_min;
  eff.lambda_max = plan.lambda_max;
  const PathIntegrator integ(s, o, rgb, plan);
  // Emission lines anywhere in the requested range are exact slots (not pruned with the
  // continuum, which the plan's range is taken from).
  const WavelengthSampler ws(s, eff, true, {o.lambda_min, o.lambda_max});

  const int width = s.camera.width, height = s.camera.height;
  const int tx = (width + o.tile - 1) / o.tile, ty = (height + o.tile - 1) / o.tile;
  const int tiles = tx * ty;
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::mutex mu;
  Counters total;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int nthreads = std::max(1, std::min(o.threads > 0 ? o.threads : static_cast<int>(hw), tiles));
  std::exception_ptr error;

  auto worker = [&]() {
    Counters c;
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> cmf_km;
    Film::Pixel px = film.pixel();
    try {
      for (;;) {
        if (o.cancel && o.cancel->load()) {
          cancelled = true;
          break;
        }
        const int t = next++;
        if (t >= tiles) break;
        const int x0 = (t % tx) * o.tile, y0 = (t / tx) * o.tile;
        for (int y = y0; y < std::min(y0 + o.tile, height); ++y)
          for (int x = x0; x < std::min(x0 + o.tile, width); ++x) {
            const auto ux = static_cast<std::uint64_t>(x), uy = static_cast<std::uint64_t>(y);
            numeric::Rng path(numeric::make_seed(o.seed, ux, uy, 0)), lam(numeric::make_seed(o.seed, ux, uy, 1));
            film.reset(px);
            const WavelengthSampler::Offsets off = WavelengthSampler::offsets(lam);
            for (int k = 0; k < o.spp; ++k) {
              ++c.samples;
              const Eigen::Vector2d j = o.jitter ? path.uv() : Eigen::Vector2d(0.5, 0.5);
              const geometry::Ray ray = s.camera.ray(x + j[0], y + j[1]);
              if (rgb)
                l = SampledWavelengths::rgb();
              else
                ws.draw(off, k, lam, l, cmf_km);
              const SampledSpectrum L = integ.radiance(ray, l, path, c);
              film.add(px, k, L, l, cmf_km, c);
            }
            film.write(x, y, px);
          }
        const int d = ++done;
        if (o.progress) {
          std::lock_guard<std::mutex> g(mu);
          o.progress(d, tiles);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> g(mu);
      if (!error) error = std::current_exception();
      cancelled = true;
    }
    std::lock_guard<std::mutex> g(mu);
    total += c;
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < nthreads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  if (cancelled) throw Cancelled("render cancelled; no output was written");
  Image& img = film.image();
  img.threads_used = nthreads;
  img.counters = total;
  img.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(img);
}

}  // namespace spectrad::render
