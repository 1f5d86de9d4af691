// spectrad bench, section `embree`: closest-hit rays per second of the project's BVH against
// Embree 3 (Intel's ray-tracing kernels, Debian libembree-dev; robust mode, the same rays, one
// thread), on the bvh section's 1 M-triangle mesh and on the default scene, with the two sides'
// hits compared and each side's leaks through the shared edges and vertices of a closed mesh
// counted (the watertightness test of tests/geometry/shape_test.cpp). Built against Embree when
// CMake finds it (apps/CMakeLists.txt); without it the section reports why it was skipped.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cmd_bench.h"
#include "spectrad/geometry/bvh.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/scene/scene.h"

#if defined(SPECTRAD_HAVE_EMBREE)
#include <embree3/rtcore.h>
#endif

namespace spectrad::cli {

using geometry::Vec3;

IndexedMesh jittered_sphere(int rings, int segs) {
  using constants::kPi;
  IndexedMesh m;
  numeric::Rng jit(7);
  for (int i = 0; i <= rings; ++i)
    for (int k = 0; k < segs; ++k) {
      const double th = kPi * i / rings, ph = 2 * kPi * k / segs, r = 1.0 + 0.01 * (jit.uniform() - 0.5);
      m.v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  auto at = [&](int i, int k) { return static_cast<unsigned>(i * segs + k % segs); };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segs; ++k)
      for (const auto& t : {std::array<unsigned, 3>{at(i, k), at(i + 1, k), at(i + 1, k + 1)},
                            std::array<unsigned, 3>{at(i, k), at(i + 1, k + 1), at(i, k + 1)}}) {
        const Vec3 &a = m.v[t[0]], &b = m.v[t[1]], &c = m.v[t[2]];
        if ((b - a).cross(c - a).norm() > 0.0) m.f.push_back(t);
      }
  return m;
}

std::vector<geometry::Shape> triangles_of(const IndexedMesh& m) {
  std::vector<geometry::Shape> out;
  out.reserve(m.f.size());
  for (const auto& t : m.f) out.push_back(geometry::make_triangle(m.v[t[0]], m.v[t[1]], m.v[t[2]]));
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

/// The closed sphere of the watertightness test: rings x segs, a cap of triangles at each pole,
/// radii jittered by up to 5 % so no face is symmetric (tests/geometry/shape_test.cpp).
IndexedMesh closed_sphere(int rings, int segs) {
  using constants::kPi;
  IndexedMesh m;
  numeric::Rng jit(5);
  m.v.emplace_back(0, 0, 1);
  m.v.emplace_back(0, 0, -1);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const double th = kPi * i / rings, ph = 2 * kPi * j / segs, r = 1.0 + 0.05 * (jit.uniform() - 0.5);
      m.v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  auto ring = [&](int i, int j) { return static_cast<unsigned>(2 + (i - 1) * segs + j % segs); };
  for (int j = 0; j < segs; ++j) {
    m.f.push_back({0u, ring(1, j), ring(1, j + 1)});
    m.f.push_back({1u, ring(rings - 1, j + 1), ring(rings - 1, j)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.f.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.f.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return m;
}

/// Rays from interior points aimed exactly at every vertex and at points along every edge
/// (fractions 1/2, 1/3 and a random one): a watertight intersector hits the mesh with each.
/// (From outside, a ray aimed at a point of the silhouette only grazes the surface there, and
/// whether it hits is a tie rule's convention, not a leak: both sides miss some of those.)
std::vector<geometry::Ray> edge_rays(const IndexedMesh& m) {
  std::vector<geometry::Ray> rays;
  numeric::Rng rng(11);
  auto shoot = [&](const Vec3& o, const Vec3& target) {
    geometry::Ray r;
    r.o = o;
    r.d = (target - o).normalized();
    rays.push_back(r);
  };
  for (const Vec3& o : {Vec3(0.137, -0.291, 0.613), Vec3(0.4, -0.1, 0.5), Vec3(-0.2, -0.6, 0.5)}) {
    for (const Vec3& v : m.v) shoot(o, v);
    for (const auto& t : m.f)
      for (int e = 0; e < 3; ++e) {
        const Vec3 &a = m.v[t[static_cast<std::size_t>(e)]], &b = m.v[t[static_cast<std::size_t>((e + 1) % 3)]];
        for (double f : {0.5, 1.0 / 3.0, rng.uniform()}) shoot(o, a + f * (b - a));
      }
  }
  return rays;
}

/// Random rays from inside the unit ball (every one hits the jittered sphere).
std::vector<geometry::Ray> inside_rays(int n) {
  using constants::kPi;
  numeric::Rng rng(11);
  std::vector<geometry::Ray> rays(static_cast<std::size_t>(n));
  for (auto& ray : rays) {
    ray.o = Vec3(0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5), 0.5 * (rng.uniform() - 0.5));
    const Eigen::Vector2d u = rng.uv();
    const double z = 1 - 2 * u[0], rr = std::sqrt(std::max(0.0, 1 - z * z));
    ray.d = Vec3(rr * std::cos(2 * kPi * u[1]), rr * std::sin(2 * kPi * u[1]), z);
  }
  return rays;
}

/// Closest hits [t, or infinity for a miss] of each ray, and the rays per second (one thread).
struct Trace {
  std::vector<double> t;
  double rays_per_s = 0;
};

template <class F>
Trace trace(const std::vector<geometry::Ray>& rays, F hit_t) {
  Trace out;
  out.t.assign(rays.size(), 0.0);
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < rays.size(); ++i) out.t[i] = hit_t(rays[i]);
  out.rays_per_s = static_cast<double>(rays.size()) / std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

/// The fastest of `rounds` interleaved traces of each side (the same rays).
template <class A, class B>
std::pair<Trace, Trace> race(const std::vector<geometry::Ray>& rays, A a, B b, int rounds) {
  Trace ta, tb;
  for (int r = 0; r < rounds; ++r) {
    Trace x = trace(rays, a), y = trace(rays, b);
    if (r == 0 || x.rays_per_s > ta.rays_per_s) ta = std::move(x);
    if (r == 0 || y.rays_per_s > tb.rays_per_s) tb = std::move(y);
  }
  return {ta, tb};
}

/// How two sides' hits agree: rays one side hits and the other misses, and the largest
/// relative difference of t where both hit (Embree intersects in single precision).
Json agreement(const Trace& a, const Trace& b) {
  long long only_one = 0, both = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    const bool ha = std::isfinite(a.t[i]), hb = std::isfinite(b.t[i]);
    if (ha != hb) ++only_one;
    if (ha && hb) {
      ++both;
      worst = std::max(worst, std::abs(a.t[i] - b.t[i]) / std::max(a.t[i], 1e-300));
    }
  }
  return Json{{"rays", a.t.size()},
              {"hit_by_one_side_only", only_one},
              {"hit_by_both", both},
              {"max_relative_t_difference", worst}};
}

long long misses(const Trace& t) {
  return std::count_if(t.t.begin(), t.t.end(), [](double x) { return !std::isfinite(x); });
}

double spectrad_t(const geometry::Accelerator& acc, const geometry::Ray& r) {
  const auto h = acc.intersect(r);
  return h ? h->t : std::numeric_limits<double>::infinity();
}

#if defined(SPECTRAD_HAVE_EMBREE)
/// An Embree scene built in robust mode with high build quality, one thread.
class EmbreeScene {
 public:
  EmbreeScene() : device_(rtcNewDevice("threads=1")), scene_(rtcNewScene(device_)) {
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  void add_triangles(const IndexedMesh& m) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.v.size()));
    for (std::size_t i = 0; i < m.v.size(); ++i)
      for (int c = 0; c < 3; ++c) vb[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(m.v[i][c]);
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.f.size()));
    for (std::size_t i = 0; i < m.f.size(); ++i)
      for (int c = 0; c < 3; ++c) ib[3 * i + static_cast<std::size_t>(c)] = m.f[i][static_cast<std::size_t>(c)];
    attach(g);
  }
  /// A quad: corner p, edges u and v (spectrad's Shape).
  void add_quad(const Vec3& p, const Vec3& u, const Vec3& v) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
    const Vec3 c[4] = {p, p + u, p + u + v, p + v};
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(c[i][k]);
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 1));
    for (unsigned i = 0; i < 4; ++i) ib[i] = i;
    attach(g);
  }
  void add_sphere(const Vec3& c, double r) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    for (int k = 0; k < 3; ++k) vb[k] = static_cast<float>(c[k]);
    vb[3] = static_cast<float>(r);
    attach(g);
  }
  void commit() { rtcCommitScene(scene_); }

  double hit_t(const geometry::Ray& r) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(r.o.x()), rh.ray.org_y = static_cast<float>(r.o.y());
    rh.ray.org_z = static_cast<float>(r.o.z());
    rh.ray.dir_x = static_cast<float>(r.d.x()), rh.ray.dir_y = static_cast<float>(r.d.y());
    rh.ray.dir_z = static_cast<float>(r.d.z());
    rh.ray.tnear = static_cast<float>(r.t_min);
    rh.ray.tfar = std::isfinite(r.t_max) ? static_cast<float>(r.t_max) : std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &ctx, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<double>::infinity()
                                                    : static_cast<double>(rh.ray.tfar);
  }

 private:
  void attach(RTCGeometry g) {
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  RTCDevice device_;
  RTCScene scene_;
};

