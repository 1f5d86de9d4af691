#include "spectrad/geometry/detail/embree_bvh.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "spectrad/error.h"
#include "spectrad/geometry/bvh.h"

namespace spectrad::geometry::detail {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();

/// One Embree device for the process, one build thread (header comment).
RTCDevice device() {
  static const RTCDevice d = [] {
    RTCDevice dev = rtcNewDevice("threads=1");
    if (dev == nullptr)
      throw Error("Embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
    return dev;
  }();
  return d;
}

void check(const char* what) {
  const RTCError e = rtcGetDeviceError(device());
  if (e != RTC_ERROR_NONE) throw Error(std::string("Embree: ") + what + " failed (error " + std::to_string(e) + ")");
}

/// t rounded up to a float (never below t).
float up(double t) { return std::isfinite(t) ? std::nextafter(static_cast<float>(t), kInfF) : kInfF; }

/// The ray as Embree sees it, started at `shift` along the double ray (the entry into the
/// scene's padded box, so that the float origin is within the scene and its rounding within the
/// boxes' padding however far away the origin was): float origin and direction, the interval
/// [t_min, t_max] - shift rounded outwards.
RTCRay embree_ray(const Ray& r, double shift) {
  const Vec3 o = r.o + shift * r.d;
  RTCRay e{};
  e.org_x = static_cast<float>(o.x()), e.org_y = static_cast<float>(o.y()), e.org_z = static_cast<float>(o.z());
  e.dir_x = static_cast<float>(r.d.x()), e.dir_y = static_cast<float>(r.d.y()), e.dir_z = static_cast<float>(r.d.z());
  e.tnear = std::max(0.0f, std::nextafter(static_cast<float>(r.t_min - shift), -kInfF));
  e.tfar = up(r.t_max - shift);
  e.mask = 0xffffffffu;
  return e;
}

}  // namespace

struct EmbreeBvh::Impl {
  const Shape* shapes = nullptr;
  std::vector<std::uint32_t> prims;
  double pad = 0.0;
  Bounds box;  ///< the union of the shapes' boxes, padded by 2 pad

  /// Where the ray enters `box` (at least t_min), or nothing when it misses it within
  /// [t_min, t_max] (the slab test in double; the box is padded, so no primitive is lost).
  std::optional<double> entry(const Ray& r) const {
    double t0 = r.t_min, t1 = r.t_max;
    for (int i = 0; i < 3; ++i) {
      const double inv = 1.0 / r.d[i];
      double tn = (box.lo[i] - r.o[i]) * inv, tf = (box.hi[i] - r.o[i]) * inv;
      if (tn > tf) std::swap(tn, tf);
      if (tn > t0) t0 = tn;  // NaN (a zero direction along an axis, the origin on a face) leaves t0
      if (tf < t1) t1 = tf;
    }
    if (!(t0 <= t1) || !std::isfinite(t0)) return std::nullopt;
    return t0;
  }
  RTCScene scene = nullptr;

  /// What the callbacks need: the double ray and the best hit so far.
  struct Query {
    const Impl* self;
    Ray ray;
    std::optional<Hit> best;
    int ignore = -1;
    TraversalStats* stats = nullptr;
    double shift = 0.0;  ///< Embree's ray starts there along the double ray (embree_ray)
  };
  /// Embree hands the context pointer back to the callbacks: a standard-layout struct whose
  /// first member is Embree's context converts to and from it.
  struct Context {
    RTCIntersectContext ctx;
    Query* q;
  };
  static Query& query(const RTCIntersectContext* ctx) { return *reinterpret_cast<const Context*>(ctx)->q; }

  static void bounds_fn(const RTCBoundsFunctionArguments* a) {
    const auto* self = static_cast<const Impl*>(a->geometryUserPtr);
    const Bounds b = bounds(self->shapes[self->prims[a->primID]]);
    auto down = [&](double x) { return std::nextafter(static_cast<float>(x - self->pad), -kInfF); };
    auto up = [&](double x) { return std::nextafter(static_cast<float>(x + self->pad), kInfF); };
    RTCBounds* o = a->bounds_o;
    o->lower_x = down(b.lo.x()), o->lower_y = down(b.lo.y()), o->lower_z = down(b.lo.z());
    o->upper_x = up(b.hi.x()), o->upper_y = up(b.hi.y()), o->upper_z = up(b.hi.z());
  }

