#pragma once
// HoldWatch: the control holding the line, judged once a tick. How long it has held in all, when a hold has
// lasted long enough to warn the operator (feed hold, an alarm), when the port profile says to give up
// (xoff_timeout_action = "abort"), and a control that never sends its first XON. Pure logic, no port.
#include "common/port_profile.h"
#include "dnc/flow/xon_xoff.h"

namespace dnc {

class HoldWatch {
 public:
  enum class Verdict {
    Sending,  // nothing to say
    Warn,     // held past xoff_warn_s: say so once per hold
    Abort,    // held past xoff_abort_s (or the warning time) with action "abort"
    NoStart,  // no first XON within start_timeout_s
  };

  /// `port` is kept by reference.
  explicit HoldWatch(const common::PortProfile& port);

  /// The flow was in `state` for `in_state_s`; `dt_s` since the last tick.
  Verdict on_tick(FlowState state, double in_state_s, double dt_s);
  /// The control released the line: the next hold is warned about afresh.
  void on_released() { warned_ = false; }
  /// Seconds held in all.
  double held_s() const { return held_s_; }

 private:
  const common::PortProfile& port_;
  double held_s_ = 0;
  bool warned_ = false;
};

}  // namespace dnc
