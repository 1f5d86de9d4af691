#include "spectrad/spectrum/spectrum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spectrad/spectrum/integrate.h"

namespace spectrad {

const char* to_string(Extrapolation e) {
  switch (e) {
    case Extrapolation::Zero: return "zero";
    case Extrapolation::Clamp: return "clamp";
    case Extrapolation::Error: return "error";
  }
  return "?";
}

namespace {
// Linear interpolation on a regular grid lo + i step of values v[0 .. last + 1]: the segment and
// the position in it from one division (at a knot the quotient is its index and t exactly 0 or 1).
inline double lerp_regular(const double* v, std::size_t last, double lo, double step, double nm) {
  const double x = (nm - lo) / step;
  const std::size_t i = std::min(static_cast<std::size_t>(x), last);
  const double t = x - static_cast<double>(i);
  return v[i] + t * (v[i + 1] - v[i]);
}
}  // namespace

struct Spectrum::Impl {
  bool tabulated = false;
  WavelengthGrid grid;
  std::vector<double> values;
  Function f;
  std::vector<double> knots;
  double lo = 0.0, hi = 0.0;
  double step = 0.0;  ///< a regular grid's step [nm] (0: irregular, or a single value)
  Extrapolation extrapolation = Extrapolation::Zero;
  SpectrumInfo info;

