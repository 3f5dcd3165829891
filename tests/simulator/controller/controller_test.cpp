// The controller as pure logic: bytes and simulated time in, flow characters and state out (no pty).
#include "simulator/controller/controller.h"

#include <gtest/gtest.h>

#include "simulator/controller/controller_test_env.h"
#include "support/temp_dir.h"

namespace simulator {
namespace {

using controller_test::config;
using controller_test::feed;
using controller_test::kHead;

TEST(Controller, ExecutesInSimulatedTimeAndEndsAtM30) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  c.power_on(0);
  feed(c, kHead + "X10\nX20\nM30\n\x1a", 0);
  c.tick(0.5);
  EXPECT_EQ(c.state(), ControlState::Running);
  EXPECT_NEAR(c.snapshot(0.5).position_mm.x, 0.0, 1e-9) << "block X10 takes 1 s at F600";
  c.tick(2.0);
  EXPECT_EQ(c.state(), ControlState::Done);
  EXPECT_TRUE(c.finished());
  EXPECT_NEAR(c.snapshot(2.0).position_mm.x, 20.0, 1e-9);
  EXPECT_FALSE(c.any_alarm());
}

TEST(Controller, XoffIsDueAtTheExactByteAndXonAfterDraining) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  c.power_on(0);
  feed(c, kHead + "X50\n", 0);  // 5 s of motion: nothing else leaves the buffer meanwhile
  c.tick(0);
  std::string program;
  for (int i = 1; i <= 80; ++i) {
    program.push_back('X');
    program.append(std::to_string(i));
    program.push_back('\n');
  }
  const std::size_t allowed = c.bytes_until_flow_change();
  ASSERT_GT(allowed, 0u);
  ASSERT_LT(allowed, program.size());
  feed(c, program.substr(0, allowed - 1), 0);
  EXPECT_EQ(c.take_output(), "");
  feed(c, program.substr(allowed - 1, 1), 0);
  EXPECT_EQ(c.take_output(), "\x13") << "XOFF right after the byte that crossed the threshold";
  c.tick(1000);  // the buffer drains as blocks run
  EXPECT_EQ(c.take_output(), "\x11");
}

TEST(Controller, SyntaxErrorAlarmNamesTheBlockAndNothingAfterRuns) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  feed(c, kHead + "X10\nX20 Q4\nX30\nM30\n", 0);
  c.tick(100);
  ASSERT_EQ(c.state(), ControlState::Alarm);
  const HmiState s = c.snapshot(100);
  ASSERT_EQ(s.alarms.size(), 1u);
  EXPECT_EQ(s.alarms[0].kind, AlarmKind::SyntaxError);
  EXPECT_EQ(s.alarms[0].block, 6u);
  EXPECT_NEAR(s.position_mm.x, 10.0, 1e-9);
}

TEST(Controller, OverlongBlockWithoutLineFeedIsASyntaxError) {
  ControllerConfig cfg = config();
  cfg.machine.buffer_size_bytes = 4096;
  cfg.machine.xoff_free_below_bytes = 120;
  cfg.machine.xon_free_above_bytes = 1024;
  Controller c(cfg, AlarmTable::load_default(), nullptr, nullptr);
  std::string overlong = "%_N_T_MPF\n";
  overlong.append(600, 'X');
  feed(c, overlong, 0);
  ASSERT_EQ(c.state(), ControlState::Alarm);
  EXPECT_EQ(c.snapshot(0).alarms[0].block, 2u);
}

TEST(Controller, ReceiveModeChecksAndStoresAndNeedsM30) {
  Controller c(config(SimMode::Receive), AlarmTable::load_default(), nullptr, nullptr);
  feed(c, kHead + "X10\n\x1a", 0);
  ASSERT_EQ(c.state(), ControlState::Alarm);
  EXPECT_EQ(c.snapshot(0).alarms[0].kind, AlarmKind::EndOfFile);
}

