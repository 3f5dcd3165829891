#include "engine/plan/spiral_planner.h"

#include <gtest/gtest.h>

#include "plan_fixtures.h"

namespace {

using engine::CLGraph;
using engine::GridSpec;
using engine::RowEntry;
using engine::VertexId;

GridSpec small_grid(int cells) {
  GridSpec g;
  g.x_min_mm = -10, g.x_max_mm = 10, g.y_min_mm = -10, g.y_max_mm = 10;
  g.cells_x = g.cells_y = cells;
  return g;
}

std::vector<int> row_visits(const engine::SpiralPlan& plan, std::size_t n) {
  std::vector<int> visits(n, 0);
  for (const auto& row : plan.rows)
    for (VertexId v : row.vertices) ++visits.at(v);
  return visits;
}

// Consecutive CL positions of a row, and an edge-step row's start after the previous row's end, are mesh edges.
void expect_edge_steps(const CLGraph& g, const engine::SpiralPlan& plan) {
  for (std::size_t r = 0; r < plan.rows.size(); ++r) {
    const auto& row = plan.rows[r];
    for (std::size_t k = 1; k < row.vertices.size(); ++k)
      ASSERT_TRUE(g.adjacent(row.vertices[k - 1], row.vertices[k])) << "row " << r << " step " << k;
    if (row.entry == RowEntry::EdgeStep && r > 0) {
      ASSERT_TRUE(g.adjacent(plan.rows[r - 1].vertices.back(), row.vertices.front())) << "row " << r;
    }
  }
}

TEST(SpiralPlanner, FirstRowIsTheWholeBoundaryLoop) {
  const CLGraph g(plan_test::flat_offset_mesh(small_grid(8), 3));
  const auto plan = engine::plan_spiral_rows(g);
  ASSERT_FALSE(plan.rows.empty());
  ASSERT_EQ(g.boundary_loops().size(), 1u);
  EXPECT_TRUE(plan.rows.front().boundary);
  EXPECT_EQ(plan.rows.front().vertices.size(), g.boundary_loops().front().size());
  for (VertexId v : plan.rows.front().vertices) EXPECT_TRUE(g.on_boundary(v));
}

TEST(SpiralPlanner, EveryVertexOnceAlongEdgesOnASquare) {
  const CLGraph g(plan_test::flat_offset_mesh(small_grid(20), 3));
  const auto plan = engine::plan_spiral_rows(g);
  for (int visits : row_visits(plan, g.vertex_count())) ASSERT_EQ(visits, 1);
  expect_edge_steps(g, plan);
  EXPECT_EQ(plan.areas, 1u);
  // A square grid spirals in: rows continue by edge steps, the paper's "few retractions".
  EXPECT_LE(plan.corner_escapes, 2u);
}

TEST(SpiralPlanner, RowsFollowTheFormerRow) {
  // Every vertex of a row after the first is one edge from some vertex of an earlier row (the Former Row rule),
  // so no row strays more than one edge from the material already cut.
  const CLGraph g(plan_test::flat_offset_mesh(small_grid(16), 3));
  const auto plan = engine::plan_spiral_rows(g);
  std::vector<std::size_t> row_of(g.vertex_count());
  for (std::size_t r = 0; r < plan.rows.size(); ++r)
    for (VertexId v : plan.rows[r].vertices) row_of[v] = r;
  for (std::size_t r = 1; r < plan.rows.size(); ++r)
    for (VertexId v : plan.rows[r].vertices) {
      bool touches_earlier = false;
      for (auto it = g.neighbours_begin(v); it != g.neighbours_end(v); ++it) touches_earlier |= row_of[*it] < r;
      EXPECT_TRUE(touches_earlier) << "row " << r << " vertex " << v;
    }
}

TEST(SpiralPlanner, TwoAreasEachStartFromTheirBoundary) {
  auto grid = small_grid(20);
  const CLGraph g(plan_test::flat_offset_mesh(grid, 3, [](double x, double) { return std::abs(x) > 3; }));
  ASSERT_EQ(g.area_count(), 2u);
  const auto plan = engine::plan_spiral_rows(g);
  for (int visits : row_visits(plan, g.vertex_count())) ASSERT_EQ(visits, 1);
  expect_edge_steps(g, plan);
  EXPECT_EQ(plan.areas, 2u);
  std::size_t boundary_rows = 0;
  for (const auto& row : plan.rows) {
    if (!row.boundary) continue;
    ++boundary_rows;
    EXPECT_EQ(row.entry, RowEntry::FromSafeHeight);
  }
  EXPECT_EQ(boundary_rows, 2u);
}

TEST(SpiralPlanner, HoledPlateCoversEveryVertex) {
  const CLGraph g(
      plan_test::flat_offset_mesh(small_grid(24), 3, [](double x, double y) { return x * x + y * y > 16; }));
  ASSERT_EQ(g.boundary_loops().size(), 2u);
  const auto plan = engine::plan_spiral_rows(g);
  for (int visits : row_visits(plan, g.vertex_count())) ASSERT_EQ(visits, 1);
  expect_edge_steps(g, plan);
  // The outline (longest loop) is the first row, not the hole.
  const std::size_t outline = std::max(g.boundary_loops()[0].size(), g.boundary_loops()[1].size());
  EXPECT_EQ(plan.rows.front().vertices.size(), outline);
}

TEST(SpiralPlanner, DumbbellTrapsTheFormerPointAndEscapes) {
  // Two 8 x 8 lobes joined by a neck two cells wide: the rows pinch at the neck, the Former Point is trapped in
  // one lobe while the other still has unused vertices: corner escapes are needed (Fig. 7-8).
  const CLGraph g(plan_test::flat_offset_mesh(small_grid(20), 3,
                                              [](double x, double y) { return std::abs(x) > 4 || std::abs(y) < 1.1; }));
  ASSERT_EQ(g.area_count(), 1u);
  const auto plan = engine::plan_spiral_rows(g);
  for (int visits : row_visits(plan, g.vertex_count())) ASSERT_EQ(visits, 1);
  expect_edge_steps(g, plan);
  EXPECT_GE(plan.corner_escapes, 1u);
  std::size_t escape_rows = 0;
  for (const auto& row : plan.rows) escape_rows += row.entry == RowEntry::CornerEscape;
  EXPECT_EQ(escape_rows, plan.corner_escapes);
}

TEST(SpiralPlanner, IsolatedVerticesAndAClosedPieceAreStillCovered) {
  auto mesh = plan_test::flat_offset_mesh(small_grid(4), 3);
  mesh.add_vertex(engine::TriMesh::Point(50, 50, 3));  // a vertex with no face: an area of one vertex
  const CLGraph g(mesh);
  const auto plan = engine::plan_spiral_rows(g);
  for (int visits : row_visits(plan, g.vertex_count())) ASSERT_EQ(visits, 1);
  EXPECT_EQ(plan.areas, 2u);
}

}  // namespace
