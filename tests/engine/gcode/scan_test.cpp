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

TEST(ScanToBlock, OnItsOwnProgramTheTargetInARowIsItsOwnReentryPointWithTheStateInForce) {
  const ToolPath path = test_paths::parallel_rows(4, 10, 1, 0.5, 1000);
  std::ostringstream out;
  GcodeWriter writer(PostSettings{}, out);
  path.replay(writer);
  const std::string program = out.str();
  // A block in the middle of row 2 (0-based): five blocks after the one the third ";RESUME" mark names.
  const std::size_t mark = program.find(";RESUME 2\n");
  ASSERT_NE(mark, std::string::npos);
  const std::size_t row_start = mark + std::string(";RESUME 2\n").size();
  ASSERT_EQ(program[row_start], 'N');
  const long target_n = std::stol(program.substr(row_start + 1)) + 5 * 10;
  const ScanResult r = scan(program, BlockTarget::block_number(target_n));
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.reentry_point);
  EXPECT_EQ(r.reentry_point->block_number, target_n);
  EXPECT_EQ(r.reentry_point->line, r.line);
  EXPECT_EQ(r.reentry_point->byte_offset, r.byte_offset);
  EXPECT_EQ(r.reentry_point->state_before, r.state_before);
  EXPECT_TRUE(r.not_reentry_why.empty()) << r.not_reentry_why;
  // The state before the target: the position after the block before it.
  EXPECT_EQ(r.state_before.motion, MotionMode::Linear);
  EXPECT_EQ(r.state_before.last_block_number, target_n - 10);
  const std::string target_word = std::string("N").append(std::to_string(target_n));
  EXPECT_EQ(program.substr(r.byte_offset, target_word.size()), target_word);
}

TEST(ScanToBlock, OnAForeignProgramTheReentryCarriesTheModalStateInForce) {
  const std::string program =
      "G90 G17 G71 G94\n"  // 1
      "T1 D1 S8000 M3\n"   // 2
      "G0 Z20\n"           // 3
      "X5 Y5\n"            // 4
      "G1 Z-1 F300\n"      // 5
      "X10 F1000\n"        // 6
      "Y10\n"              // 7
      "G0 Z15\n"           // 8
      "X20\n"              // 9
      "G1 Z-2 F300\n"      // 10
      "X30\n"              // 11
      "G91 X1\n";          // 12
  ScanResult r = scan(program, BlockTarget::line(7));
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.reentry_point);
  EXPECT_EQ(r.reentry_point->line, 7u);
  EXPECT_EQ(r.reentry_point->byte_offset, program.find("Y10"));
  EXPECT_EQ(r.reentry_point->state_before.position_tip_mm, (Vec3{10, 5, -1}));
  EXPECT_EQ(r.reentry_point->state_before.spindle, SpindleState::Cw);
  EXPECT_DOUBLE_EQ(r.reentry_point->state_before.feed, 1000);
  // The block that switches to incremental is entered with the absolute state in force before it.
  r = scan(program, BlockTarget::line(12));
  ASSERT_TRUE(r.reentry_point);
  EXPECT_EQ(r.reentry_point->line, 12u);
  EXPECT_EQ(r.reentry_point->state_before.distance, DistanceMode::Absolute);
  EXPECT_EQ(r.reentry_point->state_before.position_tip_mm, (Vec3{30, 10, -2}));
  // A block that is not there: not found, state at the end.
  r = scan(program, BlockTarget::block_number(70));
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.state_before.distance, DistanceMode::Incremental);
}

TEST(ScanToBlock, AnyBlockWithAKnownStartIsAReentryPointOnAProgramWithoutMarks) {
  std::ostringstream text;
  text << "G90 G17 G71 G94\nT1 D1 S8000 M3\nG0 X0 Y0\nG0 Z5\nG1 Z0 F300\n";  // lines 1-5
  for (int i = 1; i <= 200; ++i) text << "X" << i << " Z" << -0.01 * i << " F1500\n";
  const std::string program = text.str();
  // Before the first Z there is no known start height: no re-entry point, and the scan says why.
  const ScanResult early = scan(program, BlockTarget::line(3));
  EXPECT_FALSE(early.reentry_point);
  EXPECT_NE(early.not_reentry_why.find("before the program's first Z"), std::string::npos) << early.not_reentry_why;
  // In the middle of the one continuous feed path: the target itself, with the state in force there.
  const ScanResult mid = scan(program, BlockTarget::line(150));
  ASSERT_TRUE(mid.reentry_point);
  EXPECT_EQ(mid.reentry_point->line, 150u);
  EXPECT_EQ(mid.reentry_point->byte_offset, mid.byte_offset);
  EXPECT_EQ(mid.reentry_point->state_before, mid.state_before);
  EXPECT_NEAR(mid.reentry_point->state_before.position_tip_mm.x, 144, 1e-9);  // line 149 is X144
  EXPECT_NEAR(mid.reentry_point->state_before.position_tip_mm.z, -1.44, 1e-9);
  EXPECT_EQ(mid.reentry_point->state_before.motion, MotionMode::Linear);
  EXPECT_TRUE(mid.not_reentry_why.empty());
}

TEST(ScanToBlock, AReentryStepsBackOutOfAHelixAndToAnArcsOwnGWord) {
  const std::string program =
      "G90 G17 G71 G94\n"        // 1
      "G0 X10 Y0 Z5\n"           // 2
      "G1 Z0 F300\n"             // 3
      "G2 X10 Y0 I-10 J0 Z-1\n"  // 4  the helix's first turn starts at the bore's entry: a re-entry point
      "X10 Y0 I-10 J0 Z-2\n"     // 5  inside the helix (and no G word of its own)
      "G2 X10 Y0 I-10 J0 Z-3\n"  // 6  inside the helix
      "G2 X10 Y0 I-10 J0\n"      // 7  inside: the last turn left the tool at Z-3 in the bore
      "G1 X0 F1000\n"            // 8  after a flat circle: the bore's floor is open above
      "G2 X-5 Y5 I0 J5\n"        // 9
      "X-10 Y0 I-5 J0\n"         // 10 continues the arc without a G word
      "G1 X-20\n";               // 11
  for (const auto& [target, expected] :
       std::vector<std::pair<long, std::size_t>>{{4, 4}, {5, 4}, {6, 4}, {7, 4}, {8, 8}, {9, 9}, {10, 9}, {11, 11}}) {
    SCOPED_TRACE(testing::Message() << "target line " << target);
    const ScanResult r = scan(program, BlockTarget::line(target));
    ASSERT_TRUE(r.reentry_point);
    EXPECT_EQ(r.reentry_point->line, expected);
    if (expected != std::size_t(target)) {
      EXPECT_FALSE(r.not_reentry_why.empty());
    }
  }
  EXPECT_NE(scan(program, BlockTarget::line(6)).not_reentry_why.find("inside a helix"), std::string::npos);
  EXPECT_NE(scan(program, BlockTarget::line(10)).not_reentry_why.find("without its own G word"), std::string::npos);
  const ScanResult four = scan(program, BlockTarget::line(4));
  EXPECT_NEAR(four.reentry_point->state_before.position_tip_mm.z, 0, 1e-9);  // the bore's entry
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
