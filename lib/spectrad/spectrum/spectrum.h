#pragma once
// Spectrum: a continuous function of wavelength (nm), tabulated or analytic.
//
// Tabulated spectra are piecewise linear between their samples (CIE 15:2004 Sec. 7.2.1:
// linear interpolation is acceptable for tables at <= 5 nm; the choice is explicit here).
// Outside the tabulated (or analytic) domain a spectrum follows its Extrapolation policy,
// chosen per use and never silent:
//   Zero  - 0 outside (colour-matching functions: they are 0 by definition beyond
//           their table; emission spectra measured over their full extent);
//   Clamp - the nearest end value (CIE 15:2004 Sec. 7.2.2.1 for reflectances and
//           illuminants measured over a shorter range than the CMFs);
//   Error - evaluating outside throws RangeError (a mismatched range is an input error).
//
// A Spectrum is an immutable value with cheap copies (shared storage).
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "spectrad/error.h"
#include "spectrad/spectrum/wavelength_grid.h"

namespace spectrad {

enum class Extrapolation { Zero, Clamp, Error };
const char* to_string(Extrapolation e);

/// Provenance and meaning of a spectrum's values.
struct SpectrumInfo {
  std::string name;      ///< e.g. "D65", "TCS01"
  std::string quantity;  ///< e.g. "relative spectral power", "reflectance", "spectral radiance"
  std::string unit;      ///< e.g. "1", "W m^-2 sr^-1 nm^-1" (per nm of wavelength)
  std::string source;    ///< file or citation the values came from
};

/// Thrown when a spectrum with Extrapolation::Error is evaluated outside its domain.
class RangeError : public Error {
 public:
  using Error::Error;
};

class Spectrum {
 public:
  using Function = std::function<double(double nm)>;

  Spectrum();  ///< the zero spectrum (analytic, all wavelengths)

  /// Tabulated, piecewise linear. values.size() must equal grid.size(); values must be
  /// finite (std::invalid_argument otherwise).
  Spectrum(WavelengthGrid grid, std::vector<double> values, Extrapolation extrapolation, SpectrumInfo info = {});

  /// Analytic on [lo_nm, hi_nm]; `extrapolation` applies outside. `f` must be pure
  /// and thread-safe. `knots` are wavelengths where integrals should split the range
  /// (features narrower than the integrator's 1 nm panels, e.g. a narrow Gaussian).
  static Spectrum analytic(Function f, double lo_nm, double hi_nm, Extrapolation extrapolation, SpectrumInfo info = {},
                           std::vector<double> knots = {});

  /// Integration knots of an analytic spectrum (empty for tabulated ones).
  std::span<const double> knots() const noexcept;

  bool is_tabulated() const noexcept;
  /// The sample grid (tabulated spectra only; throws std::logic_error otherwise).
  const WavelengthGrid& grid() const;
  std::span<const double> values() const;

  double domain_min() const noexcept;
  double domain_max() const noexcept;
  Extrapolation extrapolation() const noexcept;
  const SpectrumInfo& info() const noexcept;
  const std::string& name() const noexcept { return info().name; }

  /// Value at `nm`; outside the domain per the extrapolation policy (RangeError for Error).
  double operator()(double nm) const;
  /// Value at `nm` assuming nm is inside [domain_min, domain_max] or policy allows.
  double eval(double nm) const { return (*this)(nm); }
  /// out[i] = (*this)(nm[i]) for every i (out holds nm.size() values): one dispatch for a
  /// set of wavelengths (the renderer's per-sample evaluation of a parameter or emission).
  void evaluate(std::span<const double> nm, double* out) const;

  /// True when the spectrum is defined (not by Error extrapolation) on all of [lo, hi].
  bool defined_on(double lo_nm, double hi_nm) const noexcept;

  /// Point samples on `grid` (interpolation), as a new tabulated spectrum.
  Spectrum sampled(const WavelengthGrid& grid) const;

  /// Resampling that averages when it coarsens and interpolates when it refines: the
  /// value at target point j is the mean of this spectrum over the target cell
  /// [mid(j-1, j), mid(j, j+1)] (exact for piecewise-linear data) when that cell holds
  /// at least two of this spectrum's samples, and the interpolated value otherwise.
  /// Averaging preserves the integral over the grid to within the end cells.
  Spectrum resampled(const WavelengthGrid& grid) const;

  Spectrum scaled(double factor) const;
  Spectrum with_extrapolation(Extrapolation e) const;
  Spectrum with_info(SpectrumInfo info) const;

 private:
  struct Impl;
  explicit Spectrum(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  static const Impl& zero_impl();
  const Impl& impl() const { return impl_ ? *impl_ : zero_impl(); }
  static double outside(const Impl& s, double nm);  ///< operator() beyond the domain
  std::shared_ptr<const Impl> impl_;
};

}  // namespace spectrad
