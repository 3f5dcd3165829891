#pragma once
// XonXoff: the pure XON/XOFF state machine of the sender's side (no I/O, unit-testable).
// The controller sends XOFF (DC3) when its buffer is nearly full and XON (DC1) when it has drained; bytes it
// sends are fed here as they are read and the streamer asks may_send() before every write.
//
//   WaitingForXon --XON--> Released <--XON-- Held
//                              \----XOFF-----^
// Start: WaitingForXon when the port profile says "start with XON", else Released.
// Every other received byte is ignored (counted in ignored_bytes()).
#include <chrono>
#include <cstddef>
#include <string_view>

namespace dnc {

enum class FlowState { WaitingForXon, Released, Held };

class XonXoff {
 public:
  using Clock = std::chrono::steady_clock;

  /// xon/xoff: the characters from the port profile; start_with_xon: wait for the first XON before sending.
  XonXoff(unsigned char xon, unsigned char xoff, bool start_with_xon, Clock::time_point now);

  /// Feeds bytes read from the line at time `now`; the last XON/XOFF among them decides the state.
  void on_received(std::string_view bytes, Clock::time_point now);
  /// True when a write may start now.
  bool may_send() const { return state_ == FlowState::Released; }
  FlowState state() const { return state_; }
  /// Since when the current state holds (for "held by XOFF for N s").
  Clock::time_point state_since() const { return since_; }
  /// Seconds spent in the current state at `now`.
  double seconds_in_state(Clock::time_point now) const;
  std::size_t xoff_count() const { return xoff_count_; }
  std::size_t ignored_bytes() const { return ignored_bytes_; }

 private:
  void enter(FlowState next, Clock::time_point now);
  unsigned char xon_;
  unsigned char xoff_;
  FlowState state_;
  Clock::time_point since_;
  std::size_t xoff_count_ = 0;
  std::size_t ignored_bytes_ = 0;
};

/// "sending", "held by XOFF" or "waiting for XON".
const char* to_string(FlowState state);

}  // namespace dnc
