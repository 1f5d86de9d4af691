#pragma once
// Small text-parsing helpers shared by the readers (CGATS, CSV spectra, numeric CSV).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace spectrad::text {

/// Calls `fn(line_number, line)` for each line of `text` (1-based; '\r' stripped).
/// Throws InputError naming `source` and the line if a line holds a NUL byte.
void for_each_line(std::string_view text, const std::string& source,
                   const std::function<void(int, std::string_view)>& fn);

/// Leading and trailing whitespace removed.
std::string trim(std::string_view s);

/// Comma-separated cells, each trimmed (no quoting: spectral tables do not need it).
std::vector<std::string> split_cells(std::string_view line);

}  // namespace spectrad::text

namespace spectrad {

/// Reads a whole text file, refusing files larger than `max_bytes` (InputError).
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = 64u << 20);

/// A number for a message: printf's %.6g ("550", "0.005", "1.2e+07").
std::string short_number(double v);

/// Parses a finite double from the whole of `token`; std::nullopt when it is not a
/// number or is NaN/infinite.
std::optional<double> parse_finite_double(std::string_view token);

}  // namespace spectrad
