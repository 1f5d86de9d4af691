#include "spectrad/color/observer.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "spectrad/spectrum/csv.h"
#include "spectrad/spectrum/detail/embedded_tables.h"

namespace spectrad {
namespace {
// The CIE's 1 nm tables (spectra/cie*_1nm.csv). Their values at 5 nm are the CIE 15:2004
// 5 nm tables T.4 and T.5 exactly (tests/spectrum/cie_tables_test.cpp compares them with
// colord's 5 nm tables), so the 5 nm summation of CIE 15 eq. 7.1 is unchanged by the 1 nm
// tables, and 1 nm data is summed at 1 nm as CIE 15:2004 Sec. 7.1 recommends.
Observer load(ObserverId id, const char* table, const char* name) {
  const embedded::Table& t = embedded::table(table);
  auto s = parse_spectra_csv(t.text, std::string("<embedded:") + t.name + ">", Extrapolation::Zero).spectra;
  if (s.size() != 3) throw Error(std::string(table) + ": expected 3 columns (x, y, z)");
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
  // The four tables parsed together at first use (about 1900 rows; immutable, thread-safe).
  static const std::vector<Observer> all = [] {
    std::vector<Observer> o;
    o.push_back(load(ObserverId::Cie1931_2, "spectrad/cie1931_2deg_1nm", "cie1931-2"));
    o.push_back(load(ObserverId::Cie1964_10, "spectrad/cie1964_10deg_1nm", "cie1964-10"));
    o.push_back(load(ObserverId::Cie2015_2, "spectrad/cie2015_2deg_1nm", "cie2015-2"));
    o.push_back(load(ObserverId::Cie2015_10, "spectrad/cie2015_10deg_1nm", "cie2015-10"));
    return o;
  }();
  const auto i = static_cast<std::size_t>(id);
  if (i >= all.size() || all[i].id != id) throw Error("observer: unknown id");
  return all[i];
}

const Vocabulary<ObserverId>& observer_names() {
  static constexpr Entry<ObserverId> kTerms[] = {
      {ObserverId::Cie1931_2, {"cie1931-2", "CIE 1931 2 deg standard observer (CIE 15:2004 Table T.4)", "2 cie1931"}},
      {ObserverId::Cie1964_10, {"cie1964-10", "CIE 1964 10 deg supplementary observer (CIE 15:2004)", "10 cie1964"}},
      {ObserverId::Cie2015_2, {"cie2015-2", "CIE 2015 2 deg cone-fundamental-based CMFs (CIE 170-2:2015)", ""}},
      {ObserverId::Cie2015_10, {"cie2015-10", "CIE 2015 10 deg cone-fundamental-based CMFs (CIE 170-2:2015)", ""}},
  };
  static constexpr Vocabulary<ObserverId> kVocabulary("observer", "an observer", "colour-matching functions", kTerms);
  return kVocabulary;
}

ObserverId parse_observer(std::string_view name, const std::string& option) {
  return observer_names().parse(name, "observer", option);
}

std::span<const ObserverId> all_observers() {
  static constexpr ObserverId kAll[] = {ObserverId::Cie1931_2, ObserverId::Cie1964_10, ObserverId::Cie2015_2,
                                        ObserverId::Cie2015_10};
  return kAll;
}

}  // namespace spectrad
