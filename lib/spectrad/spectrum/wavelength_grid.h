#pragma once
// WavelengthGrid: a strictly increasing set of wavelengths in nanometres.
#include <algorithm>
#include <span>
#include <string>
#include <vector>

namespace spectrad {

class WavelengthGrid {
 public:
  WavelengthGrid() = default;

  /// start, start + step, ..., end (end included when it lies on the lattice within
  /// 1e-9 step). Throws std::invalid_argument for step <= 0, end < start or non-finite.
  static WavelengthGrid regular(double start_nm, double end_nm, double step_nm);

  /// Any strictly increasing finite sequence of at least one wavelength [nm].
  /// Throws std::invalid_argument naming the first offending index otherwise.
  static WavelengthGrid irregular(std::vector<double> nm);

  std::size_t size() const noexcept { return nm_.size(); }
  bool empty() const noexcept { return nm_.empty(); }
  double operator[](std::size_t i) const { return nm_[i]; }
  double front() const { return nm_.front(); }
  double back() const { return nm_.back(); }
  std::span<const double> nm() const noexcept { return nm_; }

  /// True when constructed by regular() or when the spacing is uniform to 1e-9 nm.
  bool is_regular() const noexcept { return step_ > 0.0; }
  /// The spacing of a regular grid [nm]; 0 for an irregular one.
  double step() const noexcept { return step_; }

  /// Index i of the segment [nm[i], nm[i+1]] holding `nm` (clamped to the ends). Inline for
  /// the interior of a regular grid (the per-wavelength lookups of the renderer).
  std::size_t segment(double nm) const {
    if (step_ > 0.0 && nm > nm_.front() && nm < nm_.back())
      return std::min(static_cast<std::size_t>((nm - nm_.front()) / step_), nm_.size() - 2);
    return segment_general(nm);
  }

  bool contains(double nm) const noexcept { return !empty() && nm >= front() && nm <= back(); }

  /// The sorted union of two grids' points (points closer than 1e-9 nm merge).
  static WavelengthGrid merge(const WavelengthGrid& a, const WavelengthGrid& b);

  /// e.g. "360-830 nm, 5 nm step, 95 samples" or "380-780 nm, irregular, 12 samples".
  std::string describe() const;

  friend bool operator==(const WavelengthGrid& a, const WavelengthGrid& b) { return a.nm_ == b.nm_; }

 private:
  std::vector<double> nm_;
  double step_ = 0.0;
  std::size_t segment_general(double nm) const;
};

}  // namespace spectrad
