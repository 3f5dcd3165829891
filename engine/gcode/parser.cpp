#include "engine/gcode/parser.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "engine/gcode/header_lines.h"
#include "engine/gcode/r_expression.h"

namespace engine {
namespace {

char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }
bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

GcodeError make_error(std::size_t line, std::size_t column, GcodeErrorKind kind, std::string reason) {
  return GcodeError{line, column, kind, std::move(reason)};
}

// Lexes the words of one Normal line into a Block. Each method returns false after setting error_.
class WordLexer {
 public:
  WordLexer(std::string_view text, Block& block, const DialectLimits& limits)
      : text_(text), block_(block), limits_(limits) {}

  bool run() {
    if (!block_start()) return false;
    while (skip_blanks()) {
      if (text_[pos_] == ';') {
        block_.comment = printable(text_.substr(pos_ + 1));
        return true;
      }
      if (!word()) return false;
    }
    return call_stands_alone();
  }
  GcodeError error_;

 private:
  static std::string printable(std::string_view s) {
    std::string out;
    for (char c : s) {
      if (!is_control(c)) out.push_back(c);
    }
    return out;
  }
  bool skip_blanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || is_control(text_[pos_]))) ++pos_;
    return pos_ < text_.size();
  }
  std::size_t column() const { return pos_ + 1; }
  char peek(std::size_t ahead = 0) const {
    // Control bytes inside a word are skipped like the control does.
    std::size_t p = pos_;
    for (;;) {
      while (p < text_.size() && is_control(text_[p])) ++p;
      if (p >= text_.size()) return '\0';
      if (ahead == 0) return text_[p];
      --ahead;
      ++p;
    }
  }
  std::string token_at(std::size_t start) const {
    std::size_t end = start;
    while (end < text_.size() && text_[end] != ' ' && text_[end] != '\t' && text_[end] != ';' && end - start < 16) {
      ++end;
    }
    return printable(text_.substr(start, end - start));
  }
  bool fail(std::size_t col, GcodeErrorKind kind, std::string reason) {
    error_ = make_error(block_.line_number, col, kind, std::move(reason));
    return false;
  }

  // "/" (block skip) and ":" (a main block number in place of N) stand only at the start of a block.
  bool block_start() {
    if (!skip_blanks()) return true;
    if (text_[pos_] == '/') {
      block_.skippable = true;
      advance(1);
      if (!skip_blanks()) return true;
    }
    if (text_[pos_] == ':') {
      const std::size_t start = pos_;
      advance(1);
      if (!int_word(block_.n, ":", start, limits_.block_number_max)) return false;
      block_.main_block = true;
    }
    return true;
  }
  // True when the text at pos_ spells `name` (case-insensitive) not followed by a letter or digit (unless
  // the name ends in '=' or '('); moves past it.
  bool keyword(std::string_view name) {
    for (std::size_t k = 0; k < name.size(); ++k)
      if (upper(peek(k)) != name[k]) return false;
    const char last = name.back();
    if (last != '=' && last != '(' && std::isalnum(static_cast<unsigned char>(peek(name.size()))) != 0) return false;
    advance(name.size());
    return true;
  }
  bool keyword_word() {
    const std::size_t start = pos_;
    if (keyword("ADISPOS=")) return real_word(RealAddress::ADISPOS, "ADISPOS=", start, true);
    if (keyword("ADIS=")) return real_word(RealAddress::ADIS, "ADIS=", start, true);
    if (keyword("SOFT")) return acceleration(Acceleration::Soft, start);
    if (keyword("BRISK")) return acceleration(Acceleration::Brisk, start);
    if (keyword("MSG(")) return message(start);
    if (keyword("RET")) {
      if (block_.subprogram_return) return fail(start + 1, GcodeErrorKind::RepeatedWord, "repeated word RET");
      block_.subprogram_return.value = true;
      block_.subprogram_return.column = start + 1;
      return true;
    }
    return name_call(start);
  }
  // A word that is no keyword but could name a program ("CONTOUR_2": two letters first, letters, digits and
  // '_', at most the name limit) is a call by name; anything else is an unknown word.
  bool name_call(std::size_t start) {
    std::string name;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) != 0 || text_[pos_] == '_')) {
      name.push_back(upper(text_[pos_]));
      ++pos_;
    }
    const char after = pos_ < text_.size() ? text_[pos_] : ' ';
    if (name.size() > limits_.program_name_max_chars ||
        !(after == ' ' || after == '\t' || after == ';' || is_control(after)))
      return fail(start + 1, GcodeErrorKind::UnknownWord, "unknown word '" + token_at(start) + "'");
    return put_call(std::move(name), start, true);
  }
  // "L<digits>": a call of %_N_L<digits>_SPF (L1 .. L9999999; leading zeros make another name).
  bool l_call(std::size_t start) {
    advance(1);
    const std::string digits = number_text();
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 7)
      return fail(start + 1, GcodeErrorKind::BadNumber, "bad subprogram number L" + digits + " (L1 to L9999999)");
    return put_call("L" + digits, start, false);
  }
  bool put_call(std::string name, std::size_t start, bool by_name) {
    if (block_.call) {
      return fail(start + 1, by_name ? GcodeErrorKind::UnknownWord : GcodeErrorKind::RepeatedWord,
                  "a second subprogram call '" + token_at(start) + "' in one block");
    }
    block_.call = SubprogramCall{std::move(name), start + 1, by_name};
    return true;
  }
  // A call stands alone in its block but for N and P [P&O 2005, subroutines]; P is the call's passes only.
  bool call_stands_alone() {
    if (block_.p && !block_.call)
      return fail(block_.p.column, GcodeErrorKind::MissingValue,
                  "P (number of passes) needs a subprogram call in the block");
    if (!block_.call) return true;
    Block words_only = block_;
    words_only.n = {};
    words_only.p = {};
    words_only.call.reset();
    if (!words_only.has_words()) return true;
    const SubprogramCall& call = *block_.call;
    if (call.by_name)
      return fail(call.column, GcodeErrorKind::UnknownWord,
                  "unknown word '" + call.name +
                      "' (as a subprogram call it must stand alone in its block, with N and P only)");
    return fail(
        call.column, GcodeErrorKind::ModalGroupConflict,
        "the subprogram call " + call.name + " must stand alone in its block (N and P only) [P&O 2005, subroutines]");
  }
  bool acceleration(Acceleration mode, std::size_t start) {
    if (block_.acceleration) {
      return fail(start + 1, GcodeErrorKind::ModalGroupConflict,
                  *block_.acceleration == mode ? "repeated word " + token_at(start)
                                               : std::string("SOFT and BRISK are in one modal group"));
    }
    block_.acceleration.value = mode;
    block_.acceleration.column = start + 1;
    return true;
  }
  // MSG("text") or MSG(): the text between double quotes, then ')'.
  bool message(std::size_t start) {
    if (block_.message) return fail(start + 1, GcodeErrorKind::RepeatedWord, "repeated word MSG");
    std::string text;
    if (peek() == '"') {
      advance(1);
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (!is_control(text_[pos_])) text.push_back(text_[pos_]);
        ++pos_;
      }
      if (pos_ >= text_.size()) return fail(start + 1, GcodeErrorKind::BadNumber, "MSG text has no closing '\"'");
      ++pos_;
    }
    if (peek() != ')') return fail(start + 1, GcodeErrorKind::MissingValue, "MSG needs (\"text\") or ()");
    advance(1);
    block_.message = std::move(text);
    return true;
  }

  bool word() {
    const std::size_t start = pos_;
    const char letter = upper(text_[pos_]);
    if (std::isalpha(static_cast<unsigned char>(letter)) != 0 &&
        std::isalpha(static_cast<unsigned char>(peek(1))) != 0 && !(letter == 'C' && upper(peek(1)) == 'R') &&
        !(letter == 'S' && upper(peek(1)) == 'U'))
      return keyword_word();
    if (letter == 'C' && upper(peek(1)) == 'R' && peek(2) == '=') {
      advance(3);
      return real_word(RealAddress::CR, "CR=", start, true);
    }
    if (letter == 'S' && upper(peek(1)) == 'U' && upper(peek(2)) == 'P' && upper(peek(3)) == 'A' &&
        !std::isalnum(static_cast<unsigned char>(peek(4)))) {
      advance(4);
      return non_modal(NonModal::Supa, "SUPA", start);
    }
    if (letter == 'R' && is_digit(peek(1))) return r_assignment(start);
    if (letter == 'L' && is_digit(peek(1))) return l_call(start);
    if (letter == 'P' && is_digit(peek(1))) {
      advance(1);
      if (!int_word(block_.p, "P", start, 9999)) return false;
      if (*block_.p == 0)
        return fail(start + 1, GcodeErrorKind::OutOfRange, "value out of range: P0 (passes are 1 to 9999)");
      return true;
    }
    const bool letter_ok = std::string_view("NGMXYZIJKFSTD").find(letter) != std::string_view::npos;
    if (!letter_ok || std::isalpha(static_cast<unsigned char>(peek(1))) != 0) {
      return fail(start + 1, GcodeErrorKind::UnknownWord, "unknown word '" + token_at(start) + "'");
    }
    advance(1);
    switch (letter) {
      case 'X':
        return real_word(RealAddress::X, "X", start);
      case 'Y':
        return real_word(RealAddress::Y, "Y", start);
      case 'Z':
        return real_word(RealAddress::Z, "Z", start);
      case 'I':
        return real_word(RealAddress::I, "I", start);
      case 'J':
        return real_word(RealAddress::J, "J", start);
      case 'K':
        return real_word(RealAddress::K, "K", start);
      case 'F':
        return real_word(RealAddress::F, "F", start);
      case 'S':
        return real_word(RealAddress::S, "S", start);
      case 'N':
        return int_word(block_.n, "N", start, limits_.block_number_max);
      case 'T':
        return int_word(block_.t, "T", start, limits_.tool_number_max);
      case 'D':
        return int_word(block_.d, "D", start, limits_.offset_number_max);
      case 'G':
        return g_word(start);
      default:
        return m_word(start);
    }
  }
  void advance(std::size_t chars) {
    while (chars > 0 && pos_ < text_.size()) {
      if (!is_control(text_[pos_])) --chars;
      ++pos_;
    }
  }
  // Collects the characters of a number (control bytes skipped); returns them and moves past.
  std::string number_text() {
    std::string s;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_control(c)) {
        ++pos_;
        continue;
      }
      if (is_digit(c) || c == '.' || ((c == '-' || c == '+') && s.empty())) {
        s.push_back(c);
        ++pos_;
        continue;
      }
      break;
    }
    return s;
  }
  // A number, or after "=" an R-parameter expression ("X=R1+2": kept for the modal state to evaluate).
  bool real_word(RealAddress address, const char* name, std::size_t start, bool after_equals = false) {
    Word<double>& w = block_.real_word(address);
    if (w || block_.has_expression(address))
      return fail(start + 1, GcodeErrorKind::RepeatedWord, std::string("repeated word ") + name);
    if (!after_equals && peek() == '=') {  // "X=10" is read as "X10"
      advance(1);
      after_equals = true;
    }
    if (after_equals && !plain_number_follows()) return expression_word(address, name, start);
    const std::string s = number_text();
    if (s.empty() || s == "+" || s == "-") {
      return fail(start + 1, GcodeErrorKind::MissingValue, std::string("missing value after ") + name);
    }
    double v = 0;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
    const bool has_digit = s.find_first_of("0123456789") != std::string::npos;
    if (ec != std::errc() || ptr != s.data() + s.size() || !has_digit || s.size() > 20 || !std::isfinite(v)) {
      return fail(start + 1, GcodeErrorKind::BadNumber, std::string("bad number ") + name + s);
    }
    if (!value_in_range(address, v, limits_)) {
      return fail(start + 1, GcodeErrorKind::OutOfRange, std::string("value out of range: ") + name + s);
    }
    w.value = v;
    w.column = start + 1;
    return true;
  }
  // True when the characters up to the next blank, ';' or end are a signed decimal number.
  bool plain_number_follows() const {
    std::size_t p = pos_;
    if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
    const std::size_t digits = p;
    while (p < text_.size() && (is_digit(text_[p]) || text_[p] == '.')) ++p;
    return p > digits && (p >= text_.size() || text_[p] == ' ' || text_[p] == '\t' || text_[p] == ';' ||
                          is_control(text_[p]) || std::isalpha(static_cast<unsigned char>(text_[p])) != 0);
  }
  bool expression_word(RealAddress address, const char* name, std::size_t start) {
    if (pos_ >= text_.size() || text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == ';')
      return fail(start + 1, GcodeErrorKind::MissingValue, std::string("missing value after ") + name);
    const RExpressionScan scan = parse_r_expression(text_, pos_);
    if (!scan.error.empty())
      return fail(scan.error_at + 1, GcodeErrorKind::BadNumber,
                  std::string(name) + (name[1] ? "" : "=") + ": " + scan.error);
    block_.expressions.push_back(
        {address, ExpressionWord{std::string(text_.substr(pos_, scan.end - pos_)), start + 1}});
    pos_ = scan.end;
    return true;
  }
  // "R<n>=<expression>" (R0..R299).
  bool r_assignment(std::size_t start) {
    advance(1);
    long index = 0;
    if (!unsigned_int("R", start, 999999, index)) return false;
    std::string name(1, 'R');
    name += std::to_string(index);
    if (index >= static_cast<long>(kRParameterCount))
      return fail(start + 1, GcodeErrorKind::OutOfRange, name + " is beyond R299");
    if (peek() != '=') return fail(start + 1, GcodeErrorKind::MissingValue, name + " needs =<value>");
    advance(1);
    const RExpressionScan scan = parse_r_expression(text_, pos_);
    if (!scan.error.empty()) return fail(scan.error_at + 1, GcodeErrorKind::BadNumber, scan.error);
    if (scan.end == pos_) return fail(start + 1, GcodeErrorKind::MissingValue, "missing value after " + name + "=");
    block_.r_assignments.push_back(
        {static_cast<std::size_t>(index), std::string(text_.substr(pos_, scan.end - pos_)), start + 1});
    pos_ = scan.end;
    return true;
  }
  bool unsigned_int(const char* name, std::size_t start, long max, long& out) {
    const std::string s = number_text();
    if (s.empty()) return fail(start + 1, GcodeErrorKind::MissingValue, std::string("missing value after ") + name);
    if (s.find_first_not_of("0123456789") != std::string::npos) {
      return fail(start + 1, GcodeErrorKind::BadNumber,
                  std::string("bad number ") + name + s + ": an integer is required");
    }
    long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || v > max) {
      return fail(start + 1, GcodeErrorKind::OutOfRange,
                  std::string("value out of range: ") + name + s + " (at most " + std::to_string(max) + ")");
    }
    out = v;
    return true;
  }
  bool int_word(Word<long>& w, const char* name, std::size_t start, long max) {
    if (w) return fail(start + 1, GcodeErrorKind::RepeatedWord, std::string("repeated word ") + name);
    long v = 0;
    if (!unsigned_int(name, start, max, v)) return false;
    w.value = v;
    w.column = start + 1;
    return true;
  }
  bool non_modal(NonModal kind, const char* name, std::size_t start) {
    if (block_.non_modal) {
      return fail(start + 1, GcodeErrorKind::ModalGroupConflict,
                  std::string(name) + " and another non-modal function (G4/G53/SUPA) in one block");
    }
    block_.non_modal.value = kind;
    block_.non_modal.column = start + 1;
    return true;
  }
  bool g_word(std::size_t start) {
    long code = 0;
    if (!unsigned_int("G", start, 9999, code)) return false;
    if (code == 4) return non_modal(NonModal::Dwell, "G4", start);
    if (code == 9) {
      if (block_.exact_stop_once) return fail(start + 1, GcodeErrorKind::RepeatedWord, "repeated word G9");
      block_.exact_stop_once.value = true;
      block_.exact_stop_once.column = start + 1;
      return true;
    }
    if (code == 53) return non_modal(NonModal::MachineCoords, "G53", start);
    GGroup group;
    switch (code) {
      case 0:
      case 1:
      case 2:
      case 3:
        group = GGroup::Motion;
        break;
      case 17:
      case 18:
      case 19:
        group = GGroup::Plane;
        break;
      case 90:
      case 91:
        group = GGroup::Distance;
        break;
      case 70:
      case 71:
      case 700:
      case 710:
        group = GGroup::Units;
        break;
      case 94:
      case 95:
        group = GGroup::FeedMode;
        break;
      case 500:
      case 54:
      case 55:
      case 56:
      case 57:
        group = GGroup::WorkOffset;
        break;
      case 60:
      case 64:
      case 641:
        group = GGroup::PathMode;
        break;
      case 601:
      case 602:
        group = GGroup::StopWindow;
        break;
      case 40:
      case 41:
      case 42:
        group = GGroup::RadiusComp;
        break;
      case 450:
      case 451:
        group = GGroup::CornerMode;
        break;
      default:
        return fail(start + 1, GcodeErrorKind::UnknownWord, "unknown word 'G" + std::to_string(code) + "'");
    }
    return put_code(block_.g_word(group), static_cast<int>(code), 'G', start);
  }
  bool m_word(std::size_t start) {
    long code = 0;
    if (!unsigned_int("M", start, 9999, code)) return false;
    MGroup group;
    switch (code) {
      case 3:
      case 4:
      case 5:
        group = MGroup::Spindle;
        break;
      case 0:
      case 1:
      case 2:
      case 17:
      case 30:
        group = MGroup::Stop;
        break;
      case 7:
      case 8:
      case 9:
        group = MGroup::Coolant;
        break;
      case 6:
        group = MGroup::ToolChange;
        break;
      default:
        return fail(start + 1, GcodeErrorKind::UnknownWord, "unknown word 'M" + std::to_string(code) + "'");
    }
    return put_code(block_.m_word(group), static_cast<int>(code), 'M', start);
  }
  bool put_code(Word<int>& w, int code, char letter, std::size_t start) {
    std::string name(1, letter);
    name += std::to_string(code);
    if (w && *w == code) return fail(start + 1, GcodeErrorKind::RepeatedWord, "repeated word " + name);
    if (w) {
      std::string reason(1, letter);
      reason += std::to_string(*w);
      reason += " and " + name + " are in one modal group";
      return fail(start + 1, GcodeErrorKind::ModalGroupConflict, reason);
    }
    w.value = code;
    w.column = start + 1;
    return true;
  }

  std::string_view text_;
  Block& block_;
  const DialectLimits& limits_;
  std::size_t pos_ = 0;
};

}  // namespace

