#include "engine/plan/spiral_path.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "plan_fixtures.h"

namespace {

using engine::MoveKind;

struct World {
  double r = 4;
  engine::GridSpec grid;
  engine::TriMesh mesh;
  std::unique_ptr<engine::CLGraph> graph;
  plan_test::SphereProbe probe{80, 4};
  engine::PathSettings settings;
  World(int cells, const engine::CellFilter& keep = {}) {
    grid.x_min_mm = grid.y_min_mm = -20;
    grid.x_max_mm = grid.y_max_mm = 20;
    grid.cells_x = grid.cells_y = cells;
    mesh = plan_test::sphere_offset_mesh(grid, 80, r, keep);
    graph = std::make_unique<engine::CLGraph>(mesh);
    settings.radius_mm = r;
    settings.safe_z_mm = 10;
    settings.probe = &probe;
  }
  engine::SpiralToolPath plan() const {
    return engine::spiral_tool_path(*graph, engine::plan_spiral_rows(*graph), settings);
  }
};

TEST(SpiralPath, TipIsCentreMinusRadiusAndEveryVertexOnce) {
  World w(20);
  w.settings.exact = false;
  const auto out = w.plan();
  for (int visits : plan_test::vertex_visits(out.path, w.graph->vertex_count())) ASSERT_EQ(visits, 1);
  for (const auto& m : out.path.moves())
    if (m.cl_index >= 0) {
      const auto& cl = w.graph->cl_mm(static_cast<engine::VertexId>(m.cl_index));
      ASSERT_NEAR(m.end_tip_mm.z, cl.z - w.r, 1e-12);
      ASSERT_EQ(m.end_tip_mm.x, cl.x);
    }
  EXPECT_EQ(out.path.moves().front().kind, MoveKind::Rapid);
  EXPECT_EQ(out.path.moves().back().end_tip_mm.z, w.settings.safe_z_mm);
}

TEST(SpiralPath, EveryFeedStepIsAnEdgeAndWithinTheLongestEdge) {
  World w(20);
  w.settings.exact = false;
  const auto out = w.plan();
  const double longest = plan_test::longest_edge_mm(*w.graph);
  std::int64_t previous = -1;
  for (const auto& m : out.path.moves()) {
    if (m.kind != MoveKind::Feed) {
      previous = -1;
      continue;
    }
    if (previous >= 0 && m.cl_index >= 0 && m.feed_mm_per_min == w.settings.feed_mm_per_min) {
      ASSERT_TRUE(
          w.graph->adjacent(static_cast<engine::VertexId>(previous), static_cast<engine::VertexId>(m.cl_index)));
      ASSERT_LE(engine::distance(w.graph->cl_mm(previous), w.graph->cl_mm(m.cl_index)), longest + 1e-12);
    }
    if (m.cl_index >= 0) previous = m.cl_index;
  }
}

TEST(SpiralPath, PaperModeChordsGougeAConvexSurfaceAndExactModeDoesNot) {
  // On the sphere the chord between two exact CL points dips into the part; exact mode inserts drop points
  // until every segment (re-checked densely here) stays within the tolerance.
  World w(10);  // 4 mm edges: visible chord sag
  engine::GougeGuardOptions dense;
  dense.samples_per_segment = 64;
  dense.max_sample_spacing_mm = 0.02;
  auto deepest = [&](const engine::ToolPath& path) {
    double worst = 0;
    engine::Vec3 at = path.start_tip_mm();
    for (const auto& m : path.moves()) {
      worst = std::max(worst, engine::segment_gouge_mm(w.probe, at, m.end_tip_mm, dense));
      at = m.end_tip_mm;
    }
    return worst;
  };
  w.settings.exact = false;
  const auto paper = w.plan();
  EXPECT_GT(deepest(paper.path), 0.01);
  w.settings.exact = true;
  const auto exact = w.plan();
  EXPECT_LE(deepest(exact.path), w.settings.gouge.tolerance_mm + 1e-4);
  EXPECT_GT(exact.stats.inserted_points, 0u);
  EXPECT_GT(exact.stats.max_gouge_found_mm, 0.01);
  for (int visits : plan_test::vertex_visits(exact.path, w.graph->vertex_count())) ASSERT_EQ(visits, 1);
}

TEST(SpiralPath, CornerEscapeRetractsToSafeHeightAndReenters) {
  World w(20, [](double x, double y) { return std::abs(x) > 8 || std::abs(y) < 2.1; });
  const auto rows = engine::plan_spiral_rows(*w.graph);
  ASSERT_GE(rows.corner_escapes, 1u);
  const auto out = engine::spiral_tool_path(*w.graph, rows, w.settings);
  EXPECT_EQ(out.stats.retracts, rows.corner_escapes + rows.areas - 1);
  // Each retract is: G0 up to safe Z (same XY), G0 across at safe Z (a resume point), G1 down at plunge feed.
  const auto& moves = out.path.moves();
  std::size_t seen = 0;
  for (std::size_t k = 1; k + 2 < moves.size(); ++k) {
    if (moves[k].kind != MoveKind::Rapid || moves[k - 1].kind == MoveKind::Rapid) continue;
    ++seen;
    EXPECT_EQ(moves[k].end_tip_mm.z, w.settings.safe_z_mm);
    EXPECT_EQ(moves[k].end_tip_mm.x, moves[k - 1].end_tip_mm.x);
    EXPECT_EQ(moves[k + 1].kind, MoveKind::Rapid);
    EXPECT_TRUE(moves[k + 1].resume_point);
    EXPECT_EQ(moves[k + 2].kind, MoveKind::Feed);
    EXPECT_EQ(moves[k + 2].feed_mm_per_min, w.settings.plunge_feed_mm_per_min);
    EXPECT_GE(moves[k + 2].cl_index, 0);
  }
  EXPECT_EQ(seen, out.stats.retracts);
}

// With surface links the same corner escapes feed over cut vertices where a chain of them is short enough:
// fewer retracts, the rows unchanged (every vertex first reached in the plan's order), every step an edge.
// The escapes of this H-shaped part start 17-21 mm from where they are trapped: a 40 mm limit links some of
// them (the plunge from Z10 at a fifth of the feed allows 50 mm), 16 mm none.
TEST(SpiralPath, SurfaceLinksJoinCornerEscapesOverCutVerticesInsteadOfRetracting) {
  World w(20, [](double x, double y) { return std::abs(x) > 8 || std::abs(y) < 2.1; });
  const auto rows = engine::plan_spiral_rows(*w.graph);
  ASSERT_GE(rows.corner_escapes, 1u);
  w.settings.surface_links = true;
  w.settings.link_max_mm = 16;
  EXPECT_EQ(engine::spiral_tool_path(*w.graph, rows, w.settings).stats.surface_links, 0u);
  w.settings.link_max_mm = 40;
  const auto out = engine::spiral_tool_path(*w.graph, rows, w.settings);
  EXPECT_GE(out.stats.surface_links, 1u);
  EXPECT_EQ(out.stats.retracts + out.stats.surface_links, rows.corner_escapes + rows.areas - 1);
  EXPECT_GT(out.stats.surface_link_mm, 16.0);
  EXPECT_LE(out.stats.surface_link_mm, 40.0 * out.stats.surface_links + 1e-9);

  std::vector<engine::VertexId> planned_order, first_visits;
  for (const auto& row : rows.rows) planned_order.insert(planned_order.end(), row.vertices.begin(), row.vertices.end());
  std::vector<std::uint8_t> seen(w.graph->vertex_count(), 0);
  std::int64_t previous = -1;
  for (const auto& m : out.path.moves()) {
    if (m.kind != MoveKind::Feed) {
      previous = -1;
      continue;
    }
    if (m.cl_index < 0) continue;
    const auto v = static_cast<engine::VertexId>(m.cl_index);
    if (!seen[v]) first_visits.push_back(v), seen[v] = 1;
    if (previous >= 0 && m.feed_mm_per_min == w.settings.feed_mm_per_min) {
      ASSERT_TRUE(w.graph->adjacent(static_cast<engine::VertexId>(previous), v));
    }
    previous = m.cl_index;
  }
  EXPECT_EQ(first_visits, planned_order) << "a link reached a vertex before its row";

  w.settings.surface_links = false;  // the paper's corner escape: every one retracts
  EXPECT_EQ(engine::spiral_tool_path(*w.graph, rows, w.settings).stats.surface_links, 0u);
}

TEST(SpiralPath, ResumePointsAtRowStartsAndEveryFewSeconds) {
  World w(20);
  w.settings.exact = false;
  w.settings.feed_mm_per_min = 100;  // slow, so a row lasts longer than the interval
  w.settings.resume_interval_s = 3;
  const auto out = w.plan();
  const double step_s = plan_test::longest_edge_mm(*w.graph) / 100 * 60;
  double since = 0;
  std::size_t marks = 0;
  engine::Vec3 at = out.path.start_tip_mm();
  for (const auto& m : out.path.moves()) {
    if (m.resume_point) since = 0, ++marks;
    if (m.kind == MoveKind::Feed) since += engine::distance(at, m.end_tip_mm) / m.feed_mm_per_min * 60;
    // from a mark to the next at most the interval, or one step when a single step is longer
    ASSERT_LE(since, std::max(3.0, step_s) + 1e-9);
    at = m.end_tip_mm;
  }
  EXPECT_GT(marks, out.path.totals(10000).machining_time_s / 3.0 - 1);
}

TEST(SpiralPath, SafeHeightBelowThePartIsRejected) {
  World w(6);
  w.settings.safe_z_mm = -1;  // the dome's apex tip is at 0
  EXPECT_THROW(w.plan(), common::InputError);
}

TEST(SpiralPath, ExactModeWithoutProbeIsRejected) {
  World w(6);
  w.settings.probe = nullptr;
  EXPECT_THROW(w.plan(), common::InputError);
}

}  // namespace

