#include "core/model/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

namespace magpend {
namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  double Parse() {
    double v = Sum();
    Skip();
    if (Accept("deg")) v *= std::numbers::pi / 180.0;
    Skip();
    if (pos_ != s_.size()) Fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    if (!std::isfinite(v)) throw ExpressionError("expression is not a finite number", 0);
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw ExpressionError(
        what + " at column " + std::to_string(pos_ + 1) + " of '" + std::string(s_) + "'", pos_);
  }
  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool Accept(std::string_view token) {
    Skip();
    if (s_.substr(pos_, token.size()) != token) return false;
    // A word token must not be the prefix of a longer identifier ("pix").
    const std::size_t end = pos_ + token.size();
    if (std::isalpha(static_cast<unsigned char>(token.back())) && end < s_.size() &&
        std::isalnum(static_cast<unsigned char>(s_[end])))
      return false;
    pos_ = end;
    return true;
  }
  void Expect(char c) {
    if (!Accept(std::string_view(&c, 1))) Fail(std::string("expected '") + c + "'");
  }
  double Sum() {
    double v = Product();
    for (;;) {
      if (Accept("+"))
        v += Product();
      else if (Accept("-"))
        v -= Product();
      else
        return v;
    }
  }
  double Product() {
    double v = Unary();
    for (;;) {
      if (Accept("*")) {
        v *= Unary();
      } else if (Accept("/")) {
        const std::size_t at = pos_;
        const double d = Unary();
        if (d == 0.0) {
          pos_ = at;
          Fail("division by zero");
        }
        v /= d;
      } else {
        return v;
      }
    }
  }
  double Unary() {
    if (Accept("-")) return -Unary();
    if (Accept("+")) return Unary();
    return Power();
  }
  double Power() {
    const double base = Atom();
    if (Accept("^")) return std::pow(base, Unary());
    return base;
  }
  double Atom() {
    Skip();
    if (Accept("(")) {
      const double v = Sum();
      Expect(')');
      return v;
    }
    if (Accept("pi")) return std::numbers::pi;
    if (Accept("sqrt")) {
      Expect('(');
      const std::size_t at = pos_;
      const double v = Sum();
      Expect(')');
      if (v < 0) {
        pos_ = at;
        Fail("square root of a negative number");
      }
      return std::sqrt(v);
    }
    if (pos_ < s_.size() &&
        (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) {
      const std::string rest(s_.substr(pos_));
      char* end = nullptr;
      const double v = std::strtod(rest.c_str(), &end);
      if (end == rest.c_str()) Fail("malformed number");
      pos_ += static_cast<std::size_t>(end - rest.c_str());
      return v;
    }
    if (pos_ >= s_.size()) Fail("unexpected end of expression");
    Fail("unexpected '" + std::string(1, s_[pos_]) + "'");
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

double EvaluateExpression(std::string_view text) { return Parser(text).Parse(); }

}  // namespace magpend
