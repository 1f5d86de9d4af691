#pragma once
// The renderer: one light-transport code path, three colour models.
//
// The pieces, one job per file:
//   options.h      RenderOptions, the colour models (rgb, bands, spectral) and their checks
//   wavelengths.h  the wavelength set of each camera sample (hero sampling, bands, lines)
//   path.h         the path integrator: radiance along a ray (NEE + MIS through light/light.h,
//                  Russian roulette, dispersion)
//   film.h         accumulation into the image (XYZ, the odd-sample half, spectral bins)
//   plan.h         what a scene does not need (skipped shadow rays, closed forms, pruning)
//   tools.h        object ids, the spectral probe, the wavelength-count choice
//   renderer.h     this driver: tiles over threads, per-pixel seeds, progress, cancellation
//
// Determinism: every pixel's random numbers come from generators seeded by (seed, pixel)
// (numeric/random.h), so the image does not depend on the thread count or scheduling; both
// colour models use the same seeds, so their camera rays coincide.
#include "spectrad/render/film.h"
#include "spectrad/render/options.h"
#include "spectrad/render/tools.h"
#include "spectrad/render/wavelengths.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

/// The scene rendered in options.model (InputError for bad options; Cancelled when
/// options.cancel is set).
Image render(const scene::Scene& scene, const RenderOptions& options);

}  // namespace spectrad::render
