// `spiraldnc post`: --check prints every error as FILE:LINE:COLUMN: reason (exit 2); a re-post writes a
// program that reads back to the same moves, with its resume marks.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/gcode/program_reader.h"
#include "engine/toolpath/tool_path.h"
#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;
using test_support::TempDir;

const std::string kGolden = std::string(SPIRALDNC_TEST_DATA_DIR) + "/gcode/small_program.mpf";

TEST(PostCommand, CheckPrintsEveryErrorWithLineAndColumn) {
  TempDir dir;
  const auto program = dir.write("bad.mpf", "%_N_BAD_MPF\nG0 X0 Z5\nG1 X1 Q1 F100\nG0 G1 X2\nG2 X3 F100\nG1 X4\n");
  const auto r = run_command(spiraldnc_binary() + " post --check " + program.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.out.find(program.string() + ":3:7: unknown word 'Q1'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(program.string() + ":4:4: G0 and G1 are in one modal group"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(program.string() + ":5:1: arc needs a centre"), std::string::npos) << r.out;
  // Refused blocks commit nothing: F100 of lines 3 and 5 never took effect, so line 6 has no feed.
  EXPECT_NE(r.out.find(program.string() + ":6:4: feed move with no feed programmed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("4 errors"), std::string::npos) << r.err;
}

TEST(PostCommand, CheckAcceptsAValidProgram) {
  const auto r = run_command(spiraldnc_binary() + " post --check " + kGolden);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(": ok: 23 lines, 17 blocks"), std::string::npos) << r.out;
}

TEST(PostCommand, RepostWithOtherSettingsKeepsTheMoves) {
  TempDir dir;
  const auto out = dir.path() / "REPOST.MPF";
  const auto r = run_command(spiraldnc_binary() + " post " + kGolden + " -o " + out.string() +
                             " --no-block-numbers --decimals 2 --name REPOST_2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("B/s"), std::string::npos) << r.out;
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string program = text.str();
  EXPECT_EQ(program.rfind("%_N_REPOST_2_MPF\n;$PATH=/_N_MPF_DIR\n", 0), 0u) << program;
  EXPECT_EQ(program.find("\nN"), std::string::npos) << program;
  EXPECT_NE(program.find("\n;RESUME 1\n"), std::string::npos) << program;
  // The cutting moves of both programs are the same (the input's are exact at 2 decimals).
  engine::ToolPath a, b;
  engine::read_program_file_or_throw(kGolden, a);
  engine::read_program_file_or_throw(out, b);
  std::vector<engine::Vec3> feeds_a, feeds_b;
  for (const auto& m : a.moves())
    if (m.kind != engine::MoveKind::Rapid) feeds_a.push_back(m.end_tip_mm);
  for (const auto& m : b.moves())
    if (m.kind != engine::MoveKind::Rapid) feeds_b.push_back(m.end_tip_mm);
  EXPECT_EQ(feeds_a, feeds_b);
}

TEST(PostCommand, MergingAtATolerance) {
  TempDir dir;
  std::string text = "%_N_LINE_MPF\nG90 G17 G71 G94\nG0 Z5\nX0 Y0\nG1 Z0 F500\n";
  for (int i = 1; i <= 200; ++i) text.append("X").append(std::to_string(i * 0.1).substr(0, 6)).append("\n");
  text += "G0 Z5\nM30\n";
  const auto program = dir.write("line.mpf", text);
  const auto out = dir.path() / "LINE_OUT.MPF";
  const auto r =
      run_command(spiraldnc_binary() + " post " + program.string() + " -o " + out.string() + " --tolerance 0.002");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("moves -> "), std::string::npos);
  EXPECT_NE(r.err.find("not re-checked against a surface"), std::string::npos) << r.err;
  engine::ToolPath merged;
  engine::read_program_file_or_throw(out, merged);
  EXPECT_LT(merged.moves().size(), 10u);
  EXPECT_DOUBLE_EQ(merged.moves()[merged.moves().size() - 2].end_tip_mm.x, 20);
}

TEST(PostCommand, BadUsageIsExitTwoOnOneLine) {
  TempDir dir;
  auto r = run_command(spiraldnc_binary() + " post " + kGolden);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-o OUT is required"), std::string::npos) << r.err;
  r = run_command(spiraldnc_binary() + " post " + kGolden + " -o " + (dir.path() / "x.mpf").string() + " --name A-B");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'-'"), std::string::npos) << r.err;
  const auto bad = dir.write("bad.mpf", "G1 X1 Q2\n");
  r = run_command(spiraldnc_binary() + " post " + bad.string() + " -o " + (dir.path() / "y.mpf").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":1:7: unknown word 'Q2'"), std::string::npos) << r.err;
  const auto two_tools = dir.write("two.mpf", "T1 D1 S1000 M3\nG0 Z5\nG1 X1 F100\nT2 D1\nG1 X2\nM30\n");
  r = run_command(spiraldnc_binary() + " post " + two_tools.string() + " -o " + (dir.path() / "z.mpf").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(two_tools.string() + ":4: post re-posts programs with one tool"), std::string::npos) << r.err;
  r = run_command(spiraldnc_binary() + " post --check /nonexistent.mpf");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
