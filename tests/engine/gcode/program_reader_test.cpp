#include "engine/gcode/program_reader.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/gcode/line_splitter.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

ReadResult read_text(const std::string& text, ToolPath& path, ReadOptions options = {}) {
  std::istringstream in(text);
  return read_program(in, path, options);
}

TEST(LineSplitter, DropsControlBytesAndCrAndKeepsOffsets) {
  LineSplitter s(8);
  const std::string bytes = std::string("\0\0G1 X1\r\nN20 X2\x13\n", 17) + "0123456789AB\nLAST";
  std::vector<std::string> lines;
  std::vector<std::size_t> offsets, lengths;
  for (char c : bytes) {
    if (s.push(c)) {
      lines.push_back(s.line());
      offsets.push_back(s.line_offset());
      lengths.push_back(s.line_length());
    }
  }
  ASSERT_TRUE(s.finish());
  lines.push_back(s.line());
  EXPECT_EQ(lines, (std::vector<std::string>{"G1 X1", "N20 X2", "01234567", "LAST"}));
  EXPECT_EQ(offsets, (std::vector<std::size_t>{0, 9, 17}));
  EXPECT_EQ(lengths[2], 12u);  // kept 8, counted 12
  EXPECT_EQ(s.line_number(), 4u);
}

TEST(ProgramReader, ReadsAProgramWithCrLfAndLeaderIntoMoves) {
  const std::string program = std::string(20, '\0') +
                              "%_N_TEST_MPF\r\n;$PATH=/_N_MPF_DIR\r\nN10 G90 G17 G71 G94\r\nN20 G0 X1 Y2 Z5\r\n"
                              ";RESUME 0\r\nN30 G1 Z-1 F200\r\nN40 G2 X3 Y4 I2\r\nN50 M30\r\n\x1A";
  ToolPath path;
  const ReadResult r = read_text(program, path);
  ASSERT_TRUE(r.ok()) << r.errors.front().message();
  EXPECT_EQ(r.program_name, "TEST");
  EXPECT_TRUE(r.program_end_seen);
  EXPECT_EQ(r.blocks, 5u);
  ASSERT_EQ(path.moves().size(), 3u);
  EXPECT_EQ(path.moves()[0].kind, MoveKind::Rapid);
  EXPECT_FALSE(path.moves()[0].resume_point);
  EXPECT_TRUE(path.moves()[1].resume_point);
  EXPECT_EQ(path.moves()[2].kind, MoveKind::ArcCw);
  EXPECT_EQ(path.moves()[2].arc_centre_mm.x, 3);
  EXPECT_EQ(path.moves()[2].arc_centre_mm.y, 2);
  EXPECT_EQ(r.bytes, program.size());
}

TEST(ProgramReader, StopsAtTheFirstErrorWithLineAndColumn) {
  ToolPath path;
  const ReadResult r = read_text("G0 X0\nG1 X1 F100\nG1 X2 Q1\nG1 X3\n", path);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].message(), "3:7: unknown word 'Q1'");
  EXPECT_EQ(path.moves().size(), 2u);
}

TEST(ProgramReader, CollectsAllErrorsWhenAskedAndFailedBlocksChangeNothing) {
  ReadOptions options;
  options.stop_at_first_error = false;
  options.limits.block_length_max_chars = 30;
  ToolPath path;
  const std::string text = "G1 X1 F100\nG0 G1 X2\nG1 X3 Y" + std::string(40, '1') + "\nG2 X5\nG1 X4 \xFF\nG1 X9\n";
  const ReadResult r = read_text(text, path, options);
  ASSERT_EQ(r.errors.size(), 4u);
  EXPECT_EQ(r.errors[0].kind, GcodeErrorKind::ModalGroupConflict);
  EXPECT_EQ(r.errors[0].line, 2u);
  EXPECT_EQ(r.errors[1].kind, GcodeErrorKind::BlockTooLong);
  EXPECT_EQ(r.errors[1].line, 3u);
  EXPECT_EQ(r.errors[1].column, 31u);
  EXPECT_EQ(r.errors[2].kind, GcodeErrorKind::BadArc);
  EXPECT_EQ(r.errors[3].kind, GcodeErrorKind::IllegalCharacter);
  EXPECT_EQ(r.errors[3].message(), "5:7: illegal character (byte 255): only 7-bit ASCII is accepted");
  ASSERT_EQ(path.moves().size(), 2u);
  EXPECT_EQ(path.moves()[1].end_tip_mm, (Vec3{9, 0, 0}));
  EXPECT_EQ(path.moves()[1].kind, MoveKind::Feed);  // the refused G2 did not change the motion mode
}

TEST(ProgramReader, RequiresTheHeaderWhenAskedAndRefusesASecondOne) {
  ReadOptions options;
  options.require_header = true;
  ToolPath path;
  ReadResult r = read_text("G0 X1\n", path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].kind, GcodeErrorKind::BadHeader);
  r = read_text("%_N_A_MPF\nG0 X1\n%_N_B_MPF\n", path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].line, 3u);
}

TEST(ProgramReader, MissingFileIsAnInputErrorNamingIt) {
  ToolPath path;
  try {
    read_program_file("/nonexistent/x.mpf", path);
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.mpf"), std::string::npos);
  }
}

}  // namespace
}  // namespace engine
