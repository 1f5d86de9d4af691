#include "spectrad/texture/image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "spectrad/error.h"

namespace spectrad::texture {

int Image::channel(const std::string& name) const {
  const auto it = std::find(channel_names.begin(), channel_names.end(), name);
  return it == channel_names.end() ? -1 : static_cast<int>(it - channel_names.begin());
}

Image read_image(const std::string& path, const InputLocation& where, long max_texels) {
  auto fail = [&](const std::string& what, const std::string& sub = "") -> InputError {
    return InputError({where.source, where.line, sub.empty() ? where.field : where.field + "." + sub},
                      "'" + path + "' " + what);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fail("no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = "not an image format OpenImageIO reads";
    throw fail("cannot be read as an image: " + why);
  }
  const OIIO::ImageSpec& spec = in->spec();
  Image im;
  im.path = path;
  im.width = spec.width;
  im.height = spec.height;
  im.channels = spec.nchannels;
  im.channel_names = spec.channelnames;
  im.format = in->format_name();
  im.float_data = spec.format.is_floating_point();
  im.color_space = spec.get_string_attribute("oiio:ColorSpace");
  if (im.width <= 0 || im.height <= 0 || im.channels <= 0) throw fail("is empty");
  if (spec.depth > 1) throw fail("is a volume image; textures are 2-D");
  if (static_cast<long>(im.width) * im.height > max_texels)
    throw fail(std::to_string(im.width) + " x " + std::to_string(im.height) + " texels is more than the " +
               std::to_string(max_texels) + " a texture may have");
  im.pixels.resize(static_cast<std::size_t>(im.width) * im.height * im.channels);
  if (!in->read_image(0, 0, 0, im.channels, OIIO::TypeDesc::FLOAT, im.pixels.data()))
    throw fail("cannot be decoded: " + in->geterror());
  in->close();
  check_image(im, where, max_texels);
  return im;
}

void check_image(const Image& im, const InputLocation& where, long max_texels) {
  auto fail = [&](const std::string& what, const std::string& sub = "") -> InputError {
    return InputError({where.source, where.line, sub.empty() ? where.field : where.field + "." + sub},
                      "'" + im.path + "' " + what);
  };
  if (im.width <= 0 || im.height <= 0 || im.channels <= 0) throw fail("is empty");
  if (static_cast<long>(im.width) * im.height > max_texels)
    throw fail(std::to_string(im.width) + " x " + std::to_string(im.height) + " texels is more than the " +
               std::to_string(max_texels) + " a texture may have");
  if (im.pixels.size() != static_cast<std::size_t>(im.width) * im.height * im.channels ||
      im.channel_names.size() != static_cast<std::size_t>(im.channels))
    throw fail("has " + std::to_string(im.pixels.size()) + " values and " + std::to_string(im.channel_names.size()) +
               " channel names for " + std::to_string(im.width) + " x " + std::to_string(im.height) + " x " +
               std::to_string(im.channels));
  for (std::size_t i = 0; i < im.pixels.size(); ++i)
    if (!std::isfinite(im.pixels[i])) {
      const std::size_t texel = i / static_cast<std::size_t>(im.channels);
      const auto c = i % static_cast<std::size_t>(im.channels);
      throw fail("texel (" + std::to_string(texel % static_cast<std::size_t>(im.width)) + ", " +
                     std::to_string(texel / static_cast<std::size_t>(im.width)) + ") is not finite",
                 im.channel_names[c]);
    }
}

}  // namespace spectrad::texture
