#include "engine/gcode/resume_sidecar.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

TEST(ResumeSidecar, RoundTripsThroughAFile) {
  ResumeSidecar s;
  s.program = "PART.MPF";
  s.program_bytes = 1234;
  WrittenResumePoint rp;
  rp.resume_index = 3;
  rp.block_number = 120;
  rp.line = 17;
  rp.byte_offset = 345;
  rp.state_before.motion = MotionMode::ArcCw;
  rp.state_before.units = UnitsMode::MetricAll;
  rp.state_before.feed = 1500.25;
  rp.state_before.spindle = SpindleState::Ccw;
  rp.state_before.spindle_rpm = 9000;
  rp.state_before.tool = 4;
  rp.state_before.offset = 2;
  rp.state_before.position_tip_mm = {1.25, -3.5, 0.125};
  rp.state_before.last_block_number = 110;
  s.resume_points.push_back(rp);
  test_support::TempDir dir;
  const auto path = resume_sidecar_path(dir.path() / "PART.MPF");
  EXPECT_EQ(path.filename(), "PART.MPF.resume.json");
  write_resume_sidecar(path, s);
  const ResumeSidecar back = read_resume_sidecar(path);
  EXPECT_EQ(back.program, "PART.MPF");
  EXPECT_EQ(back.program_bytes, 1234u);
  ASSERT_EQ(back.resume_points.size(), 1u);
  EXPECT_EQ(back.resume_points[0].resume_index, 3);
  EXPECT_EQ(back.resume_points[0].block_number, 120);
  EXPECT_EQ(back.resume_points[0].line, 17u);
  EXPECT_EQ(back.resume_points[0].byte_offset, 345u);
  EXPECT_EQ(back.resume_points[0].state_before, rp.state_before);
  EXPECT_EQ(parse_modal_state_json(modal_state_json(rp.state_before), "x"), rp.state_before);
}

TEST(ResumeSidecar, BadJsonNamesTheSourceAndTheKey) {
  EXPECT_THROW(parse_resume_sidecar("{", "a.json"), common::InputError);
  try {
    parse_modal_state_json(R"({"motion":"G7"})", "b.json");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("motion"), std::string::npos);
  }
}

}  // namespace
}  // namespace engine
