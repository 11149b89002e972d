// number.hpp: the one parser of numbers written as text (tables, logs, expressions, settings).
//
// The rules are those of std::from_chars in general format, with non-finite values refused: an
// optional '-', decimal digits with an optional '.', an optional exponent (e or E, an optional
// sign, digits). Nothing else is a number: no leading or trailing blanks, no '+' before the
// number, no hex floats, no "nan", "inf" or "infinity", and no value outside the range of a
// double (1e999 and 1e-400 alike; strtod would give inf and 0). The result does not depend on the
// locale, so a decimal comma is never a decimal point (readers that accept one convert first).
//
//   std::optional<double> v = ParseNumber("2.5e-3");       // 0.0025
//   ParseNumber(" 1"), ParseNumber("nan"), ParseNumber("0x1p3");  // nullopt
//   NumberPrefix p = *ParseNumberPrefix("2.5*pi");         // {2.5, 3}
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace magpend {

// Why a text is not a number, for readers whose messages tell the cases apart.
enum class NumberError {
  kNotANumber,  // not of the form above ("abc", " 1", "+1", "0x1p3", "")
  kNotFinite,   // "nan", "inf" or "infinity" (any case, with an optional '-')
  kOutOfRange,  // of the form above, but beyond a double ("1e999", "1e-400")
};

// The value of `text` when all of it is one finite number by the rules above; nullopt otherwise,
// with the reason in *why when given.
std::optional<double> ParseNumber(std::string_view text, NumberError* why = nullptr);

// The number at the start of `text` (for a tokenizer): its value and how many characters it
// takes. `out_of_range` is set when the characters form a number a double cannot hold.
struct NumberPrefix {
  double value = 0.0;
  std::size_t length = 0;  // 0: no number starts there
  bool out_of_range = false;
};
NumberPrefix ParseNumberPrefix(std::string_view text);

}  // namespace magpend
