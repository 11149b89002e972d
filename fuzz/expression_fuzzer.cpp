// libFuzzer target: the number-expression parser (core/model/expression). Any input is either a
// finite number or an ExpressionError; anything else (a crash, a sanitizer report, another
// exception, a stack overflow) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/model/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    magpend::EvaluateExpression(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const magpend::ExpressionError&) {
  }
  return 0;
}
