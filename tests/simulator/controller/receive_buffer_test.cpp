#include "simulator/controller/receive_buffer.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace simulator {
namespace {

ReceiveBuffer small() { return ReceiveBuffer({64, 10, 40}); }

TEST(ReceiveBuffer, XoffOnceWhenFreeFallsBelowTheThresholdAndXonAfterDraining) {
  ReceiveBuffer b = small();
  EXPECT_EQ(b.bytes_until_xoff(), 64u - 10u + 1u);
  for (int i = 0; i < 54; ++i) ASSERT_TRUE(b.push('x', 0));
  EXPECT_EQ(b.free_bytes(), 10u);
  EXPECT_EQ(b.flow_request(0), FlowRequest::None) << "free == threshold: not below yet";
  ASSERT_TRUE(b.push('\n', 0));
  EXPECT_EQ(b.bytes_until_xoff(), 0u);
  EXPECT_EQ(b.flow_request(0), FlowRequest::SendXoff);
  EXPECT_EQ(b.flow_request(0), FlowRequest::None) << "one XOFF, not one per byte";
  EXPECT_TRUE(b.xoff_in_force());
  // Draining one 55-byte block frees 64 > 40: XON.
  ASSERT_TRUE(b.take_block().has_value());
  EXPECT_EQ(b.flow_request(0), FlowRequest::SendXon);
  EXPECT_FALSE(b.xoff_in_force());
  EXPECT_EQ(b.xoff_count(), 1u);
}

TEST(ReceiveBuffer, BytesAfterXoffAreCountedAndTheFullBufferRefusesMore) {
  ReceiveBuffer b = small();
  for (int i = 0; i < 55; ++i) b.push('x', 0);
  ASSERT_EQ(b.flow_request(0), FlowRequest::SendXoff);
  for (int i = 0; i < 9; ++i) ASSERT_TRUE(b.push('y', 0));
  EXPECT_FALSE(b.push('z', 0)) << "byte 65 of a 64-byte buffer is an overflow";
  EXPECT_EQ(b.bytes_after_xoff_total(), 10u);
  EXPECT_EQ(b.bytes_after_xoff_max(), 10u);
  EXPECT_EQ(b.level_bytes(), 64u);
  EXPECT_EQ(b.max_level_bytes(), 64u);
}

// The reader found the threshold crossed late: bytes the line delivered before the XOFF left are its own
// lateness and are counted apart; from the moment the XOFF left, every byte is the sender's overrun.
TEST(ReceiveBuffer, OnlyBytesArrivingAfterTheXoffLeftAreChargedToTheSender) {
  ReceiveBuffer b = small();
  for (int i = 0; i < 55; ++i) b.push('x', 1.000 + i * 1e-4);              // the 55th byte makes XOFF due at ~1.0054 s
  ASSERT_EQ(b.flow_request(1.010), FlowRequest::SendXoff);                 // ... but it leaves at 1.010 s
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(b.push('y', 1.006 + i * 1e-3));  // 1.006 .. 1.009: before it left
  EXPECT_EQ(b.bytes_after_xoff_total(), 0u);
  EXPECT_EQ(b.bytes_before_xoff_left_total(), 4u);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(b.push('z', 1.010 + i * 1e-3));  // at and after its departure
  EXPECT_EQ(b.bytes_after_xoff_total(), 3u);
  EXPECT_EQ(b.bytes_after_xoff_max(), 3u);
  EXPECT_EQ(b.bytes_before_xoff_left_total(), 4u);
  EXPECT_EQ(b.level_bytes(), 62u) << "excused bytes still take room: overflow is judged on every byte";
}

TEST(ReceiveBuffer, BlocksComeOutInOrderWithoutTheirLineFeed) {
  ReceiveBuffer b = small();
  for (char c : std::string("G1 X1\nG1 X2\nG1")) b.push(c, 0);
  EXPECT_EQ(*b.take_block(), "G1 X1");
  EXPECT_EQ(*b.take_block(), "G1 X2");
  EXPECT_FALSE(b.has_block()) << "an unterminated block is not complete";
  EXPECT_FALSE(b.take_block().has_value());
  for (char c : std::string(" X3\n")) b.push(c, 0);
  EXPECT_EQ(*b.take_block(), "G1 X3");
}

TEST(ReceiveBuffer, WrapsAroundTheRing) {
  ReceiveBuffer b = small();
  for (int round = 0; round < 20; ++round) {
    std::string block = std::to_string(round);
    block.insert(0, 1, 'N');
    block.append(" G1 X");
    block.append(20, '1');
    for (char c : block + "\n") ASSERT_TRUE(b.push(c, 0));
    ASSERT_EQ(*b.take_block(), block);
  }
}

TEST(ReceiveBuffer, OperatorHoldForcesXoffAndReleasesIt) {
  ReceiveBuffer b = small();
  b.set_hold(true);
  EXPECT_EQ(b.flow_request(0), FlowRequest::SendXoff);
  EXPECT_EQ(b.bytes_until_xoff(), 0u);
  b.set_hold(false);
  EXPECT_EQ(b.flow_request(0), FlowRequest::SendXon);
}

TEST(ReceiveBuffer, ClearEmptiesAndMakesXonDue) {
  ReceiveBuffer b = small();
  for (int i = 0; i < 60; ++i) b.push('\n', 0);
  ASSERT_EQ(b.flow_request(0), FlowRequest::SendXoff);
  b.clear();
  EXPECT_EQ(b.level_bytes(), 0u);
  EXPECT_FALSE(b.has_block());
  EXPECT_EQ(b.flow_request(0), FlowRequest::SendXon);
}

TEST(ReceiveBuffer, RejectsThresholdsThatDoNotFit) {
  EXPECT_THROW(ReceiveBuffer({64, 0, 40}), common::InputError);
  EXPECT_THROW(ReceiveBuffer({64, 50, 40}), common::InputError);
  EXPECT_THROW(ReceiveBuffer({64, 10, 64}), common::InputError);
}

}  // namespace
}  // namespace simulator
