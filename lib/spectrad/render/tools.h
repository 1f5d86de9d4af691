#pragma once
// Tools around the renderer: per-pixel object ids, a pixel's spectral probe, and the
// hero-wavelength count for a target colour error.
#include <utility>
#include <vector>

#include "spectrad/render/options.h"
#include "spectrad/scene/scene.h"

namespace spectrad::render {

/// The scene object seen through each pixel's centre (-1 = nothing), for per-object reports.
std::vector<int> object_ids(const scene::Scene& scene);
/// Per pixel, the index into `names` of the report cell it sees wholly (its centre's and its four
/// corners' primary rays all in one cell; pixels across a cell's edge are in none): an object
/// with report cells (scene::Object::cells) is cut into cells_u x cells_v equal cells of
/// its texture space, counted row by row from the top left (v = 1), named "<object>: <cell>";
/// -1 elsewhere. `names` lists the cells seen, in order of first appearance.
std::vector<int> cell_ids(const scene::Scene& scene, std::vector<std::string>& names);

/// A pixel's spectral radiance [W m^-2 sr^-1 nm^-1] at `nm` (all wavelengths carried on
/// every path, no hero sampling), averaged over `spp` camera samples with the render's
/// per-pixel seeds: the input of a hand calculation (--probe).
std::vector<double> probe_spectrum(const scene::Scene& scene, int x, int y, const std::vector<double>& nm,
                                   const RenderOptions& options);

/// The hero-wavelength count for a target colour error (--target-delta-e): the smallest
/// N in 1, 2, 4, ..., 256 whose wavelength-sampling error on a pilot pixel — a white
/// reflector under the scene's emission mix, spp samples of N wavelengths with the
/// renderer's own estimator (density, stratification) — has a mean CIEDE2000 (32 trials,
/// at the pilot's own white) at most the target. Spiky emission (line spectra) needs more
/// wavelengths than smooth emission. It bounds the wavelength part of the error only: path
/// noise (light positions, bounces) is the same in every colour model.
struct WavelengthChoice {
  int wavelengths = 0;
  double target_delta_e = 0, predicted_delta_e = 0;
  std::vector<std::pair<int, double>> tried;  ///< (N, mean Delta E)
};
WavelengthChoice choose_wavelength_count(const scene::Scene& scene, const RenderOptions& options,
                                         double target_delta_e);

}  // namespace spectrad::render
