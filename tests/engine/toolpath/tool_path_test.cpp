#include "engine/toolpath/tool_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using engine::Move;
using engine::MoveKind;
using engine::Vec3;

TEST(ToolPath, TotalsSplitFeedAndRapid) {
  engine::ToolPath path({0, 0, 10});
  path.move(engine::rapid_to({0, 0, 1}));
  path.move(engine::feed_to({3, 4, 1}, 600));
  const auto t = path.totals(6000);
  EXPECT_DOUBLE_EQ(t.rapid_length_mm, 9.0);
  EXPECT_DOUBLE_EQ(t.feed_length_mm, 5.0);
  EXPECT_NEAR(t.machining_time_s, 9.0 / 6000 * 60 + 5.0 / 600 * 60, 1e-12);
}

TEST(ToolPath, ArcLengthIsAlongTheArc) {
  // Quarter circle of radius 10, counter-clockwise from (10,0) to (0,10) about the origin.
  Move arc = engine::arc_to(false, {0, 10, 0}, {0, 0, 0}, 100);
  EXPECT_NEAR(engine::move_length_mm({10, 0, 0}, arc), 10 * std::numbers::pi / 2, 1e-9);
  // The same end points clockwise is the long way round: three quarters.
  arc.kind = MoveKind::ArcCw;
  EXPECT_NEAR(engine::move_length_mm({10, 0, 0}, arc), 10 * 3 * std::numbers::pi / 2, 1e-9);
}

TEST(ToolPath, ReplayForwardsEveryMoveInOrder) {
  struct Recorder : engine::MoveSink {
    Vec3 start;
    std::vector<Move> got;
    int ended = 0;
    void begin(const Vec3& s) override { start = s; }
    void move(const Move& m) override { got.push_back(m); }
    void end() override { ++ended; }
  } rec;
  engine::ToolPath path({1, 2, 3});
  path.move(engine::feed_to({1, 2, 0}, 100));
  path.move(engine::feed_to({2, 2, 0}, 100));
  path.replay(rec);
  EXPECT_EQ(rec.start, (Vec3{1, 2, 3}));
  ASSERT_EQ(rec.got.size(), 2u);
  EXPECT_EQ(rec.got[1].end_tip_mm, (Vec3{2, 2, 0}));
  EXPECT_EQ(rec.ended, 1);
}

}  // namespace

namespace {

engine::ToolPath path_through(const std::vector<engine::Vec3>& points) {
  engine::ToolPath path({points.front().x, points.front().y, 10});
  path.move(engine::rapid_to({points.front().x, points.front().y, 10}));
  for (const auto& p : points) path.move(engine::feed_to(p, 1000));  // the first feed is the plunge
  return path;
}

TEST(SharpTurns, CornersOfASquareCountAndACircleAndTinyStepsDoNot) {
  EXPECT_EQ(engine::count_sharp_turns(path_through({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {0, 0, 0}}), 45),
            3u);
  std::vector<engine::Vec3> circle;
  for (int i = 0; i <= 72; ++i)
    circle.push_back({10 * std::cos(i * std::numbers::pi / 36), 10 * std::sin(i * std::numbers::pi / 36), 0});
  EXPECT_EQ(engine::count_sharp_turns(path_through(circle), 45), 0u);
  // A 5 um zigzag inside a straight cut is below the chord the directions are judged over.
  EXPECT_EQ(
      engine::count_sharp_turns(path_through({{0, 0, 0}, {5, 0, 0}, {5.005, 0.005, 0}, {5.01, 0, 0}, {10, 0, 0}}), 45),
      0u);
  // A spur out and back is a reversal.
  EXPECT_EQ(engine::count_sharp_turns(path_through({{0, 0, 0}, {5, 0, 0}, {5, 2, 0}, {5, 0, 0}, {10, 0, 0}}), 45), 3u);
}

}  // namespace
