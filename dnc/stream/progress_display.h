#pragma once
// ProgressDisplay: what the operator sees while a program streams.
//   Bar (a terminal): one line redrawn in place, e.g.
//     [##########..........]  50.2%  block 1234  1893 B/s  ETA 0:01:12  sending
//     ...  held by XOFF for 12 s   /   waiting for XON
//   Lines (not a terminal): one plain log line every 5 s and at every state change.
//   None: nothing (a library caller shows its own).
// A summary line is printed at the end in every style but None.
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "dnc/flow/xon_xoff.h"

namespace dnc {

struct ProgressSnapshot {
  std::uintmax_t sent_bytes = 0;   // wire bytes written so far
  std::uintmax_t total_bytes = 0;  // wire bytes of the whole send (estimate from the file size)
  std::size_t line = 0;            // last program line written
  double bytes_per_s = 0;          // recent rate
  FlowState state = FlowState::Released;
  double state_s = 0;  // seconds in that state
};

class ProgressDisplay {
 public:
  enum class Style { Bar, Lines, None };
  ProgressDisplay(Style style, std::ostream& out) : style_(style), out_(out) {}

  /// Redraws (Bar) or logs when due (Lines) at `now`.
  void update(const ProgressSnapshot& s, std::chrono::steady_clock::time_point now);
  /// Ends the bar's line and prints `summary` on its own line.
  void finish(const std::string& summary);

 private:
  Style style_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point last_line_{};
  FlowState last_state_ = FlowState::Released;
  bool drew_ = false;
};

/// One status text: "held by XOFF for 12 s", "waiting for XON", "sending".
std::string state_text(FlowState state, double state_s);
/// "h:mm:ss" of `seconds` (negative or unknown: "--:--").
std::string clock_text(double seconds);

}  // namespace dnc
