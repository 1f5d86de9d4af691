#include "spectrad/integrate/detail/peak_rule.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/quadrature.h"

namespace spectrad::integrators::detail {

using brdf::Vec2;
using brdf::Vec3;
using constants::kPi;

Peak find_peak(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, long& evals) {
  struct Probe {
    double mu, phi, v;
  };
  std::vector<Probe> probes;
  probes.reserve(256);
  for (int a = 0; a < 16; ++a)
    for (int b = 0; b < 16; ++b) {
      const brdf::Sample smp = f.sample(wo, Vec2((a + 0.5) / 16, (b + 0.5) / 16), l);
      ++evals;
      if (!smp.valid || smp.delta || smp.wi.z() <= 0.0) continue;
      const double v = f.eval(smp.wi, wo, l).mean() * smp.wi.z();
      ++evals;
      if (std::isfinite(v) && v > 0.0) probes.push_back({smp.wi.z(), std::atan2(smp.wi.y(), smp.wi.x()), v});
    }
  Peak p;
  if (probes.empty()) return p;  // no lobe seen: the plain Gauss map (w_mu 1, s_phi 1)
  const Probe& top =
      *std::max_element(probes.begin(), probes.end(), [](const Probe& x, const Probe& y) { return x.v < y.v; });
  p.mu = top.mu;
  p.phi = top.phi;
  double dmu = 0.0, dphi = 0.0;
  for (const Probe& q : probes)
    if (q.v >= 0.5 * top.v) {
      dmu = std::max(dmu, std::abs(q.mu - p.mu));
      dphi = std::max(dphi, std::abs(std::remainder(q.phi - p.phi, 2.0 * kPi)));
    }
  // A lobe narrower than the probes' spacing leaves only the peak above half: the nearest
  // probe's distance then bounds its width.
  if (dmu == 0.0 || dphi == 0.0)
    for (const Probe& q : probes) {
      if (dmu == 0.0 && q.mu != p.mu) dmu = std::abs(q.mu - p.mu);
      if (dphi == 0.0 && q.phi != p.phi) dphi = std::abs(std::remainder(q.phi - p.phi, 2.0 * kPi));
    }
  p.w_mu = std::clamp(dmu, 1e-7, 1e3);
  // Four times the measured azimuthal width: with the half maximum itself at tau = +-pi/2 the
  // tails (and the rows far from the peak, wider than the model below says) get too few
  // nodes. Measured on GGX at theta_o 60 and 85 deg (alpha 0.1) and Beckmann (0.1, 60 deg):
  // factors 3-4 converge fastest at 60 deg, 6 at 85 deg; the error at 32 x 64 nodes rises
  // 100-fold with factor 1.
  p.d_phi = std::max(4.0 * dphi, 1e-7);
  return p;
}

// Peak-centred product rule over (mu, phi): n nodes-worth of Gauss panels in mu (below),
// each row by the periodic trapezoid (2n nodes) in tau after
// phi = phi_p + 2 atan(s tan(tau / 2)), a smooth periodic bijection of the circle (a Moebius
// map of the unit circle; d phi / d tau = s / (cos^2(tau/2) + s^2 sin^2(tau/2))), so the
// trapezoid keeps its geometric convergence for an analytic periodic integrand. The domain
// stays the whole hemisphere, so unlike the sampling map there is no kink where sampled
// directions leave it; for s = 1 and a broad lobe the rule is close to plain Gauss.
SampledSpectrum peak_rule(const brdf::Brdf& f, const Vec3& wo, const SampledWavelengths& l, const Peak& p, int n,
                          long& evals) {
  // The mu nodes. A core of half-width K w on either side of the peak by Gauss-Legendre
  // in t after mu = mu_p + w tan t (a lobe falling off like a Cauchy density of width w
  // becomes a smooth function of t, its half maximum at t = +-pi/4); outside it, panels graded
  // geometrically (widths K w R^k) away from the core and, on the lower side, up from the
  // horizon too, where the masking term has a layer of width ~ alpha (GGX's G1(wi)). A tangent
  // map over the whole of [0, 1] squeezed those far parts (the cosine, the masking layer) into
  // slivers of t: every companion rule then made the same error (1.3e-6 for GGX alpha 0.01 at
  // normal incidence) and their differences could not see it.
  struct Node {
    double mu, w;
  };
  std::vector<Node> nodes;
  // K = 4, R = 4, n/2 nodes per core side and n/4 per far panel: of the settings tried (K 4,
  // 8, 16; n/4 or n/2 per core side; n/8 or n/4 per far panel) the fastest to 1e-6 on GGX at
  // alpha 0.01 (normal incidence) and alpha 0.1 (60 and 85 deg).
  constexpr double K = 4.0, R = 4.0;
  const double core = K * p.w_mu;
  const int n_core = std::max(2, n / 2), n_far = std::max(2, n / 4);
  auto gauss_panel = [&](double a, double b, int k) {
    const auto& g = numeric::gauss_legendre(k);
    for (int i = 0; i < k; ++i)
      nodes.push_back({0.5 * (a + b) + 0.5 * (b - a) * g.nodes[i], 0.5 * (b - a) * g.weights[i]});
  };
  auto tan_panel = [&](double mu0, double mu1, int k) {
    const double t0 = std::atan((mu0 - p.mu) / p.w_mu), t1 = std::atan((mu1 - p.mu) / p.w_mu);
    const auto& g = numeric::gauss_legendre(k);
    const double tc = 0.5 * (t0 + t1), th = 0.5 * (t1 - t0);
    for (int i = 0; i < k; ++i) {
      const double t = tc + th * g.nodes[i], ct = std::cos(t);
      nodes.push_back({std::clamp(p.mu + p.w_mu * std::tan(t), 0.0, 1.0), th * g.weights[i] * p.w_mu / (ct * ct)});
    }
  };
  // Panels from `from` towards `to` of widths width, R width, ...; a remainder shorter than the
  // next width joins the last panel.
  auto graded = [&](double from, double to, double width) {
    const double len = std::abs(to - from), dir = to > from ? 1.0 : -1.0;
    double at = 0.0;
    while (at < len) {
      double next = at + width;
      if (len - next < R * width) next = len;
      gauss_panel(std::min(from + dir * at, from + dir * next), std::max(from + dir * at, from + dir * next), n_far);
      at = next;
      width *= R;
    }
  };
  const double lo = std::max(0.0, p.mu - core), hi = std::min(1.0, p.mu + core);
  if (p.mu > lo) tan_panel(lo, p.mu, n_core);
  if (hi > p.mu) tan_panel(p.mu, hi, n_core);
  if (lo > 0.0) {
    graded(lo, 0.5 * lo, std::min(core, 0.5 * lo));
    graded(0.0, 0.5 * lo, std::min(core, 0.5 * lo));
  }
  if (hi < 1.0) graded(hi, 1.0, std::min(core, 1.0 - hi));
  const int m = 2 * n;
  SampledSpectrum sum = SampledSpectrum::Zero(static_cast<Eigen::Index>(l.size()));
  for (const Node& q : nodes) {
    const double sp = p.s_phi(q.mu);
    for (int j = 0; j < m; ++j) {
      const double half = 0.5 * (-kPi + 2.0 * kPi * (j + 0.5) / m), c = std::cos(half), sn = std::sin(half);
      const double phi = p.phi + 2.0 * std::atan2(sp * sn, c);
      const double w_phi = (2.0 * kPi / m) * sp / (c * c + sp * sp * sn * sn);
      sum += f.eval(warp::spherical(q.mu, phi), wo, l) * (q.mu * q.w * w_phi);
      ++evals;
    }
  }
  return sum;
}

}  // namespace spectrad::integrators::detail
