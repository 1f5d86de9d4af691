#pragma once
// Reader for CGATS.17 / IT8.7 text files (ANSI CGATS.17-2009), as used by Argyll and
// colord for spectral data: a file-type line, KEYWORD value lines, a field list between
// BEGIN_DATA_FORMAT and END_DATA_FORMAT, and data sets between BEGIN_DATA and END_DATA.
// Spectral fields are named SPEC_<nm> (e.g. SPEC_380); their wavelengths must increase.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct CgatsTable {
  std::string source;                                         ///< file path or pseudo-name, used in error messages
  std::string file_type;                                      ///< first token of the file, e.g. "CMF", "SPECT", "CTI3"
  std::vector<std::pair<std::string, std::string>> keywords;  ///< in file order, unquoted
  std::vector<std::string> fields;
  std::vector<int> field_lines;                ///< line of each field name (1-based)
  std::vector<std::vector<std::string>> rows;  ///< one per data set, fields.size() each
  std::vector<int> row_lines;                  ///< line where each set starts (1-based)

  std::optional<std::string> keyword(std::string_view name) const;
};

/// Parses CGATS text; throws InputError naming `source`, the line and the field/keyword.
CgatsTable parse_cgats(std::string_view text, const std::string& source);

/// Reads and parses a file (InputError if it cannot be read; files over 64 MiB are refused).
CgatsTable read_cgats_file(const std::filesystem::path& path);

/// One tabulated spectrum per data set, with wavelengths from the SPEC_<nm> fields
/// (cross-checked against SPECTRAL_START_NM / SPECTRAL_END_NM / SPECTRAL_BANDS when the
/// file has them). Names come from SAMPLE_ID or SAMPLE_NAME when present, otherwise
/// "<DISPLAY or source>#<set number>". `base` supplies quantity and unit.
std::vector<Spectrum> cgats_spectra(const CgatsTable& table, Extrapolation extrapolation,
                                    const SpectrumInfo& base = {});

}  // namespace spectrad
