#pragma once
// CIE tables embedded at build time (cmake/embed_tables.cmake) from Debian's
// colord-data package, verbatim. Parse them with parse_cgats().
#include <span>
#include <string_view>

namespace spectrad::embedded {

struct Table {
  const char* name;    ///< e.g. "illuminant/CIE-A", "cmf/CIE1931-2deg-XYZ"
  const char* origin;  ///< the file it was read from at build time
  const char* text;    ///< the CGATS text
};

std::span<const Table> tables();

/// The embedded table `name`; throws spectrad::Error if the build did not embed it.
const Table& table(std::string_view name);

}  // namespace spectrad::embedded
