// The fault campaign's judge on hand-made traces: a clean resume, a lost block, a block cut again before
// the overlap, a wrong end point, and re-entries that do not start with the retract.
#include "app/jobs/fault_verdict.h"

#include <gtest/gtest.h>

namespace app {
namespace {

// A program of lines 1..40, each 25 bytes; lines 5..40 move to (line, 0, -1) (lines 1-4: header, setup).
FaultJudgeInput program_of_40_lines() {
  FaultJudgeInput in;
  in.line_end_byte.push_back(0);
  for (int line = 1; line <= 40; ++line) in.line_end_byte.push_back(in.line_end_byte.back() + 25);
  for (std::size_t line = 5; line <= 40; ++line) in.reference.push_back({line, {double(line), 0, -1}, 1500});
  in.overlap_bytes = 100;  // four lines
  in.safe_z_mm = 10;
  return in;
}

ExecutedSend first_send(std::size_t last_line) {
  ExecutedSend s;
  for (std::size_t line = 5; line <= last_line; ++line) s.rows.push_back({line, {double(line), 0, -1}, 1500});
  return s;
}

// A resume at `restart`: the retract from where the tool stopped, XY over the restart point, the plunge (three
// preamble lines numbered 1-3 by the control), then the program from `restart` (numbered from 4).
ExecutedSend resumed_send(std::size_t restart, engine::Vec3 stop, std::size_t last_line = 40) {
  ExecutedSend s;
  s.restart_line = restart;
  s.preamble_lines = 3;
  s.start_tip_mm = stop;
  const engine::Vec3 entry{double(restart - 1), 0, -1};
  s.rows.push_back({1, {stop.x, stop.y, 10}, 0});
  s.rows.push_back({2, {entry.x, entry.y, 10}, 0});
  s.rows.push_back({3, entry, 300});
  for (std::size_t line = restart; line <= last_line; ++line)
    s.rows.push_back({line - restart + 4, {double(line), 0, -1}, 1500});
  return s;
}

TEST(FaultVerdict, AResumeWithinTheOverlapIsClean) {
  FaultJudgeInput in = program_of_40_lines();
  in.sends = {first_send(20), resumed_send(18, {20, 0, -1})};
  const FaultVerdict v = judge_fault_run(in);
  EXPECT_TRUE(v.clean()) << v.why;
  EXPECT_EQ(v.overlap_bytes_max, 3u * 25);  // lines 18-20 cut again
}

TEST(FaultVerdict, ARestartPastTheStopLosesTheBlocksBetween) {
  FaultJudgeInput in = program_of_40_lines();
  in.sends = {first_send(20), resumed_send(24, {20, 0, -1})};
  const FaultVerdict v = judge_fault_run(in);
  EXPECT_EQ(v.blocks_lost, 3u);  // 21, 22, 23
  EXPECT_NE(v.why.find("line 21 never executed"), std::string::npos) << v.why;
}

TEST(FaultVerdict, ARestartBeforeTheOverlapRepeatsBlocksOutsideIt) {
  FaultJudgeInput in = program_of_40_lines();
  in.sends = {first_send(30), resumed_send(10, {30, 0, -1})};
  const FaultVerdict v = judge_fault_run(in);
  EXPECT_EQ(v.blocks_lost, 0u);
  // The overlap starts one line before the line holding byte 750 - 100 (line 27, bytes 650-674): line 26.
  EXPECT_EQ(v.blocks_repeated_outside_overlap, 16u);  // 10..25
}

TEST(FaultVerdict, AMoveToAnotherEndPointIsCorrupted) {
  FaultJudgeInput in = program_of_40_lines();
  ExecutedSend whole = first_send(40);
  whole.rows[10].tip_mm.y = 0.5;  // line 15 ran elsewhere (a flipped digit the line did not catch)
  in.sends = {whole};
  const FaultVerdict v = judge_fault_run(in);
  EXPECT_EQ(v.blocks_corrupted, 1u);
  EXPECT_EQ(v.blocks_lost, 1u);  // and line 15 itself never ran as programmed
}

TEST(FaultVerdict, AReentryMustRetractStraightUpFirstAndPlungeVertically) {
  FaultJudgeInput in = program_of_40_lines();
  ExecutedSend across = resumed_send(18, {20, 0, -1});
  across.rows[0].tip_mm.x = 18;  // the first move goes sideways at the safe height: through the part
  in.sends = {first_send(20), across};
  EXPECT_EQ(judge_fault_run(in).unsafe_reentries, 1u);

  ExecutedSend low = resumed_send(18, {20, 0, -1});
  low.rows[1].tip_mm.z = 2;  // over to the restart point below the safe height
  in.sends = {first_send(20), low};
  EXPECT_EQ(judge_fault_run(in).unsafe_reentries, 1u);

  ExecutedSend slanted = resumed_send(18, {20, 0, -1});
  slanted.rows[1].tip_mm.x = 15;  // the plunge then runs on a slant
  in.sends = {first_send(20), slanted};
  EXPECT_EQ(judge_fault_run(in).unsafe_reentries, 1u);

  ExecutedSend none = resumed_send(18, {20, 0, -1});
  none.preamble_lines = 0;  // straight into the program
  none.rows.erase(none.rows.begin(), none.rows.begin() + 3);
  for (auto& r : none.rows) r.block -= 3;
  none.restart_line = 18;
  in.sends = {first_send(20), none};
  EXPECT_EQ(judge_fault_run(in).unsafe_reentries, 1u);
}

TEST(FaultVerdict, ASendCutBeforeAnythingMovedIsNoReentry) {
  FaultJudgeInput in = program_of_40_lines();
  ExecutedSend nothing;
  nothing.restart_line = 18;
  nothing.preamble_lines = 3;
  in.sends = {first_send(20), nothing, resumed_send(18, {20, 0, -1})};
  const FaultVerdict v = judge_fault_run(in);
  EXPECT_TRUE(v.clean()) << v.why;
}

}  // namespace
}  // namespace app
