#include "spectrad/render/shard.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <memory>
#include <mutex>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"
#include "spectrad/render/adaptive.h"

namespace spectrad::render {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kMaxShards = 1 << 20;

std::size_t pixels_of(const scene::Scene& s) {
  return static_cast<std::size_t>(s.camera.width) * static_cast<std::size_t>(s.camera.height);
}
}  // namespace

Shard parse_shard(std::string_view text, const std::string& context, const std::string& field) {
  const auto bad = [&](const std::string& why) {
    throw InputError({context, 0, field}, "'" + std::string(text) + "' " + why);
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) bad("is not K/N (shard K of N, K from 0)");
  Shard s;
  const auto whole = [&](std::string_view part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) bad("is not K/N with whole numbers");
  };
  whole(text.substr(0, slash), s.index);
  whole(text.substr(slash + 1), s.count);
  if (s.count < 1 || s.count > kMaxShards) bad("has N outside [1, " + std::to_string(kMaxShards) + "]");
  if (s.index < 0 || s.index >= s.count) bad("has K outside [0, N - 1] (shards count from 0)");
  return s;
}

std::string to_string(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

std::pair<int, int> shard_range(int size, const Shard& s) {
  const auto at = [&](int k) { return static_cast<int>(static_cast<long long>(size) * k / s.count); };
  return {at(s.index), at(s.index + 1)};
}

void SamplePlan::units(std::size_t pixel, std::vector<Unit>& out) const {
  if (need.empty())
    fixed_units(spp, 0, out);
  else
    adaptive_units(need[pixel], pilot_spp, out);
}

int SamplePlan::max_units(std::size_t pixels) const {
  std::vector<Unit> u;
  if (need.empty()) {
    fixed_units(spp, 0, u);
    return static_cast<int>(u.size());
  }
  // The unit count depends on the count alone: each distinct count once.
  std::vector<int> counts(need.begin(), need.begin() + static_cast<std::ptrdiff_t>(std::min(pixels, need.size())));
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  std::size_t most = 0;
  for (int c : counts) {
    u.clear();
    adaptive_units(c, pilot_spp, u);
    most = std::max(most, u.size());
  }
  return static_cast<int>(most);
}

std::vector<PartSums> render_shard(const scene::Scene& s, const std::vector<RenderOptions>& models,
                                   const SamplePlan& plan, const Shard& shard) {
  if (models.empty() || models.size() > 2) throw Error("render_shard: one model or a pair");
  if (models.size() == 2 &&
      (models[0].model == ColorModel::Rgb || models[1].model != ColorModel::Rgb || models[0].seed != models[1].seed))
    throw InputError({"render options", 0, "model"}, "a pair is a spectral model and the RGB model with one seed");
  if (!plan.need.empty() && plan.need.size() != pixels_of(s))
    throw InputError({"sample plan", 0, "need"}, "the plan's counts are for another image size");
  const RenderOptions& first = models[0];
  std::vector<std::unique_ptr<ModelRenderer>> mrs;
  std::vector<Film> films;
  for (const RenderOptions& o : models) {
    mrs.push_back(std::make_unique<ModelRenderer>(s, o));
    films.push_back(mrs.back()->make_film());
  }
  const int w = s.camera.width, h = s.camera.height;
  const std::size_t n = pixels_of(s);
  const int slots = plan.max_units(n);
  std::vector<PartSums> parts(models.size());
  for (std::size_t m = 0; m < models.size(); ++m) {
    PartSums& p = parts[m];
    p.model = models[m].model;
    p.width = w;
    p.height = h;
    p.slots = slots;
    p.sum.assign(n * static_cast<std::size_t>(slots) * 3, 0.0);
    p.taken.assign(n * static_cast<std::size_t>(slots), 0);
    p.bin_count = films[m].image().bin_count;
    p.bins.assign(n * static_cast<std::size_t>(p.bin_count), 0.0);
    p.plan = mrs[m]->plan_notes();
  }
  std::mutex mu;
  std::vector<double> seconds(models.size(), 0.0);
  const auto t_start = Clock::now();
  for_each_tile(
      w, h, first.tile, first.threads,
      [&](int x0, int y0, int x1, int y1) {
        ModelRenderer::Scratch sc;
        std::vector<Counters> c(models.size());
        std::vector<double> t(models.size(), 0.0);
        std::vector<Unit> units;
        std::vector<Film::Pixel> px;
        px.reserve(films.size());
        for (const Film& f : films) px.push_back(f.pixel());
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x;
            units.clear();
            plan.units(i, units);
            for (std::size_t m = 0; m < models.size(); ++m) {
              const auto t0 = Clock::now();
              films[m].reset(px[m]);
              PartSums& p = parts[m];
              for (std::size_t j = 0; j < units.size(); ++j) {
                const auto [lo, hi] = shard_range(units[j].size, shard);
                mrs[m]->add_unit(films[m], x, y, units[j], lo, hi, px[m], sc, c[m]);
                const auto [sum, taken] = films[m].take_open(px[m]);
                const std::size_t k = i * static_cast<std::size_t>(slots) + j;
                for (int ch = 0; ch < 3; ++ch) p.sum[k * 3 + static_cast<std::size_t>(ch)] = sum[ch];
                p.taken[k] = static_cast<std::uint32_t>(taken);
              }
              std::copy(px[m].bins.begin(), px[m].bins.end(),
                        p.bins.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(p.bin_count)));
              t[m] += std::chrono::duration<double>(Clock::now() - t0).count();
            }
          }
        std::lock_guard<std::mutex> g(mu);
        for (std::size_t m = 0; m < models.size(); ++m) {
          parts[m].counters += c[m];
          seconds[m] += t[m];
        }
      },
      first.progress, first.cancel);
  if (first.cancel && first.cancel->load()) throw Cancelled("render cancelled; no output was written");
  // Wall-clock seconds of each model: the shard's, split by the models' summed thread times
  // (render_pair's rule).
  const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
  double total = 1e-12;
  for (double sec : seconds) total += sec;
  for (std::size_t m = 0; m < models.size(); ++m) parts[m].seconds = wall * seconds[m] / total;
  return parts;
}

