// SendLedger: written against drained, block by block, and the block the control may be executing.
#include "dnc/stream/send_ledger.h"

#include <gtest/gtest.h>

namespace {

// Three blocks of 10 bytes (lines 5, 6, 7) into a control with a 15-byte buffer.
dnc::SendLedger three_blocks() {
  dnc::SendLedger ledger(15);
  for (std::size_t line = 5; line <= 7; ++line) {
    ledger.on_written(10);
    ledger.on_block_written(line, line == 6);
  }
  return ledger;
}

TEST(SendLedger, CountsWrittenBlocksAndTheLastResumeMark) {
  const dnc::SendLedger ledger = three_blocks();
  EXPECT_EQ(ledger.written_bytes(), 30u);
  EXPECT_EQ(ledger.blocks_written(), 3u);
  EXPECT_EQ(ledger.last_line_written(), 7u);
  EXPECT_EQ(ledger.resume_point(), 6u);
  EXPECT_EQ(ledger.drained_bytes(), 0u);
  EXPECT_EQ(ledger.last_line_drained(), 0u);
  EXPECT_EQ(ledger.executing_line(), 0u);  // nothing has reached the control
}

TEST(SendLedger, ABlockDrainsWithItsLastByte) {
  dnc::SendLedger ledger = three_blocks();
  ledger.set_queued(21);  // 9 bytes out: line 5 not whole yet
  EXPECT_EQ(ledger.drained_bytes(), 9u);
  EXPECT_EQ(ledger.last_line_drained(), 0u);
  ledger.set_queued(20);  // 10 out: line 5 has drained
  EXPECT_EQ(ledger.last_line_drained(), 5u);
  EXPECT_FALSE(ledger.all_drained());
  ledger.set_queued(40);  // more queued than written: nothing drained, never below zero
  EXPECT_EQ(ledger.drained_bytes(), 0u);
}

// The control may still be running any block within a buffer's worth behind the drained byte, never a later
// one: the executing block is the oldest of those.
TEST(SendLedger, TheExecutingBlockIsABufferBehindTheDrainedByte) {
  dnc::SendLedger ledger = three_blocks();
  ledger.set_queued(10);  // 20 drained: lines 5 and 6 in the control; 5 ended at 10 > 20 - 15
  EXPECT_EQ(ledger.executing_line(), 5u);
  ledger.set_queued(4);  // 26 drained: line 5 ended at 10 <= 26 - 15, surely run; 6 may still be
  EXPECT_EQ(ledger.executing_line(), 6u);
  ledger.set_all_drained();  // 30: line 6 ended at 20 > 15, still possibly running
  EXPECT_TRUE(ledger.all_drained());
  EXPECT_EQ(ledger.last_line_drained(), 7u);
  EXPECT_EQ(ledger.executing_line(), 6u);
}

TEST(SendLedger, TheRateIsSmoothedOverCalls) {
  dnc::SendLedger ledger(100);
  ledger.on_written(100);
  EXPECT_DOUBLE_EQ(ledger.smoothed_rate(0.1), 0.2 * 1000);  // 1000 B/s this tick, weighted 0.2
  EXPECT_DOUBLE_EQ(ledger.smoothed_rate(0.1), 0.8 * 200);   // nothing since
  EXPECT_DOUBLE_EQ(ledger.smoothed_rate(0), 0.8 * 160);     // no time: no new rate
}

}  // namespace
