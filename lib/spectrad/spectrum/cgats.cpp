#include "spectrad/spectrum/cgats.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "spectrad/io/text.h"

namespace spectrad {
namespace {

struct Token {
  std::string text;
  int line;
};

// Splits one line into tokens: whitespace-separated, "quoted strings" kept whole
// (quotes removed), '#' outside quotes starts a comment.
std::vector<std::string> split_line(std::string_view line, const std::string& source, int lineno) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '#') break;
    if (c == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string_view::npos) throw InputError({source, lineno, ""}, "unterminated quoted string");
      out.emplace_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
      continue;
    }
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r' && line[j] != '#') ++j;
    out.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<long> parse_count(const std::string& s) {
  long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::string> CgatsTable::keyword(std::string_view name) const {
  for (const auto& [k, v] : keywords)
    if (k == name) return v;
  return std::nullopt;
}

CgatsTable parse_cgats(std::string_view text, const std::string& source) {
  CgatsTable t;
  t.source = source;
  enum class State { Type, Header, Format, Data, Done } state = State::Type;
  std::vector<Token> data;
  int data_line = 0;
  bool saw_format_end = false;
  int lineno = 0;
  text::for_each_line(text, source, [&](int line_number, std::string_view line) {
    lineno = line_number;
    auto toks = split_line(line, source, lineno);
    if (toks.empty()) return;
    switch (state) {
      case State::Type:
        t.file_type = toks[0];
        state = State::Header;
        break;
      case State::Header:
        if (toks[0] == "BEGIN_DATA_FORMAT") {
          state = State::Format;
          for (std::size_t i = 1; i < toks.size(); ++i) {
            if (toks[i] == "END_DATA_FORMAT") {
              saw_format_end = true;
              state = State::Header;
              break;
            }
            t.fields.push_back(toks[i]);
            t.field_lines.push_back(lineno);
          }
        } else if (toks[0] == "BEGIN_DATA") {
          if (!saw_format_end)
            throw InputError({source, lineno, "BEGIN_DATA"},
                             "data before a BEGIN_DATA_FORMAT ... END_DATA_FORMAT block");
          state = State::Data;
          data_line = lineno;
          for (std::size_t i = 1; i < toks.size(); ++i) data.push_back({toks[i], lineno});
        } else {
          std::string value;
          for (std::size_t i = 1; i < toks.size(); ++i) value += (i > 1 ? " " : "") + toks[i];
          t.keywords.emplace_back(toks[0], value);
        }
        break;
      case State::Format:
        for (const auto& tok : toks) {
          if (tok == "END_DATA_FORMAT") {
            saw_format_end = true;
            state = State::Header;
            break;
          }
          t.fields.push_back(tok);
          t.field_lines.push_back(lineno);
        }
        break;
      case State::Data:
        for (const auto& tok : toks) {
          if (tok == "END_DATA") {
            state = State::Done;
            break;
          }
          data.push_back({tok, lineno});
        }
        break;
      case State::Done: throw InputError({source, lineno, toks[0]}, "unexpected content after END_DATA");
    }
  });
  if (t.file_type.empty()) throw InputError({source, 0, ""}, "empty file (no CGATS file-type line)");
  if (state == State::Format) throw InputError({source, lineno, "BEGIN_DATA_FORMAT"}, "END_DATA_FORMAT missing");
  if (state == State::Data) throw InputError({source, lineno, "BEGIN_DATA"}, "END_DATA missing");
  if (state != State::Done) throw InputError({source, lineno, "BEGIN_DATA"}, "no BEGIN_DATA section");
  if (t.fields.empty()) throw InputError({source, data_line, "BEGIN_DATA_FORMAT"}, "no fields declared");

  if (auto nf = t.keyword("NUMBER_OF_FIELDS")) {
    auto n = parse_count(*nf);
    if (!n || static_cast<std::size_t>(*n) != t.fields.size())
      throw InputError({source, 0, "NUMBER_OF_FIELDS"},
                       "says " + *nf + " but BEGIN_DATA_FORMAT lists " + std::to_string(t.fields.size()) + " fields");
  }
  const std::size_t nfields = t.fields.size();
  if (data.size() % nfields != 0) {
    const Token& last = data.back();
    throw InputError({source, last.text.empty() ? data_line : last.line, t.fields[data.size() % nfields]},
                     "the data end in the middle of a set: " + std::to_string(data.size()) +
                         " values is not a multiple of " + std::to_string(nfields) + " fields");
  }
  for (std::size_t i = 0; i < data.size(); i += nfields) {
    std::vector<std::string> row;
    row.reserve(nfields);
    for (std::size_t j = 0; j < nfields; ++j) row.push_back(data[i + j].text);
    t.rows.push_back(std::move(row));
    t.row_lines.push_back(data[i].line);
  }
  if (t.rows.empty()) throw InputError({source, data_line, "BEGIN_DATA"}, "no data sets");
  if (auto ns = t.keyword("NUMBER_OF_SETS")) {
    auto n = parse_count(*ns);
    if (!n || static_cast<std::size_t>(*n) != t.rows.size())
      throw InputError({source, 0, "NUMBER_OF_SETS"},
                       "says " + *ns + " but the data hold " + std::to_string(t.rows.size()) + " sets");
  }
  // Keep the data tokens' lines for error messages in cgats_spectra.
  return t;
}

CgatsTable read_cgats_file(const std::filesystem::path& path) {
  return parse_cgats(read_text_file(path), path.string());
}

namespace {

// The spectral field naming conventions of CGATS files in use: SPEC_<nm> (ArgyllCMS, colord),
// SPECTRAL_NM<nm> and SPECTRAL_NM_<nm> (X-Rite i1Profiler, ISO 28178 style), NM<nm> / NM_<nm>
// (older ProfileMaker exports); case-insensitive. The prefix's length, or 0 if none matches.
std::size_t spectral_prefix(const std::string& field) {
  std::string f = field;
  std::transform(f.begin(), f.end(), f.begin(), [](unsigned char c) { return std::toupper(c); });
  for (const char* p : {"SPECTRAL_NM_", "SPECTRAL_NM", "SPEC_", "NM_", "NM"}) {
    const std::string_view pv(p);
    if (f.size() > pv.size() && f.compare(0, pv.size(), pv) == 0 &&
        std::isdigit(static_cast<unsigned char>(f[pv.size()])))
      return pv.size();
  }
  return 0;
}

}  // namespace

std::vector<Spectrum> cgats_spectra(const CgatsTable& t, Extrapolation extrapolation, const SpectrumInfo& base) {
  std::vector<std::size_t> spec_idx;
  std::vector<double> nm;
  std::optional<std::size_t> name_idx;
  for (std::size_t j = 0; j < t.fields.size(); ++j) {
    const std::string& f = t.fields[j];
    const std::size_t prefix = f.rfind("SPEC_", 0) == 0 ? 5 : spectral_prefix(f);
    if (prefix > 0) {
      auto w = parse_finite_double(std::string_view(f).substr(prefix));
      const int line = j < t.field_lines.size() ? t.field_lines[j] : 0;
      if (!w || *w <= 0.0) throw InputError({t.source, line, f}, "field name does not give a wavelength in nm");
      if (!nm.empty() && !(*w > nm.back()))
        throw InputError({t.source, line, f},
                         "wavelengths out of order: " + f + " follows " + t.fields[spec_idx.back()]);
      spec_idx.push_back(j);
      nm.push_back(*w);
    } else if (f == "SAMPLE_ID" || f == "SAMPLE_NAME") {
      if (!name_idx) name_idx = j;
    }
  }
  if (nm.empty())
    throw InputError({t.source, 0, "BEGIN_DATA_FORMAT"},
                     "no spectral fields (SPEC_<nm>, SPECTRAL_NM<nm>, NM<nm>): not a spectral file");
  if (nm.size() < 2) throw InputError({t.source, 0, "BEGIN_DATA_FORMAT"}, "a spectrum needs at least two wavelengths");
  // colord-data's 1 nm tables (illuminant/CIE-A.sp) name their fields SPEC_300000 ...
  // SPEC_830000, i.e. in units of 1e-3 nm, while SPECTRAL_START_NM / SPECTRAL_END_NM say
  // 300.0 / 830.0. Accept that one reading, only when the keywords confirm it exactly.
  if (auto start = t.keyword("SPECTRAL_START_NM"), end = t.keyword("SPECTRAL_END_NM"); start && end) {
    auto a = parse_finite_double(*start), b = parse_finite_double(*end);
    if (a && b && std::abs(nm.front() - *a) > 1e-6 && std::abs(nm.front() * 1e-3 - *a) < 1e-9 &&
        std::abs(nm.back() * 1e-3 - *b) < 1e-9)
      for (double& w : nm) w *= 1e-3;
  }
  auto check_kw = [&](const char* key, double expect) {
    if (auto v = t.keyword(key)) {
      auto x = parse_finite_double(*v);
      if (!x || std::abs(*x - expect) > 1e-6 * std::max(1.0, std::abs(expect)))
        throw InputError({t.source, 0, key}, "says " + *v + " but the SPEC_ fields give " + std::to_string(expect));
    }
  };
  check_kw("SPECTRAL_START_NM", nm.front());
  check_kw("SPECTRAL_END_NM", nm.back());
  check_kw("SPECTRAL_BANDS", static_cast<double>(nm.size()));

  const WavelengthGrid grid = WavelengthGrid::irregular(nm);
  std::string stem = t.keyword("DISPLAY").value_or(t.source);
  std::vector<Spectrum> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> v(nm.size());
    for (std::size_t k = 0; k < spec_idx.size(); ++k) {
      const std::string& tok = t.rows[r][spec_idx[k]];
      auto x = parse_finite_double(tok);
      if (!x)
        throw InputError({t.source, t.row_lines[r], t.fields[spec_idx[k]]},
                         "'" + tok + "' is not a finite number (set " + std::to_string(r + 1) + ")");
      v[k] = *x;
    }
    SpectrumInfo info = base;
    info.name = name_idx ? t.rows[r][*name_idx] : stem + "#" + std::to_string(r + 1);
    if (info.source.empty()) info.source = t.source;
    out.emplace_back(grid, std::move(v), extrapolation, std::move(info));
  }
  return out;
}

}  // namespace spectrad
