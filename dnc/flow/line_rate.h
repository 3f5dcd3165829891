#pragma once
// Whether a serial line keeps up with a program: the bytes a second the axes draw from the control's buffer
// (the post's estimate, at their feeds and accelerations) against what the port carries. A line slower than
// the program starves the look-ahead: the axes dwell and leave marks on the part.
#include <string>

#include "common/port_profile.h"
#include "engine/gcode/gcode_writer.h"

namespace dnc {

/// A warning line when streaming the program `report` describes needs more than `port` carries, naming both
/// rates, the port and its baud; empty when the line keeps up. CR LF framing counts the CR the streamer adds.
std::string line_rate_warning(const engine::PostReport& report, const common::PortProfile& port);

}  // namespace dnc
