#pragma once
// Correlated colour temperature and Duv (CIE 15:2004 Sec. 9.5).
//
// CCT is the temperature of the Planckian radiator whose chromaticity is nearest in the
// CIE 1960 UCS (u, v) to the test chromaticity; Duv is that distance, positive above the
// locus (greenish), negative below (pinkish) (ANSI C78.377; Ohno 2013). The locus is
// computed here from Planck's law (c2 = 1.4388e-2 m K, CIE 15:2004) and the CIE 1931
// 2 degree CMFs by exact integration, not taken from a pasted table.
//
// Methods:
//   Ohno2013      - Y. Ohno, "Practical use and calculation of CCT and Duv", LEUKOS
//                   10(1), 47-55 (2014; presented 2013): cascade search of a 1% Planckian
//                   table, refined here until the bracket is 1e-9 wide (the locus is
//                   computed, not interpolated), then the parabolic vertex; Duv is the
//                   exact distance to the locus at that CCT. Range 1000 K - 1e6 K.
//   Robertson1968 - A. R. Robertson, "Computation of correlated color temperature and
//                   distribution temperature", JOSA 58(11), 1528-1535 (1968): linear
//                   interpolation between 31 isotemperature lines (0-600 mired), whose
//                   points and slopes are computed here from the locus. Range 1667 K - inf.
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/color/tristimulus.h"
#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

enum class CctMethod { Ohno2013, Robertson1968 };

struct CctResult {
  double cct_K = 0.0;
  double duv = 0.0;
  /// CIE 15:2004 Sec. 9.5: the concept is meaningful only near the locus; spectrad uses
  /// |Duv| <= 0.05.
  bool meaningful = true;
};

/// CIE 1960 (u, v) of a Planckian radiator at T (CIE 1931 2 degree observer). T = inf
/// gives the limit (spectrum proportional to lambda^-4). `locus` Exact integrates Planck's
/// law against the CMFs (the definition); Cie15Sum sums at the CMF table's 5 nm points, for
/// computations that must be consistent with 5 nm summation throughout (CIE 13.3).
UV1960 planckian_uv(double T_K, TristimulusMethod locus = TristimulusMethod::Exact);

/// `locus` as for planckian_uv (Ohno2013 only; Robertson's lines use the exact locus).
CctResult cct_from_uv(const UV1960& uv, CctMethod method = CctMethod::Ohno2013,
                      TristimulusMethod locus = TristimulusMethod::Exact);
/// CCT of a light (CIE 1931 2 degree observer, as CIE 15 prescribes).
CctResult cct_of_spectrum(const Spectrum& spd, CctMethod method = CctMethod::Ohno2013);

/// One of Robertson's isotemperature lines: reciprocal temperature [mired = 1e6/K], the
/// locus point and the slope t of the isotemperature line in (u, v).
struct IsotemperatureLine {
  double mired, u, v, t;
};
/// The 31 lines (0, 10, ..., 100, 125, ..., 600 mired), computed once.
const std::vector<IsotemperatureLine>& robertson_isotemperature_lines();

/// The vocabulary "cct-method".
const Vocabulary<CctMethod>& cct_method_names();
CctMethod parse_cct_method(std::string_view name, const std::string& option = "method");
const char* to_string(CctMethod m);

}  // namespace spectrad
