// Subprograms and several programs in one transfer: the call words as the parser reads them, and which blocks
// run in what order (ProgramFlow), through the reader that post --check and verify use. Manual rules: 802D /
// 802D bl Programming and Operating (08/2005), subroutines (names, L numbers, P passes, a call alone in its
// block, M17 / RET); the family's eight program levels (808D Programming, subroutines).
#include "engine/gcode/program_flow.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/gcode/parser.h"
#include "engine/gcode/parse_helpers.h"
#include "engine/gcode/program_reader.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

using test_lines::parse_fail;
using test_lines::parse_ok;

ReadResult read_text(const std::string& text, ToolPath& path) {
  std::istringstream in(text);
  ReadOptions options;
  options.stop_at_first_error = false;
  return read_program(in, path, options);
}

TEST(SubprogramCalls, LNumbersAndNamesWithPasses) {
  const Block l = parse_ok("N50 L0123 P3");
  ASSERT_TRUE(l.call);
  EXPECT_EQ(l.call->name, "L0123");  // leading zeros name another program than L123
  EXPECT_FALSE(l.call->by_name);
  EXPECT_EQ(*l.p, 3);
  EXPECT_EQ(l.call->column, 5u);
  const Block named = parse_ok("N60 contour_2");
  ASSERT_TRUE(named.call);
  EXPECT_EQ(named.call->name, "CONTOUR_2");
  EXPECT_TRUE(named.call->by_name);
  EXPECT_FALSE(named.p);
  EXPECT_TRUE(parse_ok("N70 RET").subprogram_return);
  EXPECT_TRUE(parse_ok("%_N_L12_SPF").kind == BlockKind::Header);        // an L number names a subprogram
  EXPECT_EQ(parse_fail("%_N_L12_MPF").kind, GcodeErrorKind::BadHeader);  // but not a main program
}

TEST(SubprogramCalls, RefusalsNameTheRule) {
  const GcodeError crowded = parse_fail("N10 L12 X5");
  EXPECT_EQ(crowded.column, 5u);
  EXPECT_NE(crowded.reason.find("must stand alone in its block"), std::string::npos) << crowded.reason;
  const GcodeError name_with_words = parse_fail("N10 G1 FOO X5");
  EXPECT_EQ(name_with_words.kind, GcodeErrorKind::UnknownWord);
  EXPECT_NE(name_with_words.reason.find("unknown word 'FOO'"), std::string::npos) << name_with_words.reason;
  EXPECT_NE(parse_fail("N10 P3").reason.find("needs a subprogram call"), std::string::npos);
  EXPECT_EQ(parse_fail("N10 L12 P0").kind, GcodeErrorKind::OutOfRange);
  EXPECT_EQ(parse_fail("N10 L12 P10000").kind, GcodeErrorKind::OutOfRange);
  EXPECT_EQ(parse_fail("N10 L12345678").kind, GcodeErrorKind::BadNumber);            // L1 .. L9999999
  EXPECT_EQ(parse_fail("N10 ABCDEFGHIJKLMNOPQ").kind, GcodeErrorKind::UnknownWord);  // longer than a name
  EXPECT_EQ(parse_fail("N10 L12 L13").kind, GcodeErrorKind::RepeatedWord);
}

const char* kTransfer =
    "%_N_STEP_SPF\n"
    "N10 G91 G1 X1 F600\n"
    "N20 G90 M17\n"  // the end block's other words stay
    "%_N_L7_SPF\n"
    "N10 STEP P2\n"
    "N20 G91 Y1\n"
    "N30 G90 RET\n"
    "%_N_PART_MPF\n"
    "N10 G90 G0 X0 Y0 Z5\n"
    "N20 L7 P3\n"
    "N30 M30\n";

TEST(ProgramFlow, StoresSubprogramsAndRunsTheirBlocksForEachPass) {
  ToolPath path;
  const ReadResult r = read_text(kTransfer, path);
  ASSERT_TRUE(r.ok()) << r.errors.front().message();
  EXPECT_EQ(r.program_name, "PART");
  EXPECT_TRUE(r.program_end_seen);
  // L7 P3: three times (STEP twice: X+1, X+1; then Y+1): 3 x 3 moves after the positioning.
  EXPECT_EQ(r.moves, 1u + 9u);
  EXPECT_DOUBLE_EQ(r.final_state.position_tip_mm.x, 6);
  EXPECT_DOUBLE_EQ(r.final_state.position_tip_mm.y, 3);
  EXPECT_EQ(r.final_state.distance, DistanceMode::Absolute);
  EXPECT_FALSE(r.final_state.program_ended && r.moves == 0);
}

