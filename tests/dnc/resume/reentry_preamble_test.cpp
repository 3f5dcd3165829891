#include "dnc/resume/reentry_preamble.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "dnc/stream/gcode_block_checker.h"

namespace dnc {
namespace {

engine::ModalState cutting_state() {
  engine::ModalState s;
  s.motion = engine::MotionMode::Linear;
  s.feed = 1500;
  s.spindle_rpm = 12000;
  s.spindle = engine::SpindleState::Cw;
  s.tool = 1;
  s.offset = 1;
  s.position_tip_mm = {12.5, -3.25, -0.75};
  return s;
}

TEST(ReentryPreamble, RetractFirstThenXyThenPlungeThenProgramFeed) {
  const common::MachineProfile machine = common::default_machine_profile();
  ReentryInput in;
  in.header_lines = {"%_N_PART_MPF", ";$PATH=/_N_MPF_DIR"};
  in.state_before = cutting_state();
  const auto lines = reentry_preamble(in, machine);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "%_N_PART_MPF");
  EXPECT_EQ(lines[2], machine.safe_start_block);
  EXPECT_NE(lines[3].find("T1 D1"), std::string::npos) << lines[3];
  EXPECT_NE(lines[3].find("M3"), std::string::npos) << lines[3];
  for (const char* motion : {" G0 ", " G1 ", " G2 ", " G3 "}) {
    EXPECT_EQ((lines[3] + " ").find(motion), std::string::npos) << "a motion word among the modal lines: " << lines[3];
  }
  EXPECT_EQ(lines[4], "G90 G71 G94 G0 Z10");
  EXPECT_EQ(lines[5], "G0 X12.5 Y-3.25");
  EXPECT_EQ(lines[6], "G1 Z-.75 F300");
  EXPECT_EQ(lines[7], "F1500");
  // Every line is one the control accepts, in this order, from a reset control.
  GcodeBlockChecker checker(machine, engine::ModalState{}, false);
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_FALSE(checker.check(lines[i], i + 1).error) << lines[i];
  EXPECT_NEAR(checker.state().position_tip_mm.x, 12.5, 1e-9);
  EXPECT_NEAR(checker.state().position_tip_mm.z, -0.75, 1e-9);
}

// A program that moves by X=R1 after the restart needs the R values and the continuous-path mode it had.
TEST(ReentryPreamble, RestoresRParametersAndThePathMode) {
  const common::MachineProfile machine = common::default_machine_profile();
  ReentryInput in;
  in.state_before = cutting_state();
  in.state_before.path_mode = engine::PathMode::Smoothed;
  in.state_before.adis_mm = 0.02;
  in.state_before.acceleration = engine::Acceleration::Soft;
  in.state_before.r[1] = 2.5;
  in.state_before.r[20] = -0.125;
  const auto lines = reentry_preamble(in, machine);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_NE(lines[1].find("G641 ADIS=.02"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("SOFT"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2], "R1=2.5 R20=-.125");
  GcodeBlockChecker checker(machine, engine::ModalState{}, false);
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_FALSE(checker.check(lines[i], i + 1).error) << lines[i];
  EXPECT_EQ(checker.state().r, in.state_before.r);
  EXPECT_EQ(checker.state().path_mode, engine::PathMode::Smoothed);
  EXPECT_FALSE(checker.check("G1 X=R1*2 Y=R20", lines.size() + 1).error);
  EXPECT_DOUBLE_EQ(checker.state().position_tip_mm.x, 5);
  EXPECT_DOUBLE_EQ(checker.state().position_tip_mm.y, -0.125);
}

TEST(ReentryPreamble, RestoresIncrementalRapidAndFeedPerRevolution) {
  ReentryInput in;
  in.state_before = cutting_state();
  in.state_before.distance = engine::DistanceMode::Incremental;
  in.state_before.motion = engine::MotionMode::Rapid;
  in.state_before.feed_mode = engine::FeedMode::PerRevolution;
  in.state_before.feed = 0.1;
  const auto lines = reentry_preamble(in, common::default_machine_profile());
  EXPECT_EQ(lines.back(), "G91 G95 G0 F.1");
}

TEST(ReentryPreamble, UnknownPositionRetractsOnly) {
  ReentryInput in;
  in.state_before = cutting_state();
  in.position_known = false;
  const auto lines = reentry_preamble(in, common::default_machine_profile());
  for (const auto& l : lines) EXPECT_EQ(l.find("G0 X"), std::string::npos) << l;
  EXPECT_EQ(lines[lines.size() - 2], "G90 G71 G94 G0 Z10");
}

TEST(ReentryPreamble, ModalArcWithoutItsOwnGWordIsRefused) {
  ReentryInput in;
  in.state_before = cutting_state();
  in.state_before.motion = engine::MotionMode::ArcCw;
  EXPECT_THROW(reentry_preamble(in, common::default_machine_profile()), common::InputError);
  in.restart_has_motion_word = true;
  EXPECT_NO_THROW(reentry_preamble(in, common::default_machine_profile()));
}

}  // namespace
}  // namespace dnc
