// text_encoding.hpp: the text encodings a log's names may arrive in, and conversion to UTF-8.
//
// LabVIEW writes a file's text (channel names, units, comments) in the code page of the Windows
// system it runs on: Windows-1250 on a Polish, Czech or Hungarian system, Windows-1252 in Western
// Europe; a file does not say which. A byte sequence that is not valid UTF-8 is the cue that the
// text is in a code page; the reader then asks the user to name it (there is no reliable guess).
//
// Whether a text is valid UTF-8, and where it stops being so, is core/io/utf8.hpp's (one
// validator for the project).
//
//   std::string utf8 = ToUtf8("K\xB9t", TextEncoding::kWindows1250);   // "Kąt"
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/io/utf8.hpp"

namespace magpend {

enum class TextEncoding { kUtf8, kWindows1250, kWindows1252 };

// "utf-8", "windows-1250", "windows-1252" (also "utf8", "cp1250", "cp1252", any case); nullopt
// for anything else.
std::optional<TextEncoding> ParseTextEncoding(std::string_view name);
const char* TextEncodingName(TextEncoding e);  // "utf-8", "windows-1250", "windows-1252"
// The names ParseTextEncoding accepts, for messages: "utf-8, windows-1250, windows-1252".
const char* TextEncodingChoices();

// Thrown by ToUtf8 for a byte the code page leaves undefined (e.g. 0x81 in Windows-1252) or for
// invalid UTF-8 when the encoding is UTF-8; the message names the byte and the encoding.
class EncodingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// s converted from `from` to UTF-8 (UTF-8 is checked and returned as it is).
std::string ToUtf8(std::string_view s, TextEncoding from);

// s with every byte that is not part of valid UTF-8 written as \xHH: safe to print in a message
// whatever the text's encoding.
std::string PrintableUtf8(std::string_view s);

}  // namespace magpend
