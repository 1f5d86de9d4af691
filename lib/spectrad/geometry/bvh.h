#pragma once
// A bounding volume hierarchy over shapes; unbounded shapes (planes) are tested linearly.
//
// Build: the surface-area heuristic with 12 centroid bins per node on the longest centroid
// axis (MacDonald & Booth 1990; binning as Wald 2007, pbrt-v3 Sec. 4.3.2): a split costs
// 1/8 + (N_L A_L + N_R A_R) / A (intersection cost 1 per primitive, A the box areas),
// a leaf N; the node becomes a leaf when that is cheaper and N <= 4, or when the
// centroids coincide. Traversal: the child nearer along the split axis first (the sign of
// the ray's direction there), so the first hits found shorten t_max early.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "spectrad/geometry/shape.h"

namespace spectrad::geometry {

/// Axis-aligned box.
struct Bounds {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  void extend(const Bounds& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double area() const {
    const Vec3 e = (hi - lo).cwiseMax(0.0);
    return 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
  }
};

/// Whose hierarchy the bounded shapes are traversed with. Both test each primitive they reach
/// with geometry::intersect in double precision and keep the closest hit by `closer`, so both
/// give the same hits (tests/geometry/embree_test.cpp); Embree 3's (geometry/detail/embree_bvh.h)
/// traverses 1.9x faster on a 10^6-triangle mesh (docs/performance.md).
///   Auto    Embree when this build has it and the scene has at least kEmbreeMinShapes bounded
///           shapes, else spectrad's own
///   Own     spectrad's own (below)
///   Embree  Embree's (spectrad's own when the build lacks Embree: not an error)
enum class BvhBackend { Auto, Own, Embree };
/// Auto's threshold, chosen between two measured points (docs/performance.md), not tuned finer:
/// the default scene's 18 bounded shapes, where Embree ran 0.87-1.00x the own BVH, and meshes
/// of 9 x 10^4 and 10^6 triangles, where it ran 1.47x and 1.6-1.7x.
inline constexpr std::size_t kEmbreeMinShapes = 64;
/// True when the library was built with Embree 3.
bool embree_available();

/// The build and traversal choices (both on by default; off for the benchmark's before/after).
struct BvhOptions {
  bool sah = true;         ///< false: median split on the longest centroid axis
  bool near_first = true;  ///< false: always the left child first
  BvhBackend backend = BvhBackend::Auto;
};

/// The closest-hit rule of every traversal: a hit on shape i replaces `best` when it is nearer,
/// or as near and i is the lower index, so that which of two surfaces at exactly the same
/// distance is seen does not depend on the order a hierarchy visits them in.
inline bool closer(const Hit& h, int i, const std::optional<Hit>& best) {
  return !best || h.t < best->t || (h.t == best->t && i < best->shape);
}

namespace detail {
class EmbreeBvh;
}

/// Work done by traversals (for benchmarks): box and primitive tests, rays.
struct TraversalStats {
  long long rays = 0, box_tests = 0, primitive_tests = 0;
};
Bounds bounds(const Shape& s);

/// Bounding volume hierarchy (median split on the longest centroid axis; leaves of at most
/// 4 primitives) over the bounded shapes; unbounded ones (planes) are tested linearly.
class Accelerator {
 public:
  Accelerator() = default;
  /// Over `shapes`, which must not be resized afterwards (moving the vector is fine).
  explicit Accelerator(const std::vector<Shape>* shapes, BvhOptions options = {});
  /// Closest hit; with `stats`, the work is counted there (Embree's box tests are not seen:
  /// only rays and primitive tests are counted on that backend).
  std::optional<Hit> intersect(const Ray& ray) const;
  std::optional<Hit> intersect(const Ray& ray, TraversalStats& stats) const;
  /// True if anything lies strictly between t_min and t_max (shadow rays).
  bool occluded(const Ray& ray) const;
  /// The same, shape `ignore` aside: a shadow ray towards a point sampled on a primitive (a
  /// sphere, quad, disk or triangle light) cannot be blocked by that primitive, which is convex
  /// and whose point was the first one along the ray; near its silhouette the ray from the
  /// offset origin can graze it again short of the point (a sphere light lost 7e-4 of its
  /// irradiance so).
  bool occluded(const Ray& ray, int ignore) const;
  std::size_t node_count() const { return nodes_.size(); }
  /// The backend in use (Own or Embree).
  BvhBackend backend() const { return embree_ ? BvhBackend::Embree : BvhBackend::Own; }

 private:
  struct Node {
    Bounds box;
    std::uint32_t first = 0, count = 0;  ///< leaf: range in prims_; interior: count 0
    std::uint32_t left = 0, right = 0;
    int axis = 0;  ///< interior: the split axis (left holds the lower centroids)
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Bounds>& b, int depth);
  template <bool AnyHit>
  std::optional<Hit> traverse(const Ray& ray, TraversalStats* stats, int ignore = -1) const;
  BvhOptions opt_;
  const Shape* shapes_ = nullptr;  ///< the vector's buffer (survives moves of the vector)
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> prims_, unbounded_;
  std::shared_ptr<const detail::EmbreeBvh> embree_;  ///< set: Embree traverses the bounded shapes
};

}  // namespace spectrad::geometry
