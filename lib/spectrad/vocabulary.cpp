#include "spectrad/vocabulary.h"

namespace spectrad {

std::vector<std::string_view> Term::alias_list() const {
  std::vector<std::string_view> out;
  std::string_view a = aliases;
  while (!a.empty()) {
    const std::size_t space = a.find(' ');
    out.push_back(a.substr(0, space));
    if (space == std::string_view::npos) break;
    a.remove_prefix(space + 1);
  }
  return out;
}

bool Term::accepts(std::string_view text) const {
  if (text == name) return true;
  for (std::string_view a : alias_list())
    if (a == text) return true;
  return false;
}

std::string either_of(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

}  // namespace spectrad
