#include "engine/gcode/modal_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/gcode/parser.h"

namespace engine {
namespace {

ModalState::Effect run(ModalState& s, std::string_view line) {
  ParseResult r = parse_block(line, 3, {});
  EXPECT_TRUE(r.ok()) << r.error().message();
  return s.apply(r.block());
}

TEST(ModalState, LinearMovesInAbsoluteAndIncrementalModes) {
  ModalState s;
  ASSERT_TRUE(run(s, "G90 G1 X10 Y5 Z-1 F1200").ok());
  EXPECT_EQ(s.motion, MotionMode::Linear);
  EXPECT_EQ(s.position_tip_mm, (Vec3{10, 5, -1}));
  auto e = run(s, "G91 X1 Z-.5");
  ASSERT_TRUE(e.ok());
  ASSERT_TRUE(e.move);
  EXPECT_EQ(e.move->kind, MoveKind::Feed);
  EXPECT_EQ(e.move->end_tip_mm, (Vec3{11, 5, -1.5}));
  EXPECT_DOUBLE_EQ(e.move->feed_mm_per_min, 1200);
  e = run(s, "G90 G0 Z10");
  EXPECT_EQ(e.move->kind, MoveKind::Rapid);
  EXPECT_EQ(s.position_tip_mm, (Vec3{11, 5, 10}));
}

TEST(ModalState, AFailedBlockLeavesTheStateUntouched) {
  ModalState s;
  ASSERT_TRUE(run(s, "G1 X1 F100").ok());
  const ModalState before = s;
  const auto e = run(s, "G91 G2 X5 K1 F900 S100 M3");  // K is no centre word in G17
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error->kind, GcodeErrorKind::BadArc);
  EXPECT_EQ(e.error->column, 11u);
  EXPECT_EQ(s, before);
}

TEST(ModalState, ArcsWithCentreAndWithRadius) {
  ModalState s;
  ASSERT_TRUE(run(s, "G1 X10 Y0 Z0 F500").ok());
  auto e = run(s, "G3 X0 Y10 I-10 J0");
  ASSERT_TRUE(e.ok()) << e.error->message();
  EXPECT_EQ(e.move->kind, MoveKind::ArcCcw);
  EXPECT_NEAR(e.move->arc_centre_mm.x, 0, 1e-12);
  EXPECT_NEAR(e.move->arc_centre_mm.y, 0, 1e-12);
  // CR=+10 from (0,10) to (-10,0), counter-clockwise minor arc: centre (0,0). CR=-10: the major arc, centre (-10,10).
  ModalState t = s;
  e = run(t, "X-10 Y0 CR=10");
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e.move->arc_centre_mm.x, 0, 1e-9);
  EXPECT_NEAR(e.move->arc_centre_mm.y, 0, 1e-9);
  t = s;
  e = run(t, "X-10 Y0 CR=-10");
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e.move->arc_centre_mm.x, -10, 1e-9);
  EXPECT_NEAR(e.move->arc_centre_mm.y, 10, 1e-9);
  t = s;
  e = run(t, "G2 X-10 Y0 CR=10");  // clockwise minor arc: centre on the right of the chord
  EXPECT_NEAR(e.move->arc_centre_mm.x, -10, 1e-9);
  EXPECT_NEAR(e.move->arc_centre_mm.y, 10, 1e-9);
}

TEST(ModalState, ACentreWithoutAnEndPointIsAFullCircle) {
  ModalState s;
  ASSERT_TRUE(run(s, "G1 X10 Y0 Z-1 F500").ok());
  const auto e = run(s, "G2 I-10");
  ASSERT_TRUE(e.ok());
  ASSERT_TRUE(e.move);
  EXPECT_EQ(e.move->kind, MoveKind::ArcCw);
  EXPECT_EQ(e.move->end_tip_mm, (Vec3{10, 0, -1}));
  EXPECT_EQ(e.move->arc_centre_mm.x, 0);
  EXPECT_FALSE(run(s, "G2").move);                                       // the mode alone moves nothing
  EXPECT_EQ(run(s, "G2 CR=5").error->kind, GcodeErrorKind::StateError);  // CR= needs an end point
}

