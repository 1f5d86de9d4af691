// Textured material parameters in scene files (docs/textures.md, docs/scene-format.md): the
// JSON forms of a texture, read into texture/texture.h's objects. Every error names the scene
// and the JSON path; errors about an image name the image file too.
#include <algorithm>
#include <cmath>

#include "spectrad/color/color_space.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/scene/detail/json_values.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/texture/image.h"
#include "spectrad/texture/texture.h"

namespace spectrad::scene::json_values {

namespace {

// [a, b], both finite (and > 0 when `positive`).
texture::Vec2 pair_of(Obj& o, const std::string& key, texture::Vec2 def, bool positive) {
  if (!o.has(key)) return def;
  const json& v = o.raw(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    o.fail("must be an array of 2 numbers", key);
  texture::Vec2 p(v[0].get<double>(), v[1].get<double>());
  if (!p.allFinite()) o.fail("must be finite", key);
  if (positive && !(p.minCoeff() > 0.0)) o.fail("must be > 0", key);
  return p;
}

template <class E>
E choice(Obj& o, const std::string& key, const Vocabulary<E>& vocabulary, E def) {
  if (!o.has(key)) return def;
  const std::string text = o.str(key);
  const Entry<E>* e = vocabulary.find(text);
  if (!e) o.fail(vocabulary.refusal(text), key);
  return e->value;
}

// The image a texture's "texture" names: one given in memory (SceneOverrides::images), else the
// file relative to the scene.
texture::Image texture_image(const Context& c, Obj& o) {
  const std::string name = o.str("texture");
  const InputLocation where{c.source, 0, o.at("texture")};
  if (c.images != nullptr) {
    const auto it = c.images->find(name);
    if (it != c.images->end()) {
      texture::check_image(it->second, where);
      return it->second;
    }
  }
  return texture::read_image(scene_file(c, name), where);
}

texture::Sampling sampling(Obj& o) {
  texture::Sampling s;
  s.wrap = choice(o, "wrap", texture::wrap_names(), texture::Wrap::Repeat);
  s.filter = choice(o, "filter", texture::filter_names(), texture::Filter::Bilinear);
  s.scale = pair_of(o, "uv_scale", texture::Vec2::Ones(), false);
  s.offset = pair_of(o, "uv_offset", texture::Vec2::Zero(), false);
  if (s.scale.cwiseAbs().maxCoeff() > 1e6) o.fail("must be within [-1e6, 1e6]", "uv_scale");
  if (s.offset.cwiseAbs().maxCoeff() > 1e6) o.fail("must be within [-1e6, 1e6]", "uv_offset");
  return s;
}

}  // namespace

bool is_texture(const json& v) {
  return v.is_object() &&
         (v.contains("texture") || v.contains("checkerboard") || v.contains("uv_grid") || v.contains("chart"));
}

namespace {
// The built-in chart {"chart": "colorchecker", "as": "spectral" | "srgb8"}: 6 x 4 texels, one per
// patch, row by row from the top left (N. Ohta 1997's 24 spectra, spectra/), nearest-filtered
// unless the texture says otherwise. "spectral": a spectral image of the measured spectra at
// their own 5 nm samples; "srgb8": what an artist would paint from them, each patch's RGB-model
// colour in linear Rec. 709 under D65 (the reflectance's sRGB), sRGB-encoded and rounded to 8
// bits, read back as an 8-bit sRGB texture.
texture::TexturePtr chart_texture(const Context& c, Obj& o, const std::string& path) {
  const std::string name = o.str("chart");
  if (name != "colorchecker") o.fail("'" + name + "' is not a built-in chart (colorchecker)", "chart");
  const std::string as = o.str("as", "spectral");
  if (as != "spectral" && as != "srgb8") o.fail("must be \"spectral\" or \"srgb8\"", "as");
  texture::Sampling s = sampling(o);
  if (!o.has("filter")) s.filter = texture::Filter::Nearest;
  const std::vector<Spectrum>& patches = colorchecker_spectra();
  texture::Image im;
  im.width = 6;
  im.height = 4;
  const InputLocation where{c.source, 0, path};
  if (as == "spectral") {
    im.path = "<colorchecker spectra>";
    im.float_data = true;
    for (int nm = 380; nm <= 780; nm += 5) im.channel_names.push_back("T." + std::to_string(nm) + "nm");
    im.channels = static_cast<int>(im.channel_names.size());
    for (const Spectrum& p : patches)
      for (int nm = 380; nm <= 780; nm += 5) im.pixels.push_back(static_cast<float>(p(nm)));
    return texture::make_spectral_image(im, s, c.space, texture::SpectralRgb::Spectra, where);
  }
  im.path = "<colorchecker srgb8>";
  im.channels = 3;
  im.channel_names = {"R", "G", "B"};
  for (const Spectrum& p : patches) {
    const Eigen::Vector3d rgb = rgb_model_reflectance(p, RgbSpace::LinRec709, c.observer);
    for (int k = 0; k < 3; ++k)
      im.pixels.push_back(static_cast<float>(std::round(255.0 * srgb_encode(std::clamp(rgb[k], 0.0, 1.0))) / 255.0));
  }
  texture::RgbImageOptions opt;
  opt.sampling = s;
  opt.space = "srgb";
  return texture::make_rgb_image(im, opt, c.space, where);
}
}  // namespace

texture::TexturePtr colour_texture(const Context& c, const json& v, const std::string& path) {
  Obj o(v, path, c.source);
  int forms = 0;
  for (const char* k : {"texture", "checkerboard", "uv_grid", "chart"}) forms += o.has(k) ? 1 : 0;
  if (forms != 1) o.fail("needs exactly one of texture, checkerboard, uv_grid, chart");
  texture::TexturePtr t;
  if (o.has("chart")) {
    t = chart_texture(c, o, path);
  } else if (o.has("checkerboard")) {
    const json& pair = o.raw("checkerboard");
    if (!pair.is_array() || pair.size() != 2) o.fail("must be an array of two reflectances", "checkerboard");
    const ParamPair a = reflectance_param(c, pair[0], o.at("checkerboard") + "[0]");
    const ParamPair b = reflectance_param(c, pair[1], o.at("checkerboard") + "[1]");
    const texture::Vec2 checks = pair_of(o, "checks", texture::Vec2(8, 8), true);
    t = texture::make_checkerboard(a.in(false), a.rgb, b.in(false), b.rgb, checks,
                                   "checkerboard of " + a.description + " and " + b.description);
  } else {
    const texture::Sampling s = sampling(o);
    const InputLocation where{c.source, 0, path};
    if (o.has("uv_grid")) {
      const int cells = o.integer("uv_grid", 8, 1, 64);
      t = texture::make_rgb_image(texture::uv_grid_image(32 * cells, cells), {"lin_rec709", s}, c.space, where);
    } else {
      const texture::Image im = texture_image(c, o);
      if (texture::spectral_channels(im).size() >= 2) {
        const texture::SpectralRgb rgb = choice(o, "rgb", texture::spectral_rgb_names(), texture::SpectralRgb::Spectra);
        t = texture::make_spectral_image(im, s, c.space, rgb, where);
      } else {
        texture::RgbImageOptions opt;
        opt.sampling = s;
        opt.space = o.str("space", "");
        opt.out_of_range = choice(o, "out_of_range", texture::out_of_range_names(), texture::OutOfRange::Clamp);
        t = texture::make_rgb_image(im, opt, c.space, where);
      }
    }
  }
  o.done();
  return t;
}

texture::ScalarTexturePtr number_texture(const Context& c, const json& v, const std::string& path, double min,
                                         double max, bool min_exclusive) {
  Obj o(v, path, c.source);
  const texture::Image im = texture_image(c, o);
  const std::string& file = im.path;
  int channel = 0;
  if (o.has("channel")) {
    const json& ch = o.raw("channel");
    if (ch.is_string()) {
      channel = im.channel(ch.get<std::string>());
      if (channel < 0) o.fail("'" + file + "' has no channel '" + ch.get<std::string>() + "'", "channel");
    } else {
      channel = o.integer("channel", 0, 0, im.channels - 1);
    }
  }
  const texture::Vec2 range = pair_of(o, "range", texture::Vec2(0, 1), false);
  // Numbers are data, used as stored unless the file says it was sRGB-encoded.
  const std::string encoding = o.str("encoding", "linear");
  if (encoding != "linear" && encoding != "srgb") o.fail("must be \"linear\" or \"srgb\"", "encoding");
  const bool srgb = encoding == "srgb";
  texture::Sampling s = sampling(o);
  if (s.wrap == texture::Wrap::Black)
    o.fail("a number texture cannot wrap to black (0 may be outside its range)", "wrap");
  o.done();
  std::vector<float> values(static_cast<std::size_t>(im.width) * im.height);
  for (std::size_t i = 0; i < values.size(); ++i) {
    double t = im.pixels[i * static_cast<std::size_t>(im.channels) + static_cast<std::size_t>(channel)];
    if (srgb) t = srgb_decode(t);
    values[i] = static_cast<float>(range.x() + (range.y() - range.x()) * t);
  }
  auto tex = std::make_shared<texture::ScalarTexture>(std::move(values), im.width, im.height, s,
                                                      file + " channel " + std::to_string(channel));
  const double lo = tex->min_value(), hi = tex->max_value();
  if (lo < min || (min_exclusive && lo <= min) || hi > max)
    throw InputError({c.source, 0, path}, "'" + file + "' gives values in [" + std::to_string(lo) + ", " +
                                              std::to_string(hi) + "], outside the parameter's range " +
                                              (min_exclusive ? "(" : "[") + std::to_string(min) + ", " +
                                              std::to_string(max) + "] (map the texels with \"range\")");
  return tex;
}

texture::TexturePtr emission_texture(const Context& c, const json& v, const std::string& path, ParamPair& mean,
                                     bool environment) {
  Obj o(v, path, c.source);
  if (!o.has("texture"))
    o.fail("an emission texture is an image file: {\"texture\": FILE, ...} (no checkerboard or uv_grid)");
  texture::Sampling s = sampling(o);
  if (environment) s.wrap_v = texture::Wrap::Clamp;  // v runs from pole to pole: no wrapping there
  const double scale = o.has("scale") ? o.positive("scale") : 1.0;
  const texture::Image im = texture_image(c, o);
  const std::string& file = im.path;
  const InputLocation where{c.source, 0, path};
  texture::TexturePtr t;
  if (texture::spectral_channels(im, "S0").size() >= 2) {
    t = texture::make_spectral_emission_image(im, s, c.space, c.observer, scale, where);
  } else {
    if (texture::spectral_channels(im, "T").size() >= 2)
      o.fail("'" + file + "' holds reflectances (T.<wavelength>nm); an emission image has S0.<wavelength>nm channels",
             "texture");
    texture::RgbImageOptions opt;
    opt.sampling = s;
    opt.space = o.str("space", "");
    opt.out_of_range = choice(o, "out_of_range", texture::out_of_range_names(), texture::OutOfRange::Clamp);
    t = texture::make_rgb_emission_image(im, opt, c.space, c.observer, scale, where);
  }
  o.done();
  const auto m = t->average();
  if (!m || !(t->max_value() > 0.0)) o.fail("'" + file + "' emits nothing (every texel is black)", "texture");
  mean.spectral = m->first;
  mean.rgb = m->second;
  mean.description = "texture " + t->description();
  return t;
}

}  // namespace spectrad::scene::json_values
