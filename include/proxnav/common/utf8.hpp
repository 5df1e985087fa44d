// UTF-8 well-formedness: the length of the sequence at a byte, and the first byte of a text that
// is not part of a well-formed sequence. For loaders (ids and names end up in JSON, which must
// be UTF-8) and for printable().
#pragma once

#include <cstddef>
#include <string_view>

namespace proxnav {

/// Length (1..4) of the well-formed UTF-8 sequence starting at text[k], or 0 when there is none
/// there (a stray continuation byte, an overlong form, a surrogate, a code point above U+10FFFF
/// or a sequence cut short). Unicode 15, table 3-7.
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t k) {
  auto byte = [&](std::size_t j) { return static_cast<unsigned char>(text[j]); };
  const unsigned char b = byte(k);
  if (b < 0x80) return 1;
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
  if (len == 0 || k + len > text.size()) return 0;
  for (std::size_t j = 1; j < len; ++j) {
    const unsigned char c = byte(k + j);
    if (j == 1 ? (c < lo || c > hi) : (c < 0x80 || c > 0xbf)) return 0;
  }
  return len;
}

/// Offset of the first byte of `text` that starts no well-formed UTF-8 sequence, or npos when
/// the whole text is well-formed UTF-8.
inline std::size_t first_invalid_utf8(std::string_view text) {
  for (std::size_t k = 0; k < text.size();) {
    const std::size_t len = utf8_sequence_length(text, k);
    if (len == 0) return k;
    k += len;
  }
  return std::string_view::npos;
}

}  // namespace proxnav
