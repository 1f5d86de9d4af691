#include "spectrad/spectrum/wavelength_grid.h"

#include "spectrad/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectrad {

WavelengthGrid WavelengthGrid::regular(double start_nm, double end_nm, double step_nm) {
  if (!std::isfinite(start_nm) || !std::isfinite(end_nm) || !std::isfinite(step_nm))
    throw InputError({"wavelength grid", 0, "step"}, "start, end and step must be finite");
  if (step_nm <= 0.0) throw InputError({"wavelength grid", 0, "step"}, "step must be > 0 nm");
  if (end_nm < start_nm) throw InputError({"wavelength grid", 0, "end"}, "end must be >= start");
  const double span = (end_nm - start_nm) / step_nm;
  const auto n = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
  if (n > 10'000'000) throw InputError({"wavelength grid", 0, "step"}, "more than 1e7 samples");
  WavelengthGrid g;
  g.nm_.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.nm_[i] = start_nm + static_cast<double>(i) * step_nm;
  g.step_ = n > 1 ? step_nm : 0.0;
  return g;
}

WavelengthGrid WavelengthGrid::irregular(std::vector<double> nm) {
  if (nm.empty()) throw InputError({"wavelength grid", 0, "wavelengths"}, "no wavelengths");
  for (std::size_t i = 0; i < nm.size(); ++i) {
    if (!std::isfinite(nm[i]))
      throw InputError({"wavelength grid", 0, "wavelengths"},
                       "wavelength #" + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(nm[i] > nm[i - 1]))
      throw InputError({"wavelength grid", 0, "wavelengths"},
                       "wavelengths must increase strictly (#" + std::to_string(i + 1) + " = " + std::to_string(nm[i]) +
                           " nm after " + std::to_string(nm[i - 1]) + " nm)");
  }
  WavelengthGrid g;
  g.nm_ = std::move(nm);
  if (g.nm_.size() > 1) {
    const double h = (g.nm_.back() - g.nm_.front()) / static_cast<double>(g.nm_.size() - 1);
    bool uniform = true;
    for (std::size_t i = 1; i < g.nm_.size() && uniform; ++i) uniform = std::abs((g.nm_[i] - g.nm_[i - 1]) - h) < 1e-9;
    g.step_ = uniform ? h : 0.0;
  }
  return g;
}

std::size_t WavelengthGrid::segment_general(double nm) const {
  if (nm_.size() < 2 || nm <= nm_.front()) return 0;
  if (nm >= nm_.back()) return nm_.size() - 2;
  if (step_ > 0.0) {
    auto i = static_cast<std::size_t>((nm - nm_.front()) / step_);
    return std::min(i, nm_.size() - 2);
  }
  auto it = std::upper_bound(nm_.begin(), nm_.end(), nm);
  return static_cast<std::size_t>(it - nm_.begin()) - 1;
}

WavelengthGrid WavelengthGrid::merge(const WavelengthGrid& a, const WavelengthGrid& b) {
  std::vector<double> out;
  out.reserve(a.size() + b.size());
  std::merge(a.nm_.begin(), a.nm_.end(), b.nm_.begin(), b.nm_.end(), std::back_inserter(out));
  std::vector<double> uniq;
  uniq.reserve(out.size());
  for (double x : out)
    if (uniq.empty() || x - uniq.back() > 1e-9) uniq.push_back(x);
  return irregular(std::move(uniq));
}

std::string WavelengthGrid::describe() const {
  std::ostringstream s;
  if (empty()) return "empty grid";
  s << front() << "-" << back() << " nm, ";
  if (is_regular())
    s << step() << " nm step, ";
  else if (size() > 1)
    s << "irregular, ";
  s << size() << " samples";
  return s.str();
}

}  // namespace spectrad
