#include "engine/plan/level_spiral_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/shop_parts.h"
#include "engine/plan/contour_rows.h"
#include "engine/plan/plan_pipeline.h"
#include "engine/verify/verify_run.h"
#include "plan_checks.h"

namespace {

constexpr double kRadiusMm = 4, kScallopMm = 0.2;  // L (Eq. 3) = 2.5 mm: quick tests
constexpr double kGougeToleranceMm = 0.002;

engine::PlanRequest spiral_request(double scallop_mm = kScallopMm) {
  engine::PlanRequest r;
  r.radius_mm = kRadiusMm;
  r.scallop_mm = scallop_mm;
  r.path.safe_z_mm = 60;
  return r;
}

engine::ErrorStats cut_on_a_zmap(const engine::TriMesh& design, const engine::ToolPath& path,
                                 double scallop_mm = kScallopMm) {
  return plan_test::cut_on_a_zmap(design, path, kRadiusMm, scallop_mm);
}

using plan_test::feed_over_area_per_interval;

TEST(LevelSpiral, IsTheDefaultStrategy) {
  EXPECT_EQ(engine::PlanRequest{}.strategy, engine::PlanStrategy::spiral);
  EXPECT_EQ(engine::parse_plan_strategy("spiral"), engine::PlanStrategy::spiral);
  EXPECT_EQ(engine::parse_plan_strategy("vertex-spiral"), engine::PlanStrategy::vertex_spiral);
  EXPECT_THROW(engine::parse_plan_strategy("spirals"), common::InputError);
}

// One area, one spiral: no retract at all, every point of the dome within h on the Z-map, the path within
// 1.3 x area / L at the benchmark's scallop.
TEST(LevelSpiral, TheDomeIsOneContinuousSpiralWithinTheScallop) {
  constexpr double kFineScallopMm = 0.05;
  const auto design = engine::make_named_surface("dome", 100);
  const auto r = engine::run_plan_pipeline(design, spiral_request(kFineScallopMm));
  const engine::PlanSummary& s = r.summary;
  EXPECT_EQ(s.strategy, "spiral");
  EXPECT_EQ(s.chains, 1u);
  EXPECT_EQ(s.retracts, 0u);
  EXPECT_EQ(s.coverage_left, 0u);
  EXPECT_GT(s.levels, 10u);
  EXPECT_LE(s.max_step_over_interval, 1.0 + 1e-9);
  EXPECT_LE(feed_over_area_per_interval(s), 1.3);
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path, kFineScallopMm);
  EXPECT_LE(cut.max_undercut_normal_mm, kFineScallopMm * 1.03);
  EXPECT_LE(cut.max_overcut_mm, kGougeToleranceMm + 1e-4);
  EXPECT_EQ(cut.rapid_cut_cells, 0u);
  EXPECT_GE(cut.coverage_pct, 99.9);
}

// A CAD export: fans of needle triangles 50 mm long round a drafted boss. The spiral does not follow them:
// one area, no retract, no gouge, and within h wherever the ball reaches: everywhere but the wall itself (80
// degrees steep, where the Z-map's figure along the normal does not hold) and the band at its foot a ball of
// radius 4 cannot enter (the concave corner: about r beyond the foot on the plate, up to r on the wall).
TEST(LevelSpiral, ACadExportOfNeedleFansIsOneSpiralWithinTheScallopWhereTheBallReaches) {
  const auto design = engine::make_cad_boss_mesh(64);
  const auto r = engine::run_plan_pipeline(design, spiral_request());
  EXPECT_EQ(r.summary.areas, 1u);
  EXPECT_EQ(r.summary.retracts, 0u);
  engine::VerifyRequest v;
  v.radius_mm = kRadiusMm;
  v.allowance_mm = kScallopMm;
  v.grid_mm = 0.1;
  const engine::VerifyResult verified =
      engine::verify_moves(design, v, [&r](engine::MoveSink& sink) { r.path.replay(sink); });
  EXPECT_LE(verified.stats.max_overcut_mm, kGougeToleranceMm + 1e-4);
  EXPECT_EQ(verified.stats.rapid_cut_cells, 0u);
  const engine::ZMapGrid& grid = verified.machined.grid();
  double worst_reached_mm = 0;
  std::size_t judged = 0;
  for (int j = 0; j < grid.cells_y; ++j)
    for (int i = 0; i < grid.cells_x; ++i) {
      const double from_axis = std::hypot(grid.x_mm(i), grid.y_mm(j));
      const double error = verified.error_mm[grid.index(i, j)];
      if ((from_axis > 16.5 && from_axis < 25) || !std::isfinite(error)) continue;
      worst_reached_mm = std::max(worst_reached_mm, error * verified.design_normal_z[grid.index(i, j)]);
      ++judged;
    }
  EXPECT_GT(judged, grid.cell_count() / 2);
  EXPECT_LE(worst_reached_mm, kScallopMm * 1.03);
}