TEST(Controller, AfterAnAlarmInputIsDiscardedUntilANewProgramHeader) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  feed(c, kHead + "X999\n", 0);
  c.tick(10);
  ASSERT_EQ(c.state(), ControlState::Alarm);
  EXPECT_EQ(c.snapshot(10).alarms[0].kind, AlarmKind::AxisLimit);
  feed(c, "X1\nX2\n", 11);
  EXPECT_EQ(c.snapshot(11).bytes_discarded, 6u);
  feed(c, kHead + "X5\nM30\n", 12);
  c.tick(20);
  EXPECT_EQ(c.state(), ControlState::Done) << "a resent program runs after the alarm";
  EXPECT_NEAR(c.snapshot(20).position_mm.x, 5.0, 1e-9);
}

TEST(Controller, DataTimeoutWhenStarvedTooLong) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  feed(c, kHead + "X10\n", 0);
  c.tick(3);
  EXPECT_EQ(c.state(), ControlState::Running);
  c.tick(6.5);  // motion ended at 1 s, starved 5.5 s > 5 s
  ASSERT_EQ(c.state(), ControlState::Alarm);
  EXPECT_EQ(c.snapshot(7).alarms[0].kind, AlarmKind::DataTimeout);
}

TEST(Controller, DropAtByteKillsTheLineAtThatByte) {
  ControllerConfig cfg = config();
  cfg.faults = parse_faults({"drop-at-byte=20"});
  Controller c(cfg, AlarmTable::load_default(), nullptr, nullptr);
  EXPECT_EQ(c.bytes_until_flow_change(), 20u);
  feed(c, kHead, 0);
  EXPECT_TRUE(c.line_dead());
  EXPECT_EQ(c.snapshot(0).bytes_received, 20u);
  EXPECT_EQ(c.bytes_until_flow_change(), 0u);
}

}  // namespace
}  // namespace simulator

namespace simulator {
namespace {

TEST(Controller, AlarmThatStopsReadingLetsTheBufferedBlocksRunOut) {
  test_support::TempDir dir;
  std::string table;
  for (std::size_t k = 0; k < kAlarmKinds; ++k)  // every kind the table must have
    table +=
        std::string("[") + to_string(static_cast<AlarmKind>(k)) + "]\nnumber = 1\ntext = \"t\"\nstops = \"reading\"\n";
  Controller c(config(), AlarmTable::load(dir.write("alarms.toml", table)), nullptr, nullptr);
  std::string program = kHead + "X50\n";  // 5 s of motion; meanwhile the buffer fills up
  for (int i = 1; i <= 80; ++i) {
    program.push_back('X');
    program.append(std::to_string(i));
    program.push_back('\n');
  }
  feed(c, program, 0);
  ASSERT_EQ(c.snapshot(0).overflows, 1u);
  EXPECT_EQ(c.state(), ControlState::Running) << "reading stopped, the buffered blocks still run";
  feed(c, "%_N_NEW_MPF\n", 0.1);
  EXPECT_EQ(c.snapshot(0.1).overflows, 1u) << "no new program while the old one runs out";
  c.tick(1000);
  EXPECT_EQ(c.state(), ControlState::Alarm);
  const HmiState s = c.snapshot(1000);
  EXPECT_GT(s.position_mm.x, 1.0) << "the blocks after X50 that were in the buffer ran";
  EXPECT_EQ(s.alarms.size(), 1u);
}

}  // namespace
}  // namespace simulator

namespace simulator {
namespace {

// Memory must not grow with the program: nothing per block may be kept once the block has left the buffer.
TEST(Controller, LongProgramsKeepNothingPerBlock) {
  for (SimMode mode : {SimMode::Execute, SimMode::Receive}) {
    Controller c(config(mode), AlarmTable::load_default(), nullptr, nullptr);
    feed(c, kHead, 0);
    double t = 0;
    for (int i = 0; i < 20000; ++i) {
      feed(c, i % 2 ? "X1\n" : "X0\n", t);
      t += 0.2;
      c.tick(t);
    }
    EXPECT_EQ(c.pending_block_times(), 0u) << to_string(mode);
    EXPECT_LE(c.snapshot(t).starvations.size(), Executor::kMaxStarvationEvents);
  }
}

}  // namespace
}  // namespace simulator
