#pragma once
// Lexer and parser of one line of the 802D dialect (docs/gcode-dialect.md):
//   [%_N_NAME_MPF] | [;$PATH=/_N_MPF_DIR] | [N<int>] {word} [;comment]
//   word := G<int> | M<int> | X|Y|Z|I|J|K|F|S <number> | CR=<number> | T<int> | D<int> | SUPA
// Spaces separate words but are optional ("G1X10Y5" is accepted); addresses are case-insensitive.
// Leader/trailer bytes below 0x20 (CR, NUL, DC1, EOT ...) are skipped wherever they appear; LF never reaches
// here (it ends the line). Bytes 0x7F and above are refused (7-bit ASCII).
#include <cstddef>
#include <string_view>
#include <variant>

#include "engine/gcode/block.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/gcode_error.h"

namespace engine {

/// Either the parsed block or the first error found in the line.
struct ParseResult {
  std::variant<Block, GcodeError> value;
  bool ok() const { return std::holds_alternative<Block>(value); }
  const Block& block() const { return std::get<Block>(value); }
  Block& block() { return std::get<Block>(value); }
  const GcodeError& error() const { return std::get<GcodeError>(value); }
};

/// Parses one line (without its LF) numbered `line_number` (1-based). Checks syntax, ranges, repeated words,
/// modal-group conflicts and the block length; the state-dependent checks are ModalState::apply()'s.
/// O(length); never throws for any input bytes.
ParseResult parse_block(std::string_view line, std::size_t line_number, const DialectLimits& limits);

/// The BlockTooLong error for a line of `length_chars` characters (for readers whose LineSplitter kept only
/// the first limit + 1 characters of a longer line).
GcodeError block_too_long_error(std::size_t line_number, std::size_t length_chars, const DialectLimits& limits);

}  // namespace engine