// A flat plate: the first revolution stands less than half an interval inside the outline for about half of
// its way round, and cuts the rim there itself. The outline is fed along only for the rest, and the rim is
// within the scallop all round.
TEST(LevelSpiral, TheOutlineIsCutOnlyWhereTheFirstRevolutionLeavesItsRim) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -20;
  grid.x_max_mm = grid.y_max_mm = 20;
  grid.cells_x = grid.cells_y = 40;
  const auto design = engine::make_height_field_mesh([](double, double) { return 0.0; }, grid);
  const auto r = engine::run_plan_pipeline(design, spiral_request());
  ASSERT_EQ(r.summary.retracts, 0u);
  // Feed along the rim: both ends of the move on the plate's edge (tip coordinates; the plate's top is z = 0).
  const auto on_rim = [](const engine::Vec3& p) {
    return std::max(std::abs(p.x), std::abs(p.y)) > 20 - 1e-3 && std::abs(p.z) < 1e-3;
  };
  double along_rim_mm = 0;
  const auto& moves = r.path.moves();
  for (std::size_t i = 1; i < moves.size(); ++i)
    if (moves[i].kind == engine::MoveKind::Feed && on_rim(moves[i - 1].end_tip_mm) && on_rim(moves[i].end_tip_mm))
      along_rim_mm += engine::distance(moves[i - 1].end_tip_mm, moves[i].end_tip_mm);
  constexpr double kPerimeterMm = 160;
  EXPECT_GT(along_rim_mm, 0.3 * kPerimeterMm) << "the rim the revolution leaves is cut along the outline";
  EXPECT_LT(along_rim_mm, 0.75 * kPerimeterMm) << "the rim the revolution cuts is not fed along again";
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path);
  EXPECT_LE(cut.max_undercut_normal_mm, kScallopMm * 1.03);
  EXPECT_GE(cut.coverage_pct, 99.9);
}

// The dome's outline is a square: the first revolution takes a corner it passes across, a spacing off, and
// leaves it to a spur. Each corner of the design keeps at most the coverage's allowance (0.9 h) from the balls
// swept along the feed moves (a Z-map's cells lie half a cell inside a corner and miss it).
TEST(LevelSpiral, TheOutlineCornersTheFirstRevolutionPassesAreSpurred) {
  constexpr double kFineScallopMm = 0.05;
  const auto design = engine::make_named_surface("dome", 100);
  const auto r = engine::run_plan_pipeline(design, spiral_request(kFineScallopMm));
  double x_max = 0;
  for (const auto v : design.vertices()) x_max = std::max(x_max, static_cast<double>(design.point(v)[0]));
  const auto& moves = r.path.moves();
  std::size_t corners = 0;
  for (const auto v : design.vertices()) {
    const auto& p = design.point(v);
    if (std::abs(std::abs(p[0]) - x_max) > 1e-9 || std::abs(std::abs(p[1]) - x_max) > 1e-9) continue;
    ++corners;
    const engine::Vec3 corner{p[0], p[1], p[2]};
    double least_mm = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < moves.size(); ++i) {
      if (moves[i].kind != engine::MoveKind::Feed) continue;
      const engine::Vec3 up{0, 0, kRadiusMm};  // the ball's centre above its tip
      const engine::ContourPoint a{moves[i - 1].end_tip_mm + up, {}, 0, -1, false};
      const engine::ContourPoint b{moves[i].end_tip_mm + up, {}, 0, -1, false};
      least_mm = std::min(least_mm, engine::residue_mm(corner, a, b, kRadiusMm));
    }
    EXPECT_LE(least_mm, 0.9 * kFineScallopMm + 1e-3) << "corner " << corner.x << ", " << corner.y;
  }
  EXPECT_EQ(corners, 4u);
}