namespace {

TEST(PathWriter, RapidAtSafeHeightThroughThePartIsRejected) {
  // Both ends clear the safe height, the apex between them does not: the rapid across is checked too.
  const plan_test::SphereProbe probe(80, 4);
  engine::PathSettings s;
  s.radius_mm = 4;
  s.safe_z_mm = -0.5;  // tips at x = +-15 are at about -1.4, the apex tip at 0
  s.probe = &probe;
  engine::PathWriter w(s);
  const auto cl = [&](double x) { return engine::Vec3{x, 0, *probe.tip_z_mm(x, 0) + 4}; };
  w.enter_from_safe_height(cl(-15), 0);
  EXPECT_THROW(w.retract_and_reenter(cl(15), 1), common::InputError);
  s.safe_z_mm = 1;
  engine::PathWriter ok(s);
  ok.enter_from_safe_height(cl(-15), 0);
  ok.retract_and_reenter(cl(15), 1);
  EXPECT_EQ(ok.stats().retracts, 1u);
}

// With the stock top known, every entry is G0 across at safe Z (the resume point), G0 down to the approach
// height (stock top + clearance), then G1 down at the plunge feed; the corner escapes of the path too.
TEST(PathWriter, KnownStockTopEntriesRapidDownToTheApproachHeight) {
  World w(20, [](double x, double y) { return std::abs(x) > 8 || std::abs(y) < 2.1; });
  w.settings.stock_top_z_mm = 0.5;  // the dome's apex tip is at 0
  w.settings.approach_clearance_mm = 1;
  const auto rows = engine::plan_spiral_rows(*w.graph);
  const auto out = engine::spiral_tool_path(*w.graph, rows, w.settings);
  ASSERT_GE(out.stats.retracts, 1u);
  const auto& moves = out.path.moves();
  std::size_t entries = 0;
  for (std::size_t k = 0; k + 2 < moves.size(); ++k) {
    if (!moves[k].resume_point || moves[k].kind != MoveKind::Rapid) continue;
    ++entries;
    EXPECT_EQ(moves[k].end_tip_mm.z, w.settings.safe_z_mm);
    EXPECT_EQ(moves[k + 1].kind, MoveKind::Rapid);
    EXPECT_EQ(moves[k + 1].end_tip_mm.z, 1.5);
    EXPECT_EQ(moves[k + 1].end_tip_mm.x, moves[k].end_tip_mm.x);
    EXPECT_EQ(moves[k + 2].kind, MoveKind::Feed);
    EXPECT_EQ(moves[k + 2].feed_mm_per_min, w.settings.plunge_feed_mm_per_min);
    EXPECT_LE(moves[k + 2].end_tip_mm.z, 0.0);  // at or below the apex
  }
  EXPECT_EQ(entries, out.stats.retracts + 1);

  // The approach height must leave room below the safe height.
  w.settings.stock_top_z_mm = 9.0;
  EXPECT_THROW(engine::PathWriter{w.settings}, common::InputError);
}

}  // namespace
