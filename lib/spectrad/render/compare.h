#pragma once
// RGB vs spectral, per pixel: CIEDE2000 in CIELAB relative to the scene's white, the
// image statistics, and a per-material table.
//
// The white: chromaticity of Scene::reference_white (its emissive XYZ), luminance Y_w =
// Scene::white_Y when the scene gives it, else the 99th percentile of the spectral
// image's Y over the pixels that do not see an emitter directly (an exposure choice: the
// brightest diffuse surfaces come out near L* = 100,
// as a photographer exposes; emitters and highlights above it give L* > 100, which
// CIELAB and CIEDE2000 accept). Both renders use the same white.
#include <optional>
#include <string>
#include <vector>

#include "spectrad/color/types.h"
#include "spectrad/render/renderer.h"

namespace spectrad::render {

struct DeltaEStats {
  double mean = 0, p95 = 0, max = 0;
  double frac_gt_1 = 0, frac_gt_2_3 = 0;  ///< fraction of pixels with Delta E > 1 and > 2.3 (a JND, Sharma 2003)
  long long pixels = 0;
};
/// Statistics of a set of values (p95 by the nearest-rank method).
DeltaEStats delta_e_stats(std::vector<double> values);

struct MaterialRow {
  std::string material;  ///< material name, "emitter:<object>", or "background"
  DeltaEStats stats;
  /// CIEDE2000 between the two renders' mean XYZ over the material's pixels (noise averages out).
  double delta_e2000_of_mean = 0;
};

/// The Monte Carlo noise in Delta E terms: per pixel, half the CIEDE2000 between the
/// means of the even- and odd-numbered samples (the two halves are independent, so their
/// difference has twice the standard deviation of the full mean), then statistics.
struct NoiseEstimate {
  DeltaEStats spectral, rgb;
  DeltaEStats combined;  ///< per pixel sqrt(spectral^2 + rgb^2): the Delta E that noise alone would give
};

struct Comparison {
  XYZ white;  ///< absolute (same unit as the images)
  std::string white_source;
  std::vector<float> delta_e2000;  ///< per pixel
  DeltaEStats stats;
  std::vector<MaterialRow> per_material;  ///< in the order materials first appear in the scene
  /// Present when both renders have spp >= 2.
  std::optional<NoiseEstimate> noise;
};

Comparison compare(const scene::Scene& scene, const Image& spectral, const Image& rgb,
                   const std::vector<int>& object_ids);

/// The Lab white for a scene given its spectral image (see the header comment). With
/// `object_ids`, pixels that see an emitter directly are left out of the percentile.
XYZ scene_white(const scene::Scene& scene, const Image& spectral, const std::vector<int>* object_ids = nullptr,
                std::string* source = nullptr);

}  // namespace spectrad::render
