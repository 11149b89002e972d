// format.hpp: numbers as text, in one place. Each helper prints exactly what the printf
// conversion named beside it prints (the C locale's '.', "inf", "nan"), so text built from them is
// byte-identical to text built with snprintf.
//
//   FormatNumber(0.52359877, 6)                  // "0.523599"     %.6g
//   FormatNumber(1e-3, 4, Sign::kAlways)         // "+0.001"       %+.4g
//   FormatFixed(-0.5, 3)                         // "-0.500"       %.3f
//   DisplayNumber(-0.5, 3)                       // "−0.5"         %.3g, true minus
//   PadLeft(FormatNumber(2.5, 6), 8)             // "     2.5"     %8.6g
//   PadRight("beta", 6)                          // "beta  "       %-6s
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace magpend {

// Whether a non-negative number gets a '+' (printf's '+' flag).
enum class Sign { kNegativeOnly, kAlways };

// v with `significant` significant digits, %g-style: fixed or exponent notation, whichever is
// shorter, trailing zeros dropped (printf "%.*g"; significant 0 counts as 1).
std::string FormatNumber(double v, int significant = 6, Sign sign = Sign::kNegativeOnly);

// FormatNumber for a reader: the same digits with a true minus sign (U+2212), as figures and the
// report print numbers; −0 is written "0".
std::string DisplayNumber(double v, int significant = 6);

// v with `decimals` digits after the point (printf "%.*f").
std::string FormatFixed(double v, int decimals, Sign sign = Sign::kNegativeOnly);

// text right-aligned in a field of `width` characters (printf "%*s"); longer text is not cut.
// Widths count bytes, as printf's do.
std::string PadLeft(std::string_view text, std::size_t width);

// text left-aligned in a field of `width` characters (printf "%-*s"); longer text is not cut.
std::string PadRight(std::string_view text, std::size_t width);

}  // namespace magpend
