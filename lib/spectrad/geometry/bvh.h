#pragma once
// A bounding volume hierarchy over shapes (median split on the longest centroid axis;
// leaves of at most 4 primitives); unbounded shapes (planes) are tested linearly.
#include <cstdint>
#include <limits>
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
};
Bounds bounds(const Shape& s);

/// Bounding volume hierarchy (median split on the longest centroid axis; leaves of at most
/// 4 primitives) over the bounded shapes; unbounded ones (planes) are tested linearly.
class Accelerator {
 public:
  Accelerator() = default;
  /// Over `shapes`, which must not be resized afterwards (moving the vector is fine).
  explicit Accelerator(const std::vector<Shape>* shapes);
  /// Closest hit.
  std::optional<Hit> intersect(const Ray& ray) const;
  /// True if anything lies strictly between t_min and t_max (shadow rays).
  bool occluded(const Ray& ray) const;
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    Bounds box;
    std::uint32_t first = 0, count = 0;  ///< leaf: range in prims_; interior: count 0
    std::uint32_t left = 0, right = 0;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Bounds>& b);
  template <bool AnyHit>
  std::optional<Hit> traverse(const Ray& ray) const;
  const Shape* shapes_ = nullptr;  ///< the vector's buffer (survives moves of the vector)
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> prims_, unbounded_;
};

}  // namespace spectrad::geometry
