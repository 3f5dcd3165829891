#include "engine/verify/zmap_cutter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/thread_limit.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

ZMap flat_stock(double size_mm, double cell_mm, double top_mm) {
  return ZMap(ZMapGrid::covering(0, size_mm, 0, size_mm, cell_mm), top_mm);
}

// Parallel passes along x at y = k * spacing with the ball touching z = 0.
ToolPath parallel_passes(double size_mm, double spacing_mm) {
  ToolPath path({0, 0, 20});
  path.move(rapid_to({0, 0, 5}));
  bool forward = true;
  const int rows = static_cast<int>(std::floor(size_mm / spacing_mm + 1e-9)) + 1;
  for (int k = 0; k < rows; ++k) {
    const double y = k * spacing_mm;
    path.move(feed_to({forward ? 0.0 : size_mm, y, 0}, 1000));
    path.move(feed_to({forward ? size_mm : 0.0, y, 0}, 1000));
    forward = !forward;
  }
  path.move(rapid_to({0, (rows - 1) * spacing_mm, 5}));
  return path;
}

TEST(ZMapCutterTest, ParallelPassesOnAPlaneLeaveTheScallopOfTheirSpacing) {
  const double r = 4, spacing = 1.2, cell = 0.01;
  ZMap map = flat_stock(12, cell, 1.0);
  const BallCutter ball(r);
  ZMapCutter cutter(map, ball);
  parallel_passes(12, spacing).replay(cutter);
  const double h = r - std::sqrt(r * r - spacing * spacing / 4);  // 0.0454 mm
  // The cusp lies between two passes; a cell centre is within cell/2 of it, where the ball's slope is
  // (L/2) / sqrt(r^2 - (L/2)^2).
  const double grid_error = cell / 2 * (spacing / 2) / std::sqrt(r * r - spacing * spacing / 4) + 1e-9;
  double highest = -1;
  const ZMapGrid& g = map.grid();
  for (int j = 0; j < g.cells_y; ++j) {
    if (g.y_mm(j) < spacing || g.y_mm(j) > 12 - spacing) continue;  // between passes only
    for (int i = 0; i < g.cells_x; ++i) highest = std::max(highest, map.height_mm(i, j));
  }
  EXPECT_NEAR(highest, h, grid_error);
  // Right under a pass the ball touched z = 0.
  int i = 0, j = 0;
  ASSERT_TRUE(g.columns_within(6, 6.01, i, i) && g.rows_within(6.0, 6.005, j, j));
  EXPECT_NEAR(map.height_mm(i, j), r - std::sqrt(r * r - std::pow(g.y_mm(j) - 6.0, 2)), 1e-9);
  EXPECT_EQ(cutter.totals().retracts, 1u);
  // 11 passes, the last one forward to x = 12: the start's 15 mm down to z = 5 and the final 13 mm diagonal.
  EXPECT_NEAR(cutter.totals().rapid_length_mm, 15 + 13, 1e-9);
  EXPECT_NEAR(cutter.totals().feed_length_mm, 5 + 11 * 12 + 10 * 1.2, 1e-9);
}

TEST(ZMapCutterTest, APlungeLeavesASphericalDimple) {
  const double r = 3, depth = 2;
  ZMap map = flat_stock(10, 0.05, 0.0);
  const BallCutter ball(r);
  ZMapCutter cutter(map, ball);
  cutter.begin({5, 5, 10});
  cutter.move(feed_to({5, 5, -depth}, 100));
  cutter.end();
  const ZMapGrid& g = map.grid();
  for (int j = 0; j < g.cells_y; ++j) {
    for (int i = 0; i < g.cells_x; ++i) {
      const double d2 = std::pow(g.x_mm(i) - 5, 2) + std::pow(g.y_mm(j) - 5, 2);
      const double sphere = d2 <= r * r ? -depth + r - std::sqrt(r * r - d2) : 1e9;
      EXPECT_NEAR(map.height_mm(i, j), std::min(0.0, sphere), 1e-9) << i << "," << j;
    }
  }
  EXPECT_EQ(std::count(map.rapid_cut().begin(), map.rapid_cut().end(), 1), 0);
}

TEST(ZMapCutterTest, ARapidThroughTheStockIsFlaggedAsARapidCut) {
  ZMap map = flat_stock(20, 0.1, 0.0);
  const BallCutter ball(2);
  ZMapCutter cutter(map, ball);
  cutter.begin({0, 10, 10});
  cutter.move(rapid_to({0, 10, -0.5}));
  cutter.move(rapid_to({20, 10, -0.5}));
  cutter.end();
  int i = 0, j = 0;
  ASSERT_TRUE(map.grid().columns_within(10, 10.1, i, i) && map.grid().rows_within(10, 10.1, j, j));
  EXPECT_NEAR(map.height_mm(i, j), -0.5 + 2 - std::sqrt(4 - std::pow(map.grid().y_mm(j) - 10, 2)), 1e-9);
  EXPECT_EQ(map.rapid_cut()[map.grid().index(i, j)], 1);
  EXPECT_EQ(cutter.totals().feed_length_mm, 0);
  EXPECT_NEAR(cutter.totals().rapid_length_mm, 10.5 + 20, 1e-9);
}

