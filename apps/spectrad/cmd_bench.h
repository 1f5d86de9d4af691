#pragma once
// spectrad bench's renderer sections (cmd_bench_render.cpp), each a JSON object whose keys
// docs/performance.md lists; `quick` is the --quick subset.
#include <array>
#include <chrono>
#include <vector>

#include "cli_common.h"
#include "spectrad/geometry/shape.h"

namespace spectrad::cli {

/// Calls of f per second, over at least `min_time` seconds (in batches of 1000).
template <class F>
double per_second(F&& f, double min_time = 0.2) {
  long n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double t = 0.0;
  do {
    for (int i = 0; i < 1000; ++i) f();
    n += 1000;
    t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (t < min_time);
  return static_cast<double>(n) / t;
}
/// Where the benchmarks' results go, so the optimiser keeps their work.
inline volatile double g_sink = 0.0;

/// An indexed triangle mesh (the vertices shared exactly between faces).
struct IndexedMesh {
  std::vector<geometry::Vec3> v;
  std::vector<std::array<unsigned, 3>> f;
};
/// The bvh and embree sections' mesh (cmd_bench_embree.cpp): a sphere of rings x segs quads as
/// triangles, radii jittered by 1 %, without the degenerate ones at the poles.
IndexedMesh jittered_sphere(int rings, int segs);
std::vector<geometry::Shape> triangles_of(const IndexedMesh& m);

Json bvh_bench(bool quick);
/// The BVH against Embree 3 (cmd_bench_embree.cpp): closest-hit rays per second on the same rays,
/// the hits compared, watertightness; {"skipped": why} without Embree.
Json embree_bench(bool quick);
Json render_bench(bool quick);
Json sampler_bench(bool quick);
/// MIP-mapped lookups (cmd_bench_mip.cpp): spectrad's pyramid against OpenImageIO's
/// TextureSystem, lookups per second and the error against the exact box filter.
Json mip_bench(bool quick);
/// spectrad's rules against scipy's nquad on the albedo cases (all, or `cases`); {"skipped": why}
/// without a Python that has scipy.
Json scipy_bench(const std::vector<std::string>& cases);

}  // namespace spectrad::cli
