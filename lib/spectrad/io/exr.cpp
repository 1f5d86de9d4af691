#include "spectrad/io/exr.h"

#include <ImfChannelList.h>
#include <ImfChromaticitiesAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

#include <cmath>
#include <filesystem>

#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"

namespace spectrad::io {

void write_exr(const std::string& path, const ExrImage& im, bool overwrite) {
  if (im.width <= 0 || im.height <= 0 || im.width > 65536 || im.height > 65536)
    throw InputError({path, 0, "size"}, "image size must be in [1, 65536] per side");
  if (im.channels.empty() && im.uint_channels.empty()) throw InputError({path, 0, "channels"}, "no channels");
  const std::size_t n = static_cast<std::size_t>(im.width) * im.height;
  for (const auto& [name, data] : im.uint_channels) {
    if (im.channels.count(name)) throw InputError({path, 0, name}, "channel given both as float and as uint");
    if (data.size() != n)
      throw InputError({path, 0, name},
                       "channel has " + std::to_string(data.size()) + " values for " + std::to_string(n) + " pixels");
  }
  for (const auto& [name, data] : im.channels) {
    if (data.size() != n)
      throw InputError({path, 0, name},
                       "channel has " + std::to_string(data.size()) + " values for " + std::to_string(n) + " pixels");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(data[i]))
        throw InputError({path, 0, name}, "non-finite value at pixel (" + std::to_string(i % im.width) + ", " +
                                              std::to_string(i / im.width) + ")");
  }
  write_path_atomically(
      path,
      [&](const std::string& tmp) {
        try {
          Imf::Header header(im.width, im.height);
          for (const auto& [k, v] : im.attributes) header.insert(k, Imf::StringAttribute(v));
          if (im.chromaticities) {
            const auto& c = *im.chromaticities;
            Imf::addChromaticities(header, Imf::Chromaticities(Imath::V2f(c[0], c[1]), Imath::V2f(c[2], c[3]),
                                                               Imath::V2f(c[4], c[5]), Imath::V2f(c[6], c[7])));
          }
          Imf::FrameBuffer fb;
          for (const auto& [c, data] : im.channels) {
            header.channels().insert(c, Imf::Channel(Imf::FLOAT));
            fb.insert(c, Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(data.data())),
                                    sizeof(float), sizeof(float) * static_cast<std::size_t>(im.width)));
          }
          for (const auto& [c, data] : im.uint_channels) {
            header.channels().insert(c, Imf::Channel(Imf::UINT));
            fb.insert(c, Imf::Slice(Imf::UINT, const_cast<char*>(reinterpret_cast<const char*>(data.data())),
                                    sizeof(std::uint32_t), sizeof(std::uint32_t) * static_cast<std::size_t>(im.width)));
          }
          Imf::OutputFile file(tmp.c_str(), header);
          file.setFrameBuffer(fb);
          file.writePixels(im.height);
        } catch (const std::exception& e) {
          throw Error(std::string("OpenEXR: ") + e.what());
        }
      },
      overwrite, ".exr");
}

ExrImage read_exr(const std::string& path, long max_pixels, bool pixels) {
  ExrImage im;
  read_exr_into(path, im, max_pixels, pixels);
  return im;
}

void read_exr_into(const std::string& path, ExrImage& im, long max_pixels, bool pixels) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({path, 0, ""}, "no such file");
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    // Keep the storage of the channels this file has too; drop the others.
    std::map<std::string, std::vector<float>> floats;
    std::map<std::string, std::vector<std::uint32_t>> uints;
    for (auto it = file.header().channels().begin(); pixels && it != file.header().channels().end(); ++it) {
      const bool uint = it.channel().type == Imf::UINT;
      if (uint && im.uint_channels.count(it.name())) uints[it.name()] = std::move(im.uint_channels[it.name()]);
      if (!uint && im.channels.count(it.name())) floats[it.name()] = std::move(im.channels[it.name()]);
    }
    im.channels = std::move(floats);
    im.uint_channels = std::move(uints);
    im.attributes.clear();
    im.chromaticities.reset();
    im.width = dw.max.x - dw.min.x + 1;
    im.height = dw.max.y - dw.min.y + 1;
    if (im.width <= 0 || im.height <= 0 || static_cast<long>(im.width) * im.height > max_pixels)
      throw InputError({path, 0, "dataWindow"}, "image of " + std::to_string(im.width) + " x " +
                                                    std::to_string(im.height) + " pixels exceeds the limit of " +
                                                    std::to_string(max_pixels));
    const std::size_t n = static_cast<std::size_t>(im.width) * im.height;
    Imf::FrameBuffer fb;
    const std::ptrdiff_t origin =
        static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * im.width;
    for (auto it = file.header().channels().begin(); pixels && it != file.header().channels().end(); ++it) {
      if (it.channel().type == Imf::UINT) {
        auto& u = im.uint_channels[it.name()];
        u.resize(n);  // every value is read
        char* base = reinterpret_cast<char*>(u.data()) - origin * static_cast<std::ptrdiff_t>(sizeof(std::uint32_t));
        fb.insert(it.name(), Imf::Slice(Imf::UINT, base, sizeof(std::uint32_t),
                                        sizeof(std::uint32_t) * static_cast<std::size_t>(im.width)));
        continue;
      }
      auto& v = im.channels[it.name()];
      v.resize(n);
      char* base = reinterpret_cast<char*>(v.data()) - origin * static_cast<std::ptrdiff_t>(sizeof(float));
      fb.insert(it.name(),
                Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(im.width)));
    }
    if (pixels) {
      file.setFrameBuffer(fb);
      file.readPixels(dw.min.y, dw.max.y);
    }
    for (auto it = file.header().begin(); it != file.header().end(); ++it)
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        im.attributes[it.name()] = s->value();
    if (Imf::hasChromaticities(file.header())) {
      const Imf::Chromaticities& c = Imf::chromaticities(file.header());
      im.chromaticities =
          std::array<float, 8>{c.red.x, c.red.y, c.green.x, c.green.y, c.blue.x, c.blue.y, c.white.x, c.white.y};
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError({path, 0, ""}, std::string("not a readable OpenEXR file: ") + e.what());
  }
}

}  // namespace spectrad::io
