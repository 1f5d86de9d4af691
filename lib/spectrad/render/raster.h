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
// Coverage is watertight (`covers`: the top-left rule), so a closed mesh shows no background
// through the edges its triangles share.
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

using Vec2 = Eigen::Vector2d;

/// The edge function of the directed edge u -> v at p, (v - u) x (p - u): twice the signed area
/// of (u, v, p) (Pineda 1988). It is computed from the endpoints in a canonical order (the
/// lexicographically smaller (x, y) first) and negated when swapped, so the two triangles that
/// share an edge get exactly opposite values at every p, bit for bit.
double edge_function(const Vec2& u, const Vec2& v, const Vec2& p);

/// Whether sample p lies in triangle (a, b, c), of either orientation, by a watertight rule: the
/// three edge functions, signed so that the inside is positive, must be > 0, and a sample on an
/// edge (edge function exactly 0) belongs to the triangle for which that edge, traversed with the
/// inside on its left in the edge function's frame, has direction d with d.y > 0, or d.y = 0 and
/// d.x > 0 (a tie rule in the manner of Direct3D's and OpenGL's top-left rule). Of two
/// triangles sharing an edge on opposite sides, exactly one owns each sample on it: no sample is
/// missed (a crack) or taken twice. A degenerate triangle (|area| <= 1e-12) covers nothing.
/// `l` receives the screen-space barycentrics (summing to 1) when p is inside.
bool covers(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p, std::array<double, 3>& l);

/// InputError for an empty mesh, a bad size, or (perspective) a vertex at or behind the camera.
Image rasterise(const std::vector<Vec3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                const Camera& camera, const Shader& shade);

/// 8-bit sRGB (IEC 61966-2-1) of a linear image, each value clamped to [0, 1].
std::vector<std::uint8_t> encode_srgb8(const Image& image);

}  // namespace spectrad::raster
