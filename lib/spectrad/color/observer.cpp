#include "spectrad/color/observer.h"

#include <algorithm>
#include <utility>

#include "spectrad/spectrum/catalog.h"

namespace spectrad {
namespace {
Observer load(ObserverId id, const char* table, const char* name) {
  auto s = cgats_spectra(embedded_table(table), Extrapolation::Zero, {"", "colour-matching function", "1", ""});
  if (s.size() != 3) throw Error(std::string(table) + ": expected 3 sets (x, y, z)");
  const char* comp[] = {"xbar", "ybar", "zbar"};
  for (int i = 0; i < 3; ++i) {
    SpectrumInfo info = s[i].info();
    info.name = std::string(name) + ":" + comp[i];
    s[i] = s[i].with_info(info);
  }
  if (!s[0].is_tabulated() || s[0].grid().nm().size() != s[1].grid().nm().size() ||
      s[0].grid().nm().size() != s[2].grid().nm().size() || !s[1].grid().is_regular())
    throw Error(std::string(table) + ": x, y, z must share one regular grid");
  return Observer(id, name, s[0], s[1], s[2]);
}
}  // namespace

Observer::Observer(ObserverId id_, std::string name_, Spectrum x_, Spectrum y_, Spectrum z_)
    : id(id_), name(std::move(name_)), x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {
  const WavelengthGrid& g = y.grid();
  knots_ = g.size();
  lo_ = g.front();
  hi_ = g.back();
  step_ = g.size() > 1 ? g.step() : 0.0;
  const auto xv = x.values(), yv = y.values(), zv = z.values();
  xyz_.resize(3 * knots_);
  for (std::size_t i = 0; i < knots_; ++i) {
    xyz_[3 * i] = xv[i];
    xyz_[3 * i + 1] = yv[i];
    xyz_[3 * i + 2] = zv[i];
  }
}

XYZ Observer::at(double nm) const {
  if (!(nm >= lo_ && nm <= hi_)) return {};
  if (knots_ < 2) return {xyz_[0], xyz_[1], xyz_[2]};
  // The grid's own segment rule (WavelengthGrid::segment) on the regular grid.
  const double pos = (nm - lo_) / step_;  // one division for the segment and the position in it
  const std::size_t i = std::min(static_cast<std::size_t>(pos), knots_ - 2);
  const double t = pos - static_cast<double>(i);
  const double* a = &xyz_[3 * i];
  return {a[0] + t * (a[3] - a[0]), a[1] + t * (a[4] - a[1]), a[2] + t * (a[5] - a[2])};
}

const Observer& observer(ObserverId id) {
  static const Observer o2 = load(ObserverId::Cie1931_2, "cmf/CIE1931-2deg-XYZ", "cie1931-2");
  static const Observer o10 = load(ObserverId::Cie1964_10, "cmf/CIE1964-10deg-XYZ", "cie1964-10");
  return id == ObserverId::Cie1931_2 ? o2 : o10;
}

ObserverId parse_observer(std::string_view name, const std::string& option) {
  if (name == "cie1931-2" || name == "2" || name == "cie1931") return ObserverId::Cie1931_2;
  if (name == "cie1964-10" || name == "10" || name == "cie1964") return ObserverId::Cie1964_10;
  throw InputError({"observer", 0, option},
                   "'" + std::string(name) + "' is not an observer; use cie1931-2 or cie1964-10");
}

}  // namespace spectrad
