#include "engine/gcode/r_expression.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace engine {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// One pass of recursive descent over the expression. Without `r` it only checks the syntax (R values read
// as 0, no domain errors); with `r` it evaluates. The first error stops it.
class Evaluator {
 public:
  Evaluator(std::string_view text, std::size_t start, const RParameters* r) : text_(text), pos_(start), r_(r) {}

  double run() {
    const double v = expression();
    if (ok() && !at_end()) fail("unexpected '" + std::string(1, text_[pos_]) + "' in an expression");
    if (ok() && r_ && !std::isfinite(v)) fail("the expression's value is not finite");
    return v;
  }
  bool ok() const { return error_.empty(); }
  std::size_t pos() const { return pos_; }
  std::size_t error_at() const { return error_at_; }
  const std::string& error() const { return error_; }

 private:
  // Blanks end the expression outside parentheses and are skipped inside them.
  void skip_inner_blanks() {
    if (depth_ == 0) return;
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool at_end() const {
    return pos_ >= text_.size() || text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == ';';
  }
  char peek() {
    skip_inner_blanks();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  double fail(std::string why) {
    if (ok()) error_ = std::move(why), error_at_ = pos_;
    return 0;
  }
  double domain(bool bad, const char* why, double value) {
    if (r_ && bad) return fail(why);
    return value;
  }

  double expression() {
    double v = term();
    for (char c = peek(); ok() && (c == '+' || c == '-'); c = peek()) {
      ++pos_;
      const double t = term();
      v = c == '+' ? v + t : v - t;
    }
    return v;
  }
  double term() {
    double v = factor();
    for (char c = peek(); ok() && (c == '*' || c == '/'); c = peek()) {
      ++pos_;
      const std::size_t at = pos_;
      const double f = factor();
      if (c == '*') {
        v *= f;
      } else if (r_ && f == 0) {
        pos_ = at;
        return fail("division by zero");
      } else {
        v = r_ ? v / f : 0;
      }
    }
    return v;
  }
  double factor() {
    const char c = peek();
    if (c == '+' || c == '-') {
      ++pos_;
      const double v = factor();
      return c == '-' ? -v : v;
    }
    if (c == '(') {
      ++pos_;
      ++depth_;
      const double v = expression();
      if (ok() && peek() != ')') return fail("missing ')'");
      --depth_;
      ++pos_;
      return v;
    }
    if (is_digit(c) || c == '.') return number();
    if (upper(c) == 'R' && (is_digit(text_[pos_ + 1 < text_.size() ? pos_ + 1 : pos_]))) return parameter();
    if (std::isalpha(static_cast<unsigned char>(c)) != 0) return function();
    if (c == '\0' || at_end()) return fail("missing value in an expression");
    return fail("unexpected '" + std::string(1, c) + "' in an expression");
  }
  double number() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (is_digit(text_[pos_]) || text_[pos_] == '.')) ++pos_;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, v);
    if (ec != std::errc() || ptr != text_.data() + pos_ || pos_ - start > 20) {
      std::string why = "bad number '";
      why += text_.substr(start, pos_ - start);
      why += '\'';
      pos_ = start;
      return fail(why);
    }
    return v;
  }
  double parameter() {
    const std::size_t start = pos_++;
    long index = 0;
    const std::size_t digits = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) index = std::min(index * 10 + (text_[pos_++] - '0'), 100000L);
    if (index >= static_cast<long>(kRParameterCount)) {
      std::string why(1, 'R');
      why += text_.substr(digits, pos_ - digits);
      why += " is beyond R299";
      pos_ = start;
      return fail(why);
    }
    return r_ ? (*r_)[static_cast<std::size_t>(index)] : 0;
  }
  double function() {
    const std::size_t start = pos_;
    std::string name;
    while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_])) != 0)
      name += upper(text_[pos_++]);
    if (pos_ >= text_.size() || text_[pos_] != '(') {
      pos_ = start;
      return fail("unknown name '" + name + "' in an expression");
    }
    ++pos_;
    ++depth_;
    const double a = expression();
    double b = 0;
    const bool two = name == "ATAN2";
    if (two && ok()) {
      if (peek() != ',') return fail("ATAN2 needs two values");
      ++pos_;
      b = expression();
    }
    if (ok() && peek() != ')') return fail("missing ')'");
    if (!ok()) return 0;
    --depth_;
    ++pos_;
    if (name == "SIN") return std::sin(a * kDegree);
    if (name == "COS") return std::cos(a * kDegree);
    if (name == "TAN") return std::tan(a * kDegree);
    if (name == "ASIN") return domain(std::fabs(a) > 1, "ASIN of a value beyond 1", std::asin(a) / kDegree);
    if (name == "ACOS") return domain(std::fabs(a) > 1, "ACOS of a value beyond 1", std::acos(a) / kDegree);
    if (name == "ATAN2") return std::atan2(a, b) / kDegree;
    if (name == "SQRT") return domain(a < 0, "SQRT of a negative value", std::sqrt(std::max(a, 0.0)));
    if (name == "POT") return a * a;
    if (name == "ABS") return std::fabs(a);
    if (name == "TRUNC") return std::trunc(a);
    if (name == "LN") return domain(a <= 0, "LN of a value not above 0", std::log(a > 0 ? a : 1));
    if (name == "EXP") return std::exp(a);
    pos_ = start;
    return fail("unknown function '" + name + "'");
  }

  std::string_view text_;
  std::size_t pos_;
  const RParameters* r_;
  int depth_ = 0;
  std::string error_;
  std::size_t error_at_ = 0;
};

}  // namespace

RExpressionScan parse_r_expression(std::string_view text, std::size_t start) {
  Evaluator e(text, start, nullptr);
  e.run();
  RExpressionScan scan;
  scan.end = e.pos();
  if (!e.ok()) scan.error = e.error(), scan.error_at = e.error_at();
  return scan;
}

std::optional<double> evaluate_r_expression(std::string_view expression, const RParameters& r, std::string* why) {
  Evaluator e(expression, 0, &r);
  const double v = e.run();
  if (!e.ok()) {
    if (why) *why = e.error();
    return std::nullopt;
  }
  return v;
}

}  // namespace engine
