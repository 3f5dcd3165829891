#include "engine/gcode/scan.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/gcode/gcode_test_paths.h"
#include "engine/gcode/gcode_writer.h"

namespace engine {
namespace {

ScanResult scan(const std::string& program, BlockTarget target, ScanOptions options = {}) {
  std::istringstream in(program);
  return scan_to_block(in, target, options);
}

TEST(ScanToBlock, OwnProgramResumePointsMatchTheWriter) {
  const ToolPath path = test_paths::parallel_rows(4, 10, 1, 0.5, 1000);
  std::ostringstream out;
  GcodeWriter writer(PostSettings{}, out);
  path.replay(writer);
  const std::string program = out.str();
  const auto& written = writer.resume_points();
  ASSERT_EQ(written.size(), 4u);
  // A block in the middle of row 2 (0-based): its resume point is the third ";RESUME".
  const long target_n = written[2].block_number + 5 * 10;
  const ScanResult r = scan(program, BlockTarget::block_number(target_n));
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.resume_point);
  EXPECT_EQ(r.resume_point->resume_index, 2);
  EXPECT_EQ(r.resume_point->block_number, written[2].block_number);
  EXPECT_EQ(r.resume_point->line, written[2].line);
  EXPECT_EQ(r.resume_point->byte_offset, written[2].byte_offset);
  EXPECT_EQ(r.resume_point->state_before, written[2].state_before);
  const std::string resume_n = std::string("N").append(std::to_string(written[2].block_number));
  EXPECT_EQ(program.substr(r.resume_point->byte_offset, resume_n.size()), resume_n);
  // The state before the target: the position after the block before it.
  EXPECT_EQ(r.state_before.motion, MotionMode::Linear);
  EXPECT_EQ(r.state_before.last_block_number, target_n - 10);
  const std::string target_word = std::string("N").append(std::to_string(target_n));
  EXPECT_EQ(program.substr(r.byte_offset, target_word.size()), target_word);
}

TEST(ScanToBlock, ForeignProgramResumesAfterARetractToSafeHeight) {
  const std::string program =
      "G90 G17 G71 G94\n"  // 1
      "T1 D1 S8000 M3\n"   // 2
      "G0 Z20\n"           // 3
      "X5 Y5\n"            // 4  starts at Z20: resume point
      "G1 Z-1 F300\n"      // 5  starts at Z20: resume point
      "X10 F1000\n"        // 6
      "Y10\n"              // 7
      "G0 Z15\n"           // 8
      "X20\n"              // 9  starts at Z15: resume point
      "G1 Z-2 F300\n"      // 10 starts at Z15: resume point
      "X30\n"              // 11
      "G91 X1\n";          // 12
  ScanOptions options;
  options.safe_z_mm = 10;
  ScanResult r = scan(program, BlockTarget::line(7), options);
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.resume_point);
  EXPECT_EQ(r.resume_point->line, 5u);
  EXPECT_EQ(r.resume_point->resume_index, -1);
  EXPECT_EQ(r.resume_point->state_before.position_tip_mm, (Vec3{5, 5, 20}));
  EXPECT_EQ(r.resume_point->state_before.spindle, SpindleState::Cw);
  EXPECT_EQ(r.state_before.position_tip_mm, (Vec3{10, 5, -1}));
  EXPECT_DOUBLE_EQ(r.state_before.feed, 1000);
  r = scan(program, BlockTarget::line(12), options);
  EXPECT_EQ(r.resume_point->line, 10u);
  EXPECT_EQ(r.resume_point->byte_offset, program.find("G1 Z-2"));
  // No resume point before the tool ever reached the safe height.
  r = scan(program, BlockTarget::line(2), options);
  EXPECT_FALSE(r.resume_point);
  // A block that is not there: not found, state at the end.
  r = scan(program, BlockTarget::block_number(70), options);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.state_before.distance, DistanceMode::Incremental);
}

TEST(ScanToBlock, AnInvalidBlockBeforeTheTargetIsAnInputError) {
  const std::string program = "N10 G0 Z10\nN20 G1 X1\nN30 X2\n";  // N20: no feed
  try {
    scan(program, BlockTarget::block_number(30));
    FAIL() << "no error";
  } catch (const GcodeInputError& e) {
    EXPECT_EQ(e.error().line, 2u);
    EXPECT_EQ(e.error().kind, GcodeErrorKind::StateError);
  }
}

}  // namespace
}  // namespace engine
