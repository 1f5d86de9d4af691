#include "spectrad/spectrum/csv.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "spectrad/io/text.h"
#include "spectrad/spectrum/cgats.h"

namespace spectrad {
using text::split_cells;
using text::trim;

namespace {

// The wavelength of the next row: finite, > 0 nm, above the previous one (InputError at `where`).
double next_wavelength(const std::string& cell, const std::vector<double>& previous, const InputLocation& where) {
  auto w = parse_finite_double(cell);
  if (!w) throw InputError(where, "'" + cell + "' is not a finite number");
  if (*w <= 0.0) throw InputError(where, "wavelength must be > 0 nm");
  if (!previous.empty() && !(*w > previous.back()))
    throw InputError(where, "wavelengths out of order: " + cell + " nm does not exceed the previous row's");
  return *w;
}

// The least reflectance or transmittance a file may hold (see the check below).
constexpr double kLeastFactor = -0.05;

}  // namespace

SpectraCsv parse_spectra_csv(std::string_view text, const std::string& source, Extrapolation extrapolation) {
  SpectraCsv out;
  std::vector<std::string> columns;
  std::vector<double> nm;
  std::vector<std::vector<double>> values;
  int lineno = 0, header_line = 0;
  bool peer = false;     // a peer tool's CSV: provenance optional
  std::string quantity;  // the header's, once the column header is read
  text::for_each_line(text, source, [&](int line_number, std::string_view raw) {
    lineno = line_number;
    const std::string line = trim(raw);
    if (line.empty()) return;
    if (line[0] == '#') {
      if (!columns.empty()) return;  // comments after the header are allowed
      const std::string body = trim(std::string_view(line).substr(1));
      const auto colon = body.find(':');
      if (colon != std::string::npos) {
        std::string key = trim(std::string_view(body).substr(0, colon));
        std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
        out.header[key] = trim(std::string_view(body).substr(colon + 1));
      }
      return;
    }
    auto cells = split_cells(line);
    if (columns.empty()) {
      header_line = lineno;
      std::string first = cells[0];
      std::transform(first.begin(), first.end(), first.begin(), [](unsigned char ch) { return std::tolower(ch); });
      // colour-science's layout (colour.write_sds_to_csv): 'wavelength', no provenance.
      peer = first == "wavelength" || first == "wavelength (nm)" || first == "wavelength [nm]";
      if (cells[0] != "wavelength_nm" && !peer)
        throw InputError({source, lineno, cells[0]},
                         "the first column must be 'wavelength_nm' (spectrad) or 'wavelength' (colour-science)");
      if (cells.size() < 2) throw InputError({source, lineno, ""}, "no spectrum columns after wavelength_nm");
      for (std::size_t j = 1; j < cells.size(); ++j) {
        if (cells[j].empty())
          throw InputError({source, lineno, "column " + std::to_string(j + 1)}, "empty column name");
        if (std::count(cells.begin() + 1, cells.begin() + static_cast<long>(j), cells[j]))
          throw InputError({source, lineno, cells[j]}, "duplicate column name");
      }
      columns.assign(cells.begin() + 1, cells.end());
      values.resize(columns.size());
      for (const char* key : {"quantity", "unit", "source"})
        if (!peer && !out.header.count(key))
          throw InputError({source, 1, key}, std::string("provenance header '# ") + key + ": ...' is required");
      if (const auto q = out.header.find("quantity"); q != out.header.end()) quantity = q->second;
      return;
    }
    if (cells.size() != columns.size() + 1)
      throw InputError({source, lineno, ""}, "expected " + std::to_string(columns.size() + 1) + " cells, found " +
                                                 std::to_string(cells.size()));
    nm.push_back(next_wavelength(cells[0], nm, {source, lineno, "wavelength_nm"}));
    for (std::size_t j = 0; j < columns.size(); ++j) {
      auto v = parse_finite_double(cells[j + 1]);
      if (!v) throw InputError({source, lineno, columns[j]}, "'" + cells[j + 1] + "' is not a finite number");
      // A reflectance or transmittance below -0.05 is not measurement noise (an instrument's
      // dark end scatters by a few 1e-3 about 0): refused. Values down to that are kept as
      // given, not clamped (clamping noise biases the integral upwards).
      if (*v < kLeastFactor && (quantity == "reflectance" || quantity == "transmittance"))
        throw InputError({source, lineno, columns[j]}, "a " + quantity + " of " + cells[j + 1] +
                                                           " is impossible (below -0.05, more than measurement noise)");
      values[j].push_back(*v);
    }
  });
  if (columns.empty()) throw InputError({source, lineno, ""}, "no 'wavelength_nm,...' column header");
  if (nm.size() < 2) throw InputError({source, header_line, ""}, "a spectrum needs at least two rows");
  const WavelengthGrid grid = WavelengthGrid::irregular(nm);
  if (peer && !out.header.count("source")) out.header["source"] = source;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    SpectrumInfo info{columns[j], out.header["quantity"], out.header["unit"], out.header["source"]};
    out.spectra.emplace_back(grid, std::move(values[j]), extrapolation, std::move(info));
  }
  return out;
}

