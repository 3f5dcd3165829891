#include "dnc/stream/hold_watch.h"

namespace dnc {

HoldWatch::HoldWatch(const common::PortProfile& port) : port_(port) {}

HoldWatch::Verdict HoldWatch::on_tick(FlowState state, double in_state_s, double dt_s) {
  if (state == FlowState::WaitingForXon)
    return in_state_s >= port_.start_timeout_s ? Verdict::NoStart : Verdict::Sending;
  if (state != FlowState::Held) return Verdict::Sending;
  held_s_ += dt_s;
  const double abort_s = port_.xoff_abort_s > 0 ? port_.xoff_abort_s : port_.xoff_warn_s;
  if (port_.xoff_timeout_action == common::XoffTimeoutAction::Abort && in_state_s >= abort_s) return Verdict::Abort;
  if (!warned_ && in_state_s >= port_.xoff_warn_s) {
    warned_ = true;
    return Verdict::Warn;
  }
  return Verdict::Sending;
}

}  // namespace dnc
