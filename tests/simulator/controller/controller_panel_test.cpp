// The operator's panel as pure logic: NC Stop holds the axes and the line, NC Start goes on, RESET aborts.
#include <gtest/gtest.h>

#include "simulator/controller/controller.h"
#include "simulator/controller/controller_test_env.h"

namespace simulator {
namespace {

using controller_test::config;
using controller_test::feed;
using controller_test::kHead;

TEST(ControllerPanel, CycleStopHoldsTheAxesAndTheLineWithoutATimeoutAndStartGoesOn) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  c.power_on(0);
  (void)c.take_output();
  feed(c, kHead + "X10\n", 0);  // 1 s at F600
  c.tick(0.5);
  c.cycle_stop(0.5);
  std::string lines;
  for (int i = 0; i < 70; ++i) lines += i % 2 ? "X10\n" : "X0\n";  // 245 bytes: past XOFF, not full
  feed(c, lines, 1.0);
  c.tick(100);  // far beyond the 5 s data timeout
  EXPECT_TRUE(c.snapshot(100).cycle_stopped);
  EXPECT_NEAR(c.snapshot(100).position_mm.x, 0.0, 1e-9) << "the block in motion has not ended";
  EXPECT_TRUE(c.xoff_in_force());
  EXPECT_NE(c.take_output().find('\x13'), std::string::npos) << "XOFF went out";
  EXPECT_FALSE(c.any_alarm());
  EXPECT_EQ(c.snapshot(100).starvation_count, 0u);
  c.cycle_start(100);
  c.tick(100.5);  // the half of X10 left
  EXPECT_NEAR(c.snapshot(100.5).position_mm.x, 10.0, 1e-9);
  feed(c, "M30\n", 101);
  c.tick(200);
  EXPECT_EQ(c.state(), ControlState::Done);
  EXPECT_FALSE(c.any_alarm());
  EXPECT_EQ(c.snapshot(200).starvation_count, 0u) << "waiting for the operator is not waiting for data";
}

TEST(ControllerPanel, ResetAbortsTheProgramAndDiscardsUntilANewHeader) {
  Controller c(config(), AlarmTable::load_default(), nullptr, nullptr);
  c.power_on(0);
  feed(c, kHead + "X10\nX20\n", 0);
  c.tick(0.5);
  c.operator_reset(0.5);
  EXPECT_EQ(c.state(), ControlState::Idle);
  EXPECT_EQ(c.snapshot(0.5).resets, 1u);
  EXPECT_NEAR(c.snapshot(0.5).position_mm.x, 5.0, 1e-9) << "the axes stopped where they were";
  feed(c, "X30\n", 1);
  EXPECT_EQ(c.snapshot(1).bytes_discarded, 4u);
  feed(c, kHead + "X7\nM30\n", 2);
  c.tick(50);
  EXPECT_EQ(c.state(), ControlState::Done);
  EXPECT_NEAR(c.snapshot(50).position_mm.x, 7.0, 1e-9);
}

}  // namespace
}  // namespace simulator