// The steep bowl's rim (walls up to 78 degrees, its outline a staircase of the grid): the first revolution
// leaves the rim's corners over the allowance, so the outline is cut there; the rim stays within the scallop.
TEST(LevelSpiral, ASteepRimTheFirstRevolutionLeavesIsCutAlongTheOutline) {
  const auto design = engine::make_named_surface("steep-bowl", 100);
  const auto r = engine::run_plan_pipeline(design, spiral_request());
  EXPECT_EQ(r.summary.retracts, 0u);
  EXPECT_EQ(r.summary.coverage_left, 0u);
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path);
  EXPECT_LE(cut.max_undercut_normal_mm, kScallopMm * 1.03);
  EXPECT_GE(cut.coverage_pct, 99.99);
}

// A groove 3 mm wide and 2 mm deep, narrower than the ball: the CL surface bridges it. The part plans (the
// contour strategy refuses it), with no gouge, and what the ball cannot reach is reported, not spurred.
TEST(LevelSpiral, AHollowNarrowerThanTheBallIsBridgedNotRefused) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -10;
  grid.x_max_mm = grid.y_max_mm = 10;
  grid.cells_x = grid.cells_y = 40;
  const auto design =
      engine::make_height_field_mesh([](double x, double) { return -2 * std::max(0.0, 1 - std::abs(x) / 1.5); }, grid);
  auto contour = spiral_request();
  contour.strategy = engine::PlanStrategy::contour;
  EXPECT_THROW(engine::run_plan_pipeline(design, contour), common::InputError);
  const auto r = engine::run_plan_pipeline(design, spiral_request());
  EXPECT_EQ(r.summary.retracts, 0u) << "the chains along the groove's sides are joined over the bridge";
  EXPECT_GT(r.summary.coverage_left, 0u) << "the groove's floor is out of the ball's reach";
  EXPECT_LT(r.summary.coverage_spurs, 20u) << "no spurs into the groove";
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path);
  EXPECT_LE(cut.max_overcut_mm, kGougeToleranceMm + 1e-4);
  EXPECT_EQ(cut.rapid_cut_cells, 0u);
}

// Two separate areas: one spiral each, one retract between them. A hole: the outer and the inner fronts are
// two chains of one area, joined over the surface.
TEST(LevelSpiral, TwoAreasRetractOnceAndAHoleNotAtAll) {
  for (const char* name : {"two-areas", "holed", "dumbbell"}) {
    const auto design = engine::make_named_surface(name, 80);
    const auto r = engine::run_plan_pipeline(design, spiral_request());
    EXPECT_LE(r.summary.retracts + 1, r.summary.areas) << name;
    EXPECT_EQ(r.summary.coverage_left, 0u) << name;
    EXPECT_LE(r.summary.max_step_over_interval, 1.0 + 1e-9) << name;
    const engine::ErrorStats cut = cut_on_a_zmap(design, r.path);
    EXPECT_LE(cut.max_undercut_normal_mm, kScallopMm * 1.03) << name;
    EXPECT_LE(cut.max_overcut_mm, kGougeToleranceMm + 1e-4) << name;
    EXPECT_EQ(cut.rapid_cut_cells, 0u) << name;
    if (std::string(name) == "two-areas") {
      EXPECT_EQ(r.summary.areas, 2u);
    } else if (std::string(name) == "holed") {
      EXPECT_GE(r.summary.surface_links, 1u);
    } else {
      EXPECT_GE(r.summary.chains, 3u) << "the levels split round the islands";
    }
  }
}

}  // namespace
