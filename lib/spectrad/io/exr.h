#pragma once
// OpenEXR images with named float channels and string attributes (the renderer's output:
// layers such as spectral.R/G/B, rgb.R/G/B, deltaE2000, XYZ.X/Y/Z; attributes recording the
// observer, wavelength sampling, working space...). Written to a temporary file in the
// target folder and renamed when complete; read back for tests and tools.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spectrad::io {

struct ExrImage {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;  ///< row-major, width * height each
  /// 32-bit unsigned integer channels (OpenEXR's UINT: counts, and the words of exact doubles
  /// in spectrad's part files, api/part_file.h), row-major like `channels`.
  std::map<std::string, std::vector<std::uint32_t>> uint_channels;
  std::map<std::string, std::string> attributes;
  /// The standard `chromaticities` attribute (OpenEXR's Imf::Chromaticities): CIE 1931 xy
  /// of the red, green and blue primaries and the white, in that order (rx, ry, gx, gy,
  /// bx, by, wx, wy). Absent: RGB channels are Rec. 709 / D65 by the OpenEXR convention.
  std::optional<std::array<float, 8>> chromaticities;
};

/// Throws InputError for inconsistent sizes, non-finite pixels (named by channel and
/// pixel) or an unwritable folder; Error if OpenEXR fails.
void write_exr(const std::string& path, const ExrImage& image, bool overwrite = true);

/// Reads every UINT channel into uint_channels, every other as float, and every string
/// attribute; images larger than
/// `max_pixels` are refused before allocating (InputError).
/// `pixels` false: the size and attributes only (no channel is read).
ExrImage read_exr(const std::string& path, long max_pixels = 64L * 1024 * 1024, bool pixels = true);
/// The same into `im`, reusing its channels' storage where names and sizes repeat (many files
/// of one layout read in turn: the pages are not allocated, faulted and zeroed again).
void read_exr_into(const std::string& path, ExrImage& im, long max_pixels = 64L * 1024 * 1024, bool pixels = true);

}  // namespace spectrad::io
