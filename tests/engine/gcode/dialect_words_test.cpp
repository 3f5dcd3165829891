// The 802D words beyond motion that third-party posts write (docs/gcode-dialect.md): each accepted and
// modelled where it matters, each refusal with its reason. Manual rules: 802D / 802D bl Programming and
// Operating (08/2005) for the block structure, names and G4; the family's programming manual for groups 10,
// 12 and 21 (G60 / G64 / G641, G601 / G602, BRISK / SOFT).
#include <gtest/gtest.h>

#include "engine/gcode/modal_state.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/parse_helpers.h"

namespace engine {
namespace {

using test_lines::parse_fail;
using test_lines::parse_ok;

ModalState::Effect run(ModalState& s, std::string_view line) {
  ParseResult r = parse_block(line, 3, DialectLimits{});
  EXPECT_TRUE(r.ok()) << line << ": " << (r.ok() ? "" : r.error().message());
  if (!r.ok()) return {};
  return s.apply(r.block(), DialectLimits{});
}

TEST(DialectWords, GroupTenSelectsHowBlocksEnd) {
  ModalState s;
  EXPECT_EQ(s.path_mode, PathMode::ExactStop);  // the usual reset value
  ASSERT_TRUE(run(s, "G1 X1 F100").ok());
  EXPECT_TRUE(run(s, "X2").exact_stop);
  ASSERT_TRUE(run(s, "G64").ok());
  EXPECT_EQ(s.path_mode, PathMode::Continuous);
  EXPECT_FALSE(run(s, "X3").exact_stop);
  EXPECT_TRUE(run(s, "G9 X4").exact_stop);  // G9: exact stop for this block only
  EXPECT_FALSE(run(s, "X5").exact_stop);
  ASSERT_TRUE(run(s, "G641 ADIS=0.05 ADISPOS=0.5").ok());
  EXPECT_EQ(s.path_mode, PathMode::Smoothed);
  EXPECT_DOUBLE_EQ(s.adis_mm, 0.05);
  EXPECT_DOUBLE_EQ(s.adispos_mm, 0.5);
  ASSERT_TRUE(run(s, "G60 G602").ok());
  EXPECT_EQ(s.path_mode, PathMode::ExactStop);
  EXPECT_FALSE(s.fine_stop_window);
  EXPECT_EQ(parse_fail("G60 G64").kind, GcodeErrorKind::ModalGroupConflict);
  EXPECT_EQ(parse_fail("G601 G602").kind, GcodeErrorKind::ModalGroupConflict);
  EXPECT_EQ(parse_fail("G9 G9 X1").kind, GcodeErrorKind::RepeatedWord);
  ModalState t;
  const auto negative = run(t, "G641 ADIS=-1");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error->reason.find("ADIS= below 0"), std::string::npos);
}

TEST(DialectWords, SoftAndBriskAreOneGroup) {
  ModalState s;
  EXPECT_EQ(s.acceleration, Acceleration::Brisk);
  ASSERT_TRUE(run(s, "SOFT").ok());
  EXPECT_EQ(s.acceleration, Acceleration::Soft);
  ASSERT_TRUE(run(s, "g64 soft").ok());  // addresses and keywords are case-insensitive
  ASSERT_TRUE(run(s, "BRISK").ok());
  EXPECT_EQ(s.acceleration, Acceleration::Brisk);
  const GcodeError e = parse_fail("SOFT BRISK");
  EXPECT_EQ(e.kind, GcodeErrorKind::ModalGroupConflict);
  EXPECT_EQ(e.column, 6u);
  EXPECT_EQ(parse_fail("G1 SOFTX1").kind, GcodeErrorKind::UnknownWord);  // alone it would call SOFTX1
}

TEST(DialectWords, MessagesAreShownAndCleared) {
  ModalState s;
  const Block b = parse_ok("N60 MSG(\"FINISHING ; PASS 2\")");
  ASSERT_TRUE(b.message);
  EXPECT_EQ(*b.message, "FINISHING ; PASS 2");  // a ';' inside the text is not a comment
  EXPECT_TRUE(b.comment.empty());
  ASSERT_TRUE(s.apply(b).ok());
  EXPECT_EQ(s.message, "FINISHING ; PASS 2");
  ASSERT_TRUE(run(s, "MSG()").ok());
  EXPECT_EQ(s.message, "");
  EXPECT_NE(parse_fail("MSG(\"OPEN").reason.find("closing"), std::string::npos);
  EXPECT_EQ(parse_fail("MSG(\"A\"").kind, GcodeErrorKind::MissingValue);
}

TEST(DialectWords, BlockSkipAndMainBlocks) {
  const Block skip = parse_ok("/N120 M0");
  EXPECT_TRUE(skip.skippable);
  EXPECT_EQ(*skip.n, 120);
  EXPECT_EQ(*skip.m_word(MGroup::Stop), 0);
  const Block main = parse_ok(":130 G0 X0 Y0 Z10");
  EXPECT_TRUE(main.main_block);
  EXPECT_EQ(*main.n, 130);
  EXPECT_TRUE(parse_ok("/ :140 G1 X1 F100").main_block);
  EXPECT_EQ(parse_fail(":X1").kind, GcodeErrorKind::MissingValue);
  EXPECT_EQ(parse_fail("G1 X1 /").kind, GcodeErrorKind::UnknownWord);  // "/" only at the start of a block
}

TEST(DialectWords, RadiusCompensationIsAcceptedAndFlagged) {
  ModalState s;
  ASSERT_TRUE(run(s, "G1 X0 Y0 F100 G450").ok());
  const auto e = run(s, "G41 X10");
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e.compensation);  // readers say the path is not compensated
  EXPECT_EQ(s.radius_comp, RadiusComp::Left);
  EXPECT_DOUBLE_EQ(e.move->end_tip_mm.x, 10);  // the programmed path, as written
  ASSERT_TRUE(run(s, "G451 G42 X11").ok());
  EXPECT_FALSE(s.corner_arc);
  EXPECT_FALSE(run(s, "G40 X12").compensation);
  EXPECT_EQ(parse_fail("G41 G42").kind, GcodeErrorKind::ModalGroupConflict);
}

