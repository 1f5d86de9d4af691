#include "spectrad/render/tools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/detail/path.h"
#include "spectrad/render/plan.h"
#include "spectrad/render/wavelengths.h"

namespace spectrad::render {

std::vector<int> object_ids(const scene::Scene& s) {
  std::vector<int> ids(static_cast<std::size_t>(s.camera.width) * static_cast<std::size_t>(s.camera.height), -1);
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const auto h = s.accel().intersect(s.camera.ray(x + 0.5, y + 0.5));
      if (h)
        ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.camera.width) + static_cast<std::size_t>(x)] =
            s.shapes[static_cast<std::size_t>(h->shape)].object;
    }
  return ids;
}

std::vector<int> cell_ids(const scene::Scene& s, std::vector<std::string>& names) {
  std::vector<int> ids(static_cast<std::size_t>(s.camera.width) * static_cast<std::size_t>(s.camera.height), -1);
  // The cell a ray sees: (object, column, row), or object -1.
  auto cell_at = [&](double px, double py) -> std::array<int, 3> {
    const auto h = s.accel().intersect(s.camera.ray(px, py));
    if (!h) return {-1, 0, 0};
    const geometry::Shape& sh = s.shapes[static_cast<std::size_t>(h->shape)];
    if (sh.object < 0) return {-1, 0, 0};
    const scene::Object& o = s.objects[static_cast<std::size_t>(sh.object)];
    if (o.cells_u < 1 || o.cells_v < 1) return {-1, 0, 0};
    const Eigen::Vector2d uv = geometry::surface_uv(sh, *h);
    return {sh.object, std::clamp(static_cast<int>(std::floor(uv.x() * o.cells_u)), 0, o.cells_u - 1),
            std::clamp(static_cast<int>(std::floor((1.0 - uv.y()) * o.cells_v)), 0, o.cells_v - 1)};
  };
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      // A pixel belongs to a cell when its centre and its four corners all see it: no jittered
      // sample of it reaches a neighbouring cell (whose colour would bias the cell's mean).
      const std::array<int, 3> c = cell_at(x + 0.5, y + 0.5);
      if (c[0] < 0) continue;
      bool inside = true;
      for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}})
        inside = inside && cell_at(x + dx, y + dy) == c;
      if (!inside) continue;
      const scene::Object& o = s.objects[static_cast<std::size_t>(c[0])];
      const int col = c[1], row = c[2];
      const std::size_t k =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(o.cells_u) + static_cast<std::size_t>(col);
      const std::string name =
          o.name + ": " +
          (k < o.cell_names.size() ? o.cell_names[k]
                                   : "cell (" + std::to_string(col) + ", " + std::to_string(row) + ")");
      auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) it = names.insert(names.end(), name);
      ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.camera.width) + static_cast<std::size_t>(x)] =
          static_cast<int>(it - names.begin());
    }
  return ids;
}

WavelengthChoice choose_wavelength_count(const scene::Scene& s, const RenderOptions& o, double target_delta_e) {
  check_options(o);
  if (!(target_delta_e > 0.0)) throw InputError({"render options", 0, "target_delta_e"}, "must be > 0");
  // The pilot pixel: a white Lambertian reflector lit by every emitter at once (each
  // normalised to unit luminance), so L(lambda) is the scene's emission mix. Its XYZ is
  // exact (color/xyz_kernel.h); the estimate is the renderer's wavelength estimator with
  // spp samples of N hero wavelengths, offsets rotated per trial.
  const Plan plan = o.use_plan ? make_plan(s, o.lambda_min, o.lambda_max) : Plan{};
  RenderOptions eff = o;
  eff.model = ColorModel::Spectral;
  if (o.use_plan) {
    eff.lambda_min = plan.lambda_min;
    eff.lambda_max = plan.lambda_max;
  }
  const Observer& obs = observer(s.observer);
  // Each emitter normalised to unit Y over the range; the mix's XYZ is their sum (exact).
  std::vector<std::pair<const Spectrum*, double>> em;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (const auto& e : s.emitters()) {
    if (!e->emission().has_spectrum()) continue;
    const Spectrum* sp = &e->emission().continuum();
    const XYZ c = binned_tristimulus(sp, obs, eff.lambda_min, eff.lambda_max, 1).front();
    const double k = c.Y > 0.0 ? 1.0 / c.Y : 0.0;
    em.emplace_back(sp, k);
    truth += k * Eigen::Vector3d(c.X, c.Y, c.Z);
  }
  auto mix = [&](double nm) {
    double v = 0.0;
    for (const auto& [e, k] : em) v += k * std::max(0.0, (*e)(nm));
    return v;
  };
  const XYZ white{truth[0] / truth[1], 1.0, truth[2] / truth[1]};
  WavelengthChoice out;
  out.target_delta_e = target_delta_e;
  for (int n = 1; n <= 256; n *= 2) {
    eff.wavelengths = n;
    const WavelengthSampler ws(s, eff);
    numeric::Rng rng(numeric::make_seed(o.seed, 0, 0, 7));
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> w;
    double sum = 0.0;
    const int trials = 32;
    for (int t = 0; t < trials; ++t) {
      const WavelengthSampler::Offsets off = WavelengthSampler::offsets(rng);
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      for (int k = 0; k < o.spp; ++k) {
        ws.draw(off, k, rng, l, w);
        for (std::size_t q = 0; q < l.size(); ++q) acc += mix(l.nm(q)) * l.weight(q) * w[q] / constants::kKm;
      }
      acc /= o.spp;
      sum += delta_e_2000(to_Lab(XYZ{acc[0] / truth[1], acc[1] / truth[1], acc[2] / truth[1]}, white),
                          to_Lab(white, white));
    }
    out.tried.emplace_back(n, sum / trials);
    out.wavelengths = n;
    out.predicted_delta_e = sum / trials;
    if (out.predicted_delta_e <= target_delta_e) break;
  }
  return out;
}

std::vector<double> probe_spectrum(const scene::Scene& s, int x, int y, const std::vector<double>& nm,
                                   const RenderOptions& o) {
  check_options(o);
  if (x < 0 || y < 0 || x >= s.camera.width || y >= s.camera.height)
    throw InputError({"render options", 0, "probe"}, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                                         ") is outside the " + std::to_string(s.camera.width) + "x" +
                                                         std::to_string(s.camera.height) + " image");
  // One wavelength at a time (so dispersive paths need no hero termination), each with
  // the pixel's camera seeds.
  Plan plan;
  if (o.use_plan) plan = make_plan(s, o.lambda_min, o.lambda_max);
  const PathIntegrator integ(s, o, false, plan);
  Counters c;
  std::vector<double> out(nm.size(), 0.0);
  for (std::size_t q = 0; q < nm.size(); ++q) {
    SampledWavelengths l = SampledWavelengths::single(nm[q]);
    numeric::PathSampler path(
        o.sampler, numeric::make_seed(o.seed, static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(y), 0), o.spp);
    double acc = 0.0;
    int used = 0;
    for (int k = 0; k < o.spp; ++k) {
      path.start(static_cast<std::uint32_t>(k));
      const Eigen::Vector2d j = o.jitter ? path.get2d(kPixelDim) : Eigen::Vector2d(0.5, 0.5);
      const SampledSpectrum L = integ.radiance(s.camera.ray(x + j[0], y + j[1]), l, path, c);
      if (!L.allFinite()) continue;
      acc += L[0];
      ++used;
    }
    out[q] = used > 0 ? acc / used : 0.0;
  }
  return out;
}

}  // namespace spectrad::render
