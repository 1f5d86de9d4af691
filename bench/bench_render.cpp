// Rendering kernels: the precomputed XYZ weight kernel, GGX with gold's spectral Fresnel
// (eval and sample at 4 and 8 wavelengths), conductor Fresnel, one ray against the default
// scene, and one pixel (16 samples) of the default scene in each colour model.
#include <benchmark/benchmark.h>

#include <spectrad/brdf/microfacet.h>
#include <spectrad/color/xyz_kernel.h>
#include <spectrad/optics/metals.h>
#include <spectrad/spectrad.h>

using namespace spectrad;

namespace {

SampledWavelengths wavelengths(int n) {
  SampledWavelengths l;
  for (int j = 0; j < n; ++j) l.add(400.0 + 300.0 * j / n, 1.0);
  return l;
}

brdf::BrdfPtr gold_ggx() {
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(360.0, 830.0, 5.0));
  brdf::MicrofacetParams p;
  p.alpha_x = p.alpha_y = 0.2;
  p.fresnel = brdf::FresnelSpec::conductor(n.with_extrapolation(Extrapolation::Clamp),
                                           k.with_extrapolation(Extrapolation::Clamp));
  return brdf::make_microfacet(p);
}

void BM_XyzKernel(benchmark::State& state) {
  const WavelengthGrid g = WavelengthGrid::regular(360.0, 830.0, 470.0 / static_cast<double>(state.range(0) - 1));
  const TristimulusWeights W = TristimulusWeights::emissive(g, observer(ObserverId::Cie1931_2));
  std::vector<double> v(g.size(), 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(W.apply(v));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_XyzKernel)->Arg(95)->Arg(471);

void BM_GgxEval(benchmark::State& state) {
  const auto f = gold_ggx();
  const SampledWavelengths l = wavelengths(static_cast<int>(state.range(0)));
  const brdf::Vec3 wi = brdf::Vec3(0.3, 0.2, 0.9).normalized(), wo = brdf::Vec3(-0.4, 0.1, 0.8).normalized();
  for (auto _ : state) benchmark::DoNotOptimize(f->eval(wi, wo, l));
}
BENCHMARK(BM_GgxEval)->Arg(4)->Arg(8);

void BM_GgxSample(benchmark::State& state) {
  const auto f = gold_ggx();
  const SampledWavelengths l = wavelengths(static_cast<int>(state.range(0)));
  const brdf::Vec3 wo = brdf::Vec3(-0.4, 0.1, 0.8).normalized();
  double u = 0.1;
  for (auto _ : state) {
    u += 0.618;
    u -= std::floor(u);
    benchmark::DoNotOptimize(f->sample(wo, brdf::Vec2(u, 1.0 - u), l));
  }
}
BENCHMARK(BM_GgxSample)->Arg(4)->Arg(8);

void BM_FresnelConductor(benchmark::State& state) {
  const auto [n, k] = metal("Au").index_spectra(WavelengthGrid::regular(360.0, 830.0, 5.0));
  const auto F = brdf::FresnelSpec::conductor(n.with_extrapolation(Extrapolation::Clamp),
                                              k.with_extrapolation(Extrapolation::Clamp));
  const SampledWavelengths l = wavelengths(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(F.eval(0.7, l));
}
BENCHMARK(BM_FresnelConductor)->Arg(4)->Arg(8);

void BM_RaySceneIntersection(benchmark::State& state) {
  const scene::Scene s = scene::default_scene();
  double x = 0.0;
  for (auto _ : state) {
    x += 0.37;
    if (x > 320.0) x -= 320.0;
    benchmark::DoNotOptimize(s.accel().intersect(s.camera.ray(x, 0.61 * x)));
  }
}
BENCHMARK(BM_RaySceneIntersection);

// Pixels of the default scene (a 16 x 12 render at the same field of view, 16 samples, one
// thread); items = pixels, so items_per_second is pixels per second including the per-render
// setup (plan, wavelength tables) amortised over 192 pixels.
void BM_DefaultScenePixel(benchmark::State& state, render::ColorModel m, int wavelengths) {
  scene::Scene s = scene::default_scene();
  s.camera.width = 16;
  s.camera.height = 12;
  render::RenderOptions o;
  o.model = m;
  o.spp = 16;
  o.wavelengths = wavelengths;
  o.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(render::render(s, o));
  state.SetItemsProcessed(state.iterations() * 16 * 12);
}
BENCHMARK_CAPTURE(BM_DefaultScenePixel, rgb, render::ColorModel::Rgb, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DefaultScenePixel, spectral4, render::ColorModel::Spectral, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DefaultScenePixel, spectral8, render::ColorModel::Spectral, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DefaultScenePixel, bands16, render::ColorModel::Bands, 16)->Unit(benchmark::kMillisecond);

}  // namespace