TEST(ModalState, RefusesArcsThatDoNotCloseAndStateErrors) {
  ModalState s;
  ASSERT_TRUE(run(s, "G1 X10 Y0 F500").ok());
  auto e = run(s, "G2 X0 Y11 I-10 J0");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error->kind, GcodeErrorKind::BadArc);
  EXPECT_NE(e.error->reason.find("not on the circle"), std::string::npos);
  e = run(s, "G2 X0 Y10");
  EXPECT_EQ(e.error->kind, GcodeErrorKind::BadArc);
  e = run(s, "G18 G2 X0 Z10 CR=10");
  EXPECT_EQ(e.error->kind, GcodeErrorKind::BadArc);
  e = run(s, "G1 X2 I1");
  EXPECT_EQ(e.error->kind, GcodeErrorKind::StateError);
  ModalState fresh;
  e = run(fresh, "G1 X1");  // no feed programmed yet
  EXPECT_EQ(e.error->kind, GcodeErrorKind::StateError);
  EXPECT_EQ(e.error->column, 4u);
  e = run(fresh, "G95 G1 X1 F.1");  // feed per revolution with the spindle off
  EXPECT_EQ(e.error->kind, GcodeErrorKind::StateError);
  ASSERT_TRUE(run(fresh, "G95 S1000 M3 G1 X1 F.1").ok());
  EXPECT_DOUBLE_EQ(fresh.feed_mm_per_min(), 100);
}

TEST(ModalState, InchUnitsDwellAndProgramEnd) {
  ModalState s;
  ASSERT_TRUE(run(s, "G70 G1 X1 F100").ok());
  EXPECT_DOUBLE_EQ(s.position_tip_mm.x, 25.4);
  EXPECT_DOUBLE_EQ(s.feed_mm_per_min(), 100);  // G70: geometry only
  ASSERT_TRUE(run(s, "G700").ok());
  EXPECT_DOUBLE_EQ(s.feed_mm_per_min(), 2540);  // G700: the feed too
  auto e = run(s, "G4 F2.5");
  ASSERT_TRUE(e.ok());
  EXPECT_DOUBLE_EQ(e.dwell_s, 2.5);
  EXPECT_DOUBLE_EQ(s.feed, 100);  // the dwell's F is not a feed
  EXPECT_EQ(run(s, "G4 X1 F1").error->kind, GcodeErrorKind::StateError);
  e = run(s, "M30");
  EXPECT_TRUE(e.program_end);
  EXPECT_EQ(run(s, "G1 X0").error->kind, GcodeErrorKind::StateError);
}

TEST(ModalState, ModalWordsReestablishTheState) {
  ModalState s;
  ASSERT_TRUE(run(s, "G90 G17 G71 G94 T2 D1 S9000 M3").ok());
  ASSERT_TRUE(run(s, "G1 X1 Y2 Z3 F1234.5").ok());
  const std::string words = s.modal_words();
  EXPECT_EQ(words, "G90 G17 G71 G94 G500 G60 BRISK T2 D1 S9000 M3 G1 F1234.5");
  ModalState fresh;
  fresh.position_tip_mm = s.position_tip_mm;
  ASSERT_TRUE(run(fresh, words).ok());
  fresh.last_block_number = s.last_block_number;
  EXPECT_EQ(fresh, s);
  // Continuous path with smoothing, a coarse stop window and SOFT are restored too (resume's preamble).
  ASSERT_TRUE(run(s, "G641 ADIS=0.05 ADISPOS=0.5 G602 SOFT").ok());
  EXPECT_EQ(s.modal_words(), "G90 G17 G71 G94 G500 G641 ADIS=.05 ADISPOS=.5 G602 SOFT T2 D1 S9000 M3 G1 F1234.5");
  ModalState again;
  again.position_tip_mm = s.position_tip_mm;
  ASSERT_TRUE(run(again, s.modal_words()).ok());
  again.last_block_number = s.last_block_number;
  EXPECT_EQ(again, s);
}

}  // namespace
}  // namespace engine