GcodeError block_too_long_error(std::size_t line_number, std::size_t length_chars, const DialectLimits& limits) {
  return make_error(line_number, limits.block_length_max_chars + 1, GcodeErrorKind::BlockTooLong,
                    "block too long: " + std::to_string(length_chars) + " characters, the limit is " +
                        std::to_string(limits.block_length_max_chars));
}

ParseResult parse_block(std::string_view line, std::size_t line_number, const DialectLimits& limits) {
  Block block;
  block.line_number = line_number;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto u = static_cast<unsigned char>(line[i]);
    if (u >= 0x7F) {
      return {make_error(line_number, i + 1, GcodeErrorKind::IllegalCharacter,
                         "illegal character (byte " + std::to_string(u) + "): only 7-bit ASCII is accepted")};
    }
    if (u >= 0x20) ++block.length_chars;
  }
  if (block.length_chars > limits.block_length_max_chars) {
    return {block_too_long_error(line_number, block.length_chars, limits)};
  }
  std::size_t first = 0;
  while (first < line.size() && is_control(line[first])) ++first;
  const std::string_view text = line.substr(first);
  if (!text.empty() && text[0] == '%') return parse_header_line(text, std::move(block), limits);
  if (text.compare(0, 7, ";$PATH=") == 0) return parse_path_line(text, std::move(block));
  WordLexer lexer(line, block, limits);
  if (!lexer.run()) return {lexer.error_};
  return {std::move(block)};
}

}  // namespace engine
