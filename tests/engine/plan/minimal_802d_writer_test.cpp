#include "engine/plan/minimal_802d_writer.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace {

engine::ToolPath sample_path() {
  engine::ToolPath p({0, 0, 10});
  auto r = engine::rapid_to({1, 2, 10});
  r.resume_point = true;
  p.move(r);
  p.move(engine::feed_to({1, 2, -0.5}, 300));
  p.move(engine::feed_to({1.25, 2, -0.5}, 1500));
  p.move(engine::feed_to({1.25, 2, -0.5}, 1500));  // no motion: dropped
  p.move(engine::feed_to({1.5, 2.0004, -0.25}, 1500));
  p.move(engine::rapid_to({1.5, 2, 10}));
  return p;
}

TEST(Minimal802dWriter, WritesHeaderModalMovesAndEnd) {
  common::MachineProfile m;
  m.cancel_offsets_block = "";
  common::ToolProfile t;
  t.tool_number = 3;
  t.offset_number = 2;
  engine::ProgramSettings s;
  s.program_name = "DOME_1";
  s.spindle_rpm = 10000;
  const std::string text = engine::write_minimal_802d_program(sample_path(), m, t, s);
  EXPECT_EQ(text,
            "%_N_DOME_1_MPF\n;$PATH=/_N_MPF_DIR\n"
            "N10 G90 G17 G71 G94\nN20 T3 D2\nN30 S10000 M3\nN40 G0 Z10\n"
            ";RESUME 0\nN50 X1 Y2\nN60 G1 Z-0.5 F300\nN70 X1.25 F1500\nN80 X1.5 Z-0.25\nN90 G0 Z10\n"
            "N100 M5\nN110 M30\n");
}

TEST(Minimal802dWriter, BadProgramNamesAreRejected) {
  common::MachineProfile m;
  engine::ProgramSettings s;
  s.program_name = "BAD-NAME";
  EXPECT_THROW(engine::write_minimal_802d_program(sample_path(), m, {}, s), common::InputError);
  s.program_name = std::string(30, 'A');
  EXPECT_THROW(engine::write_minimal_802d_program(sample_path(), m, {}, s), common::InputError);
}

TEST(Minimal802dWriter, ProgramNameFromAFileName) {
  EXPECT_EQ(engine::program_name_from_path("dome-part.v2", 24), "DOME_PART_V2");
  EXPECT_EQ(engine::program_name_from_path("averyveryverylongname_for_a_part", 8), "AVERYVER");
}

}  // namespace
