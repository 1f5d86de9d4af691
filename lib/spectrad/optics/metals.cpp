#include "spectrad/optics/metals.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/detail/embedded_tables.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad {

namespace {}

double photon_energy_eV(double nm) {
  return constants::kPlanck * constants::kSpeedOfLight / (nm * 1e-9) / constants::kElementaryCharge;
}

std::complex<double> LorentzDrudeMetal::permittivity(double nm) const {
  if (!(nm >= min_nm && nm <= max_nm))
    throw InputError({name, 0, "wavelength_nm"},
                     "wavelength " + short_number(nm) + " nm is outside the model's range, " + short_number(min_nm) +
                         "-" + short_number(max_nm) + " nm (" + name + "'s Lorentz-Drude fit, Rakic et al. 1998)");
  using C = std::complex<double>;
  const double w = photon_energy_eV(nm), wp2 = omega_p_eV * omega_p_eV;
  C eps(1.0, 0.0);
  for (const auto& t : terms) {
    if (t.omega_eV == 0.0)
      eps -= t.f * wp2 / (w * C(w, -t.gamma_eV));  // Drude: 1 - f0 wp^2 / (w (w - i G0))
    else
      eps += t.f * wp2 / C(t.omega_eV * t.omega_eV - w * w, w * t.gamma_eV);
  }
  // Rakic writes the model for exp(+i w t) fields, where absorption makes Im eps < 0;
  // spectrad's convention (n + i k, k >= 0) is the complex conjugate.
  return std::conj(eps);
}

std::complex<double> LorentzDrudeMetal::index(double nm) const {
  std::complex<double> n = std::sqrt(permittivity(nm));  // principal root: Re >= 0
  if (n.imag() < 0.0) n = -n;
  return n;
}

std::pair<Spectrum, Spectrum> LorentzDrudeMetal::index_spectra(const WavelengthGrid& grid) const {
  std::vector<double> n(grid.size()), k(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const auto c = index(grid[i]);
    n[i] = c.real();
    k[i] = c.imag();
  }
  const std::string src = "Rakic et al. 1998 Lorentz-Drude model";
  return {Spectrum(grid, std::move(n), Extrapolation::Error, {name + ":n", "refractive index", "1", src}),
          Spectrum(grid, std::move(k), Extrapolation::Error, {name + ":k", "extinction coefficient", "1", src})};
}

std::pair<Spectrum, Spectrum> LorentzDrudeMetal::index_spectra() const {
  constexpr double kStep = 5.0;  // nm: the step the renderer and the BRDFs have always used
  return index_spectra(
      WavelengthGrid::regular(std::ceil(min_nm / kStep) * kStep, std::floor(max_nm / kStep) * kStep, kStep));
}

std::vector<LorentzDrudeMetal> parse_metal_catalogue(std::string_view text, const std::string& source) {
  std::vector<LorentzDrudeMetal> out;
  std::vector<std::string> header;
  text::for_each_line(text, source, [&](int line, std::string_view raw) {
    const std::string s = text::trim(raw);
    if (s.empty() || s[0] == '#') return;
    auto cells = text::split_cells(s);
    if (header.empty()) {
      header = cells;
      if (header !=
          std::vector<std::string>{"metal", "omega_p_eV", "min_nm", "max_nm", "term", "f", "Gamma_eV", "omega_eV"})
        throw InputError({source, line, ""}, "unexpected header");
      return;
    }
    if (cells.size() != header.size()) throw InputError({source, line, ""}, "wrong number of cells");
    double v[7];
    for (int j = 0; j < 7; ++j) {
      auto x = parse_finite_double(cells[j + 1]);
      if (!x) throw InputError({source, line, header[j + 1]}, "'" + cells[j + 1] + "' is not a finite number");
      v[j] = *x;
    }
    if (out.empty() || out.back().name != cells[0]) {
      out.push_back({cells[0], v[0], {}, v[1], v[2]});
    }
    out.back().terms.push_back({v[4], v[5], v[6]});
  });
  return out;
}

const std::vector<LorentzDrudeMetal>& metal_catalogue() {
  static const std::vector<LorentzDrudeMetal> metals = [] {
    const embedded::Table& t = embedded::table("spectrad/metals_rakic1998");
    return parse_metal_catalogue(t.text, t.origin);
  }();
  return metals;
}

bool is_metal(std::string_view name) {
  for (const auto& m : metal_catalogue())
    if (m.name == name) return true;
  return false;
}

const LorentzDrudeMetal& metal(std::string_view name) {
  std::string known;
  for (const auto& m : metal_catalogue()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw InputError({"metals", 0, "material"}, "'" + std::string(name) + "' is not a known metal; known: " + known);
}

Spectrum spectrum_or_metal(const std::string& name, const std::string& field, Extrapolation files) {
  if (is_metal(name)) return metal_reflectance_spectrum(metal(name));
  return resolve_spectrum(name, field, files);
}

Spectrum metal_reflectance_spectrum(const LorentzDrudeMetal& m) {
  const WavelengthGrid g = WavelengthGrid::regular(std::max(kVisibleMinNm, std::ceil(m.min_nm)),
                                                   std::min(kVisibleMaxNm, std::floor(m.max_nm)), 1.0);
  std::vector<double> v;
  v.reserve(g.size());
  for (double nm : g.nm()) {
    const std::complex<double> n = m.index(nm);
    const double a = n.real(), k = n.imag();
    v.push_back(((a - 1) * (a - 1) + k * k) / ((a + 1) * (a + 1) + k * k));
  }
  return Spectrum(
      g, v, Extrapolation::Error,
      {m.name, "reflectance", "1",
       "reflectance at normal incidence from the Lorentz-Drude model of Rakic et al. 1998 (optics/metals.h)"});
}

}  // namespace spectrad
