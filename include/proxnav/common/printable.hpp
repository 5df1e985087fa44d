// printable(): a message made safe for one line of a terminal. Loader messages quote the bad
// input, which may hold control bytes (a terminal escape) or bytes that are not UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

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
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  std::size_t k = 0;
  while (k < text.size()) {
    const unsigned char b = byte(k);
    if (b < 0x80) {
      if (b < 0x20 || b == 0x7f)
        escape(b);
      else
        out.push_back(static_cast<char>(b));
      ++k;
      continue;
    }
    // Length and the allowed range of the second byte (no overlongs, surrogates or > U+10FFFF).
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xbf;
    if (b >= 0xc2 && b <= 0xdf) len = 2;
    else if (b == 0xe0) len = 3, lo = 0xa0;
    else if (b == 0xed) len = 3, hi = 0x9f;
    else if (b >= 0xe1 && b <= 0xef) len = 3;
    else if (b == 0xf0) len = 4, lo = 0x90;
    else if (b >= 0xf1 && b <= 0xf3) len = 4;
    else if (b == 0xf4) len = 4, hi = 0x8f;
    bool ok = len > 0 && k + len <= text.size();
    for (std::size_t j = 1; ok && j < len; ++j) {
      const unsigned char c = byte(k + j);
      ok = j == 1 ? (c >= lo && c <= hi) : (c >= 0x80 && c <= 0xbf);
    }
    if (!ok) {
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
