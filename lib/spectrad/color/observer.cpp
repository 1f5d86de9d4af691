#include "spectrad/color/observer.h"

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
  return Observer{id, name, s[0], s[1], s[2]};
}
}  // namespace

XYZ Observer::at(double nm) const {
  const WavelengthGrid& g = y.grid();
  if (!(nm >= g.front() && nm <= g.back())) return {};
  const std::size_t i = g.size() > 1 ? g.segment(nm) : 0;
  const double t = g.size() > 1 ? (nm - g[i]) / (g[i + 1] - g[i]) : 0.0;
  auto lerp = [&](const Spectrum& s) {
    const auto v = s.values();
    return g.size() > 1 ? v[i] + t * (v[i + 1] - v[i]) : v[0];
  };
  return {lerp(x), lerp(y), lerp(z)};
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
