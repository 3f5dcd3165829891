#include "engine/gcode/gcode_error.h"

namespace engine {

const char* to_string(GcodeErrorKind kind) {
  switch (kind) {
    case GcodeErrorKind::UnknownWord:
      return "unknown word";
    case GcodeErrorKind::MissingValue:
      return "missing value";
    case GcodeErrorKind::BadNumber:
      return "bad number";
    case GcodeErrorKind::OutOfRange:
      return "value out of range";
    case GcodeErrorKind::ModalGroupConflict:
      return "modal group conflict";
    case GcodeErrorKind::RepeatedWord:
      return "repeated word";
    case GcodeErrorKind::BlockTooLong:
      return "block too long";
    case GcodeErrorKind::IllegalCharacter:
      return "illegal character";
    case GcodeErrorKind::BadHeader:
      return "bad header";
    case GcodeErrorKind::BadArc:
      return "bad arc";
    case GcodeErrorKind::StateError:
      return "not allowed in this state";
  }
  return "error";
}

std::string GcodeError::message() const { return std::to_string(line) + ":" + std::to_string(column) + ": " + reason; }

}  // namespace engine