TEST(DialectWords, DwellInSecondsOrSpindleRevolutions) {
  ModalState s;
  EXPECT_DOUBLE_EQ(run(s, "G4 F2.5").dwell_s, 2.5);
  const auto stopped = run(s, "G4 S10");
  ASSERT_FALSE(stopped.ok());
  EXPECT_NE(stopped.error->reason.find("spindle stopped"), std::string::npos);
  ASSERT_TRUE(run(s, "S600 M3").ok());
  EXPECT_DOUBLE_EQ(run(s, "G4 S30").dwell_s, 3.0);  // 30 revolutions at 600 rpm
  EXPECT_DOUBLE_EQ(s.spindle_rpm, 600);             // the dwell's S is not a speed
  EXPECT_FALSE(run(s, "G4 F1 S1").ok());
}

TEST(DialectWords, RParametersAreAssignedInOrderAndGiveAddressesTheirValues) {
  ModalState s;
  ASSERT_TRUE(run(s, "R1=5 R2=R1*2+1 R3=SQRT(POT(3)+POT(4)) R4=-R1/4").ok());
  EXPECT_DOUBLE_EQ(s.r[1], 5);
  EXPECT_DOUBLE_EQ(s.r[2], 11);  // sees R1 assigned before it in the same block
  EXPECT_DOUBLE_EQ(s.r[3], 5);
  EXPECT_DOUBLE_EQ(s.r[4], -1.25);
  ASSERT_TRUE(run(s, "R10=SIN(30)+COS(60)+ATAN2(1,1) R11=TRUNC(2.7)+ABS(-1) R12=( R1 + 1 )*2").ok());
  EXPECT_NEAR(s.r[10], 46, 1e-12);  // degrees
  EXPECT_DOUBLE_EQ(s.r[11], 3);
  EXPECT_DOUBLE_EQ(s.r[12], 12);
  auto e = run(s, "G1 X=R1 Y=-R2 Z=R3+10 F=R1*100");
  ASSERT_TRUE(e.ok());
  EXPECT_DOUBLE_EQ(e.move->end_tip_mm.x, 5);
  EXPECT_DOUBLE_EQ(e.move->end_tip_mm.y, -11);
  EXPECT_DOUBLE_EQ(e.move->end_tip_mm.z, 15);
  EXPECT_DOUBLE_EQ(e.move->feed_mm_per_min, 500);
  EXPECT_DOUBLE_EQ(run(s, "X10.5").move->end_tip_mm.x, 10.5);  // plain numbers as before
  EXPECT_DOUBLE_EQ(run(s, "X=2.5").move->end_tip_mm.x, 2.5);
}

