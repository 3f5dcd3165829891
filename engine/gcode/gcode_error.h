#pragma once
// GcodeError: why one line of a program was refused, with where (1-based line and column).
// The parser and the modal state return them; the simulator turns them into alarms, `post --check` prints them
// as "LINE:COLUMN: reason". Never thrown by the parser itself: a bad line is data, not an exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"

namespace engine {

enum class GcodeErrorKind : std::uint8_t {
  UnknownWord,         // an address letter or G/M code the dialect does not know (e.g. "Q5", "G81")
  MissingValue,        // an address without its number ("X", "CR=")
  BadNumber,           // a malformed number ("X1.2.3", "N-5", "G1.5")
  OutOfRange,          // a value beyond the dialect's limits (coordinate, feed, speed, T, D, N)
  ModalGroupConflict,  // two words of one modal group in a block ("G0 G1", "M3 M5")
  RepeatedWord,        // the same address twice in a block ("X1 X2")
  BlockTooLong,        // more characters than the machine's block length limit
  IllegalCharacter,    // a byte the control does not accept (8-bit, or outside the alphabet)
  BadHeader,           // "%..." or ";$PATH=" lines that break the punched-tape header rules
  BadArc,              // arc without centre/radius, end not on the circle, arc outside G17, ...
  StateError,          // a legal block the current state forbids (feed move with F0, G95 without S, ...)
};

/// Short name of a kind, e.g. "unknown word" (used in messages and alarms).
const char* to_string(GcodeErrorKind kind);

struct GcodeError {
  std::size_t line = 0;    // 1-based line number in the program (0 when not known)
  std::size_t column = 0;  // 1-based column of the offending word's first character (0: whole line)
  GcodeErrorKind kind = GcodeErrorKind::UnknownWord;
  std::string reason;  // one line, names the word and value, e.g. "value out of range: F200000"

  /// "LINE:COLUMN: reason" (the form `post --check` prints and tests match).
  std::string message() const;
};

/// An InputError (exit 2) carrying the GcodeError, for callers that stop at the first bad line.
class GcodeInputError : public common::InputError {
 public:
  GcodeInputError(const std::string& source, GcodeError error)
      : common::InputError(source.empty() ? error.message() : source + ":" + error.message()),
        error_(std::move(error)) {}
  const GcodeError& error() const { return error_; }

 private:
  GcodeError error_;
};

}  // namespace engine
