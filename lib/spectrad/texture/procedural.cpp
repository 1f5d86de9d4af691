// The procedural textures (texture/texture.h): the checkerboard of two parameters and the UV
// test grid's image.
#include <cmath>
#include <string>
#include <utility>

#include "spectrad/texture/texture.h"

namespace spectrad::texture {

// ---- checkerboard and the UV grid -----------------------------------------------------------

namespace {
class Checkerboard final : public Texture {
 public:
  Checkerboard(Param as, const Eigen::Vector3d& ar, Param bs, const Eigen::Vector3d& br, const Vec2& checks,
               std::string d)
      : as_(std::move(as)), bs_(std::move(bs)), ar_(ar), br_(br), checks_(checks), d_(std::move(d)) {
    max_ = std::max({as_.max(), bs_.max(), ar_.maxCoeff(), br_.maxCoeff()});
  }
  bool first(const Vec2& uv) const {
    const auto i = static_cast<long>(std::floor(uv.x() * checks_.x()));
    const auto j = static_cast<long>(std::floor(uv.y() * checks_.y()));
    return ((i + j) % 2 + 2) % 2 == 0;
  }
  // Point-sampled at any width (an edge is sharp: the camera's pixel samples antialias it).
  Param spectral(const Vec2& uv, double /*width*/) const override { return first(uv) ? as_ : bs_; }
  Eigen::Vector3d rgb(const Vec2& uv, double /*width*/) const override { return first(uv) ? ar_ : br_; }
  std::string description() const override { return d_; }
  double max_value() const override { return max_; }

 private:
  Param as_, bs_;
  Eigen::Vector3d ar_, br_;
  Vec2 checks_;
  std::string d_;
  double max_ = 0;
};
}  // namespace

std::shared_ptr<const Texture> make_checkerboard(Param a_spectral, const Eigen::Vector3d& a_rgb, Param b_spectral,
                                                 const Eigen::Vector3d& b_rgb, const Vec2& checks,
                                                 std::string description) {
  return std::make_shared<Checkerboard>(std::move(a_spectral), a_rgb, std::move(b_spectral), b_rgb, checks,
                                        std::move(description));
}

Image uv_grid_image(int size, int cells) {
  Image im;
  im.path = "<uv grid>";
  im.width = im.height = size;
  im.channels = 3;
  im.channel_names = {"R", "G", "B"};
  im.format = "builtin";
  im.float_data = true;
  im.pixels.resize(static_cast<std::size_t>(size) * size * 3);
  const int cell = size / cells;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float* p = &im.pixels[(static_cast<std::size_t>(y) * size + x) * 3];
      const int i = x / cell, j = (size - 1 - y) / cell;  // j counts cells from v = 0 (the bottom)
      const bool line = x % cell == 0 || (size - 1 - y) % cell == 0;
      p[0] = line ? 0.9f : static_cast<float>((i + 0.5) / cells);
      p[1] = line ? 0.9f : static_cast<float>((j + 0.5) / cells);
      p[2] = line ? 0.9f : 0.1f;
    }
  return im;
}

}  // namespace spectrad::texture
