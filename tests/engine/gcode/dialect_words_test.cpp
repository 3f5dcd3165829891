// The 802D words beyond motion that third-party posts write (docs/gcode-dialect.md): each accepted and
// modelled where it matters, each refusal with its reason. Manual rules: 802D / 802D bl Programming and
// Operating (08/2005) for the block structure, names and G4; the family's programming manual for groups 10,
// 12 and 21 (G60 / G64 / G641, G601 / G602, BRISK / SOFT).
#include <gtest/gtest.h>

#include "engine/gcode/modal_state.h"
#include "engine/gcode/parser.h"

namespace engine {
namespace {

Block parse_ok(std::string_view line) {
  ParseResult r = parse_block(line, 3, DialectLimits{});
  EXPECT_TRUE(r.ok()) << line << ": " << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.block() : Block{};
}

GcodeError parse_fail(std::string_view line) {
  ParseResult r = parse_block(line, 3, DialectLimits{});
  EXPECT_FALSE(r.ok()) << "accepted: " << line;
  return r.ok() ? GcodeError{} : r.error();
}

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
  EXPECT_EQ(parse_fail("SOFTX1").kind, GcodeErrorKind::UnknownWord);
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
  EXPECT_DOUBLE_EQ(s.spindle_rpm, 600);              // the dwell's S is not a speed
  EXPECT_FALSE(run(s, "G4 F1 S1").ok());
}

TEST(DialectWords, AThirdPartyFinishingProgramReadsToItsEnd) {
  const char* program[] = {"%_N_FINISH_MPF",      ";$PATH=/_N_MPF_DIR", "N10 G90 G17 G71 G94 G40",
                           "N20 T1 D1",           "N30 M6",             "N40 S8000 M3 M8",
                           "N50 G64 SOFT",        "N60 MSG(\"FINISHING\")", "N70 G0 X0 Y0 Z5",
                           "N80 G1 Z0 F300",      "N90 X10 F1500",      "N100 G9 Y10",
                           "/N120 M0",            ":130 G641 ADIS=.02 X0", "N140 G4 S100",
                           "N150 G60 G0 Z50",     "N160 MSG()",         "N170 M9 M5",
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
  EXPECT_DOUBLE_EQ(s.position_tip_mm.z, 50);
  EXPECT_EQ(s.path_mode, PathMode::ExactStop);
  EXPECT_EQ(s.acceleration, Acceleration::Soft);
}

}  // namespace
}  // namespace engine
