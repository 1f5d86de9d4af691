// The RGB model of the lobed BRDFs: every per-channel estimate must equal the quadrature of
// the same model, whatever the channels' colours (issue 13: the lobe probability was taken
// from an RGB parameter integrated over 380-780 nm, i.e. 400 x its blue channel, so a
// material with blue = 0 never sampled its diffuse lobe and BRDF-sampled albedo came out at
// half the quadrature).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "spectrad/brdf/brdf.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/statistics.h"
#include "spectrad/numeric/warp.h"

using namespace spectrad;
using namespace spectrad::brdf;
namespace I = spectrad::integrators;

namespace {
Vec3 dir(double theta_deg) { return warp::spherical(std::cos(theta_deg * warp::kPi / 180.0), 0.4); }

}  // namespace

TEST_CASE("RGB model: BRDF-sampled albedo of coloured lobed models equals quadrature per channel", "[brdf][rgb]") {
  // Coloured coefficients with one channel exactly 0 in each, the case that broke.
  const Param kd = Param::rgb(Eigen::Vector3d(0.8, 0.2, 0.0)), ks = Param::rgb(Eigen::Vector3d(0.0, 0.1, 0.2));
  const std::vector<std::pair<std::string, BrdfPtr>> models = {
      {"phong-classic", make_phong_classic(kd, ks, 20.0)},
      {"phong-normalized", make_phong_normalized(kd, ks, 20.0)},
      {"blinn-phong", make_blinn_phong(kd, ks, 40.0)},
      {"ward", make_ward(kd, ks, 0.2, 0.2)},
  };
  const std::vector<double> angles = {0.0, 30.0, 60.0, 80.0};
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  // 4 models x 4 angles x 3 channels: each z within 3 sigma (fixed seeds). The three channels
  // of one run share its samples (correlated), so the chi-square over the cases takes one
  // channel (green, non-zero in both lobes) from each of the 16 independently seeded runs.
  double chi2 = 0.0;
  int n = 0;
  std::uint64_t seed = 20261215;
  for (const auto& [name, f] : models)
    for (double t : angles) {
      I::Options q;
      q.method = I::Method::Adaptive;
      q.tolerance = 1e-7;
      const I::Estimate ref = I::directional_albedo(*f, dir(t), rgb, q);
      I::Options mc;
      mc.method = I::Method::McBrdf;
      mc.samples = 200000;
      mc.seed = seed++;
      const I::Estimate e = I::directional_albedo(*f, dir(t), rgb, mc);
      for (Eigen::Index ch = 0; ch < 3; ++ch) {
        const double se = std::sqrt(e.variance[ch]);
        const double d = e.value[ch] - ref.value[ch];
        INFO(name << " theta_o " << t << " channel " << ch << ": MC " << e.value[ch] << " +- " << se << ", quadrature "
                  << ref.value[ch] << " +- " << ref.error[ch]);
        CHECK(ref.error[ch] < 1e-4);
        if (se == 0.0) {  // a zero channel in both lobes: exactly zero in both methods
          CHECK(e.value[ch] == 0.0);
          CHECK(std::abs(ref.value[ch]) < 1e-12);
          continue;
        }
        const double z = d / std::sqrt(se * se + ref.error[ch] * ref.error[ch]);
        CHECK(std::abs(z) <= 3.0);
        if (ch == 1) {
          chi2 += z * z;
          ++n;
        }
      }
    }
  INFO("chi2 " << chi2 << " over " << n << " runs");
  CHECK(numeric::chi2_p_value(chi2, n) >= 0.01);
}

TEST_CASE("RGB model: the lobe choice and zero-lobe skip follow the channels, not a wavelength integral",
          "[brdf][rgb]") {
  // k_d = (0, 0, 0) in RGB with k_s = 0.5: the diffuse lobe is zero, so every sample is a glossy
  // one and the estimate is exact for the lecture's normalised Phong at normal incidence
  // (albedo k_s, the lobe integrating to 1).
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  const BrdfPtr f = make_phong_normalized(Param::rgb(Eigen::Vector3d::Zero()), Param(0.5), 50.0);
  CHECK(f->sample_breaks().front() == 0.0);  // probability of the diffuse lobe
  const BrdfPtr g = make_phong_normalized(Param::rgb(Eigen::Vector3d(0.0, 0.0, 0.9)), Param(0.0), 50.0);
  CHECK(g->sample_breaks().front() == 1.0);  // only a diffuse lobe
  const Sample s = g->sample(Vec3::UnitZ(), Vec2(0.3, 0.6), rgb);
  REQUIRE(s.valid);
  CHECK(s.weight[2] == Approx(0.9).epsilon(1e-12));  // cosine sampling of k_d / pi: weight k_d
  CHECK(s.weight[0] == 0.0);
}
