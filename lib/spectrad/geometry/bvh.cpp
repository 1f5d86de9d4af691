#include "spectrad/geometry/bvh.h"

#if defined(SPECTRAD_HAVE_EMBREE)
#include "spectrad/geometry/detail/embree_bvh.h"
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace spectrad::geometry {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxSahDepth = 40;
}  // namespace

Bounds bounds(const Shape& s) {
  Bounds b;
  switch (s.kind) {
    case ShapeKind::Sphere:
      b.extend(s.p - Vec3::Constant(s.r));
      b.extend(s.p + Vec3::Constant(s.r));
      break;
    case ShapeKind::Quad:
      b.extend(s.p);
      b.extend(s.p + s.u);
      b.extend(s.p + s.v);
      b.extend(s.p + s.u + s.v);
      break;
    case ShapeKind::Triangle:
      b.extend(s.p);
      b.extend(s.has_vertices ? s.pb : Vec3(s.p + s.u));
      b.extend(s.has_vertices ? s.pc : Vec3(s.p + s.v));
      break;
    case ShapeKind::Disk: {
      // Extent of a disk along axis i: r sqrt(1 - n_i^2).
      const Vec3 e = (Vec3::Ones() - s.n.cwiseProduct(s.n)).cwiseMax(0.0).cwiseSqrt() * s.r;
      b.extend(s.p - e);
      b.extend(s.p + e);
      break;
    }
    case ShapeKind::Plane:
      b.extend(Vec3::Constant(-kInf));
      b.extend(Vec3::Constant(kInf));
      break;
  }
  return b;
}

namespace {
// Slab test (Kay & Kajiya 1986) with the reciprocal direction; NaN-safe ordering.
bool hit_box(const Bounds& b, const Vec3& o, const Vec3& inv_d, double t0, double t1) {
  for (int i = 0; i < 3; ++i) {
    double tn = (b.lo[i] - o[i]) * inv_d[i];
    double tf = (b.hi[i] - o[i]) * inv_d[i];
    if (tn > tf) std::swap(tn, tf);
    // Robust traversal: enlarge tf by 2 gamma(3) (Ize 2013; pbrt-v3 Bounds3::IntersectP).
    tf *= 1.0 + 2.0 * 3.0 * 1.1102230246251565e-16 / (1.0 - 3.0 * 1.1102230246251565e-16);
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
    if (t0 > t1) return false;
  }
  return true;
}
}  // namespace

Accelerator::Accelerator(const std::vector<Shape>* shapes, BvhOptions options)
    : opt_(options), shapes_(shapes->data()) {
  std::vector<Bounds> b;
  for (std::uint32_t i = 0; i < shapes->size(); ++i) {
    if ((*shapes)[i].bounded()) {
      prims_.push_back(i);
      b.push_back(bounds((*shapes)[i]));
    } else {
      unbounded_.push_back(i);
    }
  }
  const bool embree =
      embree_available() && !prims_.empty() &&
      (opt_.backend == BvhBackend::Embree || (opt_.backend == BvhBackend::Auto && prims_.size() >= kEmbreeMinShapes));
#if defined(SPECTRAD_HAVE_EMBREE)
  if (embree) {
    embree_ = std::make_shared<const detail::EmbreeBvh>(shapes_, prims_);
    return;
  }
#endif
  if (!prims_.empty() && !embree) {
    nodes_.reserve(2 * prims_.size());
    build(0, static_cast<std::uint32_t>(prims_.size()), b, 0);
  }
}

bool embree_available() {
#if defined(SPECTRAD_HAVE_EMBREE)
  return true;
#else
  return false;
#endif
}

