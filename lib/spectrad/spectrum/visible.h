#pragma once
// The visible range of colorimetry: the wavelengths the CIE's colour-matching functions are
// tabulated over, 360-830 nm at 1 nm (CIE 15:2004 Sec. 7.2 and Table T.4; ISO/CIE 11664-1).
// Outside it the CMFs are zero by definition, so no colour depends on a spectrum there: it is
// the default band of the renderer, the wavelengths a spectrum is shown at when it has no
// table of its own, and the range a metal's or an upsampled reflectance is tabulated over.
// (tests/spectrum/visible_test.cpp checks it against the embedded CIE 1931 and 1964 tables.)
namespace spectrad {

inline constexpr double kVisibleMinNm = 360.0;  ///< [nm]
inline constexpr double kVisibleMaxNm = 830.0;  ///< [nm]

}  // namespace spectrad
