#include "engine/gcode/gcode_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "engine/gcode/gcode_test_paths.h"
#include "engine/gcode/post_program.h"
#include "engine/gcode/program_reader.h"

namespace engine {
namespace {

std::string post_plain(const ToolPath& path, PostSettings settings, PostReport* report = nullptr) {
  std::ostringstream out;
  GcodeWriter writer(std::move(settings), out);
  path.replay(writer);
  if (report) *report = writer.report();
  return out.str();
}

ToolPath read_back(const std::string& program, ReadResult* result = nullptr) {
  std::istringstream in(program);
  ToolPath back;
  ReadOptions options;
  options.require_header = true;
  ReadResult r = read_program(in, back, options);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.errors.front().message());
  if (result) *result = r;
  return back;
}

// read(write(moves)) == moves within the decimals: kinds, feeds, resume flags and every coordinate.
void expect_round_trip(const ToolPath& path, const PostSettings& settings) {
  PostReport report;
  const std::string program = post_plain(path, settings, &report);
  const ToolPath back = read_back(program);
  ASSERT_EQ(report.skipped_moves, 0u);
  ASSERT_EQ(back.moves().size(), report.prologue_moves + path.moves().size() + report.epilogue_moves);
  const double tol = 0.5 * std::pow(10.0, -settings.decimals) + 1e-9;
  for (std::size_t i = 0; i < path.moves().size(); ++i) {
    const Move& want = path.moves()[i];
    const Move& got = back.moves()[report.prologue_moves + i];
    SCOPED_TRACE("move " + std::to_string(i));
    EXPECT_EQ(got.kind, want.kind);
    EXPECT_NEAR(got.end_tip_mm.x, want.end_tip_mm.x, tol);
    EXPECT_NEAR(got.end_tip_mm.y, want.end_tip_mm.y, tol);
    EXPECT_NEAR(got.end_tip_mm.z, want.end_tip_mm.z, tol);
    EXPECT_NEAR(got.feed_mm_per_min, want.feed_mm_per_min, tol);
    EXPECT_EQ(got.resume_point, want.resume_point);
    if (want.kind == MoveKind::ArcCw || want.kind == MoveKind::ArcCcw) {
      EXPECT_NEAR(got.arc_centre_mm.x, want.arc_centre_mm.x, 2 * tol);
      EXPECT_NEAR(got.arc_centre_mm.y, want.arc_centre_mm.y, 2 * tol);
    }
  }
}

TEST(GcodeWriter, RoundTripSpiralPath) {
  const ToolPath path = test_paths::dome_spiral({}, 6, 0.5, 0.1, 1500);
  ASSERT_GT(path.moves().size(), 1000u);
  expect_round_trip(path, PostSettings{});
}

TEST(GcodeWriter, RoundTripParallelPathWithoutBlockNumbersAndFourDecimals) {
  const ToolPath path = test_paths::parallel_rows(6, 30, 0.7, 0.2, 2000);
  PostSettings settings;
  settings.block_numbers = false;
  settings.decimals = 4;
  expect_round_trip(path, settings);
}

TEST(GcodeWriter, RoundTripArcs) {
  ToolPath path(Vec3{10, 0, 10});
  path.move(feed_to({10, 0, -1}, 300));
  path.move(arc_to(false, {0, 10, -1}, {0, 0, 0}, 1000));
  path.move(arc_to(true, {-5.25, 4.75, -1.5}, {-2.625, 7.375, 0}, 1000));  // helical, half circle
  path.move(arc_to(false, {-5.25, 4.75, -1.5}, {-5.25, 0, 0}, 1000));      // full circle: "G3 J-4.75"
  expect_round_trip(path, PostSettings{});
}

TEST(GcodeWriter, SmallProgramMatchesTheGoldenFileByteForByte) {
  ToolPath path(Vec3{0, 0, 10});
  path.move(rapid_to({0, 0, 2}));
  Move down = feed_to({0, 0, -1}, 300);
  down.resume_point = true;
  path.move(down);
  path.move(feed_to({20, 0, -1}, 1500));
  path.move(feed_to({20, 10.5, -1.25}, 1500));
  path.move(arc_to(false, {10, 20.5, -1.25}, {10, 10.5, 0}, 1200));  // quarter circle
  Move row = feed_to({0, 20.5, -1.25}, 1200);
  row.resume_point = true;
  path.move(row);
  path.move(feed_to({0.0004, 20.5, -1.2504}, 1200));  // below the decimals: not written
  path.move(feed_to({-0.5, 0, -1.0}, 1200));
  PostSettings settings;
  settings.program_name = "GOLDEN_1";
  settings.cancel_offsets_block = "G500";
  settings.header_comments = {"spiraldnc test program", "tool ball-r4 T1 D1"};
  PostReport report;
  const std::string program = post_plain(path, settings, &report);
  const std::string golden_path = std::string(SPIRALDNC_TEST_DATA_DIR) + "/gcode/small_program.mpf";
  std::ifstream golden(golden_path, std::ios::binary);
  ASSERT_TRUE(golden) << "missing " << golden_path << "; this program would be:\n" << program;
  std::stringstream want;
  want << golden.rdbuf();
  EXPECT_EQ(program, want.str());
  EXPECT_EQ(report.bytes, program.size());
  EXPECT_EQ(report.skipped_moves, 1u);
  EXPECT_EQ(report.resume_points, 2u);
  for (char c : program) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7F));
}

