#include "spectrad/render/film.h"

#include <algorithm>

namespace spectrad::render {

Eigen::Matrix3d matrix_of(const std::array<float, 9>& f) {
  Eigen::Matrix3d m;
  for (std::size_t k = 0; k < 9; ++k)
    m(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3)) = static_cast<double>(f[k]);
  return m;
}

std::array<float, 9> floats_of(const Eigen::Matrix3d& m) {
  std::array<float, 9> f{};
  for (std::size_t k = 0; k < 9; ++k)
    f[k] = static_cast<float>(m(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3)));
  return f;
}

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
      bins_(o.model == ColorModel::Rgb ? 0 : o.spectral_bins),
      lambda_min_(o.lambda_min),
      bin_width_(bins_ > 0 ? (o.lambda_max - o.lambda_min) / bins_ : 1.0) {
  img_.width = width;
  img_.height = height;
  img_.model = o.model;
  img_.spp = o.spp;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  img_.xyz.assign(n, XYZ{});
  img_.xyz_cov.assign(n, std::array<float, 6>{});
  img_.spp_map.assign(n, 0);
  img_.replicate_map.assign(n, 0);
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
  px.taken = 0;
  px.rep_sum.setZero();
  px.rep_taken = 0;
  px.rep_m2.setZero();
  px.closed = 0;
  px.replicates = 0;
  std::fill(px.bins.begin(), px.bins.end(), 0.0);
}

Eigen::Vector3d Film::add(Pixel& px, const SampledSpectrum& L, const SampledWavelengths& l,
                          const std::vector<Eigen::Vector3d>& cmf_km, Counters& c, const Eigen::Vector3d& exact) const {
  ++px.taken;
  ++px.rep_taken;
  Eigen::Vector3d v;
  if (l.is_rgb()) {
    v = Eigen::Vector3d(L[0], L[1], L[2]);  // the channels; XYZ at write()
  } else {
    v = exact;
    for (std::size_t q = 0; q < l.size(); ++q) v += L[static_cast<Eigen::Index>(q)] * l.weight(q) * cmf_km[q];
  }
  if (v.hasNaN()) {
    ++c.nan;
    return Eigen::Vector3d::Zero();
  }
  if (!v.allFinite()) {
    ++c.inf;
    return Eigen::Vector3d::Zero();
  }
  px.rep_sum += v;
  if (bins_ > 0 && !l.is_rgb())
    for (std::size_t q = 0; q < l.size(); ++q) {
      const int b = std::clamp(static_cast<int>((l.nm(q) - lambda_min_) / bin_width_), 0, bins_ - 1);
      px.bins[static_cast<std::size_t>(b)] += L[static_cast<Eigen::Index>(q)] * l.weight(q) / bin_width_;
    }
  return v;
}

Eigen::Vector3d Film::end_replicate(Pixel& px) const {
  if (px.rep_taken == 0) return Eigen::Vector3d::Zero();
  // The pixel's sum is the sum of its replicates' (so pooled shards, each holding a share of
  // every replicate, close the same way: render/shard.h).
  Eigen::Vector3d m = px.rep_sum / px.rep_taken;
  if (px.closed > 0) {  // the pairwise update (header comment)
    const Eigen::Vector3d d = m - px.sum / px.closed;
    const double w = px.rep_taken * (px.closed / static_cast<double>(px.closed + px.rep_taken));
    px.rep_m2.noalias() += w * d * d.transpose();
  }
  px.sum += px.rep_sum;
  px.closed += px.rep_taken;
  ++px.replicates;
  px.rep_sum.setZero();
  px.rep_taken = 0;
  return m;
}

std::pair<Eigen::Vector3d, int> Film::take_open(Pixel& px) const {
  std::pair<Eigen::Vector3d, int> r{px.rep_sum, px.rep_taken};
  px.rep_sum.setZero();
  px.rep_taken = 0;
  return r;
}

void Film::open(Pixel& px, const Eigen::Vector3d& sum, int taken) const {
  px.rep_sum = sum;
  px.rep_taken = taken;
  px.taken += taken;
}

void Film::write(int x, int y, Pixel px) {
  end_replicate(px);
  const bool rgb = img_.model == ColorModel::Rgb;
  const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(img_.width) + static_cast<std::size_t>(x);
  img_.spp_map[i] = px.taken;
  img_.replicate_map[i] = px.replicates;
  if (px.taken == 0) return;
  const double n = px.taken;
  const Eigen::Vector3d mean = px.sum / n;
  std::array<float, 6> cv{};
  if (px.replicates >= 2) {
    // The replicate estimator (header comment); for the RGB model in XYZ through N (N C N^T).
    Eigen::Matrix3d C = px.rep_m2 / ((px.replicates - 1.0) * n);
    if (rgb) C = N_ * C * N_.transpose();
    cv = {static_cast<float>(C(0, 0)), static_cast<float>(C(0, 1)), static_cast<float>(C(0, 2)),
          static_cast<float>(C(1, 1)), static_cast<float>(C(1, 2)), static_cast<float>(C(2, 2))};
  }
  img_.xyz_cov[i] = cv;
  if (rgb) {
    img_.rgb[i] = mean;
    const Eigen::Vector3d X = N_ * mean;
    img_.xyz[i] = XYZ{X[0], X[1], X[2]};
  } else {
    img_.xyz[i] = XYZ{mean[0], mean[1], mean[2]};
    for (int b = 0; b < bins_; ++b)
      img_.bins[i * static_cast<std::size_t>(bins_) + static_cast<std::size_t>(b)] =
          static_cast<float>(px.bins[static_cast<std::size_t>(b)] / n);
  }
}

}  // namespace spectrad::render
