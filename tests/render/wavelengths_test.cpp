// The hero-wavelength sampler (render/wavelengths.h) against the observer and a closed-form
// integral: every slot's CMFs are the observer's at the slot's wavelength, and the estimator
// sum_j cmf(lambda_j) w_j of the CMF integrals is unbiased.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "spectrad/color/observer.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/random.h"
#include "spectrad/render/wavelengths.h"
#include "spectrad/scene/scene.h"

using namespace spectrad;

namespace {
// K_m times the integral of the observer's linear interpolation over [lo, hi] (trapezoid on its
// own knots: exact for a piecewise-linear function), inside the observer's range.
Eigen::Vector3d km_cmf_integral(const Observer& obs, double lo, double hi) {
  const auto nm = obs.y.grid().nm();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < nm.size(); ++i) {
    const double a = std::max(lo, nm[i]), b = std::min(hi, nm[i + 1]);
    if (b <= a) continue;
    const XYZ ca = obs.at(a), cb = obs.at(b);
    sum += 0.5 * (b - a) * Eigen::Vector3d(ca.X + cb.X, ca.Y + cb.Y, ca.Z + cb.Z);
  }
  return constants::kKm * sum;
}
}  // namespace

TEST_CASE("wavelength sampler: each slot's CMFs are the observer's, and the CMF integrals come out unbiased") {
  const scene::Scene s = scene::default_scene();  // F11 and D65 emitters: the tabulated scene density
  const Observer& obs = observer(s.observer);
  for (int n : {1, 8, 16}) {
    CAPTURE(n);
    render::RenderOptions o;
    o.wavelengths = n;
    const render::WavelengthSampler ws(s, o);
    numeric::Rng rng(7);
    const render::WavelengthSampler::Offsets off = render::WavelengthSampler::offsets(rng);
    SampledWavelengths l;
    std::vector<Eigen::Vector3d> cmf;
    constexpr int kDraws = 20000;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
    double worst = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      ws.draw(off, k, rng, l, cmf);
      REQUIRE(l.size() == static_cast<std::size_t>(n));
      Eigen::Vector3d est = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < l.size(); ++j) {
        const double nm = l.nm(j);
        REQUIRE(nm >= o.lambda_min);
        REQUIRE(nm <= o.lambda_max);
        const XYZ c = obs.at(nm);
        const Eigen::Vector3d want = constants::kKm * Eigen::Vector3d(c.X, c.Y, c.Z);
        worst = std::max(worst, (cmf[j] - want).cwiseAbs().maxCoeff());
        est += cmf[j] * l.weight(j);
      }
      sum += est;
      sum2 += est.cwiseProduct(est);
    }
    // The CMFs to rounding (K_m ybar peaks at 683 lm/W).
    CHECK(worst <= 1e-10);
    const Eigen::Vector3d mean = sum / kDraws;
    const Eigen::Vector3d se = ((sum2 / kDraws - mean.cwiseProduct(mean)) / (kDraws - 1)).cwiseMax(0.0).cwiseSqrt();
    const Eigen::Vector3d truth = km_cmf_integral(obs, o.lambda_min, o.lambda_max);
    for (int c = 0; c < 3; ++c) {
      CAPTURE(c, mean[c], truth[c], se[c]);
      // The golden-ratio offsets make the draws stratified, so se overstates the error; 4 se
      // (and 1e-9 relative, for n large enough that the estimate is nearly exact) bounds it.
      CHECK(std::abs(mean[c] - truth[c]) <= 4.0 * se[c] + 1e-9 * truth[c]);
    }
  }
}
