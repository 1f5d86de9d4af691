#include "spectrad/brdf/rgb_projected.h"

#include "spectrad/brdf/detail/model_specs.h"

#include <stdexcept>

#include "spectrad/color/rgb_model.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::brdf {
namespace {

class RgbProjected final : public Brdf {
 public:
  RgbProjected(BrdfPtr s, RgbSpace space, ObserverId obs) : s_(std::move(s)) {
    std::vector<double> centres;
    for (double nm = kVisibleMinNm + 5.0; nm < kVisibleMaxNm; nm += 10.0) centres.push_back(nm);
    bands_ = SampledWavelengths::at(centres);
    P_.resize(3, static_cast<Eigen::Index>(centres.size()));
    for (std::size_t j = 0; j < centres.size(); ++j) {
      const double lo = centres[j] - 5.0, hi = centres[j] + 5.0;
      const Spectrum box = Spectrum::analytic([lo, hi](double x) { return x >= lo && x < hi ? 1.0 : 0.0; }, 300.0,
                                              900.0, Extrapolation::Zero, {}, {lo, hi});
      P_.col(static_cast<Eigen::Index>(j)) = rgb_model_reflectance(box, space, obs);
    }
  }
  std::string name() const override { return s_->name() + " (RGB-projected)"; }
  unsigned flags() const override { return s_->flags(); }
  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    require_rgb(l);
    return project(s_->eval(wi, wo, bands_));
  }
  double pdf(const Vec3& wi, const Vec3& wo) const override { return s_->pdf(wi, wo); }
  Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const override {
    require_rgb(l);
    Sample s = s_->sample(wo, u, bands_);
    if (s.weight.size() == static_cast<Eigen::Index>(bands_.size()))
      s.weight = project(s.weight);
    else
      s.weight = SampledSpectrum::Zero(3);
    return s;
  }

 private:
  static void require_rgb(const SampledWavelengths& l) {
    if (!l.is_rgb()) throw std::logic_error("RGB-projected BRDF evaluated at wavelengths (use the measured model)");
  }
  SampledSpectrum project(const SampledSpectrum& v) const { return (P_ * v.matrix()).array(); }
  BrdfPtr s_;
  SampledWavelengths bands_;
  Eigen::MatrixXd P_;
};

}  // namespace

BrdfPtr make_rgb_projected(BrdfPtr spectral, RgbSpace space, ObserverId obs) {
  return std::make_shared<RgbProjected>(std::move(spectral), space, obs);
}

ModelSpec specs::measured_model(std::string name, std::string summary, BrdfPtr (*read)(const std::string& path)) {
  ModelSpec m;
  m.name = std::move(name);
  m.summary = std::move(summary);
  ParamSpec file;
  file.name = "file";
  file.kind = ParamKind::File;
  file.meaning = "the data file (relative paths: to the scene's folder)";
  m.params = {file};
  m.make = [read](const ModelArgs& a) {
    const BrdfPtr spectral = read(a.text("file"));
    return BuiltModel{a.rgb_model() ? make_rgb_projected(spectral, a.space(), a.observer()) : spectral, nullptr, false};
  };
  m.measured = true;
  return m;
}

}  // namespace spectrad::brdf
