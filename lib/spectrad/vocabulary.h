#pragma once
// Vocabularies: the closed sets of names the library accepts (observers, tristimulus methods,
// samplers, encodings, ...), each declared once as a table next to its enum.
//
// An entry is a value, its name, one line of description and optional older or shorter
// spellings (aliases). The table gives the parser (an unknown name is an InputError that lists
// every choice), the name of a value, and the listing that `spectrad list` and Python's
// `spectrad.vocabularies()` print, that the jobs' choice parameters and the docs' tables take
// (api/vocabularies.h gathers them). Adding a name is one line in its table.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectrad/error.h"

namespace spectrad {

/// One name of a vocabulary, as listings show it.
struct Term {
  std::string_view name;
  std::string_view description;
  std::string_view aliases;  ///< other accepted spellings, separated by spaces ("" for none)
  /// The other spellings, one each.
  std::vector<std::string_view> alias_list() const;
  /// True for the name or one of the other spellings.
  bool accepts(std::string_view text) const;
};

/// A vocabulary without its enum: what a listing needs.
struct VocabularyInfo {
  std::string_view name;         ///< "observer": the vocabulary's name in listings
  std::string_view noun;         ///< "an observer": how an error names one
  std::string_view description;  ///< one line
  std::vector<Term> terms;
};

/// "a, b or c".
std::string either_of(const std::vector<std::string>& names);

template <class E>
struct Entry {
  E value;
  Term term;
};

template <class E>
class Vocabulary {
 public:
  constexpr Vocabulary(std::string_view name, std::string_view noun, std::string_view description,
                       std::span<const Entry<E>> entries)
      : name_(name), noun_(noun), description_(description), entries_(entries) {}

  /// The value called `text` (its name or an alias); InputError({source, 0, field}, "'text' is
  /// not <noun>; choose one of a, b or c") otherwise.
  E parse(std::string_view text, const std::string& source, const std::string& field) const {
    if (const Entry<E>* e = find(text)) return e->value;
    throw InputError({source, 0, field}, refusal(text));
  }
  /// The entry called `text` (its name or an alias); nullptr if none.
  const Entry<E>* find(std::string_view text) const {
    for (const Entry<E>& e : entries_)
      if (e.term.accepts(text)) return &e;
    return nullptr;
  }
  /// Why `text` is refused: "'text' is not <noun>; choose one of a, b or c".
  std::string refusal(std::string_view text) const {
    return "'" + std::string(text) + "' is not " + std::string(noun_) + "; choose one of " + either_of(names());
  }
  /// The name of `v` ("?" for a value outside the table: a programming error).
  const char* name_of(E v) const {
    for (const Entry<E>& e : entries_)
      if (e.value == v) return e.term.name.data();
    return "?";
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const Entry<E>& e : entries_) out.emplace_back(e.term.name);
    return out;
  }
  std::span<const Entry<E>> entries() const { return entries_; }
  VocabularyInfo info() const {
    VocabularyInfo i{name_, noun_, description_, {}};
    for (const Entry<E>& e : entries_) i.terms.push_back(e.term);
    return i;
  }

 private:
  std::string_view name_, noun_, description_;
  std::span<const Entry<E>> entries_;
};

}  // namespace spectrad