TEST(ProgramFlow, HandsOutTheLineThenTheCalledBlocksWithTheirDepth) {
  ProgramFlow flow;
  ModalState state;
  std::size_t line = 0;
  std::vector<std::size_t> depths;
  std::istringstream in(kTransfer);
  for (std::string text; std::getline(in, text);) {
    ParseResult parsed = parse_block(text, ++line, DialectLimits{});
    ASSERT_TRUE(parsed.ok());
    ASSERT_FALSE(flow.take(parsed.block(), state));
    if (line == 4) {
      EXPECT_EQ(flow.library().size(), 1u);  // STEP stored once its M17 was read
    }
    while (auto step = flow.next()) {
      ASSERT_FALSE(step->error);
      if (step->block->has_words()) depths.push_back(step->depth);
      if (step->depth > 0) {
        EXPECT_EQ(step->call_line, 10u);
      }
    }
  }
  // N10, L7 P3 -> each pass: STEP P2 (depth 1) -> G91 X1 and G90 twice (depth 2), G91 Y1 and G90 (depth 1);
  // then M30.
  std::vector<std::size_t> expected{0, 0};
  for (int pass = 0; pass < 3; ++pass) expected.insert(expected.end(), {1, 2, 2, 2, 2, 1, 1});
  expected.push_back(0);
  EXPECT_EQ(depths, expected);
}

TEST(ProgramFlow, CallsThatCannotRunAreRefusedWithWhereTheyCameFrom) {
  ToolPath path;
  const ReadResult missing = read_text("%_N_A_MPF\nN10 G0 X0 Y0 Z5\nN20 L99\nN30 M30\n", path);
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].line, 3u);
  EXPECT_EQ(missing.errors[0].column, 5u);
  EXPECT_NE(missing.errors[0].reason.find("L99 is not stored"), std::string::npos) << missing.errors[0].reason;

  const ReadResult recursive = read_text("%_N_LOOP_SPF\nN10 LOOP\nM17\n%_N_A_MPF\nN10 LOOP\nN20 M30\n", path);
  ASSERT_EQ(recursive.errors.size(), 1u);
  EXPECT_NE(recursive.errors[0].reason.find("deeper than 8 program levels"), std::string::npos);
  EXPECT_NE(recursive.errors[0].reason.find("in subprogram LOOP, called at line 5"), std::string::npos)
      << recursive.errors[0].reason;

  const ReadResult bad_block =
      read_text("%_N_ARC_SPF\nN10 G2 X5 F100\nM17\n%_N_A_MPF\nN10 G0 X0 Y0\nN20 ARC\nM30\n", path);
  ASSERT_EQ(bad_block.errors.size(), 1u);
  EXPECT_EQ(bad_block.errors[0].line, 2u);  // the subprogram's own line
  EXPECT_NE(bad_block.errors[0].reason.find("(in subprogram ARC, called at line 6)"), std::string::npos);
}

TEST(ProgramFlow, ProgramsFollowOneAnotherOnlyAfterAnEnd) {
  ToolPath path;
  const ReadResult open = read_text("%_N_S_SPF\nN10 G91 X1\n%_N_A_MPF\nN10 G0 X1\nM30\n", path);
  ASSERT_FALSE(open.errors.empty());
  EXPECT_NE(open.errors[0].reason.find("inside subprogram S: it has no end"), std::string::npos);
  const ReadResult after_end = read_text("%_N_S_SPF\nN10 G91 X1\nM17\nN20 X2\n", path);
  ASSERT_FALSE(after_end.errors.empty());
  EXPECT_EQ(after_end.errors[0].line, 4u);
  EXPECT_NE(after_end.errors[0].reason.find("block after the end of a subprogram"), std::string::npos);
  const ReadResult ret_in_main = read_text("%_N_A_MPF\nN10 G0 X1\nN20 RET\n", path);
  ASSERT_FALSE(ret_in_main.errors.empty());
  EXPECT_NE(ret_in_main.errors[0].reason.find("RET ends a subprogram"), std::string::npos);

  // Two main programs: the second starts from the reset state, where the first left the tool.
  ToolPath two;
  const ReadResult r = read_text("%_N_A_MPF\nN10 G91 G0 X5 R1=2\nN20 M30\n%_N_B_MPF\nN10 X=R1\nN20 M30\n", two);
  ASSERT_TRUE(r.ok()) << r.errors.front().message();
  EXPECT_EQ(r.program_name, "B");
  EXPECT_DOUBLE_EQ(r.final_state.position_tip_mm.x, 2);  // G90 again (reset), R1 kept
}

TEST(ProgramFlow, ARestartKeepsTheStoredSubprograms) {
  ProgramFlow flow;
  ModalState state;
  std::size_t line = 0;
  for (const char* text : {"%_N_SS_SPF", "N10 G91 X1", "M17", "%_N_A_MPF", "N10 G0 X0"}) {
    ParseResult parsed = parse_block(text, ++line, DialectLimits{});
    ASSERT_FALSE(flow.take(parsed.block(), state));
    while (flow.next()) {
    }
  }
  flow.restart();
  ParseResult call = parse_block("N20 SS P2", 7, DialectLimits{});
  ASSERT_TRUE(call.ok());
  ASSERT_FALSE(flow.take(call.block(), state));
  int called = 0;
  while (auto step = flow.next()) {
    ASSERT_FALSE(step->error);
    called += step->depth > 0 ? 1 : 0;
  }
  EXPECT_EQ(called, 2);
}

}  // namespace
}  // namespace engine