TEST(ZMapCutterTest, ArcGrooveFollowsTheCircle) {
  ZMap map = flat_stock(30, 0.1, 1.0);
  const BallCutter ball(1);
  ZMapCutter cutter(map, ball);
  cutter.begin({25, 15, 0});
  cutter.move(arc_to(false, {15, 25, 0}, {15, 15, 0}, 500));  // G3 quarter, radius 10 about (15, 15)
  cutter.end();
  const ZMapGrid& g = map.grid();
  for (int j = 0; j < g.cells_y; ++j) {
    for (int i = 0; i < g.cells_x; ++i) {
      const double x = g.x_mm(i) - 15, y = g.y_mm(j) - 15;
      const double off = std::abs(std::hypot(x, y) - 10);
      if (x > 0.5 && y > 0.5 && off < 0.9) {
        EXPECT_NEAR(map.height_mm(i, j), 1 - std::sqrt(1 - off * off), 1e-9);
      }
      if (x < -1.1 || y < -1.1) {
        EXPECT_EQ(map.height_mm(i, j), 1.0);  // beyond the swept quarter
      }
    }
  }
}

TEST(ZMapCutterTest, OneAndTwoThreadsCutTheSameMap) {
  const BallCutter ball(2);
  ZMap one = flat_stock(20, 0.05, 1.0), two = flat_stock(20, 0.05, 1.0);
  ToolPath path({0, 0, 5});
  for (int k = 0; k < 400; ++k) {
    const double a = k * 0.05;
    path.move(feed_to({10 + a / 3 * std::cos(a), 10 + a / 3 * std::sin(a), -0.2 + 0.001 * k}, 800));
  }
  path.move(arc_to(true, {3, 3, 0}, {6, 6, 0}, 800));
  {
    const common::ThreadLimit limit(1);
    ZMapCutter c1(one, ball);
    path.replay(c1);
  }
  {
    const common::ThreadLimit limit(2);
    ZMapCutter c2(two, ball);
    path.replay(c2);
  }
  EXPECT_EQ(one.heights_mm(), two.heights_mm());
}

TEST(ZMapCutterTest, SkippedEndBallsLeaveTheExactUnionOfCapsules) {
  // A random walk of short and long moves with sharp turns, slopes, level moves, plunges and retracts; every
  // cell must equal the minimum over all full capsules (brute force).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> step(-0.4, 0.4), dz(-0.15, 0.15);
  const double r = 1.5;
  ToolPath path({5, 5, 0});
  Vec3 at{5, 5, 0};
  for (int k = 0; k < 400; ++k) {
    Vec3 next = k % 37 == 0 ? Vec3{at.x, at.y, at.z + dz(rng) * 10} : at + Vec3{step(rng), step(rng), dz(rng)};
    if (k % 50 == 25) next = at + Vec3{step(rng) * 10, step(rng) * 10, 0};
    if (k % 11 == 5) next.z = at.z;
    next.x = std::clamp(next.x, 1.0, 9.0);
    next.y = std::clamp(next.y, 1.0, 9.0);
    path.move(feed_to(next, 500));
    at = next;
  }
  ZMap map = flat_stock(10, 0.05, 5.0);
  const BallCutter ball(r);
  ZMapCutter cutter(map, ball);
  path.replay(cutter);
  const ZMapGrid& g = map.grid();
  std::vector<BallLineSweep> capsules;
  Vec3 from = path.start_tip_mm();
  for (const Move& m : path.moves()) {
    capsules.emplace_back(r, from, m.end_tip_mm);
    from = m.end_tip_mm;
  }
  int lowered = 0;
  for (int j = 0; j < g.cells_y; ++j) {
    for (int i = 0; i < g.cells_x; ++i) {
      double expected = 5.0;
      for (const auto& c : capsules) expected = std::min(expected, c.envelope_mm(g.x_mm(i), g.y_mm(j)));
      ASSERT_NEAR(map.height_mm(i, j), expected, 1e-9) << i << "," << j;
      lowered += expected < 5.0 ? 1 : 0;
    }
  }
  EXPECT_GT(lowered, 10000);
}

TEST(ZMapCutterTest, FlatCutterLeavesAFlatBottomedSlot) {
  ZMap map = flat_stock(20, 0.1, 1.0);
  const FlatCutter flat(2);
  ZMapCutter cutter(map, flat);
  cutter.begin({2, 10, -0.3});
  cutter.move(feed_to({18, 10, -0.3}, 500));
  cutter.end();
  const ZMapGrid& g = map.grid();
  for (int j = 0; j < g.cells_y; ++j) {
    for (int i = 0; i < g.cells_x; ++i) {
      const double dy = std::abs(g.y_mm(j) - 10);
      if (g.x_mm(i) > 2 && g.x_mm(i) < 18) {
        EXPECT_EQ(map.height_mm(i, j), dy <= 2 ? -0.3 : 1.0);
      }
    }
  }
}

}  // namespace
}  // namespace engine
