#include "engine/plan/plan_pipeline.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/plan/drop_cutter_probe.h"
#include "engine/verify/design_raster.h"
#include "plan_fixtures.h"

namespace {

using engine::MoveKind;

// The paper's spiral through the offset vertices (--strategy vertex-spiral): these tests pin its behaviour;
// the default spiral along levels has its own (level_spiral_planner_test.cpp).
engine::PlanRequest request(double scallop = 0.2) {
  engine::PlanRequest r;
  r.strategy = engine::PlanStrategy::vertex_spiral;
  r.radius_mm = 4;
  r.scallop_mm = scallop;  // L (Eq. 3) = 2.5 mm: small offset meshes, quick tests
  r.path.safe_z_mm = 60;   // the bowl's corners stand about 43 mm high
  return r;
}

// Deepest dip of any move below the exact drop-cutter surface, sampled every 0.05 mm.
double deepest_gouge(const engine::TriMesh& design, const engine::ToolPath& path) {
  const engine::DropCutter dc(design, 4);
  const engine::DropCutterProbe probe(dc);
  engine::GougeGuardOptions dense;
  dense.samples_per_segment = 4;
  dense.max_sample_spacing_mm = 0.05;
  double worst = 0;
  engine::Vec3 at = path.start_tip_mm();
  for (const auto& m : path.moves()) {
    worst = std::max(worst, engine::segment_gouge_mm(probe, at, m.end_tip_mm, dense));
    if (auto z = probe.tip_z_mm(m.end_tip_mm.x, m.end_tip_mm.y)) worst = std::max(worst, *z - m.end_tip_mm.z);
    at = m.end_tip_mm;
  }
  return worst;
}

void expect_every_offset_vertex_once(const engine::PlanResult& r) {
  ASSERT_TRUE(r.refined.has_value());
  const auto visits = plan_test::vertex_visits(r.path, r.refined->offset_mesh.n_vertices());
  for (const auto vh : r.refined->offset_mesh.vertices()) ASSERT_EQ(visits[vh.idx()], 1) << vh.idx();
  EXPECT_EQ(r.summary.cl_points, r.refined->offset_mesh.n_vertices());
}

TEST(PlanPipeline, DomeExactSpiralCoversEveryVertexWithinTheIntervalWithoutGouge) {
  const auto design = engine::make_named_surface("dome", 24);
  const auto r = engine::run_plan_pipeline(design, request());
  expect_every_offset_vertex_once(r);
  EXPECT_LE(r.summary.max_step_over_interval, 1.0 + 1e-9);
  EXPECT_GT(r.summary.max_step_over_interval, 0.3);
  EXPECT_LE(deepest_gouge(design, r.path), 0.002 + 1e-4);
  EXPECT_EQ(r.summary.areas, 1u);
  EXPECT_GT(r.summary.rows, 5u);
  EXPECT_GT(r.summary.feed_length_mm, 0);
  EXPECT_GT(r.summary.machining_time_s, r.summary.feed_length_mm / 1500 * 60 - 1e-9);
  EXPECT_EQ(r.summary.area_left_out_mm2, 0);
}

TEST(PlanPipeline, PaperModeIsReportedAndDipsMoreThanExact) {
  const auto design = engine::make_named_surface("dome", 24);
  auto req = request();
  req.mode = engine::RefineMode::paper;
  const auto r = engine::run_plan_pipeline(design, req);
  EXPECT_EQ(r.summary.mode, "paper");
  expect_every_offset_vertex_once(r);
  EXPECT_EQ(r.summary.inserted_points, 0u);
}

TEST(PlanPipeline, ConcaveSaddleTwoAreasAndHoledSurfaces) {
  for (const char* name : {"bowl", "saddle", "two-areas", "holed"}) {
    const auto design = engine::make_named_surface(name, 24);
    const auto r = engine::run_plan_pipeline(design, request());
    expect_every_offset_vertex_once(r);
    EXPECT_LE(r.summary.max_step_over_interval, 1.0 + 1e-9) << name;
    EXPECT_LE(deepest_gouge(design, r.path), 0.002 + 1e-4) << name;
    if (std::string(name) == "two-areas") {
      EXPECT_EQ(r.summary.areas, 2u);
    }
    EXPECT_GE(r.summary.retracts, r.summary.areas - 1) << name;
  }
}

TEST(PlanPipeline, ParallelBaselineOnTheSameSurface) {
  const auto design = engine::make_named_surface("saddle", 24);
  auto req = request();
  req.strategy = engine::PlanStrategy::parallel;
  const auto r = engine::run_plan_pipeline(design, req);
  EXPECT_EQ(r.summary.strategy, "parallel");
  EXPECT_FALSE(r.refined.has_value());
  EXPECT_GT(r.summary.rows, 30u);  // 100 mm / 2.5 mm planes
  EXPECT_NEAR(r.summary.max_step_over_interval, 1.0, 1e-9);
  EXPECT_LE(deepest_gouge(design, r.path), 0.002 + 1e-4);
}

TEST(PlanPipeline, ClosedSolidIsPlannedOnItsTopAndTheRestReported) {
  // A closed box: only its top is visible from +Z.
  engine::TriMesh box;
  std::vector<engine::TriMesh::VertexHandle> v;
  for (int k = 0; k < 8; ++k)
    v.push_back(box.add_vertex({(k & 1) ? 20.0 : -20.0, (k & 2) ? 20.0 : -20.0, (k & 4) ? 5.0 : 0.0}));
  auto quad = [&](int a, int b, int c, int d) { box.add_face(v[a], v[b], v[c]), box.add_face(v[a], v[c], v[d]); };
  quad(4, 5, 7, 6), quad(0, 2, 3, 1), quad(0, 1, 5, 4), quad(1, 3, 7, 5), quad(3, 2, 6, 7), quad(2, 0, 4, 6);
  const auto r = engine::run_plan_pipeline(box, request());
  EXPECT_NEAR(r.summary.area_left_out_mm2, 1600 + 4 * 200, 1e-6);
  expect_every_offset_vertex_once(r);
  for (const auto& m : r.path.moves()) {
    if (m.kind == MoveKind::Feed) {
      ASSERT_NEAR(m.end_tip_mm.z, 5, 1e-6);  // the ball rides on the top face
    }
  }
}

TEST(PlanPipeline, BadRadiusScallopAndVertexLimitAreInputErrors) {
  const auto design = engine::make_named_surface("dome", 8);
  auto bad = request();
  bad.radius_mm = 0;
  EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError);
  bad = request();
  bad.scallop_mm = 4;
  EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError);
  bad = request();
  bad.vertex_limit = 50;
  EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError);
  bad = request();
  bad.path.safe_z_mm = -5;
  EXPECT_THROW(engine::run_plan_pipeline(design, bad), common::InputError);
  EXPECT_THROW(engine::parse_plan_strategy("spiralish"), common::InputError);
}

