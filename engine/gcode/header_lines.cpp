#include "engine/gcode/header_lines.h"

#include <cctype>
#include <string>

#include "engine/gcode/program_name.h"

namespace engine {
namespace {

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20; }

GcodeError make_error(std::size_t line, std::size_t column, GcodeErrorKind kind, std::string reason) {
  return GcodeError{line, column, kind, std::move(reason)};
}

}  // namespace

// "%_N_NAME_MPF" (or _SPF) in column 1, or the short forms "%NAME_MPF" and "%MPF123" (840D HMI Advanced
// 03/04, punched-tape format: read as well as the long one).
ParseResult parse_header_line(std::string_view text, Block block, const DialectLimits& limits) {
  const std::size_t line = block.line_number;
  std::string clean;
  for (char c : text) {
    if (!is_control(c)) clean.push_back(c);
  }
  while (!clean.empty() && (clean.back() == ' ' || clean.back() == '\t')) clean.pop_back();
  const bool numbered = clean.size() > 4 && (clean.compare(1, 3, "MPF") == 0 || clean.compare(1, 3, "SPF") == 0) &&
                        clean.find_first_not_of("0123456789", 4) == std::string::npos;
  if (numbered) {
    block.kind = BlockKind::Header;
    block.program_name = clean.substr(1);
    block.program_suffix = clean.substr(1, 3);
    return {std::move(block)};
  }
  const bool long_form = clean.compare(0, 4, "%_N_") == 0;
  if (clean.size() < (long_form ? 9u : 6u)) {
    return {make_error(line, 1, GcodeErrorKind::BadHeader,
                       "bad header '" + clean + "': expected %_N_NAME_MPF, %NAME_MPF or %MPF<number>")};
  }
  const std::string suffix = clean.substr(clean.size() - 4);
  if (suffix != "_MPF" && suffix != "_SPF") {
    return {make_error(line, clean.size() - 3, GcodeErrorKind::BadHeader,
                       "bad header '" + clean + "': the name must end in _MPF or _SPF")};
  }
  const std::size_t first = long_form ? 4 : 1;
  const std::string name = clean.substr(first, clean.size() - 4 - first);
  // A subprogram may also be named L<number> (L1 .. L9999999), called as "L123" [P&O 2005, subroutines].
  const bool l_number = suffix == "_SPF" && name.size() >= 2 && name.size() <= 8 &&
                        (name[0] == 'L' || name[0] == 'l') &&
                        name.find_first_not_of("0123456789", 1) == std::string::npos;
  if (const std::string problem = program_name_problem(name, limits.program_name_max_chars);
      !problem.empty() && !l_number) {
    return {make_error(line, first + 1, GcodeErrorKind::BadHeader, "bad header: " + problem)};
  }
  block.kind = BlockKind::Header;
  block.program_name = name;
  block.program_suffix = suffix.substr(1);
  return {std::move(block)};
}

ParseResult parse_path_line(std::string_view text, Block block) {
  std::string value(text.substr(7));
  while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.pop_back();
  for (std::size_t i = 0; i < value.size(); ++i) {
    const char c = value[i];
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_' && c != '/') {
      return {make_error(block.line_number, 8 + i, GcodeErrorKind::BadHeader,
                         "bad path line: '" + std::string(1, c) + "' in " + value)};
    }
  }
  if (value.compare(0, 4, "/_N_") != 0) {
    return {make_error(block.line_number, 8, GcodeErrorKind::BadHeader,
                       "bad path line: '" + value + "' does not start with /_N_")};
  }
  block.kind = BlockKind::Path;
  block.path = value;
  block.comment = std::string(text.substr(1));
  return {std::move(block)};
}

}  // namespace engine