  static void intersect_fn(const RTCIntersectFunctionNArguments* a) {
    if (a->N != 1 || a->valid[0] == 0) return;
    Query* c = &query(a->context);
    const std::uint32_t i = c->self->prims[a->primID];
    if (c->stats) ++c->stats->primitive_tests;
    if (offer(*c, c->self->shapes[i], static_cast<int>(i))) {
      auto* rh = reinterpret_cast<RTCRayHit*>(a->rayhit);
      // Traversal goes on up to the hit (rounded up: boxes at the same distance still count).
      rh->ray.tfar = up(c->best->t - c->shift);
      rh->hit.geomID = a->geomID;
      rh->hit.primID = a->primID;
    }
  }

  static void occluded_fn(const RTCOccludedFunctionNArguments* a) {
    if (a->N != 1 || a->valid[0] == 0) return;
    const Query* c = &query(a->context);
    const std::uint32_t i = c->self->prims[a->primID];
    if (static_cast<int>(i) == c->ignore) return;
    if (geometry::intersect(c->self->shapes[i], c->ray))
      reinterpret_cast<RTCRay*>(a->ray)->tfar = -kInfF;  // Embree's "occluded"
  }

  /// Accept shape i's hit if it is closer than the best so far (bvh.cpp closer: ties to the
  /// lower index, whatever order the traversal visits them in).
  static bool offer(Query& c, const Shape& s, int i) {
    Ray probe = c.ray;
    if (c.best) probe.t_max = std::nextafter(c.best->t, std::numeric_limits<double>::infinity());
    auto h = geometry::intersect(s, probe);
    if (!h || !closer(*h, i, c.best)) return false;
    h->shape = i;
    c.best = h;
    return true;
  }
};

EmbreeBvh::EmbreeBvh(const Shape* shapes, const std::vector<std::uint32_t>& prims) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.shapes = shapes;
  m.prims = prims;
  Bounds all;
  for (std::uint32_t i : prims) all.extend(bounds(shapes[i]));
  const double extent = prims.empty() ? 1.0 : std::max((all.hi - all.lo).maxCoeff(), all.lo.cwiseAbs().maxCoeff());
  m.pad = 1e-6 * std::max(1.0, std::max(extent, all.hi.cwiseAbs().maxCoeff()));
  m.box = all;
  m.box.lo -= Vec3::Constant(2.0 * m.pad);
  m.box.hi += Vec3::Constant(2.0 * m.pad);
  m.scene = rtcNewScene(device());
  check("rtcNewScene");
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(prims.size()));
  rtcSetGeometryUserData(g, &m);
  rtcSetGeometryBoundsFunction(g, &Impl::bounds_fn, &m);
  rtcSetGeometryIntersectFunction(g, &Impl::intersect_fn);
  rtcSetGeometryOccludedFunction(g, &Impl::occluded_fn);
  rtcCommitGeometry(g);
  rtcAttachGeometry(m.scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(m.scene);
  check("building the scene");
}

EmbreeBvh::~EmbreeBvh() {
  if (impl_ && impl_->scene) rtcReleaseScene(impl_->scene);
}

std::optional<Hit> EmbreeBvh::intersect(const Ray& ray, std::optional<Hit> best, TraversalStats* stats) const {
  const std::optional<double> shift = impl_->entry(ray);
  if (!shift || (best && best->t < *shift)) return best;
  Impl::Query q{impl_.get(), ray, std::move(best), -1, stats, *shift};
  Impl::Context c{{}, &q};
  rtcInitIntersectContext(&c.ctx);
  RTCRayHit rh{};
  rh.ray = embree_ray(ray, *shift);
  if (q.best) rh.ray.tfar = up(q.best->t - *shift);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &c.ctx, &rh);
  return q.best;
}

bool EmbreeBvh::occluded(const Ray& ray, int ignore) const {
  const std::optional<double> shift = impl_->entry(ray);
  if (!shift) return false;
  Impl::Query q{impl_.get(), ray, std::nullopt, ignore, nullptr, *shift};
  Impl::Context c{{}, &q};
  rtcInitIntersectContext(&c.ctx);
  RTCRay r = embree_ray(ray, *shift);
  rtcOccluded1(impl_->scene, &c.ctx, &r);
  return r.tfar == -kInfF;
}

}  // namespace spectrad::geometry::detail
