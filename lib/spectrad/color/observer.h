#pragma once
// Colorimetric observers: the colour-matching functions x-bar, y-bar, z-bar of
//   cie1931-2   the CIE 1931 standard colorimetric observer (2 degree; CIE 15:2004 Sec. 3.2,
//               ISO/CIE 11664-1), the CIE's 1 nm table, 360-830 nm;
//   cie1964-10  the CIE 1964 supplementary standard observer (10 degree), 1 nm, 360-830 nm;
//   cie2015-2,  the CIE 2015 XYZ functions derived from the CIE 2006 cone fundamentals
//   cie2015-10  (CIE 170-2:2015), 1 nm, 390-830 nm (the CIE defines them from 390 nm);
// from spectra/cie*_1nm.csv, zero outside their tables by definition.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/vocabulary.h"

namespace spectrad {

enum class ObserverId { Cie1931_2, Cie1964_10, Cie2015_2, Cie2015_10 };

struct Observer {
  /// x, y and z on one regular grid (checked by the caller); builds at()'s interleaved table.
  Observer(ObserverId id_, std::string name_, Spectrum x_, Spectrum y_, Spectrum z_);
  ObserverId id;
  std::string name;  ///< "cie1931-2", "cie1964-10", "cie2015-2" or "cie2015-10"
  Spectrum x, y, z;  ///< dimensionless, Extrapolation::Zero, on one regular grid
  double min_nm() const { return y.domain_min(); }
  double max_nm() const { return y.domain_max(); }
  /// (x-bar, y-bar, z-bar) at `nm` in one lookup of the shared grid (0 outside the table):
  /// the per-wavelength evaluation of hot loops (the renderer's film, the wavelength sampler).
  /// The linear interpolation of x, y and z, from an interleaved copy of their values (one
  /// index computation and six loads; 4% of a spectral render's instructions went to the three
  /// spectra's separate lookups).
  XYZ at(double nm) const;

 private:
  std::vector<double> xyz_;
  double lo_ = 0.0, hi_ = 0.0, step_ = 0.0;  ///< the grid's ends and step [nm]
  std::size_t knots_ = 0;
};

/// The observer (parsed from the embedded table once; immutable; thread-safe).
const Observer& observer(ObserverId id);

/// "cie1931-2" | "cie1964-10" (also "2" and "10") | "cie2015-2" | "cie2015-10"; InputError
/// otherwise.
ObserverId parse_observer(std::string_view name, const std::string& option = "observer");

/// The observers' names: the vocabulary "observer".
const Vocabulary<ObserverId>& observer_names();

/// Every observer, in the order of ObserverId.
std::span<const ObserverId> all_observers();

}  // namespace spectrad
