// expression.hpp: numbers written as short arithmetic, so a spec can say `alpha_rad: pi/6`.
//
// Grammar (recursive descent): sum := product (('+'|'-') product)*;  product := unary (('*'|'/')
// unary)*;  unary := ('+'|'-') unary | power;  power := atom ('^' unary)?;  atom := number | 'pi' |
// 'sqrt' '(' sum ')' | '(' sum ')'. A trailing `deg` multiplies the whole value by π/180, so
// `30 deg` equals `pi/6`. Whitespace is ignored. Anything else is an error that names its column.
//
// Bounded: a text longer than kMaxExpressionLength bytes, or nested deeper than
// kMaxExpressionDepth levels (parentheses, signs and powers each add one), is an error at the
// place where the limit is reached, so no input recurses without end.
//
//   double a = magpend::EvaluateExpression("pi/10");   // 0.3141592653589793
//   magpend::EvaluateExpression("2*(1+");               // throws ExpressionError
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace magpend {

class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, std::size_t column)
      : std::runtime_error(message), column_(column) {}
  // 0-based offset in the expression text where the problem was found.
  [[nodiscard]] std::size_t column() const { return column_; }

 private:
  std::size_t column_;
};

inline constexpr std::size_t kMaxExpressionLength = 1000;
inline constexpr int kMaxExpressionDepth = 100;

// Evaluates text; throws ExpressionError for a syntax error, a non-finite result or
// an expression beyond the limits above.
double EvaluateExpression(std::string_view text);

}  // namespace magpend
