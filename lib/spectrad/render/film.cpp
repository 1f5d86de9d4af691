#include "spectrad/render/film.h"

#include <algorithm>

namespace spectrad::render {

Counters& Counters::operator+=(const Counters& o) {
  nan += o.nan;
  inf += o.inf;
  zero_pdf += o.zero_pdf;
  samples += o.samples;
  rays += o.rays;
  return *this;
}

Film::Film(int width, int height, const RenderOptions& o, const Eigen::Matrix3d& rgb_to_xyz)
    : N_(rgb_to_xyz),
      spp_(o.spp),
      bins_(o.model == ColorModel::Rgb ? 0 : o.spectral_bins),
      lambda_min_(o.lambda_min),
      bin_width_(bins_ > 0 ? (o.lambda_max - o.lambda_min) / bins_ : 1.0) {
  img_.width = width;
  img_.height = height;
  img_.model = o.model;
  img_.spp = o.spp;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  img_.xyz.assign(n, XYZ{});
  if (o.spp >= 2) img_.xyz_odd.assign(n, XYZ{});
  if (o.model == ColorModel::Rgb) img_.rgb.assign(n, Eigen::Vector3d::Zero());
  img_.bin_count = bins_;
  if (bins_ > 0) img_.bins.assign(n * static_cast<std::size_t>(bins_), 0.0f);
}

Film::Pixel Film::pixel() const {
  Pixel p;
  p.bins.assign(static_cast<std::size_t>(bins_), 0.0);
  return p;
}

void Film::reset(Pixel& px) const {
  px.sum.setZero();
  px.odd.setZero();
  std::fill(px.bins.begin(), px.bins.end(), 0.0);
}

void Film::add(Pixel& px, int k, const SampledSpectrum& L, const SampledWavelengths& l,
               const std::vector<Eigen::Vector3d>& cmf_km, Counters& c) const {
  Eigen::Vector3d v;
  if (l.is_rgb()) {
    v = Eigen::Vector3d(L[0], L[1], L[2]);  // the channels; XYZ at write()
  } else {
    v.setZero();
    for (std::size_t q = 0; q < l.size(); ++q) v += L[static_cast<Eigen::Index>(q)] * l.weight(q) * cmf_km[q];
  }
  if (v.hasNaN()) {
    ++c.nan;
    return;
  }
  if (!v.allFinite()) {
    ++c.inf;
    return;
  }
  px.sum += v;
  if (k % 2 == 1) px.odd += v;
  if (bins_ > 0 && !l.is_rgb())
    for (std::size_t q = 0; q < l.size(); ++q) {
      const int b = std::clamp(static_cast<int>((l.nm(q) - lambda_min_) / bin_width_), 0, bins_ - 1);
      px.bins[static_cast<std::size_t>(b)] += L[static_cast<Eigen::Index>(q)] * l.weight(q) / bin_width_;
    }
}

void Film::write(int x, int y, const Pixel& px) {
  const bool rgb = img_.model == ColorModel::Rgb;
  const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(img_.width) + static_cast<std::size_t>(x);
  const Eigen::Vector3d mean = px.sum / spp_;
  if (spp_ >= 2) {
    const int odd_samples = spp_ / 2;  // samples 1, 3, 5, ... (integer division intended)
    const Eigen::Vector3d odd = px.odd / static_cast<double>(odd_samples);
    const Eigen::Vector3d X = rgb ? Eigen::Vector3d(N_ * odd) : odd;
    img_.xyz_odd[i] = XYZ{X[0], X[1], X[2]};
  }
  if (rgb) {
    img_.rgb[i] = mean;
    const Eigen::Vector3d X = N_ * mean;
    img_.xyz[i] = XYZ{X[0], X[1], X[2]};
  } else {
    img_.xyz[i] = XYZ{mean[0], mean[1], mean[2]};
    for (int b = 0; b < bins_; ++b)
      img_.bins[i * static_cast<std::size_t>(bins_) + static_cast<std::size_t>(b)] =
          static_cast<float>(px.bins[static_cast<std::size_t>(b)] / spp_);
  }
}

}  // namespace spectrad::render
