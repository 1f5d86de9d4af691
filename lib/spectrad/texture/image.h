#pragma once
// Images read for textures, through OpenImageIO (PNG, JPEG, TIFF, OpenEXR, Radiance HDR and
// whatever else the installed OpenImageIO reads): no decoder of the project's own.
//
// Pixels are float32 as OpenImageIO converts them (integer formats to [0, 1]), row 0 at the
// top of the image as stored, channels interleaved in the file's order with its names.
// Every texel must be finite: a NaN or infinity is an InputError naming the file, the texel
// (x, y) and the channel, never passed on to a render.
#include <string>
#include <vector>

#include "spectrad/error.h"

namespace spectrad::texture {

struct Image {
  std::string path;
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  std::vector<float> pixels;  ///< width * height * channels, row-major from the top row
  std::string format;         ///< OpenImageIO's format name ("png", "openexr", ...)
  bool float_data = false;    ///< stored as floating point (EXR, HDR, float TIFF): linear by default
  std::string color_space;    ///< the file's own claim (OpenImageIO's "oiio:ColorSpace"), may be empty

  float at(int x, int y, int c) const { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
  /// The index of the channel named `name`, or -1.
  int channel(const std::string& name) const;
};

/// Reads the first subimage's top MIP level of `path`. InputError at `where` (the scene and the
/// texture's JSON path), its message naming the file, when it is missing, not an image
/// OpenImageIO reads, empty, larger than `max_texels`, or holds a non-finite texel (then the
/// field names the channel too).
Image read_image(const std::string& path, const InputLocation& where, long max_texels = 1L << 26);

/// The checks read_image makes of an image given in memory (the Python module's arrays): not
/// empty, at most `max_texels`, as many values and channel names as its size says, every
/// value finite. InputError at `where`, naming the image's `path` (and the channel).
void check_image(const Image& im, const InputLocation& where, long max_texels = 1L << 26);

}  // namespace spectrad::texture
