#pragma once
// Embree 3's BVH over spectrad's own primitive tests (geometry/bvh.h, BvhBackend::Embree):
// Embree (Intel; Debian libembree-dev) builds and traverses its hierarchy of single-precision
// boxes, and every primitive it reaches is tested by geometry::intersect in double precision on
// the double ray, so the hits are those of spectrad's own BVH to the bit (the same primitive
// tests, the same closest-hit and tie rule) while the traversal is Embree's. The boxes are the
// shapes' double boxes rounded outwards and padded by 1e-6 of the scene's extent, which covers
// the float ray's rounding (origin and direction within 6e-8 relative) along any distance
// inside the scene: Embree's ray starts where the double ray enters the scene's padded box, so
// its float origin lies in the scene however far away the ray's origin was. Built with one
// thread (builds are then deterministic and start no thread pool). Compiled only when CMake
// finds Embree (SPECTRAD_HAVE_EMBREE).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "spectrad/geometry/shape.h"

namespace spectrad::geometry {
struct TraversalStats;
}

namespace spectrad::geometry::detail {

class EmbreeBvh {
 public:
  /// Over shapes[prims[k]] (bounded shapes only).
  EmbreeBvh(const Shape* shapes, const std::vector<std::uint32_t>& prims);
  ~EmbreeBvh();
  EmbreeBvh(const EmbreeBvh&) = delete;
  EmbreeBvh& operator=(const EmbreeBvh&) = delete;

  /// The closest hit of `ray` closer than `best` (a hit on an unbounded shape found first), or
  /// `best`; with `stats`, rays and primitive tests are counted (Embree's box tests are not seen).
  std::optional<Hit> intersect(const Ray& ray, std::optional<Hit> best, TraversalStats* stats) const;
  /// True if a shape other than `ignore` lies strictly between t_min and t_max.
  bool occluded(const Ray& ray, int ignore) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spectrad::geometry::detail
