#pragma once
// 8-bit sRGB PNG output through libpng, written atomically (temporary file + rename).
#include <cstdint>
#include <string>
#include <vector>

namespace spectrad::io {

/// `rgb`: width * height * 3 bytes, row-major from the top left, already display-encoded.
/// The file carries an sRGB chunk (rendering intent perceptual). InputError for
/// inconsistent sizes or an unwritable folder; Error if libpng fails.
void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
               bool overwrite = true);

/// Reads an 8-bit RGB PNG back (tests); InputError if it is not one.
std::vector<std::uint8_t> read_png(const std::string& path, int& width, int& height);

}  // namespace spectrad::io
