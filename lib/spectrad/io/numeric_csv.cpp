#include "spectrad/io/numeric_csv.h"

#include "spectrad/error.h"
#include "spectrad/io/text.h"

namespace spectrad {

NumericTable parse_numeric_csv(std::string_view text, const std::string& source,
                               const std::vector<std::string>& columns) {
  NumericTable t;
  bool header = false;
  std::string expected;
  for (const auto& c : columns) expected += (expected.empty() ? "" : ",") + c;
  text::for_each_line(text, source, [&](int line, std::string_view raw) {
    const std::string s = text::trim(raw);
    if (s.empty() || s[0] == '#') return;
    auto cells = text::split_cells(s);
    if (!header) {
      if (cells != columns) throw InputError({source, line, ""}, "the header row must be " + expected);
      header = true;
      t.columns = columns;
      return;
    }
    if (cells.size() != columns.size())
      throw InputError({source, line, ""},
                       "expected " + std::to_string(columns.size()) + " cells, found " + std::to_string(cells.size()));
    std::vector<double> row;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      auto v = parse_finite_double(cells[k]);
      if (!v) throw InputError({source, line, columns[k]}, "'" + cells[k] + "' is not a finite number");
      row.push_back(*v);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(line);
  });
  if (!header) throw InputError({source, 0, ""}, "empty file: no header row " + expected);
  return t;
}

NumericTable read_numeric_csv(const std::string& path, const std::vector<std::string>& columns) {
  return parse_numeric_csv(read_text_file(path), path, columns);
}

}  // namespace spectrad
