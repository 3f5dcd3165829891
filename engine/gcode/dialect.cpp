#include "engine/gcode/dialect.h"

#include <algorithm>
#include <cmath>

namespace engine {

bool value_in_range(RealAddress address, double value, const DialectLimits& limits) {
  if (address == RealAddress::F) return value >= 0 && value <= std::max(limits.feed_max, limits.dwell_max_s);
  if (address == RealAddress::S) return value >= 0 && value <= limits.spindle_max_rpm;
  return std::fabs(value) <= limits.coordinate_max_abs_mm;
}

DialectLimits dialect_limits_for(const common::MachineProfile& machine) {
  DialectLimits limits;
  limits.block_length_max_chars = machine.block_length_max_chars;
  limits.program_name_max_chars = machine.program_name_max_chars;
  return limits;
}

}  // namespace engine