std::uint32_t Accelerator::build(std::uint32_t first, std::uint32_t count, std::vector<Bounds>& b, int depth) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Bounds box, cbox;
  for (std::uint32_t i = first; i < first + count; ++i) {
    box.extend(b[i]);
    cbox.extend(b[i].centre());
  }
  nodes_[index].box = box;
  auto leaf = [&] {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  };
  const Vec3 ext = cbox.hi - cbox.lo;
  int axis = 0;
  if (ext[1] > ext[axis]) axis = 1;
  if (ext[2] > ext[axis]) axis = 2;
  if (count <= 2 || !(ext[axis] > 0.0)) return leaf();
  // Binned SAH (header comment).
  constexpr int kBins = 12;
  struct Bin {
    Bounds box;
    std::uint32_t n = 0;
  };
  std::array<Bin, kBins> bins{};
  auto bin_of = [&](const Bounds& x) {
    const int k = static_cast<int>(kBins * ((x.centre()[axis] - cbox.lo[axis]) / ext[axis]));
    return std::clamp(k, 0, kBins - 1);
  };
  for (std::uint32_t i = first; i < first + count; ++i) {
    Bin& bn = bins[static_cast<std::size_t>(bin_of(b[i]))];
    bn.box.extend(b[i]);
    ++bn.n;
  }
  // Sweeps: the cost of splitting after bin k, for k = 0 .. kBins - 2.
  std::array<double, kBins - 1> cost{};
  Bounds acc;
  std::uint32_t n_left = 0;
  std::array<double, kBins - 1> left_area{};
  std::array<std::uint32_t, kBins - 1> left_n{};
  for (int k = 0; k < kBins - 1; ++k) {
    acc.extend(bins[static_cast<std::size_t>(k)].box);
    n_left += bins[static_cast<std::size_t>(k)].n;
    left_area[static_cast<std::size_t>(k)] = n_left > 0 ? acc.area() : 0.0;
    left_n[static_cast<std::size_t>(k)] = n_left;
  }
  acc = Bounds{};
  std::uint32_t n_right = 0;
  for (int k = kBins - 1; k >= 1; --k) {
    acc.extend(bins[static_cast<std::size_t>(k)].box);
    n_right += bins[static_cast<std::size_t>(k)].n;
    const auto j = static_cast<std::size_t>(k - 1);
    cost[j] = 0.125 + (left_n[j] * left_area[j] + n_right * (n_right > 0 ? acc.area() : 0.0)) / box.area();
  }
  int best = 0;
  for (int k = 1; k < kBins - 1; ++k)
    if (cost[static_cast<std::size_t>(k)] < cost[static_cast<std::size_t>(best)]) best = k;
  const std::uint32_t nl = left_n[static_cast<std::size_t>(best)];
  const bool sah_leaf =
      opt_.sah ? count <= 4 && cost[static_cast<std::size_t>(best)] >= static_cast<double>(count) : count <= 4;
  if (sah_leaf) return leaf();
  std::uint32_t mid = first + nl;
  if (!opt_.sah || nl == 0 || nl == count || depth >= kMaxSahDepth) {
    // Every centroid in one bin (clustered), or deep enough: the median, which halves the
    // count, so no path is longer than kMaxSahDepth + 32 nodes (the traversal stack holds
    // one pending node per level).
    mid = first + count / 2;
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), first);
    std::nth_element(order.begin(), order.begin() + (mid - first), order.end(),
                     [&](std::uint32_t x, std::uint32_t y) { return b[x].centre()[axis] < b[y].centre()[axis]; });
    std::vector<std::uint32_t> p2(count);
    std::vector<Bounds> b2(count);
    for (std::uint32_t k = 0; k < count; ++k) {
      p2[k] = prims_[order[k]];
      b2[k] = b[order[k]];
    }
    std::copy(p2.begin(), p2.end(), prims_.begin() + first);
    std::copy(b2.begin(), b2.end(), b.begin() + first);
  } else {
    // Partition the primitives (and their boxes, in step) by bin.
    std::uint32_t i = first, j = first + count;
    while (i < j) {
      if (bin_of(b[i]) <= best) {
        ++i;
      } else {
        --j;
        std::swap(b[i], b[j]);
        std::swap(prims_[i], prims_[j]);
      }
    }
    mid = i;
  }
  nodes_[index].axis = axis;
  const std::uint32_t l = build(first, mid - first, b, depth + 1);
  const std::uint32_t r = build(mid, first + count - mid, b, depth + 1);
  nodes_[index].left = l;
  nodes_[index].right = r;
  return index;
}

template <bool AnyHit>
std::optional<Hit> Accelerator::traverse(const Ray& ray_in, TraversalStats* stats, int ignore) const {
  Ray ray = ray_in;
  std::optional<Hit> best;
  if (stats) ++stats->rays;
  auto test = [&](std::uint32_t i) {
    if (stats) ++stats->primitive_tests;
    if (static_cast<int>(i) == ignore) return;
    // As near as the best so far counts too: `closer` breaks the tie by index.
    Ray probe = ray;
    if (!AnyHit && best) probe.t_max = std::nextafter(best->t, kInf);
    auto h = geometry::intersect(shapes_[i], probe);
    if (h && (AnyHit || closer(*h, static_cast<int>(i), best))) {
      h->shape = static_cast<int>(i);
      ray.t_max = h->t;
      best = h;
    }
  };
  for (std::uint32_t i : unbounded_) {
    test(i);
    if (AnyHit && best) return best;
  }
#if defined(SPECTRAD_HAVE_EMBREE)
  if (embree_) {
    if (AnyHit) return embree_->occluded(ray, ignore) ? std::optional<Hit>(Hit{}) : std::nullopt;
    return embree_->intersect(ray, best, stats);
  }
#endif
  if (nodes_.empty()) return best;
  const Vec3 inv_d = ray.d.cwiseInverse();
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (stats) ++stats->box_tests;
    if (!hit_box(n.box, ray.o, inv_d, ray.t_min, ray.t_max)) continue;
    if (n.count > 0) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        test(prims_[k]);
        if (AnyHit && best) return best;
      }
    } else if (top < 126) {  // always: depth <= kMaxSahDepth + 32 (build)
      // The far child below the near one on the stack: the near one is visited first.
      const bool left_first = !opt_.near_first || ray.d[n.axis] >= 0.0;
      stack[top++] = left_first ? n.right : n.left;
      stack[top++] = left_first ? n.left : n.right;
    }
  }
  return best;
}

std::optional<Hit> Accelerator::intersect(const Ray& ray) const { return traverse<false>(ray, nullptr); }
std::optional<Hit> Accelerator::intersect(const Ray& ray, TraversalStats& stats) const {
  return traverse<false>(ray, &stats);
}
bool Accelerator::occluded(const Ray& ray) const { return traverse<true>(ray, nullptr).has_value(); }
bool Accelerator::occluded(const Ray& ray, int ignore) const {
  return traverse<true>(ray, nullptr, ignore).has_value();
}

}  // namespace spectrad::geometry
