#pragma once
// The spectrad spectrum CSV format (documented in docs/conventions.md and spectra/README.md):
//
//   # spectrad-spectra 1
//   # quantity: reflectance
//   # unit: 1
//   # source: <citation, DOI or URL>
//   # licence: <licence>            (optional)
//   # sampling: 5 nm, 360-830 nm     (optional, informative)
//   wavelength_nm,NAME1,NAME2,...
//   360,0.12,0.05
//   ...
//
// '#' lines before the column header are "key: value" provenance; 'quantity', 'unit'
// and 'source' are required. The first column is the wavelength in nm, strictly
// increasing; each further column is one spectrum named by its header. Every cell must
// be a finite number. Blank lines are ignored.
//
// Peer layout: colour-science's write_sds_to_csv (first column 'wavelength', also
// 'wavelength (nm)' or 'wavelength [nm]'; no provenance header) is read too, with the
// file as its source and quantity and unit unknown.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct SpectraCsv {
  std::map<std::string, std::string> header;  ///< provenance keys (lower case)
  std::vector<Spectrum> spectra;
};

SpectraCsv parse_spectra_csv(std::string_view text, const std::string& source, Extrapolation extrapolation);
SpectraCsv read_spectra_csv(const std::filesystem::path& path, Extrapolation extrapolation);

/// A two-column spectrum file (.spd, as pbrt and other renderers ship them): one
/// "wavelength_nm value" pair per line, separated by spaces, tabs or a comma; '#' starts a
/// comment. Wavelengths strictly increasing; every value finite. No provenance or unit:
/// the file is the source.
Spectrum parse_two_column_spd(std::string_view text, const std::string& source, const std::string& name,
                              Extrapolation extrapolation);

/// Writes spectra that share one grid in the format above (values with 17 significant
/// digits). Throws std::invalid_argument if the grids differ.
std::string format_spectra_csv(const std::vector<Spectrum>& spectra, const std::map<std::string, std::string>& header);

}  // namespace spectrad
