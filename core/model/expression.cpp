#include "core/model/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "core/io/number.hpp"
#include "core/io/utf8.hpp"

namespace magpend {
namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  double Parse() {
    if (s_.size() > kMaxExpressionLength)
      throw ExpressionError("an expression of " + std::to_string(s_.size()) +
                                " bytes is longer than the " +
                                std::to_string(kMaxExpressionLength) + " allowed",
                            0);
    double v = Sum();
    Skip();
    if (Accept("deg")) v *= std::numbers::pi / 180.0;
    Skip();
    if (pos_ != s_.size()) Fail("unexpected '" + Character() + "'");
    if (!std::isfinite(v)) throw ExpressionError("expression is not a finite number", 0);
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    // The text is quoted whole when short, else about 60 bytes around the column (not splitting
    // a UTF-8 character).
    std::string quoted(s_);
    if (quoted.size() > 60) {
      const auto continuation = [&](std::size_t k) {
        return k < s_.size() && (static_cast<unsigned char>(s_[k]) & 0xC0) == 0x80;
      };
      std::size_t from = pos_ > 30 ? pos_ - 30 : 0, to = std::min(s_.size(), from + 60);
      while (from > 0 && continuation(from)) --from;
      while (continuation(to)) ++to;
      quoted = (from > 0 ? "…" : "") + std::string(s_.substr(from, to - from)) +
               (to < s_.size() ? "…" : "");
    }
    throw ExpressionError(what + " at column " + std::to_string(pos_ + 1) + " of '" + quoted + "'",
                          pos_);
  }
  // Every nested sub-expression passes through Unary(), which counts its depth.
  struct DepthGuard {
    explicit DepthGuard(Parser* p) : parser(p) {
      if (++parser->depth_ > kMaxExpressionDepth)
        parser->Fail("expression nested deeper than " + std::to_string(kMaxExpressionDepth) +
                     " levels (parentheses, signs or powers)");
    }
    ~DepthGuard() { --parser->depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser* parser;
  };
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
    const DepthGuard guard(this);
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
      const NumberPrefix n = ParseNumberPrefix(s_.substr(pos_));
      if (n.out_of_range) Fail("number out of the range of a double");
      if (n.length == 0) Fail("malformed number");
      pos_ += n.length;
      return n.value;
    }
    if (pos_ >= s_.size()) Fail("unexpected end of expression");
    Fail("unexpected '" + Character() + "'");
  }
  // The character at pos_: one UTF-8 sequence, or the single byte where none starts.
  std::string Character() const {
    const std::size_t n = Utf8SequenceLength(s_, pos_);
    return std::string(s_.substr(pos_, n == 0 ? 1 : n));
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double EvaluateExpression(std::string_view text) { return Parser(text).Parse(); }

}  // namespace magpend
