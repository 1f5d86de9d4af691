#include "spectrad/geometry/bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace spectrad::geometry {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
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
      b.extend(s.p + s.u);
      b.extend(s.p + s.v);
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

Accelerator::Accelerator(const std::vector<Shape>* shapes) : shapes_(shapes->data()) {
  std::vector<Bounds> b;
  for (std::uint32_t i = 0; i < shapes->size(); ++i) {
    if ((*shapes)[i].bounded()) {
      prims_.push_back(i);
      b.push_back(bounds((*shapes)[i]));
    } else {
      unbounded_.push_back(i);
    }
  }
  if (!prims_.empty()) {
    nodes_.reserve(2 * prims_.size());
    build(0, static_cast<std::uint32_t>(prims_.size()), b);
  }
}

std::uint32_t Accelerator::build(std::uint32_t first, std::uint32_t count, std::vector<Bounds>& b) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Bounds box, cbox;
  for (std::uint32_t i = first; i < first + count; ++i) {
    box.extend(b[i]);
    cbox.extend(b[i].centre());
  }
  nodes_[index].box = box;
  if (count <= 4) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  const Vec3 ext = cbox.hi - cbox.lo;
  int axis = 0;
  if (ext[1] > ext[axis]) axis = 1;
  if (ext[2] > ext[axis]) axis = 2;
  const std::uint32_t mid = first + count / 2;
  // Sort the primitive indices and their boxes together by centroid along the axis.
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
  const std::uint32_t l = build(first, mid - first, b);
  const std::uint32_t r = build(mid, first + count - mid, b);
  nodes_[index].left = l;
  nodes_[index].right = r;
  return index;
}

template <bool AnyHit>
std::optional<Hit> Accelerator::traverse(const Ray& ray_in) const {
  Ray ray = ray_in;
  std::optional<Hit> best;
  auto test = [&](std::uint32_t i) {
    if (auto h = geometry::intersect(shapes_[i], ray)) {
      h->shape = static_cast<int>(i);
      ray.t_max = h->t;
      best = h;
    }
  };
  for (std::uint32_t i : unbounded_) {
    test(i);
    if (AnyHit && best) return best;
  }
  if (nodes_.empty()) return best;
  const Vec3 inv_d = ray.d.cwiseInverse();
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!hit_box(n.box, ray.o, inv_d, ray.t_min, ray.t_max)) continue;
    if (n.count > 0) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        test(prims_[k]);
        if (AnyHit && best) return best;
      }
    } else if (top < 126) {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return best;
}

std::optional<Hit> Accelerator::intersect(const Ray& ray) const { return traverse<false>(ray); }
bool Accelerator::occluded(const Ray& ray) const { return traverse<true>(ray).has_value(); }

}  // namespace spectrad::geometry
