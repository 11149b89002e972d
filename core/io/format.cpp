#include "core/io/format.hpp"

#include <cstdio>

namespace magpend {
namespace {

// printf of one double with a precision, into a string of the exact length ("%.*f" of 1e308 has
// over 300 characters).
std::string Print(const char* format, int precision, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, precision, v);
  if (n < 0) return {};
  if (static_cast<std::size_t>(n) < sizeof buf)
    return std::string(buf, static_cast<std::size_t>(n));
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), format, precision, v);
  s.resize(static_cast<std::size_t>(n));
  return s;
}

}  // namespace

std::string FormatNumber(double v, int significant, Sign sign) {
  return Print(sign == Sign::kAlways ? "%+.*g" : "%.*g", significant, v);
}

std::string DisplayNumber(double v, int significant) {
  // −0 (e.g. a root at −1e-17 rounded for a label) reads as zero.
  std::string s = FormatNumber(v == 0.0 ? 0.0 : v, significant);
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string FormatFixed(double v, int decimals, Sign sign) {
  return Print(sign == Sign::kAlways ? "%+.*f" : "%.*f", decimals, v);
}

std::string PadLeft(std::string_view text, std::size_t width) {
  std::string s;
  if (text.size() < width) s.assign(width - text.size(), ' ');
  s.append(text);
  return s;
}

std::string PadRight(std::string_view text, std::size_t width) {
  std::string s(text);
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

}  // namespace magpend