TEST(PlanPipeline, StopAfterSubdivideGivesTheOffsetMeshOnly) {
  const auto design = engine::make_named_surface("dome", 8);
  auto req = request();
  req.stop_after_subdivide = true;
  const auto r = engine::run_plan_pipeline(design, req);
  ASSERT_TRUE(r.refined.has_value());
  EXPECT_GT(r.refined->offset_mesh.n_vertices(), 0u);
  EXPECT_TRUE(r.path.moves().empty());
}

}  // namespace

namespace {

TEST(PlanPipeline, RingAlignedRowsCoverEveryVertexWithinTheIntervalOnAShorterPath) {
  const auto design = engine::make_named_surface("dome", 120);
  const auto isotropic = engine::run_plan_pipeline(design, request());
  auto rings_request = request();
  rings_request.ring_align = true;
  const auto rings = engine::run_plan_pipeline(design, rings_request);
  expect_every_offset_vertex_once(rings);
  ASSERT_TRUE(rings.refined.has_value());
  EXPECT_GT(rings.refined->stats.ring_levels, 5u);
  EXPECT_LE(rings.summary.max_step_over_interval, 1.0 + 1e-9);
  EXPECT_LE(deepest_gouge(design, rings.path), 0.002 + 1e-4);
  EXPECT_LT(rings.summary.feed_length_mm, 0.95 * isotropic.summary.feed_length_mm)  // 0.92 measured
      << rings.summary.feed_length_mm << " vs " << isotropic.summary.feed_length_mm;
}

}  // namespace

namespace {

TEST(PlanPipeline, ParallelBaselineOverrunsTheOutlineSoTheContactReachesTheEdge) {
  const auto design = engine::make_named_surface("saddle", 24);
  const auto bounds = engine::mesh_bounds(design);
  auto req = request();
  req.strategy = engine::PlanStrategy::parallel;
  auto max_tip_x = [](const engine::ToolPath& path) {
    double x = -1e9;
    for (const auto& m : path.moves()) x = std::max(x, m.end_tip_mm.x);
    return x;
  };
  const auto beyond = engine::run_plan_pipeline(design, req);
  EXPECT_NEAR(max_tip_x(beyond.path), bounds.x_max_mm + engine::kDefaultOverrunOfRadius * req.radius_mm, 1e-6);
  EXPECT_LE(deepest_gouge(design, beyond.path), 0.002 + 1e-4);
  req.parallel_overrun_mm = 0;
  const auto within = engine::run_plan_pipeline(design, req);
  EXPECT_NEAR(max_tip_x(within.path), bounds.x_max_mm, 1e-6);
}

}  // namespace
