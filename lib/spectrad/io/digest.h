#pragma once
// A 64-bit content digest: FNV-1a (Fowler, Noll & Vo; IETF draft-eastlake-fnv, offset basis
// 14695981039346656037, prime 1099511628211). Not cryptographic: it tells a render's parts
// apart from another render's and a corrupted part from an intact one (api/part_file.h).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace spectrad::io {

class Digest {
 public:
  Digest& add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    return *this;
  }
  /// 32-bit words, one FNV-1a step per word instead of per byte (a quarter of the steps for
  /// the channels of a part file; a different digest than add() of the same bytes).
  Digest& add_words(const std::uint32_t* w, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ w[i]) * 1099511628211ull;
    return *this;
  }
  /// A string with its length first, so that ("ab", "c") and ("a", "bc") differ.
  Digest& add(std::string_view s) {
    const std::uint64_t n = s.size();
    add(&n, sizeof n);
    return add(s.data(), s.size());
  }
  std::uint64_t value() const { return h_; }
  /// 16 hexadecimal digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace spectrad::io
