#include "core/io/number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace magpend {

NumberPrefix ParseNumberPrefix(std::string_view text) {
  NumberPrefix p;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, p.value, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    p.out_of_range = true;
    p.length = static_cast<std::size_t>(r.ptr - text.data());
    return p;
  }
  // from_chars also reads "nan" and "inf": they are not numbers here.
  if (r.ec != std::errc() || !std::isfinite(p.value)) return NumberPrefix{};
  p.length = static_cast<std::size_t>(r.ptr - text.data());
  return p;
}

std::optional<double> ParseNumber(std::string_view text, NumberError* why) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v, std::chars_format::general);
  NumberError e = NumberError::kNotANumber;
  if (r.ptr != end || text.empty())
    e = NumberError::kNotANumber;
  else if (r.ec == std::errc::result_out_of_range)
    e = NumberError::kOutOfRange;
  else if (r.ec == std::errc() && !std::isfinite(v))
    e = NumberError::kNotFinite;
  else if (r.ec == std::errc())
    return v;
  if (why != nullptr) *why = e;
  return std::nullopt;
}

}  // namespace magpend