TEST(DialectWords, RParameterRefusalsNameTheWordAndTheReason) {
  EXPECT_EQ(parse_fail("R300=1").kind, GcodeErrorKind::OutOfRange);   // R0..R299
  EXPECT_EQ(parse_fail("R1 X1").kind, GcodeErrorKind::MissingValue);  // needs =
  EXPECT_NE(parse_fail("R1=(2+3").reason.find("missing ')'"), std::string::npos);
  EXPECT_NE(parse_fail("R1=FOO(2)").reason.find("unknown function 'FOO'"), std::string::npos);
  const GcodeError bad = parse_fail("G1 X=R1+*2");
  EXPECT_EQ(bad.kind, GcodeErrorKind::BadNumber);
  EXPECT_EQ(bad.column, 9u);  // at the '*'
  EXPECT_EQ(parse_fail("G1 X=").kind, GcodeErrorKind::MissingValue);
  ModalState s;
  const auto zero = run(s, "R1=0 R2=5/R1");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error->reason.find("division by zero"), std::string::npos);
  EXPECT_EQ(zero.error->column, 6u);
  EXPECT_DOUBLE_EQ(s.r[1], 0);  // a refused block changes nothing
  ASSERT_TRUE(run(s, "R1=99999").ok());
  const auto far = run(s, "G0 X=R1*2");
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error->kind, GcodeErrorKind::OutOfRange);
  EXPECT_FALSE(run(s, "R2=SQRT(-1)").ok());
}

TEST(DialectWords, RParameterBlocksRestoreTheValues) {
  ModalState s;
  EXPECT_TRUE(s.r_parameter_blocks(200).empty());
  ASSERT_TRUE(run(s, "R1=5 R7=-2.5 R299=1/3").ok());
  const auto blocks = s.r_parameter_blocks(200);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].rfind("R1=5 R7=-2.5 R299=.333333333", 0), 0u) << blocks[0];
  for (std::size_t i = 0; i < 60; ++i) s.r[i] = 1000 + static_cast<double>(i);
  const auto many = s.r_parameter_blocks(40);
  EXPECT_GT(many.size(), 10u);
  ModalState fresh;
  for (const std::string& b : many) {
    EXPECT_LE(b.size(), 40u);
    ASSERT_TRUE(run(fresh, b).ok()) << b;
  }
  EXPECT_DOUBLE_EQ(fresh.r[59], 1059);
  EXPECT_NEAR(fresh.r[299], 1.0 / 3, 1e-9);
}

TEST(DialectWords, ShortHeadersAreReadAsTheLongOne) {
  const Block numbered = parse_ok("%MPF123");
  EXPECT_EQ(numbered.kind, BlockKind::Header);
  EXPECT_EQ(numbered.program_name, "MPF123");
  EXPECT_EQ(numbered.program_suffix, "MPF");
  const Block named = parse_ok("%FINISH_2_SPF");
  EXPECT_EQ(named.program_name, "FINISH_2");
  EXPECT_EQ(named.program_suffix, "SPF");
  EXPECT_EQ(parse_ok("%_N_FINISH_MPF").program_name, "FINISH");
  EXPECT_EQ(parse_fail("%MPF12A").kind, GcodeErrorKind::BadHeader);
  const GcodeError digits_first = parse_fail("%1ABC_MPF");
  EXPECT_EQ(digits_first.column, 2u);
  EXPECT_NE(digits_first.reason.find("first two characters"), std::string::npos);
}

TEST(DialectWords, AThirdPartyFinishingProgramReadsToItsEnd) {
  const char* program[] = {"%_N_FINISH_MPF",
                           ";$PATH=/_N_MPF_DIR",
                           "N10 G90 G17 G71 G94 G40",
                           "N20 T1 D1",
                           "N30 M6",
                           "N40 S8000 M3 M8",
                           "N50 G64 SOFT",
                           "N60 MSG(\"FINISHING\")",
                           "N70 G0 X0 Y0 Z5",
                           "N80 G1 Z0 F300",
                           "N90 X10 F1500",
                           "N100 G9 Y10",
                           "/N120 M0",
                           ":130 G641 ADIS=.02 X0",
                           "N140 G4 S100",
                           "N150 G60 G0 Z50",
                           "N160 MSG()",
                           "N170 M9 M5",
                           "N175 R1=2.5 R2=R1*4",
                           "N176 G1 X=R2 Y=-R1 F=R1*200",
                           "N180 M30"};
  ModalState s;
  std::size_t line = 0;
  for (const char* text : program) {
    ParseResult r = parse_block(text, ++line, DialectLimits{});
    ASSERT_TRUE(r.ok()) << text << ": " << r.error().message();
    const auto e = s.apply(r.block(), DialectLimits{});
    ASSERT_TRUE(e.ok()) << text << ": " << e.error->message();
  }
  EXPECT_TRUE(s.program_ended);
  EXPECT_DOUBLE_EQ(s.position_tip_mm.x, 10);
  EXPECT_DOUBLE_EQ(s.position_tip_mm.y, -2.5);
  EXPECT_DOUBLE_EQ(s.position_tip_mm.z, 50);
  EXPECT_EQ(s.path_mode, PathMode::ExactStop);
  EXPECT_EQ(s.acceleration, Acceleration::Soft);
}

}  // namespace
}  // namespace engine
