#pragma once
// DialectLimits: what the SINUMERIK 802D dialect as spiraldnc uses it accepts, as numbers taken from the
// machine profile (block length) or chosen conservatively (value ranges). The parser and the modal state
// check against them; the writer never produces a block beyond them. See docs/gcode-dialect.md.
#include <cstddef>

#include "common/machine_profile.h"
#include "engine/gcode/block.h"

namespace engine {

struct DialectLimits {
  std::size_t block_length_max_chars = 200;  // characters of a block without its line end (802D: 200)
  std::size_t program_name_max_chars = 16;   // NAME of %_N_NAME_MPF (802D: 16, the first two letters)
  double coordinate_max_abs_mm = 99999.999;  // X Y Z I J K CR= (8 digits, 3 decimals in mm)
  double feed_max = 999999.0;                // F in the unit of the feed mode (mm/min, mm/rev)
  double spindle_max_rpm = 999999.0;         // S
  double dwell_max_s = 99999.0;              // G4 F.. (seconds)
  long tool_number_max = 32000;              // T
  long offset_number_max = 9;                // D (802D: D1..D9 per tool)
  long block_number_max = 99999999;          // N
  double arc_end_tolerance_mm = 0.01;        // |start radius - end radius| allowed for I J K arcs
};

/// True when `value` is within the dialect's range for `address`: F (feed, or a dwell) and S from 0, the
/// others within the coordinate format. Numbers and R-parameter expressions are judged alike.
bool value_in_range(RealAddress address, double value, const DialectLimits& limits);

/// The limits for a machine: its block length limit, the rest at the dialect defaults above.
DialectLimits dialect_limits_for(const common::MachineProfile& machine);

}  // namespace engine
