#include "engine/gcode/parser.h"

#include <gtest/gtest.h>

namespace engine {
namespace {

Block parse_ok(std::string_view line, const DialectLimits& limits = {}) {
  ParseResult r = parse_block(line, 7, limits);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.block() : Block{};
}

GcodeError parse_fail(std::string_view line, const DialectLimits& limits = {}) {
  ParseResult r = parse_block(line, 7, limits);
  EXPECT_FALSE(r.ok()) << "accepted: " << line;
  return r.ok() ? GcodeError{} : r.error();
}

TEST(Parser, ReadsAllWordsOfAMotionBlock) {
  const Block b = parse_ok("N120 G1 X-1.5 Y.25 Z10 F1500 ; finish");
  EXPECT_EQ(*b.n, 120);
  EXPECT_EQ(*b.g_word(GGroup::Motion), 1);
  EXPECT_DOUBLE_EQ(*b.x, -1.5);
  EXPECT_DOUBLE_EQ(*b.y, 0.25);
  EXPECT_DOUBLE_EQ(*b.z, 10);
  EXPECT_DOUBLE_EQ(*b.f, 1500);
  EXPECT_EQ(b.comment, " finish");
  EXPECT_EQ(b.x.column, 9u);
  EXPECT_TRUE(b.has_words());
}

TEST(Parser, AcceptsWordsWithoutSpacesLowerCaseAndControlBytes) {
  const Block b = parse_ok("g2x10y5\x11i-5j0cr=0");
  (void)b;  // both I/J and CR= parse here; ModalState refuses the combination
  const Block c = parse_ok(std::string_view("\0\0N10 G0\r X1", 12));
  EXPECT_EQ(*c.g_word(GGroup::Motion), 0);
  EXPECT_DOUBLE_EQ(*c.x, 1);
  const Block d = parse_ok("G17 G90 G71 G94 G500 T1 D1 S12000 M3 M8");
  EXPECT_EQ(*d.g_word(GGroup::Units), 71);
  EXPECT_EQ(*d.g_word(GGroup::WorkOffset), 500);
  EXPECT_EQ(*d.t, 1);
  EXPECT_EQ(*d.m_word(MGroup::Spindle), 3);
  EXPECT_EQ(*d.m_word(MGroup::Coolant), 8);
}

TEST(Parser, HeaderPathAndCommentLines) {
  const Block h = parse_ok("%_N_PART_01_MPF");
  EXPECT_EQ(h.kind, BlockKind::Header);
  EXPECT_EQ(h.program_name, "PART_01");
  EXPECT_EQ(h.program_suffix, "MPF");
  const Block p = parse_ok(";$PATH=/_N_MPF_DIR");
  EXPECT_EQ(p.kind, BlockKind::Path);
  EXPECT_EQ(p.path, "/_N_MPF_DIR");
  const Block c = parse_ok(";RESUME 12");
  EXPECT_FALSE(c.has_words());
  EXPECT_EQ(resume_index_of_comment(c.comment), 12);
  EXPECT_EQ(resume_index_of_comment("RESUME x"), -1);
  EXPECT_FALSE(parse_ok("").has_words());
}

TEST(Parser, SupaG53AndDwellAreNonModal) {
  EXPECT_EQ(*parse_ok("G0 SUPA Z0").non_modal, NonModal::Supa);
  EXPECT_EQ(*parse_ok("G53 Z0").non_modal, NonModal::MachineCoords);
  EXPECT_EQ(*parse_ok("G4 F2").non_modal, NonModal::Dwell);
}

void expect_error(std::string_view line, GcodeErrorKind kind, std::size_t column, std::string_view reason_part) {
  const GcodeError e = parse_fail(line);
  EXPECT_EQ(e.kind, kind) << line << " -> " << e.message();
  EXPECT_EQ(e.line, 7u);
  EXPECT_EQ(e.column, column) << e.message();
  EXPECT_NE(e.reason.find(reason_part), std::string::npos) << e.reason;
  EXPECT_EQ(e.message().rfind("7:" + std::to_string(column) + ": ", 0), 0u) << e.message();
}

TEST(ParserErrors, UnknownWord) {
  expect_error("G1 Q5", GcodeErrorKind::UnknownWord, 4, "'Q5'");
  expect_error("G81 X1", GcodeErrorKind::UnknownWord, 1, "G81");
  expect_error("N10 M99", GcodeErrorKind::UnknownWord, 5, "M99");
  expect_error("G1 XY1", GcodeErrorKind::UnknownWord, 4, "XY1");
}

TEST(ParserErrors, MissingValue) {
  expect_error("G1 X Y2", GcodeErrorKind::MissingValue, 4, "after X");
  expect_error("G2 CR= X1", GcodeErrorKind::MissingValue, 4, "CR=");
  expect_error("G", GcodeErrorKind::MissingValue, 1, "after G");
}

TEST(ParserErrors, BadNumber) {
  expect_error("G1 X1.2.3", GcodeErrorKind::BadNumber, 4, "X1.2.3");
  expect_error("G1.5 X1", GcodeErrorKind::BadNumber, 1, "G1.5");
  expect_error("G1 X-.", GcodeErrorKind::BadNumber, 4, "X-.");
}

TEST(ParserErrors, OutOfRange) {
  expect_error("G1 X123456", GcodeErrorKind::OutOfRange, 4, "X123456");
  expect_error("G1 F-5", GcodeErrorKind::OutOfRange, 4, "F-5");
  expect_error("T1 D12", GcodeErrorKind::OutOfRange, 4, "D12");
  expect_error("N999999999999999999999 G1", GcodeErrorKind::OutOfRange, 1, "N");
}

TEST(ParserErrors, ModalGroupConflictAndRepeatedWord) {
  expect_error("G0 G1 X1", GcodeErrorKind::ModalGroupConflict, 4, "G0 and G1");
  expect_error("M3 M5", GcodeErrorKind::ModalGroupConflict, 4, "M3 and M5");
  expect_error("G90 G91", GcodeErrorKind::ModalGroupConflict, 5, "G90 and G91");
  expect_error("G4 F1 SUPA", GcodeErrorKind::ModalGroupConflict, 7, "SUPA");
  expect_error("G1 X1 X2", GcodeErrorKind::RepeatedWord, 7, "X");
  expect_error("G1 G1 X2", GcodeErrorKind::RepeatedWord, 4, "G1");
}

TEST(ParserErrors, BlockTooLong) {
  DialectLimits limits;
  limits.block_length_max_chars = 20;
  const GcodeError e = parse_fail("N10 G1 X1 Y2 Z3 F1500 S100", limits);
  EXPECT_EQ(e.kind, GcodeErrorKind::BlockTooLong);
  EXPECT_EQ(e.column, 21u);
  EXPECT_NE(e.reason.find("26 characters, the limit is 20"), std::string::npos) << e.reason;
  EXPECT_TRUE(parse_block("N10 G1 X1 Y2 Z3 F15", 1, limits).ok());  // exactly at the limit minus one
}

TEST(ParserErrors, IllegalCharacter) {
  expect_error("G1 X1 \xC3\xA9", GcodeErrorKind::IllegalCharacter, 7, "195");
  expect_error("G1 X1\x7F", GcodeErrorKind::IllegalCharacter, 6, "127");
}

TEST(ParserErrors, BadHeader) {
  expect_error("%_N_PART-1_MPF", GcodeErrorKind::BadHeader, 5, "'-'");
  expect_error("%PART", GcodeErrorKind::BadHeader, 1, "expected %_N_NAME_MPF");
  expect_error("%_N_PART_TXT", GcodeErrorKind::BadHeader, 9, "_MPF or _SPF");
  // 802D Programming and Operating (08/2005), program names: at most 16 characters, the first two letters.
  expect_error("%_N_ABCDEFGHIJKLMNOPQ_MPF", GcodeErrorKind::BadHeader, 5, "at most 16");
  expect_error("%_N_P1ART_MPF", GcodeErrorKind::BadHeader, 5, "first two characters must be letters");
  expect_error(";$PATH=MPF_DIR", GcodeErrorKind::BadHeader, 8, "/_N_");
}

}  // namespace
}  // namespace engine
