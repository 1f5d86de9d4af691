#pragma once
// CIE 13.3-1995 colour rendering index (test-colour method).
//
// All tristimulus values are CIE 5 nm summations (the CIE 13.3 data are 5 nm tables), and
// the CCT is found on the Planckian locus summed the same way, so that a Planckian or
// daylight source is exactly its own reference.
// 1. CCT of the test source (CIE 1960 UCS; Ohno 2013 here).
// 2. Reference illuminant at that CCT: Planckian radiator below 5000 K (sampled at 5 nm),
//    CIE daylight (S0 + M1 S1 + M2 S2, unrounded M) at or above it (CIE 13.3 Sec. 5.1).
//    Above 25000 K CIE daylight is undefined and so is the index (InputError).
// 3. Tristimulus values of the 14 test colour samples under both, CIE 1931 2 degree
//    observer, source normalised to Y = 100.
// 4. Von Kries adaptation in the (c, d) chromaticity coordinates of CIE 13.3 eqs. (5)-(7).
// 5. CIE 1964 U*V*W*: W* = 25 Y^(1/3) - 17, U* = 13 W* (u - u_r), V* = 13 W* (v - v_r).
// 6. Delta E_i, R_i = 100 - 4.6 Delta E_i; Ra = mean of R1..R8.
// The chromaticity distance DC between test source and reference (CIE 13.3 requires
// DC < 5.4e-3 for the result to be meaningful) is reported.
#include <array>

#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

struct CriResult {
  double Ra = 0.0;
  std::array<double, 14> R{};  ///< R1..R14
  double cct_K = 0.0;
  double duv = 0.0;
  double dc = 0.0;    ///< CIE 13.3 DC, in CIE 1960 (u, v)
  bool dc_ok = true;  ///< dc < 5.4e-3
  bool daylight_reference = false;
};

CriResult colour_rendering_index(const Spectrum& test_source);

/// The reference illuminant CIE 13.3 uses at `cct_K` (relative spectral power).
Spectrum cri_reference_illuminant(double cct_K);

}  // namespace spectrad
