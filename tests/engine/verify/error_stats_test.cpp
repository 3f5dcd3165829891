#include "engine/verify/error_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"

namespace engine {
namespace {

TEST(ErrorStatsTest, CountsVerdictsPercentilesAndCoverageOfAHandMadeField) {
  // 10 x 10 cells; design at 0 except row 9 (off the part). Machined: 70 cells at +0.01 (within 0.05), 9 at
  // +0.2 (under-cut), one at -0.1 (gouge by a rapid); the 10 of row 8 never reached (stock top 1).
  const ZMapGrid grid = ZMapGrid::covering(0, 10, 0, 10, 1);
  std::vector<double> design(grid.cell_count(), 0.0);
  for (int i = 0; i < 10; ++i) design[grid.index(i, 9)] = std::numeric_limits<double>::quiet_NaN();
  ZMap fresh(grid, 1.0);
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 10; ++i) fresh.lower(grid.index(i, j), j == 7 && i < 9 ? 0.2 : 0.01, false);
  }
  fresh.lower(grid.index(9, 7), -0.1, true);
  const std::vector<double> error = error_field(fresh, design);
  const ErrorStats s = error_stats(fresh, error, 0.05, 0.002);
  EXPECT_EQ(s.part_cells, 90u);
  EXPECT_EQ(s.reached_cells, 80u);
  EXPECT_EQ(s.rapid_cut_cells, 1u);
  EXPECT_NEAR(s.max_undercut_mm, 1.0, 1e-12);  // the unreached row stands at the stock top
  EXPECT_NEAR(s.max_overcut_mm, 0.1, 1e-12);
  EXPECT_NEAR(s.within_allowance_pct, 100.0 * 70 / 90, 1e-9);
  EXPECT_NEAR(s.undercut_pct, 100.0 * 19 / 90, 1e-9);
  EXPECT_NEAR(s.gouge_pct, 100.0 * 1 / 90, 1e-9);
  EXPECT_NEAR(s.coverage_pct, 100.0 * 80 / 90, 1e-9);
  EXPECT_NEAR(s.mean_undercut_mm, (70 * 0.01 + 9 * 0.2 + 10 * 1.0) / 90, 1e-12);
  EXPECT_NEAR(s.p99_undercut_mm, 1.0, 1e-12);  // 10 of 90 cells at 1.0: above the 99th percentile's rank
  EXPECT_TRUE(std::isnan(error[grid.index(0, 9)]));
}

TEST(ErrorStatsTest, ClassifiesAtTheBoundaries) {
  EXPECT_EQ(classify_error(0.05, 0.05, 0.002), CellVerdict::Within);
  EXPECT_EQ(classify_error(0.0501, 0.05, 0.002), CellVerdict::Undercut);
  EXPECT_EQ(classify_error(-0.002, 0.05, 0.002), CellVerdict::Within);
  EXPECT_EQ(classify_error(-0.0021, 0.05, 0.002), CellVerdict::Gouge);
  EXPECT_EQ(classify_error(std::numeric_limits<double>::quiet_NaN(), 0.05, 0.002), CellVerdict::Outside);
}

TEST(ErrorStatsTest, AGridOffThePartIsAnInputError) {
  const ZMapGrid grid = ZMapGrid::covering(0, 2, 0, 2, 1);
  const ZMap map(grid, 1.0);
  const std::vector<double> design(grid.cell_count(), std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(error_stats(map, error_field(map, design), 0.05, 0.002), common::InputError);
}

TEST(ZMapGridTest, RejectsBadCellSizesAndHugeGrids) {
  EXPECT_THROW(ZMapGrid::covering(0, 1, 0, 1, 0), common::InputError);
  EXPECT_THROW(ZMapGrid::covering(0, 1, 0, 1, -0.1), common::InputError);
  EXPECT_THROW(ZMapGrid::covering(0, 1000, 0, 1000, 0.001), common::InputError);
  const ZMapGrid g = ZMapGrid::covering(-5, 5, 0, 2, 0.3);
  EXPECT_EQ(g.cells_x, 34);
  EXPECT_EQ(g.cells_y, 7);
}

}  // namespace
}  // namespace engine
