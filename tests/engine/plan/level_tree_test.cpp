#include "engine/plan/level_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

engine::ContourRow circle_row(std::uint32_t level, double cx, double cy, double radius_mm) {
  engine::ContourRow row;
  row.level = level;
  for (int i = 0; i < 60; ++i) {
    const double a = 2 * std::numbers::pi * i / 60;
    const engine::Vec3 p{cx + radius_mm * std::cos(a), cy + radius_mm * std::sin(a), 0};
    row.points.push_back({p, p, 1.0, 0});
  }
  return row;
}

// An outline, one level inside it, then the field splits round two bosses: two chains more, one per branch.
TEST(LevelTree, AFieldThatSplitsEndsTheChainAndStartsOneChainPerBranch) {
  const std::vector<engine::ContourRow> rows = {circle_row(0, 0, 0, 10), circle_row(1, 0, 0, 9),
                                                circle_row(2, -4, 0, 4), circle_row(2, 4, 0, 4),
                                                circle_row(3, 4, 0, 3)};
  const engine::LevelTree tree = engine::level_tree(rows, 1.0);
  EXPECT_EQ(tree.parent[0], -1);
  EXPECT_EQ(tree.parent[1], 0);
  EXPECT_EQ(tree.parent[2], 1);
  EXPECT_EQ(tree.parent[3], 1);
  EXPECT_EQ(tree.parent[4], 3);
  const auto chains = engine::level_chains(tree);
  ASSERT_EQ(chains.size(), 3u);
  EXPECT_EQ(chains[0], (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(chains[1], (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(chains[2], (std::vector<std::uint32_t>{3, 4}));
}

TEST(LevelTree, TwoOutlinesAreTwoRoots) {
  const std::vector<engine::ContourRow> rows = {circle_row(0, -20, 0, 5), circle_row(0, 20, 0, 5),
                                                circle_row(1, 20, 0, 4)};
  const engine::LevelTree tree = engine::level_tree(rows, 1.0);
  EXPECT_EQ(tree.parent[2], 1);
  EXPECT_EQ(engine::level_chains(tree).size(), 2u);
}

}  // namespace
