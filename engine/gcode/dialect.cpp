#include "engine/gcode/dialect.h"

namespace engine {

DialectLimits dialect_limits_for(const common::MachineProfile& machine) {
  DialectLimits limits;
  limits.block_length_max_chars = machine.block_length_max_chars;
  limits.program_name_max_chars = machine.program_name_max_chars;
  return limits;
}

}  // namespace engine
