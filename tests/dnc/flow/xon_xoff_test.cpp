#include "dnc/flow/xon_xoff.h"

#include <gtest/gtest.h>

namespace dnc {
namespace {

using Clock = std::chrono::steady_clock;

TEST(XonXoff, XoffHoldsAndXonReleases) {
  const auto t0 = Clock::now();
  XonXoff flow(0x11, 0x13, false, t0);
  EXPECT_TRUE(flow.may_send());
  flow.on_received("\x13", t0 + std::chrono::seconds(1));
  EXPECT_FALSE(flow.may_send());
  EXPECT_EQ(flow.state(), FlowState::Held);
  EXPECT_NEAR(flow.seconds_in_state(t0 + std::chrono::seconds(3)), 2.0, 1e-9);
  flow.on_received("\x13", t0 + std::chrono::seconds(2));  // a repeated XOFF keeps the hold's start
  EXPECT_NEAR(flow.seconds_in_state(t0 + std::chrono::seconds(3)), 2.0, 1e-9);
  flow.on_received("\x11", t0 + std::chrono::seconds(4));
  EXPECT_TRUE(flow.may_send());
  EXPECT_EQ(flow.xoff_count(), 2u);
}

TEST(XonXoff, LastCharacterOfABurstDecides) {
  XonXoff flow(0x11, 0x13, false, Clock::now());
  flow.on_received("\x13\x11\x13", Clock::now());
  EXPECT_FALSE(flow.may_send());
  flow.on_received("\x11\x13\x11", Clock::now());
  EXPECT_TRUE(flow.may_send());
}

TEST(XonXoff, StartWithXonWaitsForTheFirstXon) {
  XonXoff flow(0x11, 0x13, true, Clock::now());
  EXPECT_EQ(flow.state(), FlowState::WaitingForXon);
  EXPECT_FALSE(flow.may_send());
  flow.on_received("abc", Clock::now());
  EXPECT_FALSE(flow.may_send());
  EXPECT_EQ(flow.ignored_bytes(), 3u);
  flow.on_received("\x11", Clock::now());
  EXPECT_TRUE(flow.may_send());
}

TEST(XonXoff, CharactersComeFromTheProfile) {
  XonXoff flow('Q', 'S', false, Clock::now());
  flow.on_received("\x13", Clock::now());
  EXPECT_TRUE(flow.may_send());
  flow.on_received("S", Clock::now());
  EXPECT_FALSE(flow.may_send());
  EXPECT_STREQ(to_string(flow.state()), "held by XOFF");
}

}  // namespace
}  // namespace dnc
