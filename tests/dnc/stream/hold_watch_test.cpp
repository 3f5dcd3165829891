// HoldWatch: a held line is warned about once per hold, aborted when the profile says so, and a control
// that never sends its first XON is given up on.
#include "dnc/stream/hold_watch.h"

#include <gtest/gtest.h>

namespace {

using Verdict = dnc::HoldWatch::Verdict;

common::PortProfile port(common::XoffTimeoutAction action) {
  common::PortProfile p;
  p.xoff_warn_s = 2;
  p.xoff_abort_s = 5;
  p.xoff_timeout_action = action;
  p.start_timeout_s = 3;
  return p;
}

TEST(HoldWatch, WarnsOncePerHoldAndCountsTheHeldTime) {
  const common::PortProfile p = port(common::XoffTimeoutAction::Wait);
  dnc::HoldWatch watch(p);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 1.0, 1.0), Verdict::Sending);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 2.0, 1.0), Verdict::Warn);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 60.0, 58.0), Verdict::Sending);  // waits: no abort
  EXPECT_DOUBLE_EQ(watch.held_s(), 60.0);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Released, 1.0, 1.0), Verdict::Sending);
  EXPECT_DOUBLE_EQ(watch.held_s(), 60.0);  // released time is not held time
  watch.on_released();
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 2.5, 1.0), Verdict::Warn);  // a new hold, warned afresh
}

TEST(HoldWatch, AbortsAtTheAbortTimeWhenTheProfileSaysAbort) {
  const common::PortProfile p = port(common::XoffTimeoutAction::Abort);
  dnc::HoldWatch watch(p);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 2.0, 2.0), Verdict::Warn);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 4.9, 2.9), Verdict::Sending);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::Held, 5.0, 0.1), Verdict::Abort);
}

TEST(HoldWatch, GivesUpOnAControlThatNeverSendsItsFirstXon) {
  const common::PortProfile p = port(common::XoffTimeoutAction::Wait);
  dnc::HoldWatch watch(p);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::WaitingForXon, 2.9, 2.9), Verdict::Sending);
  EXPECT_EQ(watch.on_tick(dnc::FlowState::WaitingForXon, 3.0, 0.1), Verdict::NoStart);
  EXPECT_DOUBLE_EQ(watch.held_s(), 0.0);
}

}  // namespace
