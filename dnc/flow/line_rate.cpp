#include "dnc/flow/line_rate.h"

#include <algorithm>

#include "engine/gcode/number_format.h"

namespace dnc {

std::string line_rate_warning(const engine::PostReport& report, const common::PortProfile& port) {
  if (report.bytes == 0) return {};
  // The streamer adds a CR per line for CR LF framing.
  const double framing = port.line_ending == common::LineEnding::CrLf
                             ? static_cast<double>(report.bytes + report.lines) / static_cast<double>(report.bytes)
                             : 1.0;
  const double needed = std::max(report.peak_bytes_per_s, report.mean_bytes_per_s) * framing;
  const double line = port.line_bytes_per_s();
  if (needed <= line) return {};
  std::string s("warning: streaming needs ");
  s.append(engine::format_decimal(needed, 0))
      .append(" B/s (the axes at their feeds and accelerations) but port '")
      .append(port.name)
      .append("' carries ")
      .append(engine::format_decimal(line, 0))
      .append(" B/s (")
      .append(std::to_string(port.baud))
      .append(" baud): the axes would dwell and mark the part; raise the baud, the tolerance or lower the feed");
  return s;
}

}  // namespace dnc
