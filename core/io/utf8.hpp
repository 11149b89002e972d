// utf8.hpp: where text stops being valid UTF-8, so that a reader can name the line and column
// before the text reaches a JSON writer (which refuses invalid UTF-8) or a figure's labels.
//
// Valid means well-formed UTF-8 as RFC 3629 defines it: no overlong forms, no surrogates
// (U+D800–U+DFFF), nothing above U+10FFFF, no truncated sequence. Header-only.
//
//   if (auto bad = magpend::FindInvalidUtf8(text)) std::cerr << bad->line << ":" << bad->column;
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace magpend {

struct Utf8Problem {
  std::size_t offset = 0;  // byte offset of the first byte that is not part of valid UTF-8
  int line = 1;            // 1-based line of that byte
  int column = 1;          // 1-based column, in characters of the valid text before it
  unsigned char byte = 0;  // the offending byte
  // "invalid UTF-8 byte 0xFC" (and what the file seems to be instead, where that is clear).
  [[nodiscard]] std::string Describe() const {
    static const char* kHex = "0123456789ABCDEF";
    std::string s = "invalid UTF-8 byte 0x";
    s += kHex[byte >> 4];
    s += kHex[byte & 15];
    if (offset == 0 && (byte == 0xFE || byte == 0xFF))
      s += " (the file starts with a UTF-16 byte-order mark: save it as UTF-8)";
    else if (byte >= 0xA0)
      s += " (a Latin-1 or Windows-1252 character? save the file as UTF-8)";
    return s;
  }
};

// The length of the valid UTF-8 sequence starting at s[i], or 0 when none starts there.
inline std::size_t Utf8SequenceLength(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

// The first place where `text` is not valid UTF-8, or nullopt when all of it is.
inline std::optional<Utf8Problem> FindInvalidUtf8(std::string_view text) {
  Utf8Problem p;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = Utf8SequenceLength(text, i);
    if (n == 0) {
      p.offset = i;
      p.byte = static_cast<unsigned char>(text[i]);
      return p;
    }
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
    i += n;
  }
  return std::nullopt;
}

inline bool IsValidUtf8(std::string_view text) { return !FindInvalidUtf8(text).has_value(); }

}  // namespace magpend
