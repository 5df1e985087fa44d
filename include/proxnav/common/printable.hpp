// printable(): a message made safe for one line of a terminal. Loader messages quote the bad
// input, which may hold control bytes (a terminal escape) or bytes that are not UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "proxnav/common/utf8.hpp"

namespace proxnav {

/// `text` with every control byte (below 0x20, and 0x7f) and every byte that does not belong to
/// a well-formed UTF-8 sequence written as \xNN (lower-case hex); well-formed UTF-8 is kept.
inline std::string printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char b) {
    out.append("\\x").push_back(kHex[b >> 4]);
    out.push_back(kHex[b & 15]);
  };
  std::size_t k = 0;
  while (k < text.size()) {
    const auto b = static_cast<unsigned char>(text[k]);
    if (b < 0x80) {
      if (b < 0x20 || b == 0x7f)
        escape(b);
      else
        out.push_back(static_cast<char>(b));
      ++k;
      continue;
    }
    const std::size_t len = utf8_sequence_length(text, k);
    if (len == 0) {
      escape(b);
      ++k;
      continue;
    }
    out.append(text.substr(k, len));
    k += len;
  }
  return out;
}

}  // namespace proxnav
