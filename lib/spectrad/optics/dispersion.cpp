#include "spectrad/optics/dispersion.h"

#include <cmath>

#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/detail/embedded_tables.h"

namespace spectrad {

double SellmeierGlass::index(double nm) const {
  if (!(nm >= min_nm && nm <= max_nm))
    throw InputError({name, 0, "wavelength_nm"}, "wavelength " + std::to_string(nm) +
                                                     " nm is outside the published range " + std::to_string(min_nm) +
                                                     "-" + std::to_string(max_nm) + " nm");
  const double l2 = (nm * 1e-3) * (nm * 1e-3);
  double n2 = 1.0;
  for (int i = 0; i < 3; ++i) n2 += B[i] * l2 / (l2 - C_um2[i]);
  return std::sqrt(n2);
}

double CauchyModel::index(double nm) const {
  if (!(nm > 0.0)) throw InputError({"cauchy", 0, "wavelength_nm"}, "wavelength must be > 0");
  const double l2 = (nm * 1e-3) * (nm * 1e-3);
  return A + B_um2 / l2 + C_um4 / (l2 * l2);
}

std::vector<SellmeierGlass> parse_glass_catalogue(std::string_view text, const std::string& source) {
  std::vector<SellmeierGlass> out;
  std::vector<std::string> header;
  text::for_each_line(text, source, [&](int line, std::string_view raw) {
    const std::string s = text::trim(raw);
    if (s.empty() || s[0] == '#') return;
    auto cells = text::split_cells(s);
    if (header.empty()) {
      header = cells;
      return;
    }
    if (cells.size() != header.size()) throw InputError({source, line, ""}, "wrong number of cells");
    SellmeierGlass g;
    std::string form;
    std::array<double, 3> K{};
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const std::string& h = header[j];
      if (h == "name") {
        g.name = cells[j];
        continue;
      }
      if (h == "source") {
        g.source = cells[j];
        continue;
      }
      if (h == "form") {
        form = cells[j];
        continue;
      }
      auto v = parse_finite_double(cells[j]);
      if (!v) throw InputError({source, line, h}, "'" + cells[j] + "' is not a finite number");
      if (h == "B1" || h == "B2" || h == "B3")
        g.B[h[1] - '1'] = *v;
      else if (h == "K1" || h == "K2" || h == "K3")
        K[h[1] - '1'] = *v;
      else if (h == "min_nm")
        g.min_nm = *v;
      else if (h == "max_nm")
        g.max_nm = *v;
      else
        throw InputError({source, 1, h}, "unknown column");
    }
    for (int i = 0; i < 3; ++i) {
      if (form == "C_um2")
        g.C_um2[i] = K[i];
      else if (form == "L_um")
        g.C_um2[i] = K[i] * K[i];
      else
        throw InputError({source, line, "form"}, "form must be C_um2 or L_um");
    }
    out.push_back(std::move(g));
  });
  return out;
}

const std::vector<SellmeierGlass>& glass_catalogue() {
  static const std::vector<SellmeierGlass> glasses = [] {
    const embedded::Table& t = embedded::table("spectrad/glasses_sellmeier");
    return parse_glass_catalogue(t.text, t.origin);
  }();
  return glasses;
}

const SellmeierGlass& glass(std::string_view name) {
  const std::string_view n = name == "BK7" ? std::string_view("N-BK7") : name;
  std::string known;
  for (const auto& g : glass_catalogue()) {
    if (g.name == n) return g;
    known += (known.empty() ? "" : ", ") + g.name;
  }
  throw InputError({"glasses", 0, "material"},
                   "'" + std::string(name) + "' is not a known glass; known: " + known + ", BK7");
}

double abbe_number(const SellmeierGlass& g) {
  const double nd = g.index(587.5618), nF = g.index(486.1327), nC = g.index(656.2725);
  return (nd - 1.0) / (nF - nC);
}

}  // namespace spectrad
