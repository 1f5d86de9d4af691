#pragma once
// A z-buffer rasteriser for the shaded meshes of spectrad shade: the picture of the lecture's
// homework (the scanline algorithm of Foley, van Dam et al., Computer Graphics: Principles and
// Practice, 2nd ed., Sec. 15.4, with edge functions per sample, Pineda 1988).
//
// The camera looks along -V, V the direction towards the viewer (orthographic: the camera at
// infinity, as `shade --view dir:`), or from a position towards the mesh's bounding-box centre
// (perspective: `--view pos:`), with the image's up the projection of +y (+z when the view is
// along y). The mesh is framed to fill the image less a margin. Each pixel takes samples x
// samples points; a point inside a triangle records the triangle and its barycentric
// coordinates (perspective-correct: interpolated as b/z and renormalised) where it is nearest
// the camera, and is shaded once depth is resolved (deferred: no shading of hidden surfaces).
// The pixel is the mean of its samples' linear colours; uncovered samples take the background.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace spectrad::raster {

using Vec3 = Eigen::Vector3d;
using RGB3 = std::array<double, 3>;

struct Camera {
  bool orthographic = true;
  Vec3 vector = Vec3::UnitZ();  ///< orthographic: direction towards the viewer; else its position
  int width = 512, height = 512;
  int samples = 2;  ///< per pixel side (samples^2 per pixel)
  RGB3 background{0.0, 0.0, 0.0};
  double margin = 0.05;  ///< fraction of the image left round the mesh
};

/// The colour at barycentric coordinates b of triangle t (linear RGB).
using Shader = std::function<RGB3(std::size_t t, const std::array<double, 3>& b)>;

struct Image {
  int width = 0, height = 0;
  std::vector<RGB3> pixels;  ///< linear, row-major from the top left
  long covered_samples = 0;
};

/// InputError for an empty mesh, a bad size, or (perspective) a vertex at or behind the camera.
Image rasterise(const std::vector<Vec3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                const Camera& camera, const Shader& shade);

/// 8-bit sRGB (IEC 61966-2-1) of a linear image, each value clamped to [0, 1].
std::vector<std::uint8_t> encode_srgb8(const Image& image);

}  // namespace spectrad::raster
