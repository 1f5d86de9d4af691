#include "spectrad/validate/brdf_check.h"
#include "spectrad/numeric/constants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spectrad/brdf/microfacet.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/random.h"
#include "spectrad/numeric/statistics.h"
#include "spectrad/numeric/warp.h"

namespace spectrad::brdf {
namespace {
using constants::kPi;

Vec3 dir_deg(double theta_deg, double phi_deg = 0.0) {
  return warp::spherical(std::cos(theta_deg * constants::kDegree), phi_deg * constants::kDegree);
}

double chi2_one(const Brdf& f, const Vec3& wo, const CheckOptions& o, std::uint64_t seed, std::string& detail) {
  const int nt = o.theta_bins, np = o.phi_bins, nb = nt * np;
  const SampledWavelengths l = SampledWavelengths::single(o.wavelength_nm);
  std::vector<double> obs(nb + 1, 0.0), exp(nb + 1, 0.0);
  numeric::Rng rng(seed);
  // In chunks through Brdf::sample_many (one call per chunk for a model evaluated elsewhere).
  constexpr int kChunk = 8192;
  std::vector<Vec2> us;
  SampleBatch b;
  for (int i0 = 0; i0 < o.chi2_samples; i0 += kChunk) {
    us.resize(static_cast<std::size_t>(std::min(kChunk, o.chi2_samples - i0)));
    for (auto& u : us) u = rng.uv();
    f.sample_many(wo, us, l, b);
    for (std::size_t j = 0; j < us.size(); ++j) {
      const Vec3& wi = b.wi[j];
      if (!b.valid[j] || b.delta[j] || wi.z() <= 0.0) {
        obs[nb] += 1.0;
        continue;
      }
      const int it = std::min(nt - 1, static_cast<int>(wi.z() * nt));
      double phi = std::atan2(wi.y(), wi.x());
      if (phi < 0) phi += 2.0 * kPi;
      const int ip = std::min(np - 1, static_cast<int>(phi / (2.0 * kPi) * np));
      obs[it * np + ip] += 1.0;
    }
  }
  // Expected counts: pdf integrated over each bin in (mu, phi), d omega = d mu d phi, with
  // a 16 x 16 Gauss-Legendre rule per bin (grazing lobes are steep near mu = 0).
  constexpr int kQ = 16;
  const auto& r = numeric::gauss_legendre(kQ);
  double total = 0.0;
  // Every node's direction first, their densities in one Brdf::pdf_many call, then the sums in
  // the nodes' order.
  std::vector<Vec3> nodes;
  nodes.reserve(static_cast<std::size_t>(nb) * kQ * kQ);
  for (int it = 0; it < nt; ++it)
    for (int ip = 0; ip < np; ++ip) {
      const double m0 = static_cast<double>(it) / nt, m1 = static_cast<double>(it + 1) / nt;
      const double p0 = 2.0 * kPi * ip / np, p1 = 2.0 * kPi * (ip + 1) / np;
      for (int a = 0; a < kQ; ++a)
        for (int c = 0; c < kQ; ++c)
          nodes.push_back(warp::spherical(0.5 * (m0 + m1) + 0.5 * (m1 - m0) * r.nodes[a],
                                          0.5 * (p0 + p1) + 0.5 * (p1 - p0) * r.nodes[c]));
    }
  std::vector<double> pdfs(nodes.size());
  f.pdf_many(nodes, wo, pdfs);
  std::size_t q = 0;
  for (int it = 0; it < nt; ++it)
    for (int ip = 0; ip < np; ++ip) {
      const double m0 = static_cast<double>(it) / nt, m1 = static_cast<double>(it + 1) / nt;
      const double p0 = 2.0 * kPi * ip / np, p1 = 2.0 * kPi * (ip + 1) / np;
      double s = 0.0;
      for (int a = 0; a < kQ; ++a)
        for (int c = 0; c < kQ; ++c) s += r.weights[a] * r.weights[c] * pdfs[q++];
      s *= 0.25 * (m1 - m0) * (p1 - p0);
      exp[it * np + ip] = s * o.chi2_samples;
      total += s;
    }
  exp[nb] = std::max(0.0, 1.0 - total) * o.chi2_samples;
  // Bins with expected < 5 are pooled into one; if the pool stays below 5 it is merged into
  // the smallest regular bin (the rule of Mitsuba's chi2 test).
  double chi2 = 0.0, pool_e = 0.0, pool_o = 0.0;
  std::vector<std::pair<double, double>> bins;  // (observed, expected)
  for (int i = 0; i <= nb; ++i) {
    if (exp[i] < 5.0) {
      pool_e += exp[i];
      pool_o += obs[i];
    } else {
      bins.emplace_back(obs[i], exp[i]);
    }
  }
  if (pool_e >= 5.0) {
    bins.emplace_back(pool_o, pool_e);
  } else if (pool_e > 0.0 || pool_o > 0.0) {
    if (bins.empty()) {
      bins.emplace_back(pool_o, pool_e);
    } else {
      auto smallest = std::min_element(bins.begin(), bins.end(), [](auto& x, auto& y) { return x.second < y.second; });
      smallest->first += pool_o;
      smallest->second += pool_e;
    }
  }
  for (const auto& [ob, ex] : bins) {
    if (ex <= 0.0) {
      if (ob > 0.0) return 0.0;  // samples where the pdf says none can be
      continue;
    }
    chi2 += (ob - ex) * (ob - ex) / ex;
  }
  const int dof = static_cast<int>(bins.size()) - 1;
  std::ostringstream d;
  d << "chi2 = " << chi2 << ", dof = " << dof << ", invalid samples " << obs[nb];
  detail = d.str();
  if (dof < 1) return 1.0;
  return numeric::chi2_p_value(chi2, dof);
}

}  // namespace

std::vector<CheckResult> check_brdf(const Brdf& f, const CheckOptions& o) {
  std::vector<CheckResult> out;
  const SampledWavelengths l = SampledWavelengths::single(o.wavelength_nm);
  const bool delta = f.flags() & kDelta;

  if (!delta) {
    CheckResult c{"chi2", true, true, 1.0, ""};
    const double alpha = numeric::sidak(0.01, static_cast<int>(o.theta_o_deg.size()));
    std::ostringstream d;
    d << "seed " << o.seed << ", alpha " << alpha << " per test (Sidak, 0.01 overall); ";
    double pmin = 1.0;
    for (std::size_t i = 0; i < o.theta_o_deg.size(); ++i) {
      std::string det;
      // One stream per viewing angle, hashed from (seed, angle): seed + i made the streams of
      // seed s the streams of seed s + 1 shifted by one angle (the runs were not independent).
      const double p = chi2_one(f, dir_deg(o.theta_o_deg[i], 20.0), o, numeric::make_seed(o.seed, i, 0, 1), det);
      d << "theta_o " << o.theta_o_deg[i] << ": p = " << p << " (" << det << "); ";
      pmin = std::min(pmin, p);
      if (p < alpha) c.passed = false;
    }
    c.figure = pmin;
    c.detail = d.str();
    out.push_back(c);

    CheckResult w{"weight_identity", true, true, 0.0, ""};
    numeric::Rng rng(numeric::make_seed(o.seed, 0, 0, 2));
    std::vector<Vec2> us(2000);
    SampleBatch b;
    for (double t : o.theta_o_deg) {
      const Vec3 wo = dir_deg(t, 20.0);
      for (auto& u : us) u = rng.uv();
      f.sample_many(wo, us, l, b);
      std::vector<double> fv(us.size()), pv(us.size());
      f.eval_many(b.wi, wo, l, fv);
      f.pdf_many(b.wi, wo, pv);
      for (std::size_t i = 0; i < us.size(); ++i) {
        if (!b.valid[i] || b.delta[i]) continue;
        const double ref = fv[i] * b.wi[i].z() / pv[i];
        const double err = std::abs(b.weight[i] - ref) / std::max(std::abs(ref), 1e-300);
        if (std::isfinite(ref))
          w.figure = std::max(w.figure, err);
        else
          w.figure = std::numeric_limits<double>::infinity();
      }
    }
    w.passed = w.figure < 1e-6;
    w.detail = "max relative |weight - f cos / pdf|";
    out.push_back(w);
  }

  {
    CheckResult r{"reciprocity", true, (f.flags() & kReciprocal) != 0, 0.0, "max |f(wi,wo) - f(wo,wi)| / max(f)"};
    if (!delta) {
      numeric::Rng rng(numeric::make_seed(o.seed, 0, 0, 3));
      constexpr int kPairs = 5000;
      std::vector<Vec3> as(kPairs), bs(kPairs);
      for (int i = 0; i < kPairs; ++i) {
        as[static_cast<std::size_t>(i)] = warp::cosine_hemisphere(rng.uv());
        bs[static_cast<std::size_t>(i)] = warp::cosine_hemisphere(rng.uv());
      }
      std::vector<double> fabs(kPairs), fbas(kPairs);
      f.eval_pairs(as, bs, l, fabs);
      f.eval_pairs(bs, as, l, fbas);
      for (std::size_t i = 0; i < kPairs; ++i) {
        const double fab = fabs[i], fba = fbas[i];
        const double m = std::max(std::abs(fab), std::abs(fba));
        if (m > 0.0) r.figure = std::max(r.figure, std::abs(fab - fba) / m);
      }
    }
    r.passed = r.figure < 1e-9;
    out.push_back(r);
  }

  {
    // Energy conservation bounds the fraction of the light arriving from each direction that
    // is reflected, integral f(wi, wo) cos(theta_o) d wo <= 1 for every wi: the incident side.
    // For a reciprocal model it equals the directional albedo (the outgoing side); for one
    // that is not (the lecture's Phong) only the transposed model's albedo measures it, and
    // it is taken up to grazing incidence, cos(theta_i) down to 1e-12, where a 1/cos(theta_i)
    // factor shows itself for any coefficient > 0.
    CheckResult e{"energy", true, (f.flags() & kEnergyConserving) != 0, 0.0, ""};
    const bool reciprocal = (f.flags() & kReciprocal) != 0;
    integrators::Options io;
    io.method = integrators::Method::Gauss;
    io.gauss_n = 64;
    struct Worst {
      double albedo = 0.0, cos_theta = 1.0, error = 0.0;
    };
    std::vector<double> cosines;
    for (double t = 0.0; t <= 89.0; t += 1.0) cosines.push_back(std::cos(t * constants::kDegree));
    auto sweep = [&](const Brdf& g, bool to_grazing) {
      std::vector<double> cs = cosines;
      if (to_grazing)
        for (double c = 1e-2; c >= 1e-12; c *= 0.1) cs.push_back(c);
      Worst w;
      for (double c : cs) {
        const auto est = integrators::directional_albedo(g, warp::spherical(c, 20.0 * constants::kDegree), l, io);
        if (est.value[0] > w.albedo) w = {est.value[0], c, est.error[0]};
      }
      return w;
    };
    const Worst out_side = sweep(f, false);
    const Worst in_side =
        reciprocal || delta ? out_side : sweep(*make_transposed(BrdfPtr(&f, [](const Brdf*) {})), true);
    const Worst& worst = in_side.albedo > out_side.albedo ? in_side : out_side;
    e.figure = worst.albedo;
    e.passed = worst.albedo <= 1.0 + worst.error + 1e-9;
    std::ostringstream d;
    if (reciprocal || delta) {
      d << "max directional albedo " << out_side.albedo << " (+- " << out_side.error
        << ") at cos theta_o = " << out_side.cos_theta << " (reciprocal: the incident side is the same)";
    } else {
      d << "max reflected fraction of incident light " << in_side.albedo << " (+- " << in_side.error
        << ") at cos theta_i = " << in_side.cos_theta
        << " (non-reciprocal: the incident side, swept to cos theta_i = 1e-12); max directional albedo "
        << out_side.albedo << " at cos theta_o = " << out_side.cos_theta;
    }
    e.detail = d.str();
    out.push_back(e);
  }

  {
    // Numerical albedo against the model's closed form, wherever it has one.
    CheckResult cf{"closed_form", true, true, 0.0, ""};
    integrators::Options io;
    io.method = integrators::Method::Gauss;
    int n = 0;
    for (double t : {0.0, 30.0, 60.0, 80.0}) {
      const Vec3 wo = t == 0.0 ? Vec3::UnitZ() : dir_deg(t, 20.0);
      const auto a = f.albedo(wo, l);
      if (!a) continue;
      ++n;
      const auto est = integrators::directional_albedo(f, wo, l, io);
      const double d = std::abs(est.value[0] - (*a)[0]);
      cf.figure = std::max(cf.figure, d);
      if (d > est.error[0] + 1e-9) cf.passed = false;
    }
    if (n > 0) {
      cf.detail = "max |numerical - closed-form albedo| over " + std::to_string(n) + " viewing angles";
      out.push_back(cf);
    }
  }

  if (const auto* m = dynamic_cast<const Microfacet*>(&f)) {
    CheckResult w{"furnace", true, true, 0.0, ""};
    // Weak white furnace (Heitz 2014): integral over h of G1(wo) max(0, wo.h) D(h) / cos_o = 1.
    const auto& r = numeric::gauss_legendre(64);
    for (double t : {0.0, 30.0, 60.0, 80.0}) {
      const Vec3 wo = dir_deg(t, 20.0);
      double s = 0.0;
      const int np = 256;
      for (int i = 0; i < 64; ++i) {
        // Nodes in mu = cos(theta_h), concentrated near 1 by mu = 1 - x^2 (smooth lobes).
        const double x = 0.5 * (r.nodes[i] + 1.0), mu = 1.0 - x * x, jac = 2.0 * x * 0.5 * r.weights[i];
        for (int j = 0; j < np; ++j) {
          const Vec3 h = warp::spherical(mu, 2.0 * kPi * (j + 0.5) / np);
          s += jac * (2.0 * kPi / np) * std::max(0.0, wo.dot(h)) * m->D(h);
        }
      }
      s *= m->G1(wo) / wo.z();
      w.figure = std::max(w.figure, std::abs(s - 1.0));
    }
    w.passed = w.figure < 1e-3;
    w.detail = "max |integral - 1| over theta_o in {0, 30, 60, 80} deg";
    out.push_back(w);
  }
  return out;
}

}  // namespace spectrad::brdf
