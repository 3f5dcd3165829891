#include "engine/plan/contour_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "common/error.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/plan/drop_cutter_probe.h"
#include "engine/plan/plan_pipeline.h"
#include "engine/verify/verify_run.h"
#include "plan_checks.h"

namespace {

using engine::MoveKind;

constexpr double kRadiusMm = 4, kScallopMm = 0.2;  // L (Eq. 3) = 2.5 mm: quick tests

engine::PlanRequest contour_request(double scallop_mm = kScallopMm) {
  engine::PlanRequest r;
  r.radius_mm = kRadiusMm;
  r.scallop_mm = scallop_mm;
  r.strategy = engine::PlanStrategy::contour;
  r.path.safe_z_mm = 60;
  return r;
}

engine::ErrorStats cut_on_a_zmap(const engine::TriMesh& design, const engine::ToolPath& path,
                                 double scallop_mm = kScallopMm) {
  return plan_test::cut_on_a_zmap(design, path, kRadiusMm, scallop_mm);
}

// Material left along the normal, exactly, on the dome's sphere (R 80 about (0, 0, -80)): at points of the
// sphere spaced `step_mm`, the distance to the nearest ball of the path (ball centres every 0.05 mm along
// every feed), less r. The Z-map's normal figure (vertical error x cos of the slope) overstates a cusp on
// flanks steeper than about 55 degrees, where the square dome's corners are. Points within 3.5 mm of the
// outline are left to the Z-map: the ball touching them stands on the rim's edge, not on their normal.
double worst_left_on_dome_mm(const engine::ToolPath& path, double step_mm) {
  constexpr double kSphereMm = 80, kHalfWidthMm = 52.49 - 3.5, kBinMm = 1;
  std::map<std::pair<long, long>, std::vector<engine::Vec3>> bins;
  auto bin_of = [](double v) { return static_cast<long>(std::floor(v / kBinMm)); };
  engine::Vec3 at = path.start_tip_mm();
  for (const auto& m : path.moves()) {
    if (m.kind == MoveKind::Feed) {
      const int n = std::max(1, static_cast<int>(engine::distance(at, m.end_tip_mm) / 0.05));
      for (int k = 0; k <= n; ++k) {
        const engine::Vec3 tip = at + (m.end_tip_mm - at) * (static_cast<double>(k) / n);
        const engine::Vec3 centre{tip.x, tip.y, tip.z + kRadiusMm};
        bins[{bin_of(centre.x), bin_of(centre.y)}].push_back(centre);
      }
    }
    at = m.end_tip_mm;
  }
  const engine::Vec3 sphere_centre{0, 0, -kSphereMm};
  double worst = 0;
  for (double x = -kHalfWidthMm; x <= kHalfWidthMm; x += step_mm)
    for (double y = -kHalfWidthMm; y <= kHalfWidthMm; y += step_mm) {
      const engine::Vec3 p{x, y, -kSphereMm + std::sqrt(kSphereMm * kSphereMm - x * x - y * y)};
      // The ball touching p has its centre on the normal, r out: search around there.
      const engine::Vec3 q = sphere_centre + (p - sphere_centre) * ((kSphereMm + kRadiusMm) / kSphereMm);
      double nearest = INFINITY;
      for (long bx = bin_of(q.x) - 1; bx <= bin_of(q.x) + 1; ++bx)
        for (long by = bin_of(q.y) - 1; by <= bin_of(q.y) + 1; ++by) {
          const auto it = bins.find({bx, by});
          if (it == bins.end()) continue;
          for (const auto& c : it->second) nearest = std::min(nearest, engine::distance(c, p));
        }
      worst = std::max(worst, nearest - kRadiusMm);
    }
  return worst;
}

using plan_test::feed_over_area_per_interval;

// The square dome at the benchmark's h = 0.05 mm (L = 1.26 mm, about 40 levels): its levels turn a corner on
// each diagonal, where the next level lies sqrt 2 spacings away, and the spurs fill those gaps. Without them
// the corners leave 0.113 mm (measured; 0.045 with them), so this test fails when the coverage step does.
TEST(ContourPlanner, DomeIsCutWithinTheScallopOnAPathWithin1Point3AreaOverInterval) {
  constexpr double kFineScallopMm = 0.05;
  const auto design = engine::make_named_surface("dome", 100);
  const auto r = engine::run_plan_pipeline(design, contour_request(kFineScallopMm));
  const engine::PlanSummary& s = r.summary;
  EXPECT_EQ(s.strategy, "contour");
  EXPECT_GT(s.levels, 10u);
  EXPECT_GT(s.coverage_spurs, 4u);  // at least one per corner of the square
  EXPECT_EQ(s.coverage_left, 0u);
  EXPECT_EQ(s.retracts, 0u);  // every level is entered by one feed step from the last
  EXPECT_LE(s.max_step_over_interval, 1.0 + 1e-9);
  EXPECT_LE(feed_over_area_per_interval(s), 1.3);
  // Within h up to the facets' sag (1 mm facets on R 80: 0.003 mm).
  EXPECT_LE(worst_left_on_dome_mm(r.path, 0.1), kFineScallopMm + 0.003);
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path, kFineScallopMm);
  EXPECT_LE(cut.max_overcut_mm, 0.002 + 1e-4);
  EXPECT_EQ(cut.rapid_cut_cells, 0u);
}