  double inside(double nm) const {
    if (!tabulated) return f(nm);
    const std::size_t n = grid.size();
    if (step > 0.0) return lerp_regular(values.data(), n - 2, lo, step, nm);  // the renderer's lookup
    if (n == 1) return values[0];
    const std::size_t i = grid.segment(nm);
    const double x0 = grid[i], x1 = grid[i + 1];
    const double t = (nm - x0) / (x1 - x0);
    return values[i] + t * (values[i + 1] - values[i]);
  }
};

// The zero spectrum's state, for default-constructed spectra: they hold no pointer at all (a
// Param holds a Spectrum, and a textured material builds Params at every hit: neither an
// allocation nor a reference count per construction; one shared pointer for all of them made
// every copy's count a contended cache line across the render's threads).
const Spectrum::Impl& Spectrum::zero_impl() {
  static const Impl zero = [] {
    Impl z;
    z.f = [](double) { return 0.0; };
    z.lo = 0.0;
    z.hi = std::numeric_limits<double>::infinity();
    z.info.name = "zero";
    return z;
  }();
  return zero;
}

Spectrum::Spectrum() = default;

Spectrum::Spectrum(WavelengthGrid grid, std::vector<double> values, Extrapolation extrapolation, SpectrumInfo info) {
  if (grid.empty()) throw InputError({info.source, 0, info.name}, "a spectrum needs at least one wavelength");
  if (values.size() != grid.size())
    throw InputError({info.source, 0, info.name},
                     std::to_string(values.size()) + " values for " + std::to_string(grid.size()) + " wavelengths");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError({info.source, 0, info.name}, "value at " + std::to_string(grid[i]) + " nm is not finite");
  auto impl = std::make_shared<Impl>();
  impl->tabulated = true;
  impl->lo = grid.front();
  impl->hi = grid.back();
  if (grid.size() >= 2 && grid.step() > 0.0) impl->step = grid.step();
  impl->grid = std::move(grid);
  impl->values = std::move(values);
  impl->extrapolation = extrapolation;
  impl->info = std::move(info);
  impl_ = std::move(impl);
}

Spectrum Spectrum::analytic(Function f, double lo_nm, double hi_nm, Extrapolation extrapolation, SpectrumInfo info,
                            std::vector<double> knots) {
  if (!f) throw std::invalid_argument("analytic spectrum: empty function");
  if (!(hi_nm >= lo_nm)) throw InputError({info.source, 0, info.name}, "empty domain (the end precedes the start)");
  auto impl = std::make_shared<Impl>();
  impl->f = std::move(f);
  std::sort(knots.begin(), knots.end());
  impl->knots = std::move(knots);
  impl->lo = lo_nm;
  impl->hi = hi_nm;
  impl->extrapolation = extrapolation;
  impl->info = std::move(info);
  return Spectrum(std::shared_ptr<const Impl>(std::move(impl)));
}

bool Spectrum::is_tabulated() const noexcept { return impl().tabulated; }
const WavelengthGrid& Spectrum::grid() const {
  if (!impl().tabulated) throw std::logic_error("spectrum '" + name() + "' is not tabulated");
  return impl().grid;
}
std::span<const double> Spectrum::values() const { return impl().values; }
std::span<const double> Spectrum::knots() const noexcept { return impl().knots; }
double Spectrum::domain_min() const noexcept { return impl().lo; }
double Spectrum::domain_max() const noexcept { return impl().hi; }
Extrapolation Spectrum::extrapolation() const noexcept { return impl().extrapolation; }
const SpectrumInfo& Spectrum::info() const noexcept { return impl().info; }

double Spectrum::operator()(double nm) const {
  const Impl& s = impl();
  if (nm >= s.lo && nm <= s.hi) [[likely]]
    return s.inside(nm);
  return outside(s, nm);
}

void Spectrum::evaluate(std::span<const double> nm, double* out) const {
  const Impl& s = impl();
  if (!s.tabulated || !(s.step > 0.0)) {
    for (std::size_t q = 0; q < nm.size(); ++q) out[q] = (*this)(nm[q]);
    return;
  }
  // The regular grid's lookup of Impl::inside, with the table's constants loaded once.
  const double lo = s.lo, hi = s.hi, step = s.step;
  const double* v = s.values.data();
  const std::size_t last = s.values.size() - 2;
  for (std::size_t q = 0; q < nm.size(); ++q) {
    const double x = nm[q];
    if (!(x >= lo && x <= hi)) [[unlikely]] {
      out[q] = outside(s, x);
      continue;
    }
    out[q] = lerp_regular(v, last, lo, step, x);
  }
}

// Out of line (and the error message's stream with it), so the lookup above keeps a short
// prologue: it is the renderer's per-wavelength table lookup.
[[gnu::noinline]] double Spectrum::outside(const Impl& s, double nm) {
  if (std::isnan(nm)) return std::numeric_limits<double>::quiet_NaN();
  switch (s.extrapolation) {
    case Extrapolation::Zero: return 0.0;
    case Extrapolation::Clamp: return s.inside(nm < s.lo ? s.lo : s.hi);
    case Extrapolation::Error: break;
  }
  std::ostringstream m;
  m << "spectrum '" << s.info.name << "' is defined on [" << s.lo << ", " << s.hi << "] nm only; it was evaluated at "
    << nm << " nm";
  throw RangeError(m.str());
}

bool Spectrum::defined_on(double lo_nm, double hi_nm) const noexcept {
  if (impl().extrapolation != Extrapolation::Error) return true;
  return lo_nm >= impl().lo - 1e-9 && hi_nm <= impl().hi + 1e-9;
}

Spectrum Spectrum::sampled(const WavelengthGrid& g) const {
  std::vector<double> v(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) v[i] = (*this)(g[i]);
  return Spectrum(g, std::move(v), extrapolation(), info());
}

Spectrum Spectrum::resampled(const WavelengthGrid& g) const {
  if (g.size() < 2) return sampled(g);
  std::vector<double> v(g.size());
  for (std::size_t j = 0; j < g.size(); ++j) {
    const double a = j == 0 ? g[0] : 0.5 * (g[j - 1] + g[j]);
    const double b = j + 1 == g.size() ? g[j] : 0.5 * (g[j] + g[j + 1]);
    std::size_t inside_samples = 0;
    if (is_tabulated()) {
      const auto src = impl().grid.nm();
      inside_samples = static_cast<std::size_t>(std::upper_bound(src.begin(), src.end(), b) -
                                                std::lower_bound(src.begin(), src.end(), a));
    }
    if (inside_samples >= 2 && b > a) {
      const Spectrum* f[] = {this};
      v[j] = integrate_product(f, a, b) / (b - a);
    } else {
      v[j] = (*this)(g[j]);
    }
  }
  return Spectrum(g, std::move(v), extrapolation(), info());
}

Spectrum Spectrum::scaled(double factor) const {
  if (impl().tabulated) {
    std::vector<double> v = impl().values;
    for (double& x : v) x *= factor;
    return Spectrum(impl().grid, std::move(v), extrapolation(), info());
  }
  auto impl = std::make_shared<Impl>(this->impl());
  Function f = impl->f;
  impl->f = [f, factor](double nm) { return factor * f(nm); };
  return Spectrum(std::shared_ptr<const Impl>(std::move(impl)));
}

Spectrum Spectrum::with_extrapolation(Extrapolation e) const {
  auto impl = std::make_shared<Impl>(this->impl());
  impl->extrapolation = e;
  return Spectrum(std::shared_ptr<const Impl>(std::move(impl)));
}

Spectrum Spectrum::with_info(SpectrumInfo info) const {
  auto impl = std::make_shared<Impl>(this->impl());
  impl->info = std::move(info);
  return Spectrum(std::shared_ptr<const Impl>(std::move(impl)));
}

}  // namespace spectrad