Spectrum parse_two_column_spd(std::string_view text, const std::string& source, const std::string& name,
                              Extrapolation extrapolation) {
  std::vector<double> nm, values;
  int lineno = 0;
  text::for_each_line(text, source, [&](int line_number, std::string_view raw) {
    lineno = line_number;
    std::string line = trim(raw);
    if (const auto hash = line.find('#'); hash != std::string::npos)
      line = trim(std::string_view(line).substr(0, hash));
    if (line.empty()) return;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::vector<std::string> cells;
    std::size_t p = 0;
    while (p < line.size()) {
      const std::size_t q = line.find(' ', p);
      const std::string cell = line.substr(p, q == std::string::npos ? std::string::npos : q - p);
      if (!cell.empty()) cells.push_back(cell);
      if (q == std::string::npos) break;
      p = q + 1;
    }
    if (cells.size() != 2)
      throw InputError({source, lineno, ""},
                       "expected two numbers (wavelength [nm] and value), found " + std::to_string(cells.size()));
    const double w = next_wavelength(cells[0], nm, {source, lineno, "wavelength"});
    auto v = parse_finite_double(cells[1]);
    if (!v) throw InputError({source, lineno, "value"}, "'" + cells[1] + "' is not a finite number");
    nm.push_back(w);
    values.push_back(*v);
  });
  if (nm.size() < 2) throw InputError({source, lineno, ""}, "a spectrum needs at least two lines");
  return Spectrum(WavelengthGrid::irregular(nm), std::move(values), extrapolation, {name, "", "", source});
}

SpectraCsv read_spectra_csv(const std::filesystem::path& path, Extrapolation extrapolation) {
  return parse_spectra_csv(read_text_file(path), path.string(), extrapolation);
}

std::string format_spectra_csv(const std::vector<Spectrum>& spectra, const std::map<std::string, std::string>& header) {
  if (spectra.empty()) throw std::invalid_argument("format_spectra_csv: no spectra");
  const WavelengthGrid& g = spectra[0].grid();
  for (const auto& s : spectra)
    if (!(s.grid() == g)) throw std::invalid_argument("format_spectra_csv: spectra must share one grid");
  std::ostringstream o;
  o.precision(17);
  o << "# spectrad-spectra 1\n";
  for (const auto& [k, v] : header) o << "# " << k << ": " << v << "\n";
  o << "wavelength_nm";
  for (const auto& s : spectra) o << "," << s.name();
  o << "\n";
  for (std::size_t i = 0; i < g.size(); ++i) {
    o << g[i];
    for (const auto& s : spectra) o << "," << s.values()[i];
    o << "\n";
  }
  return o.str();
}

}  // namespace spectrad
