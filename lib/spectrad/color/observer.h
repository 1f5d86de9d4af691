#pragma once
// CIE standard colorimetric observers (CIE 15:2004 Sec. 3.2; ISO/CIE 11664-1):
// the colour-matching functions x-bar, y-bar, z-bar of the CIE 1931 2 degree and the
// CIE 1964 10 degree observers, from colord-data's cmf/CIE1931-2deg-XYZ.cmf and
// cmf/CIE1964-10deg-XYZ.cmf (360-830 nm at 5 nm; zero outside by definition).
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/color/types.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad {

enum class ObserverId { Cie1931_2, Cie1964_10 };

struct Observer {
  /// x, y and z on one regular grid (checked by the caller); builds at()'s interleaved table.
  Observer(ObserverId id_, std::string name_, Spectrum x_, Spectrum y_, Spectrum z_);
  ObserverId id;
  std::string name;  ///< "cie1931-2" or "cie1964-10"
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

/// "cie1931-2" | "cie1964-10" (also "2" and "10"); InputError otherwise.
ObserverId parse_observer(std::string_view name, const std::string& option = "observer");

}  // namespace spectrad
