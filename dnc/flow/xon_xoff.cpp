#include "dnc/flow/xon_xoff.h"

namespace dnc {

XonXoff::XonXoff(unsigned char xon, unsigned char xoff, bool start_with_xon, Clock::time_point now)
    : xon_(xon), xoff_(xoff), state_(start_with_xon ? FlowState::WaitingForXon : FlowState::Released), since_(now) {}

void XonXoff::on_received(std::string_view bytes, Clock::time_point now) {
  for (char c : bytes) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == xoff_) {
      ++xoff_count_;
      if (state_ != FlowState::Held) enter(FlowState::Held, now);
    } else if (byte == xon_) {
      if (state_ != FlowState::Released) enter(FlowState::Released, now);
    } else {
      ++ignored_bytes_;
    }
  }
}

double XonXoff::seconds_in_state(Clock::time_point now) const {
  return std::chrono::duration<double>(now - since_).count();
}

void XonXoff::enter(FlowState next, Clock::time_point now) {
  state_ = next;
  since_ = now;
}

const char* to_string(FlowState state) {
  switch (state) {
    case FlowState::WaitingForXon:
      return "waiting for XON";
    case FlowState::Released:
      return "sending";
    case FlowState::Held:
      return "held by XOFF";
  }
  return "?";
}

}  // namespace dnc
