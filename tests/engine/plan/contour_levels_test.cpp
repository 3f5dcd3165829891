#include "engine/plan/contour_levels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "engine/geometry/drop_cutter.h"
#include "engine/geometry/path_interval.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/offset/refine_offset.h"
#include "engine/plan/contour_planner.h"
#include "engine/plan/drop_cutter_probe.h"

namespace {

// The levels are the distance field from the outline measured on the part (contact distance, level by level
// as cut). On a plane each level point must lie level x spacing x L from the outline (the distance to the
// square's nearest side) at every level: an error that grew level by level would fail by level 20. On a
// cylinder (arc length across its axis, straight length along it) no level may stand farther than that. Both
// away from the centre, where the fronts meet and ridge loops lie.
constexpr double kRadiusMm = 4, kScallopMm = 0.05, kHalfSideMm = 30;

struct LevelCheck {
  double worst_error_over_spacing = 0;  // |distance - level x spacing| / spacing, worst point
  double farthest_over_spacing = 0;     // (distance - level x spacing) / spacing, most positive (a gap)
  double closest_per_level = 0;         // (distance - level x spacing) / (level x spacing), most negative
  std::size_t points = 0;
  std::uint32_t levels = 0;
};

// Plans the levels of `design` and compares every point of levels 0..levels-4 with `geodesic` (mm from the
// outline at a contact point) against level x spacing x interval_mm.
LevelCheck check_levels(const engine::TriMesh& design, double interval_mm,
                        const std::function<double(const engine::Vec3&)>& geodesic,
                        const engine::PathThinning* thinning = nullptr) {
  const engine::DropCutter drop_cutter(design, kRadiusMm);
  engine::RefineOptions options;
  options.radius_mm = kRadiusMm;
  options.scallop_mm = kScallopMm;
  const engine::RefinedOffset refined = engine::refine_offset_mesh(design, options, &drop_cutter);
  const engine::DropCutterProbe probe(drop_cutter);
  const engine::ContourOptions contour;
  std::size_t areas = 0;
  const auto rows = engine::level_rows(refined, contour.level_spacing, contour.coverage_ratio * 0.5, probe,
                                       1.1 * interval_mm, &areas, thinning);
  EXPECT_EQ(areas, 1u);
  LevelCheck check;
  for (const auto& row : rows) check.levels = std::max(check.levels, row.level + 1);
  const double spacing_mm = contour.level_spacing * interval_mm;
  for (const auto& row : rows) {
    if (row.level + 4 > check.levels) continue;  // the centre: fronts meet, ridge loops
    for (const auto& p : row.points) {
      const double signed_mm = geodesic(p.contact) - row.level * spacing_mm;
      check.worst_error_over_spacing = std::max(check.worst_error_over_spacing, std::abs(signed_mm) / spacing_mm);
      check.farthest_over_spacing = std::max(check.farthest_over_spacing, signed_mm / spacing_mm);
      if (row.level > 0)
        check.closest_per_level = std::min(check.closest_per_level, signed_mm / (row.level * spacing_mm));
      ++check.points;
    }
  }
  return check;
}

engine::GridSpec square(int cells) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -kHalfSideMm;
  grid.x_max_mm = grid.y_max_mm = kHalfSideMm;
  grid.cells_x = grid.cells_y = cells;
  return grid;
}

TEST(ContourLevels, OnAPlaneEveryLevelIsItsSpacingsFromTheOutline) {
  const auto design = engine::make_height_field_mesh([](double, double) { return 0.0; }, square(30));
  const double interval = engine::path_interval_mm(kRadiusMm, kScallopMm, INFINITY, engine::IntervalModel::exact_eq2);
  const LevelCheck check = check_levels(design, interval, [](const engine::Vec3& c) {
    return std::min(kHalfSideMm - std::abs(c.x), kHalfSideMm - std::abs(c.y));
  });
  EXPECT_GT(check.levels, 20u);
  EXPECT_GT(check.points, 1000u);
  EXPECT_LT(check.worst_error_over_spacing, 0.03) << check.worst_error_over_spacing;  // 0.011 measured
}

