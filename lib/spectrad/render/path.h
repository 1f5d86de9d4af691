#pragma once
// The path integrator: the radiance along a camera ray, one estimator for every colour
// model (render/renderer.h). The colour model enters only through the wavelength set
// (wavelengths or the RGB model's channels) and the material instances it selects.
//
// A unidirectional path tracer (Veach 1997; Pharr, Jakob & Humphreys, pbrt 4th ed. ch. 13).
// At every non-delta vertex, next-event estimation through the light interface
// (light/light.h): delta lights exactly, by one shadow ray each; every other light by one
// sample each, combined with the BRDF sample by the power heuristic (beta = 2, Veach 1997
// eq. 9.13); a BRDF-sampled ray that reaches an emitter or escapes to an infinite light adds
// its emission with the complementary weight. Russian roulette from the third vertex with
// survival probability min(0.95, max over slots of beta). bounces = 0 is direct lighting
// only (plus emitters seen directly); bounces = n follows n reflections. Through a dispersive
// interface the path keeps one slot (SampledWavelengths::terminate_secondary; with emission
// lines the kept slot is chosen uniformly among all slots).
#include "spectrad/numeric/random.h"
#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/plan.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

class PathIntegrator {
 public:
  /// `rgb`: render with the materials' RGB-model instances (the set must then be
  /// SampledWavelengths::rgb()).
  PathIntegrator(const scene::Scene& s, const RenderOptions& o, bool rgb, const Plan& plan);
  /// Radiance along `ray` at the slots of `l`; `l` may be changed by a dispersive interface.
  SampledSpectrum radiance(geometry::Ray ray, SampledWavelengths& l, numeric::Rng& rng, Counters& c) const;

 private:
  struct Frame;
  bool visible(const scene::Vec3& p, const scene::Vec3& ng, const scene::Vec3& wi, double dist, Counters& c) const;
  SampledSpectrum direct(const brdf::Brdf& b, const Frame& f, const scene::Vec3& p, const scene::Vec3& ng,
                         const scene::Vec3& wo_l, const SampledWavelengths& l, numeric::Rng& rng, Counters& c,
                         bool closed_form_infinite) const;
  const brdf::Brdf* material(const scene::Material& m, bool inside) const;
  const scene::Scene& s_;
  const RenderOptions& o_;
  const Plan& plan_;
  bool rgb_;
};

}  // namespace spectrad::render
