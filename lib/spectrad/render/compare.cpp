#include "spectrad/render/compare.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Core>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/difference.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/statistics.h"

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

Eigen::Matrix3d pixel_covariance(const Image& im, std::size_t i) {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  if (i >= im.xyz_cov.size()) return C;
  const auto& v = im.xyz_cov[i];
  C << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return C;
}

Comparison compare_images(const Image& a, const Image& b, const XYZ& white, const std::vector<int>& group,
                          const std::vector<std::string>& names, const std::vector<std::array<float, 9>>* cross) {
  const std::size_t n = a.xyz.size();
  if (b.xyz.size() != n || group.size() != n) throw Error("compare: images of different sizes");
  Comparison c;
  c.white = white;
  // assign() rather than resize(): GCC 12 warns of a null dereference in resize's inlined
  // construction (a false positive, GCC bug 106199).
  c.delta_e2000.assign(n, 0.0f);
  // Covariances exist where a pixel has two replicates or more; the noise and the test need
  // them at every pixel.
  auto has_cov = [n](const Image& im) {
    return im.xyz_cov.size() == n && im.replicate_map.size() == n &&
           std::all_of(im.replicate_map.begin(), im.replicate_map.end(), [](int r) { return r >= 2; });
  };
  const bool cov = has_cov(a) && has_cov(b);
  std::vector<double> all(n), ns, nr, nc, pv;
  if (cov) {
    ns.assign(n, 0.0);
    nr.assign(n, 0.0);
    nc.assign(n, 0.0);
    pv.assign(n, 1.0);
    c.noise_map.assign(n, 0.0f);
    c.significance_map.assign(n, 0.0f);
  }
  struct Group {
    std::vector<double> de;
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), sb = Eigen::Vector3d::Zero();
    Eigen::Matrix3d ca = Eigen::Matrix3d::Zero(), cb = Eigen::Matrix3d::Zero(), cab = Eigen::Matrix3d::Zero();
    double noise2 = 0, de2 = 0;
  };
  std::vector<Group> groups(names.size());
  Group none;  // the pixels of group -1: in the image's statistics, in no row
  double noise2 = 0, de2 = 0;
  long long at_alpha = 0;
  Significance sig;
  for (std::size_t i = 0; i < n; ++i) {
    const double de = delta_e_2000(to_Lab(a.xyz[i], white), to_Lab(b.xyz[i], white));
    c.delta_e2000[i] = static_cast<float>(de);
    all[i] = de;
    const int gi = group[i];
    if (gi < -1 || gi >= static_cast<int>(names.size())) throw Error("compare: pixel group out of range");
    Group& g = gi < 0 ? none : groups[static_cast<std::size_t>(gi)];
    g.de.push_back(de);
    g.sa += Eigen::Vector3d(a.xyz[i].X, a.xyz[i].Y, a.xyz[i].Z);
    g.sb += Eigen::Vector3d(b.xyz[i].X, b.xyz[i].Y, b.xyz[i].Z);
    g.de2 += de * de;
    de2 += de * de;
    if (cov) {
      const Eigen::Matrix3d Ca = pixel_covariance(a, i), Cb = pixel_covariance(b, i);
      g.ca += Ca;
      g.cb += Cb;
      ns[i] = delta_e_noise(a.xyz[i], lab_covariance(a.xyz[i], Ca, white), white);
      nr[i] = delta_e_noise(b.xyz[i], lab_covariance(b.xyz[i], Cb, white), white);
      const Eigen::Matrix3d X = cross && cross->size() == n ? matrix_of((*cross)[i]) : Eigen::Matrix3d::Zero();
      g.cab += X;
      // The covariances' degrees of freedom come from the replicates (render/film.h).
      const DifferenceTest t = test_difference(a.xyz[i], Ca, a.replicate_map[i], b.xyz[i], Cb, b.replicate_map[i],
                                               white, cross ? &X : nullptr);
      nc[i] = t.noise;
      pv[i] = t.p;
      at_alpha += t.p < sig.alpha;
      c.noise_map[i] = static_cast<float>(nc[i]);
      c.significance_map[i] = static_cast<float>(t.z);
      g.noise2 += nc[i] * nc[i];
      noise2 += nc[i] * nc[i];
    }
  }
  c.stats = delta_e_stats(all);
  if (cov) {
    c.noise = NoiseEstimate{delta_e_stats(ns), delta_e_stats(nr), delta_e_stats(nc), de2 > 0 ? noise2 / de2 : 0.0};
    sig.frac_at_alpha = n > 0 ? static_cast<double>(at_alpha) / static_cast<double>(n) : 0.0;
    sig.p_threshold = numeric::benjamini_hochberg(pv, sig.fdr_q);
    sig.map.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (sig.p_threshold > 0.0 && pv[i] <= sig.p_threshold) {
        sig.map[i] = 1;
        ++sig.significant;
      }
    c.significance = std::move(sig);
  }
  for (std::size_t gi = 0; gi < names.size(); ++gi) {
    const Group& g = groups[gi];
    if (g.de.empty()) continue;
    const auto k = static_cast<double>(g.de.size());
    const XYZ ma{g.sa[0] / k, g.sa[1] / k, g.sa[2] / k}, mb{g.sb[0] / k, g.sb[1] / k, g.sb[2] / k};
    MaterialRow r{names[gi], delta_e_stats(g.de), delta_e_2000(to_Lab(ma, white), to_Lab(mb, white))};
    if (cov) {
      const Eigen::Matrix3d X = g.cab / (k * k);
      const DifferenceTest t =
          test_difference(ma, g.ca / (k * k), 0, mb, g.cb / (k * k), 0, white, cross ? &X : nullptr);
      r.se = t.se;
      r.ci_low = std::max(0.0, r.delta_e2000_of_mean - 1.96 * t.se);
      r.ci_high = r.delta_e2000_of_mean + 1.96 * t.se;
      r.z = t.z;
      r.noise_share = g.de2 > 0 ? g.noise2 / g.de2 : 0.0;
    }
    c.per_material.push_back(std::move(r));
  }
  return c;
}

Comparison compare(const scene::Scene& s, const Image& a, const Image& b, const std::vector<int>& ids,
                   const std::vector<std::array<float, 9>>* cross) {
  if (a.xyz.size() != b.xyz.size() || a.xyz.size() != ids.size()) throw Error("compare: images of different sizes");
  std::string source;
  const XYZ white = scene_white(s, a, &ids, &source);
  // Groups: the materials in scene order, then emitters and the background as they appear.
  std::vector<std::string> names;
  for (const auto& m : s.materials) names.push_back(m.name);
  std::vector<int> group(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::string g = "background";
    if (ids[i] >= 0) {
      const scene::Object& o = s.objects[static_cast<std::size_t>(ids[i])];
      g = o.material >= 0 ? s.materials[static_cast<std::size_t>(o.material)].name : "emitter:" + o.name;
    }
    auto it = std::find(names.begin(), names.end(), g);
    if (it == names.end()) it = names.insert(names.end(), g);
    group[i] = static_cast<int>(it - names.begin());
  }
  Comparison c = compare_images(a, b, white, group, names, cross);
  c.white_source = "chromaticity of " + s.reference_white.name() + ", Y from the " + source;
  return c;
}

}  // namespace spectrad::render