TEST(GcodeWriter, ApproachAndRetractNeverMoveDownToTheSafeHeight) {
  // A path that starts and ends above the safe height (Z10): approach at its own height, no retract.
  ToolPath high(Vec3{5, 5, 30});
  high.move(rapid_to({5, 5, 12}));
  high.move(feed_to({5, 5, -1}, 200));
  high.move(rapid_to({5, 5, 25}));
  PostSettings settings;
  settings.block_numbers = false;
  const std::string program = post_plain(high, settings);
  EXPECT_NE(program.find("\nG0 Z30\nX5 Y5\nZ12\nG1 Z-1 F200\nG0 Z25\nM5\nM30\n"), std::string::npos) << program;
  // One that starts below: up to safe Z first, XY, then down at the plunge feed; ends with the retract.
  ToolPath low(Vec3{1, 2, -1});
  low.move(feed_to({3, 2, -1}, 900));
  const std::string p2 = post_plain(low, settings);
  EXPECT_NE(p2.find("\nG0 Z10\nX1 Y2\nG1 Z-1 F300\nX3 F900\nG0 Z10\nM5\n"), std::string::npos) << p2;
}

TEST(GcodeWriter, NumberFormatIsCompact) {
  EXPECT_EQ(GcodeWriter::format_number(10.0, 3), "10");
  EXPECT_EQ(GcodeWriter::format_number(-0.5, 3), "-.5");
  EXPECT_EQ(GcodeWriter::format_number(-0.0004, 3), "0");
  EXPECT_EQ(GcodeWriter::format_number(1.23456, 3), "1.235");
  EXPECT_EQ(GcodeWriter::format_number(0.05, 1), ".1");
  EXPECT_EQ(GcodeWriter::format_number(1500, 0), "1500");
  EXPECT_EQ(GcodeWriter::format_number(-12.3, 4), "-12.3");
}

TEST(GcodeWriter, RefusesBadSettingsAndBadMoves) {
  PostSettings bad_name;
  bad_name.program_name = "PART-1";
  std::ostringstream out;
  EXPECT_THROW(GcodeWriter(bad_name, out), common::InputError);
  PostSettings bad_start;
  bad_start.safe_start_block = "G90 G17 G81";
  GcodeWriter writer(bad_start, out);
  EXPECT_THROW(writer.begin({0, 0, 10}), common::InputError);
  GcodeWriter ok(PostSettings{}, out);
  ok.begin({0, 0, 10});
  EXPECT_THROW(ok.move(feed_to({1, 1, 1}, 0)), common::InputError);
  EXPECT_THROW(ok.move(rapid_to({NAN, 1, 1})), common::InputError);
}

TEST(GcodeWriter, ReportsBytesPerSecond) {
  const ToolPath path = test_paths::dome_spiral({}, 5, 0.5, 0.1, 3000);
  PostReport report;
  const std::string program = post_plain(path, PostSettings{}, &report);
  EXPECT_EQ(report.bytes, program.size());
  EXPECT_GT(report.mean_bytes_per_s, 0);
  // About 25 bytes per 0.1 mm at 3000 mm/min (50 mm/s): roughly 12,000 B/s, far above 19200 baud.
  EXPECT_GT(report.peak_bytes_per_s, 5000);
  EXPECT_LT(report.peak_bytes_per_s, 30000);
}

// The estimate and the bytes per second follow the machine, not the programmed feed: under G60 every
// 0.1 mm block brakes to standstill, so the program takes longer and draws fewer bytes a second.
TEST(GcodeWriter, TheTimeEstimateAndTheLineRateFollowTheAccelerationsAndPathMode) {
  const ToolPath path = test_paths::dome_spiral({}, 5, 0.5, 0.1, 3000);
  PostSettings continuous;  // G64 SOFT, the default
  PostSettings exact = continuous;
  exact.path_mode_block = "G60";
  PostReport g64, g60;
  post_plain(path, continuous, &g64);
  post_plain(path, exact, &g60);
  EXPECT_GT(g64.machining_time_s, g64.programmed_time_s) << "the ramps at the approach, the corners";
  EXPECT_LT(g64.machining_time_s, 1.2 * g64.programmed_time_s);
  EXPECT_GT(g60.machining_time_s, 2 * g64.machining_time_s);
  EXPECT_LT(g60.peak_bytes_per_s, 0.6 * g64.peak_bytes_per_s);
  EXPECT_NEAR(g60.programmed_time_s, g64.programmed_time_s, 1e-9);
}

}  // namespace
}  // namespace engine
