#include "spectrad/render/compare.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Core>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/tristimulus.h"

namespace spectrad::render {

DeltaEStats delta_e_stats(std::vector<double> v) {
  DeltaEStats s;
  s.pixels = static_cast<long long>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  long long g1 = 0, g23 = 0;
  for (double x : v) {
    sum += x;
    g1 += x > 1.0;
    g23 += x > 2.3;
  }
  const double n = static_cast<double>(v.size());
  s.mean = sum / n;
  s.max = v.back();
  // Nearest rank: the smallest value with at least 95 % of the values at or below it.
  s.p95 = v[static_cast<std::size_t>(std::max(0.0, std::ceil(0.95 * n) - 1.0))];
  s.frac_gt_1 = static_cast<double>(g1) / n;
  s.frac_gt_2_3 = static_cast<double>(g23) / n;
  return s;
}

XYZ scene_white(const scene::Scene& s, const Image& spectral, const std::vector<int>* ids, std::string* source) {
  const XYZ w = emissive_xyz(s.reference_white, observer(s.observer));
  double Y = 1.0;
  if (s.white_Y) {
    Y = *s.white_Y;
    if (source) *source = "white_Y from the scene";
  } else {
    std::vector<double> ys;
    ys.reserve(spectral.xyz.size());
    for (std::size_t i = 0; i < spectral.xyz.size(); ++i) {
      if (ids && i < ids->size() && (*ids)[i] >= 0 && s.objects[static_cast<std::size_t>((*ids)[i])].light >= 0)
        continue;
      ys.push_back(spectral.xyz[i].Y);
    }
    if (!ys.empty()) {
      const std::size_t k =
          static_cast<std::size_t>(std::max(0.0, std::ceil(0.99 * static_cast<double>(ys.size())) - 1.0));
      std::nth_element(ys.begin(), ys.begin() + static_cast<long>(k), ys.end());
      if (ys[k] > 0.0) Y = ys[k];
    }
    if (source) *source = "99th percentile of the spectral image's Y (emitters excluded)";
  }
  if (!(w.Y > 0.0)) {
    // A reference white without luminance (e.g. pure UV or IR): fall back to the D65 of the
    // interchange space (Rec. 709's 0.3127, 0.3290).
    const XYZ d = interchange_white();
    return XYZ{d.X / d.Y * Y, Y, d.Z / d.Y * Y};
  }
  return XYZ{w.X / w.Y * Y, Y, w.Z / w.Y * Y};
}

Comparison compare(const scene::Scene& s, const Image& a, const Image& b, const std::vector<int>& ids) {
  if (a.xyz.size() != b.xyz.size() || a.xyz.size() != ids.size()) throw Error("compare: images of different sizes");
  Comparison c;
  c.white = scene_white(s, a, &ids, &c.white_source);
  c.white_source = "chromaticity of " + s.reference_white.name() + ", Y from the " + c.white_source;
  c.delta_e2000.resize(a.xyz.size());
  std::vector<double> all(a.xyz.size());
  std::map<std::string, std::vector<double>> groups;
  std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> sums;
  std::vector<std::string> order;
  auto group_of = [&](int id) -> std::string {
    if (id < 0) return "background";
    const scene::Object& o = s.objects[static_cast<std::size_t>(id)];
    if (o.material >= 0) return s.materials[static_cast<std::size_t>(o.material)].name;
    return "emitter:" + o.name;
  };
  for (const auto& m : s.materials) order.push_back(m.name);
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    const double de = delta_e_2000(to_Lab(a.xyz[i], c.white), to_Lab(b.xyz[i], c.white));
    c.delta_e2000[i] = static_cast<float>(de);
    all[i] = de;
    const std::string g = group_of(ids[i]);
    if (std::find(order.begin(), order.end(), g) == order.end()) order.push_back(g);
    groups[g].push_back(de);
    auto& sm = sums.try_emplace(g, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).first->second;
    sm.first += Eigen::Vector3d(a.xyz[i].X, a.xyz[i].Y, a.xyz[i].Z);
    sm.second += Eigen::Vector3d(b.xyz[i].X, b.xyz[i].Y, b.xyz[i].Z);
  }
  const bool halves = a.xyz_odd.size() == a.xyz.size() && b.xyz_odd.size() == b.xyz.size();
  if (halves) {
    std::vector<double> ns(a.xyz.size()), nr(a.xyz.size()), nc(a.xyz.size());
    auto half_noise = [&](const Image& im, std::size_t i) {
      // even mean = (spp * full - (spp/2) * odd) / (spp - spp/2)
      const std::vector<XYZ>& f = im.xyz;
      const int odd_samples = im.spp / 2;  // integer division intended: samples 1, 3, 5, ...
      const double n = static_cast<double>(im.spp), no = static_cast<double>(odd_samples), ne = n - no;
      const XYZ ev{(n * f[i].X - no * im.xyz_odd[i].X) / ne, (n * f[i].Y - no * im.xyz_odd[i].Y) / ne,
                   (n * f[i].Z - no * im.xyz_odd[i].Z) / ne};
      return 0.5 * delta_e_2000(to_Lab(ev, c.white), to_Lab(im.xyz_odd[i], c.white));
    };
    for (std::size_t i = 0; i < a.xyz.size(); ++i) {
      ns[i] = half_noise(a, i);
      nr[i] = half_noise(b, i);
      nc[i] = std::hypot(ns[i], nr[i]);
    }
    c.noise = NoiseEstimate{delta_e_stats(ns), delta_e_stats(nr), delta_e_stats(nc)};
  }
  c.stats = delta_e_stats(all);
  for (const std::string& g : order) {
    auto it = groups.find(g);
    if (it == groups.end()) continue;
    const auto& sm = sums.at(g);
    const auto k = static_cast<double>(it->second.size());
    const XYZ ma{sm.first[0] / k, sm.first[1] / k, sm.first[2] / k},
        mb{sm.second[0] / k, sm.second[1] / k, sm.second[2] / k};
    c.per_material.push_back({g, delta_e_stats(it->second), delta_e_2000(to_Lab(ma, c.white), to_Lab(mb, c.white))});
  }
  return c;
}

}  // namespace spectrad::render
