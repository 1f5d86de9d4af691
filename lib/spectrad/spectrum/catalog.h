#pragma once
// Named spectra: the CIE tables embedded from colord-data, generated spectra, and files.
//
// Names (case-sensitive):
//   A, C, D65, E                     CIE illuminants (colord-data tables; relative)
//   F1..F12 (also FL1..FL12)         CIE 15:2004 Table T.6 (spectra/cie15_fl.csv; relative)
//   FL3.1..FL3.15, HP1..HP5, LED-B1..LED-B5, LED-BH1, LED-RGB1, LED-V1, LED-V2
//                                    CIE 15:2018 Table 10 (spectra/cie15_2018_illuminants.csv)
//   D50, D55, D75                    CIE daylight at 5000/5500/7500 K nominal (5003, 5503,
//                                    7504 K), generated from the S0/S1/S2 basis as CIE 15
//                                    defines them (colord has no D75 table, and its D50/D55
//                                    tables cover only 380-780 nm)
//   D<cct>, e.g. D5000               CIE daylight generator at exactly <cct> K (4000-25000)
//   blackbody:<K>, e.g. blackbody:3000  Planck radiance [W m^-2 sr^-1 nm^-1]
//   TCS01..TCS15                     CIE 13.3 test colour samples (reflectance; TCS01..14 from
//                                    spectra/cie13.3_tcs.csv at the CIE's 3 decimals, TCS15,
//                                    the later Japanese-skin sample, as colord ships it)
//   <path>[#NAME]                    a CGATS (.sp .cmf .cgats .it8 .ti3 .txt) or spectrad CSV
//                                    (.csv) file; #NAME picks one spectrum of several
//
// Extrapolation: the tables' own ranges cover the CMFs' 360-830 nm except F1..F12 and the
// CIE 15:2018 set (380-780 nm); every illuminant and reflectance uses Extrapolation::Clamp, the
// nearest-value rule of CIE 15:2004 Sec. 7.2.2.1 (see docs/conventions.md for the size of
// the effect). Files read through the catalogue use Extrapolation::Error: a user's
// spectrum that does not cover the range asked for is an input error, not a guess.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

/// What a named spectrum is used as; used only for messages and defaults.
enum class SpectrumRole { Illuminant, Reflectance, Any };

/// Resolves `name` as above. `option` names the command-line option or field the name
/// came from (for InputError messages). `files` is the extrapolation of spectra read from
/// files: Error (the default: a measurement that does not cover the range asked for is an
/// input error) or Clamp, the end values carried outwards as CIE 15:2004 Sec. 7.2.2.1 allows
/// (`--extrapolate nearest`, scene key "extrapolate": "nearest"). Built-in names keep theirs.
Spectrum resolve_spectrum(std::string_view name, const std::string& option = "spectrum",
                          Extrapolation files = Extrapolation::Error);

/// The vocabulary "extrapolation" of measured files: error | nearest.
const Vocabulary<Extrapolation>& file_extrapolation_names();
/// "error" -> Extrapolation::Error, "nearest" -> Extrapolation::Clamp (the spelling of the
/// command line and the scene key); InputError naming `option` otherwise.
Extrapolation parse_file_extrapolation(std::string_view text, const std::string& option = "extrapolate");

/// All spectra in a file (CGATS or CSV by extension), with the given extrapolation.
std::vector<Spectrum> read_spectra_file(const std::string& path, Extrapolation extrapolation);

/// The embedded CGATS table `name` (e.g. "illuminant/CIE-D65"), parsed.
CgatsTable embedded_table(std::string_view name);

/// The CIE daylight basis S0, S1, S2 (ref/CIE-1986-daylight-SPD), parsed once.
const std::array<Spectrum, 3>& daylight_basis();

/// The CIE fluorescent (F1..F12) and CIE 15:2018 illuminants of spectra/, parsed once.
const std::vector<Spectrum>& cie_illuminant_tables();

/// The CIE 13.3 test colour samples TCS01..TCS15, parsed once.
const std::vector<Spectrum>& cie_test_colour_samples();

/// The 24 ColorChecker Classic patches (N. Ohta 1997, = ISO 17321-1; spectra/
/// colorchecker_n_ohta1997.csv) in chart order, 4 rows of 6 from the top left, parsed once.
const std::vector<Spectrum>& colorchecker_spectra();

/// The built-in names (for --help and error messages).
std::vector<std::string> builtin_spectrum_names();

}  // namespace spectrad