void pool_into(PartSums& acc, const PartSums& p) {
  if (acc.sum.size() != p.sum.size() || acc.taken.size() != p.taken.size() || acc.bins.size() != p.bins.size() ||
      acc.model != p.model)
    throw Error("pool_into: parts of different shapes");
  for (std::size_t k = 0; k < p.sum.size(); ++k) acc.sum[k] += p.sum[k];
  for (std::size_t k = 0; k < p.taken.size(); ++k) acc.taken[k] += p.taken[k];
  for (std::size_t k = 0; k < p.bins.size(); ++k) acc.bins[k] += p.bins[k];
  acc.counters += p.counters;
  acc.seconds += p.seconds;
}

Pooled finish_pooled(const scene::Scene& s, const std::vector<PartSums>& pooled,
                     const std::vector<RenderOptions>& models, const SamplePlan& plan) {
  if (pooled.size() != models.size() || pooled.empty()) throw Error("finish_pooled: one part per model");
  const int w = s.camera.width, h = s.camera.height;
  const std::size_t n = pixels_of(s);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(s.space);
  std::vector<Film> films;
  for (std::size_t m = 0; m < models.size(); ++m) {
    films.emplace_back(w, h, models[m], N);
    films.back().image().plan = pooled[m].plan;
  }
  const bool pair = models.size() == 2;
  Pooled out;
  if (pair) out.cross.assign(n, std::array<float, 9>{});
  std::vector<Unit> units;
  std::vector<Film::Pixel> px;
  px.reserve(films.size());
  for (const Film& f : films) px.push_back(f.pixel());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x;
      units.clear();
      plan.units(i, units);
      for (std::size_t m = 0; m < models.size(); ++m) films[m].reset(px[m]);
      Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
      for (std::size_t j = 0; j < units.size(); ++j) {
        for (std::size_t m = 0; m < models.size(); ++m) {
          const PartSums& p = pooled[m];
          const std::size_t k = i * static_cast<std::size_t>(p.slots) + j;
          if (j >= static_cast<std::size_t>(p.slots) || p.taken[k] != static_cast<std::uint32_t>(units[j].size))
            throw InputError({"merge", 0, "taken"},
                             "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") has " +
                                 std::to_string(j < static_cast<std::size_t>(p.slots) ? p.taken[k] : 0) + " of the " +
                                 std::to_string(units[j].size) + " samples its unit " + std::to_string(j) +
                                 " plans (a shard missing or pooled twice)");
          films[m].open(px[m], Eigen::Vector3d(p.sum[k * 3], p.sum[k * 3 + 1], p.sum[k * 3 + 2]), units[j].size);
        }
        if (pair)
          close_pair_unit(films[0], films[1], px[0], px[1], cross);
        else
          films[0].end_replicate(px[0]);
      }
      for (std::size_t m = 0; m < models.size(); ++m) {
        const PartSums& p = pooled[m];
        std::copy(p.bins.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(p.bin_count)),
                  p.bins.begin() + static_cast<std::ptrdiff_t>((i + 1) * static_cast<std::size_t>(p.bin_count)),
                  px[m].bins.begin());
      }
      if (pair) out.cross[i] = floats_of(cross_covariance(px[0], px[1], cross, N));
      for (std::size_t m = 0; m < models.size(); ++m) films[m].write(x, y, px[m]);
    }
  for (std::size_t m = 0; m < models.size(); ++m) {
    Image im = std::move(films[m].image());
    if (!plan.need.empty()) im.spp = im.spp_map.empty() ? 0 : *std::max_element(im.spp_map.begin(), im.spp_map.end());
    im.counters = pooled[m].counters;
    im.seconds = pooled[m].seconds;
    out.images.push_back(std::move(im));
  }
  return out;
}

}  // namespace spectrad::render
