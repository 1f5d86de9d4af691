#include "spectrad/light/light.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "spectrad/spectrum/analytic.h"

namespace spectrad::light {

Emission::Emission(Spectrum continuum) : continuum_(std::move(continuum)), has_spectrum_(true) {}

Emission::Emission(Spectrum continuum, std::vector<std::pair<double, double>> lines, std::optional<Eigen::Vector3d> rgb)
    : continuum_(std::move(continuum)), lines_(std::move(lines)), rgb_(std::move(rgb)), has_spectrum_(true) {}

Emission Emission::rgb_only(const Eigen::Vector3d& rgb) {
  Emission e;
  e.rgb_ = rgb;
  return e;
}

struct Emission::Lookup {
  double lo = 0.0, hi = 0.0;
  std::once_flag once;
  std::optional<Spectrum> table;
};

Emission Emission::with_lookup_table(double lo_nm, double hi_nm) const {
  Emission e = *this;
  if (!has_spectrum_ || continuum_.is_tabulated()) return e;
  e.lookup_ = std::make_shared<Lookup>();
  e.lookup_->lo = lo_nm;
  e.lookup_->hi = hi_nm;
  e.uid_ = fresh_identity();  // other values (within the table's tolerance): another memo key
  return e;
}

Emission Emission::with_floor(double nm) const {
  Emission e = *this;
  if (!(nm > floor_nm_)) return e;
  e.floor_nm_ = nm;
  e.uid_ = fresh_identity();  // other values: another memo key
  return e;
}

const Eigen::Vector3d& Emission::rgb() const {
  if (!rgb_) throw std::logic_error("light::Emission: this emission has no RGB-model value");
  return *rgb_;
}

SampledSpectrum Emission::at(const SampledWavelengths& l) const {
  if (l.is_rgb()) return SampledSpectrum(rgb().array());
  if (!has_spectrum_) throw std::logic_error("light::Emission: an RGB-only emission evaluated at wavelengths");
  const auto n = static_cast<Eigen::Index>(l.size());
  SampledSpectrum v(n);
  if (memo_find(uid_, l, v)) return v;
  const Spectrum* table = nullptr;
  if (lookup_) {
    std::call_once(lookup_->once, [this] { lookup_->table = lookup_table(continuum_, lookup_->lo, lookup_->hi); });
    if (lookup_->table) table = &*lookup_->table;
  }
  const std::span<const double> all = l.nm();
  // No line slots and nothing below the floor: one pass over one table, the lookup table when
  // it holds every wavelength, or a tabulated continuum itself (its evaluate() extrapolates
  // as operator() does, to the same bits).
  if (!l.has_lines() && std::all_of(all.begin(), all.end(), [this](double nm) { return nm >= floor_nm_; })) {
    const Spectrum* one = nullptr;
    if (table != nullptr && std::all_of(all.begin(), all.end(), [table](double nm) {
          return nm >= table->domain_min() && nm <= table->domain_max();
        }))
      one = table;
    else if (table == nullptr && continuum_.is_tabulated())
      one = &continuum_;
    if (one != nullptr) {
      one->evaluate(all, v.data());
      memo_store(uid_, l, v);
      return v;
    }
  }
  for (Eigen::Index q = 0; q < n; ++q) {
    const auto slot = static_cast<std::size_t>(q);
    const double nm = l.nm(slot);
    if (!l.is_line(slot)) {
      if (nm < floor_nm_) {  // below where the emission is known (with_floor)
        v[q] = 0.0;
        continue;
      }
      v[q] = table != nullptr && nm >= table->domain_min() && nm <= table->domain_max() ? (*table)(nm) : continuum_(nm);
      continue;
    }
    // A line slot carries the integral over the lines at its wavelength (no density).
    double sum = 0.0;
    for (const auto& [line_nm, value] : lines_)
      if (line_nm == nm) sum += value;
    v[q] = sum;
  }
  memo_store(uid_, l, v);
  return v;
}

std::optional<SampledSpectrum> Light::irradiance(const Vec3&, const Vec3&, const SampledWavelengths&) const {
  return std::nullopt;
}

double Light::radiance_scale(const Vec3&, const Vec3&, const SurfacePoint*) const {
  throw std::logic_error("light::Light::radiance_scale: '" + name() + "' is not a one-colour light with a surface");
}

}  // namespace spectrad::light
