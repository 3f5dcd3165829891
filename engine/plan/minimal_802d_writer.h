#pragma once
// Minimal 802D program writer for the planner, used until the post-processor module (engine/gcode) lands:
// punched-tape header, safe start block, tool call, spindle on, G0/G1 moves with modal words and unchanged
// coordinates left out, ";RESUME k" comments before resume points, spindle off, M30. No point merging, no arcs.
//
//   %_N_DOME_MPF
//   ;$PATH=/_N_MPF_DIR
//   N10 G90 G17 G71 G94
//   N20 T1 D1
//   N30 S12000 M3
//   ;RESUME 0
//   N40 G0 X-50 Y-50 Z10
//   N50 G1 Z-18.2 F300 ...
//   N.. M5
//   N.. M30
#include <string>

#include "common/machine_profile.h"
#include "common/tool_profile.h"
#include "engine/toolpath/tool_path.h"

namespace engine {

struct ProgramSettings {
  std::string program_name = "SPIRAL";  // [0-9A-Za-z_], checked against the profile's length limit
  double spindle_rpm = 12000;
  std::string comment;                  // one line after the header (what made the program)
};

/// Program text for `path` under `machine`'s [post] rules with `tool`'s T and D numbers. Throws InputError for
/// a bad program name or a block longer than the control accepts.
std::string write_minimal_802d_program(const ToolPath& path, const common::MachineProfile& machine,
                                       const common::ToolProfile& tool, const ProgramSettings& settings);

/// A program name from a file name: upper case, other characters than [0-9A-Z_] as '_', cut to `max_chars`.
std::string program_name_from_path(const std::string& file_stem, std::size_t max_chars);

}  // namespace engine
