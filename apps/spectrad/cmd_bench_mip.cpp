// spectrad bench --only textures, its MIP part: spectrad's trilinear pyramid
// (texture/texture.h) against OpenImageIO's TextureSystem (the peer, installed here) on the
// same image and the same lookups in one run. Quality: each lookup's footprint is a square of
// w x w texels (w log-uniform in [2, 128]) and its truth the exact box filter over that square
// (the summed-area table of the piecewise-constant image, interpolated bilinearly: exact for
// fractional edges); the image is a texel checker of amplitude 0.4 over a smooth gradient, so
// a filter that aliases is off by up to 0.4 and one that blurs by the gradient's change.
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "cmd_bench.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/texture/texture.h"

namespace spectrad::cli {

namespace {

struct Lookup {
  double u, v, w;  // texture coordinates (v up) and the footprint's width in texels
};

// The exact mean of channel c over the square of side w (texels) centred at (x, y) in texel
// coordinates from the top left, from the summed-area table `sat` ((n + 1)^2 per channel).
double box_mean(const std::vector<double>& sat, int n, int c, double x, double y, double w) {
  auto S = [&](double a, double b) {  // the integral over [0, a] x [0, b]: bilinear in the table
    const double fa = std::floor(a), fb = std::floor(b);
    const auto i = static_cast<std::size_t>(fa), j = static_cast<std::size_t>(fb);
    const std::size_t i1 = std::min<std::size_t>(i + 1, static_cast<std::size_t>(n)),
                      j1 = std::min<std::size_t>(j + 1, static_cast<std::size_t>(n));
    const auto at = [&](std::size_t ii, std::size_t jj) {
      return sat[(jj * static_cast<std::size_t>(n + 1) + ii) * 3 + static_cast<std::size_t>(c)];
    };
    const double ta = a - fa, tb = b - fb;
    return (1 - ta) * (1 - tb) * at(i, j) + ta * (1 - tb) * at(i1, j) + (1 - ta) * tb * at(i, j1) +
           ta * tb * at(i1, j1);
  };
  const double x0 = x - w / 2, x1 = x + w / 2, y0 = y - w / 2, y1 = y + w / 2;
  return (S(x1, y1) - S(x0, y1) - S(x1, y0) + S(x0, y0)) / (w * w);
}

}  // namespace

Json mip_bench(bool quick) {
  const int n = quick ? 256 : 1024;
  const std::size_t texels = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  texture::Image im;
  im.path = "<bench mip image>";
  im.width = im.height = n;
  im.channels = 3;
  im.channel_names = {"R", "G", "B"};
  im.float_data = true;
  im.pixels.resize(texels * 3);
  std::vector<double> sat(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 1) * 3, 0.0);
  auto cell = [&](int x, int y, int c) -> double& {
    return sat[(static_cast<std::size_t>(y) * static_cast<std::size_t>(n + 1) + static_cast<std::size_t>(x)) * 3 +
               static_cast<std::size_t>(c)];
  };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = 0.5 + 0.4 * ((x + y) % 2 == 0 ? 1 : -1) +
                         0.1 * std::sin(2 * constants::kPi * (x + 0.5) / n + 2 * constants::kPi * (y + 0.5) / n + c);
        const auto f = static_cast<float>(v);
        im.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x)) * 3 +
                  static_cast<std::size_t>(c)] = f;
        cell(x + 1, y + 1, c) = static_cast<double>(f) + cell(x, y + 1, c) + cell(x + 1, y, c) - cell(x, y, c);
      }
  // The lookups: footprints inside the image (no wrap mode enters).
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Lookup> look(quick ? 4000 : 20000);
  for (Lookup& l : look) {
    l.w = std::exp2(1.0 + 6.0 * uni(rng));
    const double x = l.w / 2 + uni(rng) * (n - l.w), y = l.w / 2 + uni(rng) * (n - l.w);
    l.u = x / n;
    l.v = 1.0 - y / n;
  }
  // The same image for OpenImageIO, a temporary float EXR (its TextureSystem makes the MIP
  // levels in memory: automip).
  const std::string path =
      (std::filesystem::temp_directory_path() / ("spectrad-bench-mip-" + std::to_string(::getpid()) + ".exr")).string();
  {
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->open(path, OIIO::ImageSpec(n, n, 3, OIIO::TypeDesc::FLOAT)) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, im.pixels.data()) || !out->close())
      throw Error("bench: cannot write " + path + " for OpenImageIO's TextureSystem");
  }
  struct Remove {
    std::string p;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  } remove{path};
  // The process's shared TextureSystem, never destroyed here: OpenImageIO 2.4's
  // TextureSystem::destroy deletes its implementation through a pointer of another type
  // (AddressSanitizer: new-delete-type-mismatch, inside libOpenImageIO), and the shared one is
  // OpenImageIO's to keep until exit.
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(true);
  ts->attribute("automip", 1);
  const OIIO::ustring name(path);

  texture::RgbImageOptions opt;
  opt.space = "lin_rec709";
  opt.sampling.filter = texture::Filter::Trilinear;
  opt.sampling.wrap = texture::Wrap::Clamp;
  const auto t0 = std::chrono::steady_clock::now();
  const auto ours = texture::make_rgb_image(im, opt, RgbSpace::LinRec709, {"bench", 0, "texture"});
  const double ours_load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SampledWavelengths wl;
  for (int j = 0; j < 4; ++j) wl.add(400.0 + 75.0 * j, 1.0);

  using LookupFn = std::function<Eigen::Vector3d(const Lookup&)>;
  auto oiio = [&](OIIO::TextureOpt::MipMode mode, OIIO::TextureOpt::InterpMode interp) -> LookupFn {
    return [=, &name](const Lookup& l) {
      OIIO::TextureOpt o;
      o.mipmode = mode;
      o.interpmode = interp;
      o.swrap = o.twrap = OIIO::TextureOpt::WrapClamp;
      float r[3] = {0, 0, 0};
      const auto d = static_cast<float>(l.w / n);
      // OpenImageIO's t runs down the image (t = 1 - v).
      ts->texture(name, o, static_cast<float>(l.u), static_cast<float>(1.0 - l.v), d, 0.0f, 0.0f, d, 3, r);
      return Eigen::Vector3d(r[0], r[1], r[2]);
    };
  };
  const std::vector<std::pair<std::string, LookupFn>> filters{
      {"spectrad trilinear",
       [&](const Lookup& l) {
         return ours->rgb({l.u, l.v}, l.w / n);
       }},
      {"spectrad bilinear (no MIP)",
       [&](const Lookup& l) {
         return ours->rgb({l.u, l.v}, 0.0);
       }},
      {"oiio trilinear", oiio(OIIO::TextureOpt::MipModeTrilinear, OIIO::TextureOpt::InterpBilinear)},
      {"oiio default (anisotropic, smart bicubic)",
       oiio(OIIO::TextureOpt::MipModeDefault, OIIO::TextureOpt::InterpSmartBicubic)},
  };
  Json rows = Json::array();
  for (const auto& entry : filters) {
    const std::string& label = entry.first;
    const LookupFn& f = entry.second;  // a named reference: lambdas cannot capture structured bindings (clang)
    double sq = 0.0, worst = 0.0;
    for (const Lookup& l : look) {
      const Eigen::Vector3d got = f(l);
      for (int c = 0; c < 3; ++c) {
        const double e = got[c] - box_mean(sat, n, c, l.u * n, (1.0 - l.v) * n, l.w);
        sq += e * e;
        worst = std::max(worst, std::abs(e));
      }
    }
    std::size_t k = 0;
    const double per_s = per_second([&] {
      g_sink = g_sink + f(look[k]).x();
      k = k + 1 == look.size() ? 0 : k + 1;
    });
    rows.push_back(Json{{"name", label},
                        {"lookups_per_s", per_s},
                        {"rms_error", std::sqrt(sq / (3.0 * static_cast<double>(look.size())))},
                        {"max_error", worst}});
  }
  std::size_t k = 0;
  const double spectral_per_s = per_second([&] {
    const Lookup& l = look[k];
    g_sink = g_sink + ours->spectral({l.u, l.v}, l.w / n).at(wl)[0];
    k = k + 1 == look.size() ? 0 : k + 1;
  });
  ts->invalidate(name);  // the temporary file goes away below; forget it
  return Json{{"image", Json{{"size", n}, {"texels", texels}}},
              {"lookups", look.size()},
              {"spectrad_load_s", ours_load},
              {"filters", rows},
              {"spectrad_trilinear_spectral_4wl_per_s", spectral_per_s}};
}

}  // namespace spectrad::cli