// A boss of curvature radius 4.5 mm at its top, on 0.5 mm cells: between the vertices its flat facets lie up
// to 0.014 mm (a quarter of h) below the curved surface the interval is judged by, so a coverage measured in
// contact distance against L left 0.054 mm (exactly) over their middles. The coverage measures the material
// each swept ball leaves at points of the facets themselves.
TEST(ContourPlanner, ACoarseMeshOfATightBossIsCutWithinTheScallopOverItsFacets) {
  constexpr double kFineScallopMm = 0.05;
  engine::GridSpec spec;
  spec.x_min_mm = spec.y_min_mm = -15;
  spec.x_max_mm = spec.y_max_mm = 15;
  spec.cells_x = spec.cells_y = 60;
  const auto design = engine::make_height_field_mesh(
      [](double x, double y) { return 18 * std::exp(-(x * x + y * y) / (2 * 9.0 * 9.0)); }, spec);
  const auto r = engine::run_plan_pipeline(design, contour_request(kFineScallopMm));
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path, kFineScallopMm);
  EXPECT_LE(cut.max_undercut_normal_mm, kFineScallopMm);
  EXPECT_LE(cut.max_overcut_mm, 0.002 + 1e-4);
  EXPECT_EQ(cut.rapid_cut_cells, 0u);
}

TEST(ContourPlanner, SaddleTwoAreasAndHoledSurfacesAreCutWithinTheScallop) {
  for (const char* name : {"saddle", "two-areas", "holed"}) {
    const auto design = engine::make_named_surface(name, 80);
    const auto r = engine::run_plan_pipeline(design, contour_request());
    EXPECT_LE(r.summary.max_step_over_interval, 1.0 + 1e-9) << name;
    EXPECT_EQ(r.summary.coverage_left, 0u) << name;
    const engine::ErrorStats cut = cut_on_a_zmap(design, r.path);
    EXPECT_LE(cut.max_undercut_normal_mm, kScallopMm * 1.03) << name;
    EXPECT_LE(cut.max_overcut_mm, 0.002 + 1e-4) << name;
    EXPECT_EQ(cut.rapid_cut_cells, 0u) << name;
    if (std::string(name) == "two-areas") {
      EXPECT_EQ(r.summary.areas, 2u);
    }
  }
}

// The levels are measured from the level before them, so their spacing holds across the whole part: the dome
// (half-width 52.5 mm) needs about its contact-space half-width / (spacing x L) levels, not more.
TEST(ContourPlanner, LevelsAreOneSpacingApartAcrossThePart) {
  const auto design = engine::make_named_surface("dome", 100);
  auto req = contour_request();
  const auto standard = engine::run_plan_pipeline(design, req);
  req.contour.level_spacing = 0.6;
  const auto close = engine::run_plan_pipeline(design, req);
  const double ratio = static_cast<double>(close.summary.levels) / static_cast<double>(standard.summary.levels);
  EXPECT_NEAR(ratio, engine::ContourOptions{}.level_spacing / 0.6, 0.15);
  EXPECT_GT(close.summary.feed_length_mm, 1.3 * standard.summary.feed_length_mm);
}

TEST(ContourPlanner, PaperModeAndSpacingsOutOfRangeAreInputErrors) {
  const auto design = engine::make_named_surface("dome", 20);
  auto paper = contour_request();
  paper.mode = engine::RefineMode::paper;
  EXPECT_THROW(engine::run_plan_pipeline(design, paper), common::InputError);
  for (const double spacing : {0.0, -1.0, 1.2}) {
    auto bad = contour_request();
    bad.contour.level_spacing = spacing;
    EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError) << spacing;
  }
  auto bad = contour_request();
  bad.contour.coverage_ratio = 1.5;
  EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError);
  EXPECT_EQ(engine::parse_plan_strategy("contour"), engine::PlanStrategy::contour);
  EXPECT_THROW(engine::parse_plan_strategy("contours"), common::InputError);
}

}  // namespace

namespace {

// A flat strip 3.43 intervals (L = 1.261 mm) either side of its middle line: three levels 0.92 L apart from
// each long side leave 0.67 L to the middle, beyond the coverage limit (0.475 L) and short of a fourth level.
// The strip left gets one ridge loop at half that distance, not spurs along its length. The mesh is kept as
// fine as it is (0.1 mm), so its vertices see the ridge's height: a coarse mesh's vertices see less of it
// and leave the strip to the spurs (a known limit).
TEST(ContourPlanner, AStripNarrowerThanALevelGetsARidgeLoopNotSpursAlongIt) {
  constexpr double kFineScallopMm = 0.05, kIntervalMm = 1.2610;
  engine::GridSpec spec;
  spec.x_min_mm = -15, spec.x_max_mm = 15;
  spec.y_min_mm = -3.43 * kIntervalMm, spec.y_max_mm = 3.43 * kIntervalMm;
  spec.cells_x = 300, spec.cells_y = 86;
  const auto design = engine::make_height_field_mesh([](double, double) { return 0.0; }, spec);
  auto req = contour_request(kFineScallopMm);
  req.coarsen = false;
  const auto r = engine::run_plan_pipeline(design, req);
  EXPECT_EQ(r.summary.levels, 5u) << "outline, three levels, the ridge loop";
  EXPECT_LT(r.summary.coverage_spurs, 20u) << "only at the corners";
  const engine::ErrorStats cut = cut_on_a_zmap(design, r.path, kFineScallopMm);
  EXPECT_LE(cut.max_undercut_normal_mm, kFineScallopMm * 1.03);
  EXPECT_LE(cut.max_overcut_mm, 0.002 + 1e-4);
}

}  // namespace