#endif

}  // namespace

Json embree_bench(bool quick) {
#if !defined(SPECTRAD_HAVE_EMBREE)
  (void)quick;
  return Json{{"skipped", "built without Embree 3 (Debian libembree-dev): CMake did not find it"}};
#else
  const int rounds = quick ? 2 : 3;
  Json out{{"embree_version", RTC_VERSION_STRING}, {"mode", "robust, build quality high, rtcIntersect1, 1 thread"}};
  // The 1 M-triangle mesh (9 x 10^4 with --quick), random rays from inside.
  {
    const IndexedMesh m = jittered_sphere(quick ? 150 : 500, quick ? 300 : 1000);
    const auto tris = triangles_of(m);
    auto t0 = Clock::now();
    const geometry::Accelerator acc(&tris, {true, true, geometry::BvhBackend::Own});
    const double build_s = std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    const geometry::Accelerator exact(&tris, {true, true, geometry::BvhBackend::Embree});
    const double exact_build_s = std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    EmbreeScene es;
    es.add_triangles(m);
    es.commit();
    const double embree_build_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto rays = inside_rays(quick ? 20000 : 200000);
    const auto [ours, theirs] = race(
        rays, [&](const geometry::Ray& r) { return spectrad_t(acc, r); },
        [&](const geometry::Ray& r) { return es.hit_t(r); }, rounds);
    // The library's Embree backend: Embree's traversal, spectrad's double primitive tests.
    const auto [ours2, backend] = race(
        rays, [&](const geometry::Ray& r) { return spectrad_t(acc, r); },
        [&](const geometry::Ray& r) { return spectrad_t(exact, r); }, rounds);
    long long differ = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) differ += ours2.t[i] != backend.t[i];
    out["mesh_backend"] = Json{{"own_bvh_rays_per_s", ours2.rays_per_s},
                               {"embree_backend_rays_per_s", backend.rays_per_s},
                               {"embree_backend_build_s", exact_build_s},
                               {"embree_backend_over_own", backend.rays_per_s / ours2.rays_per_s},
                               {"t_differs", differ}};
    out["mesh"] = Json{{"triangles", tris.size()},
                       {"spectrad_build_s", build_s},
                       {"embree_build_s", embree_build_s},
                       {"spectrad_rays_per_s", ours.rays_per_s},
                       {"embree_rays_per_s", theirs.rays_per_s},
                       {"embree_over_spectrad", theirs.rays_per_s / ours.rays_per_s},
                       {"agreement", agreement(ours, theirs)}};
  }
  // The default scene: its camera's primary rays (one per pixel, through the pixel centres
  // jittered) against its quads, spheres and floor plane (for Embree a 2 x 10^4 square quad
  // around the view: Embree has no infinite plane).
  {
    scene::Scene sc = scene::default_scene();
    EmbreeScene es;
    for (const auto& s : sc.shapes) {
      switch (s.kind) {
        case geometry::ShapeKind::Quad: es.add_quad(s.p, s.u, s.v); break;
        case geometry::ShapeKind::Sphere: es.add_sphere(s.p, s.r); break;
        case geometry::ShapeKind::Plane: {
          const Vec3 a = s.n.unitOrthogonal(), b = s.n.cross(a);
          es.add_quad(s.p - 1e4 * a - 1e4 * b, 2e4 * a, 2e4 * b);
          break;
        }
        default: break;
      }
    }
    es.commit();
    std::vector<geometry::Ray> rays;
    numeric::Rng rng(3);
    const int w = sc.camera.width, h = sc.camera.height, passes = quick ? 1 : 4;
    for (int k = 0; k < passes; ++k)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) rays.push_back(sc.camera.ray(x + rng.uniform(), y + rng.uniform()));
    const geometry::Accelerator own(&sc.shapes, {true, true, geometry::BvhBackend::Own});
    const geometry::Accelerator backend(&sc.shapes, {true, true, geometry::BvhBackend::Embree});
    const auto [ours, theirs] = race(
        rays, [&](const geometry::Ray& r) { return spectrad_t(own, r); },
        [&](const geometry::Ray& r) { return es.hit_t(r); }, rounds);
    const auto [ours3, through] = race(
        rays, [&](const geometry::Ray& r) { return spectrad_t(own, r); },
        [&](const geometry::Ray& r) { return spectrad_t(backend, r); }, rounds);
    out["default_scene_backend"] =
        Json{{"own_bvh_rays_per_s", ours3.rays_per_s},
             {"embree_backend_rays_per_s", through.rays_per_s},
             {"embree_backend_over_own", through.rays_per_s / ours3.rays_per_s},
             {"scene_uses", sc.accel().backend() == geometry::BvhBackend::Embree ? "embree" : "own"}};
    out["default_scene"] = Json{{"rays", rays.size()},
                                {"spectrad_rays_per_s", ours.rays_per_s},
                                {"embree_rays_per_s", theirs.rays_per_s},
                                {"embree_over_spectrad", theirs.rays_per_s / ours.rays_per_s},
                                {"agreement", agreement(ours, theirs)}};
  }
  // Watertightness: rays through every shared edge and vertex of a closed mesh.
  {
    const IndexedMesh m = closed_sphere(9, 17);
    const auto tris = triangles_of(m);
    const geometry::Accelerator acc(&tris, {true, true, geometry::BvhBackend::Own});
    const geometry::Accelerator backend(&tris, {true, true, geometry::BvhBackend::Embree});
    EmbreeScene es;
    es.add_triangles(m);
    es.commit();
    const auto rays = edge_rays(m);
    const Trace ours = trace(rays, [&](const geometry::Ray& r) { return spectrad_t(acc, r); });
    const Trace through = trace(rays, [&](const geometry::Ray& r) { return spectrad_t(backend, r); });
    const Trace theirs = trace(rays, [&](const geometry::Ray& r) { return es.hit_t(r); });
    // Per origin (each origin's rays are contiguous).
    const std::size_t per = rays.size() / 3;
    Json by_origin = Json::array();
    for (std::size_t k = 0; k < 3; ++k) {
      long long a = 0, b = 0;
      for (std::size_t i = k * per; i < (k + 1) * per; ++i) {
        a += !std::isfinite(ours.t[i]);
        b += !std::isfinite(theirs.t[i]);
      }
      by_origin.push_back(Json{{"spectrad", a}, {"embree", b}});
    }
    out["watertight"] = Json{{"rays", rays.size()},
                             {"spectrad_misses", misses(ours)},
                             {"embree_misses", misses(theirs)},
                             {"embree_backend_misses", misses(through)},
                             {"misses_by_origin", by_origin}};
  }
  return out;
#endif
}

}  // namespace spectrad::cli
