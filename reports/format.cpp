#include "reports/format.hpp"

#include <cmath>

#include "core/io/format.hpp"

namespace magpend::report {

std::string Num(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  return DisplayNumber(value, digits);
}

std::string JsonNum(const nlohmann::json& value, int digits) {
  return value.is_number() ? Num(value.get<double>(), digits) : "–";
}

}  // namespace magpend::report
