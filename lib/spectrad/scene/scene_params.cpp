#include "spectrad/scene/scene_params.h"

#include <algorithm>
#include <cmath>

#include "spectrad/render/diverge.h"
#include "spectrad/spectrum/analytic.h"

namespace spectrad::scene {

const brdf::Wavelengths& rgb_channels() {
  static const brdf::Wavelengths w{{0.0, 1.0, 2.0}};
  return w;
}

Spectrum channel_spectrum(const Eigen::Vector3d& rgb) {
  const Eigen::Vector3d c = rgb;
  return Spectrum::analytic([c](double x) { return c[static_cast<int>(std::clamp(std::lround(x), 0L, 2L))]; }, 0.0, 2.0,
                            Extrapolation::Clamp, {"rgb", "RGB-model channels", "", "working space"});
}

namespace {

class RgbProjected final : public brdf::Brdf {
 public:
  RgbProjected(brdf::BrdfPtr s, RgbSpace space, ObserverId obs) : s_(std::move(s)) {
    // Column j of P: the RGB model of the box spectrum of band j (10 nm wide, centred on
    // the band's wavelength), so P f is the RGB model of f sampled piecewise constant.
    for (double nm = 365.0; nm < 830.0; nm += 10.0) bands_.nm.push_back(nm);
    P_.resize(3, static_cast<Eigen::Index>(bands_.size()));
    for (std::size_t j = 0; j < bands_.size(); ++j) {
      const double lo = bands_.nm[j] - 5.0, hi = bands_.nm[j] + 5.0;
      const Spectrum box = Spectrum::analytic([lo, hi](double x) { return x >= lo && x < hi ? 1.0 : 0.0; }, 300.0,
                                              900.0, Extrapolation::Zero, {}, {lo, hi});
      P_.col(static_cast<Eigen::Index>(j)) = rgb_model_reflectance(box, space, obs);
    }
  }
  std::string name() const override { return s_->name() + " (RGB-projected)"; }
  unsigned flags() const override { return s_->flags(); }
  brdf::Values eval(const brdf::Vec3& wi, const brdf::Vec3& wo, const brdf::Wavelengths&) const override {
    return project(s_->eval(wi, wo, bands_));
  }
  double pdf(const brdf::Vec3& wi, const brdf::Vec3& wo) const override { return s_->pdf(wi, wo); }
  brdf::Sample sample(const brdf::Vec3& wo, const brdf::Vec2& u, const brdf::Wavelengths&) const override {
    brdf::Sample s = s_->sample(wo, u, bands_);
    if (s.weight.size() == static_cast<Eigen::Index>(bands_.size()))
      s.weight = project(s.weight);
    else
      s.weight = brdf::Values::Zero(3);
    return s;
  }

 private:
  brdf::Values project(const brdf::Values& v) const { return (P_ * v.matrix()).array(); }
  brdf::BrdfPtr s_;
  brdf::Wavelengths bands_;
  Eigen::MatrixXd P_;
};

}  // namespace

brdf::BrdfPtr make_rgb_projected(brdf::BrdfPtr spectral, RgbSpace space, ObserverId obs) {
  return std::make_shared<RgbProjected>(std::move(spectral), space, obs);
}

}  // namespace spectrad::scene