// Across a cylinder's axis linear interpolation of the field along an offset edge places a level point up to
// 8 % of a spacing short of it, never beyond it, and the level after is measured from there: each level comes
// up to 2 % closer than the spacing. That is on the safe side (rows closer, scallops lower) and bounded; a
// level farther than the spacing (a gap) fails here.
TEST(ContourLevels, OnACylinderNoLevelStandsFartherThanItsSpacingsAndNoneComesCloserThan4PercentALevel) {
  constexpr double kCylinderMm = 40;  // axis along Y, 10 mm below the top
  const auto design = engine::make_height_field_mesh(
      [](double x, double) { return std::sqrt(kCylinderMm * kCylinderMm - x * x) - kCylinderMm; }, square(60));
  // The interval across the axis (k_max = 1 / 40) holds everywhere: principal curvature, Eq. 2.
  const double interval =
      engine::path_interval_mm(kRadiusMm, kScallopMm, kCylinderMm, engine::IntervalModel::exact_eq2);
  const double rim_angle = std::asin(kHalfSideMm / kCylinderMm);
  const auto geodesic = [&](const engine::Vec3& c) {
    const double across = kCylinderMm * (rim_angle - std::asin(std::min(1.0, std::abs(c.x) / kCylinderMm)));
    return std::min(across, kHalfSideMm - std::abs(c.y));
  };
  // As the spiral plans them (thinned: 1 % of an interval sideways) and bare.
  const engine::PathThinning thinning{0.001, 0.01 * interval, 0.5};
  for (const engine::PathThinning* thin : {static_cast<const engine::PathThinning*>(nullptr), &thinning}) {
    SCOPED_TRACE(thin ? "thinned" : "bare");
    const LevelCheck check = check_levels(design, interval, geodesic, thin);
    EXPECT_GT(check.levels, 20u);
    EXPECT_GT(check.points, 1000u);
    EXPECT_LT(check.farthest_over_spacing, 0.03) << check.farthest_over_spacing;
    EXPECT_GT(check.closest_per_level, -0.04) << check.closest_per_level;  // -0.031 measured
  }
}

}  // namespace

// A flat strip 3.72 intervals either side of its middle line: three levels 0.92 L apart leave 0.96 L to the
// middle, just beyond a fourth level. That level would be a sliver 0.04 L either side of the flat ridge, where
// the field varies by less than its own error (on the two-areas rectangles such slivers broke into dozens of
// loops); the strip's last loop stands at 0.96 - 0.475 L from the third level instead: off the ridge by the
// coverage limit, one loop.
TEST(ContourLevels, ALastLevelThatWouldBeASliverAlongARidgeStandsTheCoverageLimitOffIt) {
  const double interval = engine::path_interval_mm(kRadiusMm, kScallopMm, INFINITY, engine::IntervalModel::exact_eq2);
  const double half_width_mm = 3.72 * interval, half_length_mm = 15;
  engine::GridSpec spec;
  spec.x_min_mm = -half_length_mm, spec.x_max_mm = half_length_mm;
  spec.y_min_mm = -half_width_mm, spec.y_max_mm = half_width_mm;
  spec.cells_x = 300, spec.cells_y = 94;
  const auto design = engine::make_height_field_mesh([](double, double) { return 0.0; }, spec);
  const engine::DropCutter drop_cutter(design, kRadiusMm);
  engine::RefineOptions options;
  options.radius_mm = kRadiusMm;
  options.scallop_mm = kScallopMm;
  options.coarsen = false;  // the vertices see the ridge's height (as in the planner's ridge-loop test)
  const engine::RefinedOffset refined = engine::refine_offset_mesh(design, options, &drop_cutter);
  const engine::DropCutterProbe probe(drop_cutter);
  const engine::ContourOptions contour;
  const double limit = contour.coverage_ratio * 0.5;
  std::size_t areas = 0;
  const auto rows = engine::level_rows(refined, contour.level_spacing, limit, probe, 1.1 * interval, &areas);
  std::uint32_t levels = 0;
  for (const auto& row : rows) levels = std::max(levels, row.level + 1);
  ASSERT_EQ(levels, 5u) << "outline, three levels, the last loop";
  std::size_t last_loops = 0;
  double nearest_ridge = INFINITY, farthest_ridge = 0;  // |y| of the last loop, away from the strip's ends
  for (const auto& row : rows) {
    if (row.level != 4) continue;
    ++last_loops;
    for (const auto& p : row.points) {
      if (std::abs(p.contact.x) > half_length_mm - half_width_mm - 1) continue;
      nearest_ridge = std::min(nearest_ridge, std::abs(p.contact.y));
      farthest_ridge = std::max(farthest_ridge, std::abs(p.contact.y));
    }
  }
  EXPECT_EQ(last_loops, 1u);
  EXPECT_GT(nearest_ridge, 0.4 * interval) << "not a sliver along the ridge";
  EXPECT_LE(farthest_ridge, limit * interval * 1.02) << "the ridge within the coverage limit of it";
  EXPECT_LE(half_width_mm - farthest_ridge, 3 * contour.level_spacing * interval + contour.level_spacing * interval)
      << "within a spacing of the third level";
}
