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

TEST(ErrorStatsTest, UnderCutAlongTheNormalIsTheVerticalErrorTimesTheCosineOfTheSlope) {
  // 10 x 10 cells, all 0.08 mm above the design: on a 60 degree flank (cos 0.5) except one column without a
  // normal (a vertical triangle's cell keeps its vertical error) at 0.03 mm, and one cell gouged 0.01 mm.
  const ZMapGrid grid = ZMapGrid::covering(0, 10, 0, 10, 1);
  const std::vector<double> design(grid.cell_count(), 0.0);
  std::vector<float> normal_z(grid.cell_count(), 0.5f);
  ZMap machined(grid, 1.0);
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) machined.lower(grid.index(i, j), i == 0 ? 0.03 : 0.08, false);
    normal_z[grid.index(0, j)] = std::numeric_limits<float>::quiet_NaN();
  }
  machined.lower(grid.index(5, 5), -0.01, false);
  const std::vector<double> error = error_field(machined, design);

  const ErrorStats along = error_stats(machined, error, 0.05, 0.002, &normal_z);
  EXPECT_NEAR(along.max_undercut_mm, 0.08, 1e-12);        // the vertical figures are unchanged
  EXPECT_NEAR(along.within_allowance_pct, 10.0, 1e-9);    // only the column at 0.03
  EXPECT_NEAR(along.max_undercut_normal_mm, 0.04, 1e-6);  // 0.08 x 0.5
  EXPECT_NEAR(along.p99_undercut_normal_mm, 0.04, 1e-6);
  EXPECT_NEAR(along.within_allowance_normal_pct, 99.0, 1e-9);  // all but the gouged cell
  EXPECT_NEAR(along.max_overcut_mm, 0.01, 1e-12);              // a gouge is judged along Z either way

  const ErrorStats vertical = error_stats(machined, error, 0.05, 0.002);
  EXPECT_NEAR(vertical.max_undercut_normal_mm, 0.08, 1e-12);  // no normals: the vertical figures
  EXPECT_NEAR(vertical.within_allowance_normal_pct, vertical.within_allowance_pct, 1e-12);
}

TEST(ErrorStatsTest, NamesTheCentresOfTheWorstUnderCutAndOverCutCells) {
  // 8 x 6 cells of 0.5 mm from (-2, 1): all 0.01 above the design; cell (5, 2) 0.03 above it on a flank of
  // cos 0.5 (0.015 along the normal) and cell (3, 4) 0.02 above it flat: the normal measure picks (3, 4).
  // Cell (1, 3) gouged 0.004, cell (6, 0) 0.003.
  const ZMapGrid grid = ZMapGrid::covering(-2, 2, 1, 4, 0.5);
  ASSERT_EQ(grid.cells_x, 8);
  const std::vector<double> design(grid.cell_count(), 0.0);
  std::vector<float> normal_z(grid.cell_count(), 1.0f);
  normal_z[grid.index(5, 2)] = 0.5f;
  ZMap field(grid, 1.0);
  for (int j = 0; j < grid.cells_y; ++j) {
    for (int i = 0; i < grid.cells_x; ++i) {
      const double z = i == 5 && j == 2   ? 0.03
                       : i == 3 && j == 4 ? 0.02
                       : i == 1 && j == 3 ? -0.004
                       : i == 6 && j == 0 ? -0.003
                                          : 0.01;
      field.lower(grid.index(i, j), z, false);
    }
  }
  const ErrorStats s = error_stats(field, error_field(field, design), 0.05, 0.002, &normal_z);
  EXPECT_NEAR(s.max_undercut_normal_mm, 0.02, 1e-12);
  EXPECT_NEAR(s.max_undercut_normal_x_mm, -2 + 3.5 * 0.5, 1e-12);
  EXPECT_NEAR(s.max_undercut_normal_y_mm, 1 + 4.5 * 0.5, 1e-12);
  EXPECT_NEAR(s.max_overcut_mm, 0.004, 1e-12);
  EXPECT_NEAR(s.max_overcut_x_mm, -2 + 1.5 * 0.5, 1e-12);
  EXPECT_NEAR(s.max_overcut_y_mm, 1 + 3.5 * 0.5, 1e-12);

  ZMap clean(grid, 1.0);  // exactly on the design: no worst cell to name
  for (std::size_t k = 0; k < grid.cell_count(); ++k) clean.lower(k, 0.0, false);
  const ErrorStats none = error_stats(clean, error_field(clean, design), 0.05, 0.002, &normal_z);
  EXPECT_TRUE(std::isnan(none.max_undercut_normal_x_mm));
  EXPECT_TRUE(std::isnan(none.max_overcut_y_mm));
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
