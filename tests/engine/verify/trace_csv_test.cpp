#include "engine/verify/trace_csv.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "engine/toolpath/tool_path.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

TEST(TraceCsvTest, RowsBecomeRapidsAndFeedsFromTheFirstRow) {
  const test_support::TempDir dir;
  const auto path = dir.write("t.csv",
                              "block,x,y,z,feed_mm_min\n10,0,0,10,0\n20,5,5,10,0.0\n30,5,5,-1,300\r\n"
                              "\n40,9,5,-1,1200.0\n");
  ASSERT_TRUE(is_trace_csv(path));
  ToolPath path_read;
  EXPECT_EQ(read_trace_csv(path, path_read), 4u);
  EXPECT_EQ(path_read.start_tip_mm(), (Vec3{0, 0, 10}));
  ASSERT_EQ(path_read.moves().size(), 3u);
  EXPECT_EQ(path_read.moves()[0].kind, MoveKind::Rapid);
  EXPECT_EQ(path_read.moves()[1].kind, MoveKind::Feed);
  EXPECT_EQ(path_read.moves()[1].feed_mm_per_min, 300);
  EXPECT_EQ(path_read.moves()[2].end_tip_mm, (Vec3{9, 5, -1}));
}

TEST(TraceCsvTest, AProgramIsNotATraceAndBadRowsNameTheirLine) {
  const test_support::TempDir dir;
  EXPECT_FALSE(is_trace_csv(dir.write("p.mpf", "%_N_A_MPF\nG0 X1\n")));
  EXPECT_FALSE(is_trace_csv(dir.path() / "missing.csv"));
  ToolPath sink;
  try {
    read_trace_csv(dir.write("bad.csv", "block,x,y,z,feed_mm_min\n1,0,0,0,0\n2,1,zz,0,100\n"), sink);
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_trace_csv(dir.write("short.csv", "block,x,y,z,feed_mm_min\n1,0,0\n"), sink), common::InputError);
  EXPECT_THROW(read_trace_csv(dir.write("empty.csv", "block,x,y,z,feed_mm_min\n"), sink), common::InputError);
  EXPECT_THROW(read_trace_csv(dir.write("neg.csv", "block,x,y,z,feed_mm_min\n1,0,0,0,-5\n"), sink), common::InputError);
}

}  // namespace
}  // namespace engine
