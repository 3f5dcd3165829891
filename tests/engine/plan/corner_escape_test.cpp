#include "engine/plan/corner_escape.h"

#include <gtest/gtest.h>

#include "engine/plan/next_row.h"
#include "plan_fixtures.h"

namespace {

using engine::CLGraph;
using engine::VertexId;

// 5 x 5 vertices on a 4 x 4 cell grid: vertex (i, j) has index j * 5 + i.
engine::TriMesh grid5() {
  engine::GridSpec g;
  g.x_min_mm = 0, g.x_max_mm = 4, g.y_min_mm = 0, g.y_max_mm = 4;
  g.cells_x = g.cells_y = 4;
  return plan_test::flat_offset_mesh(g, 1);
}

VertexId at(int i, int j) { return static_cast<VertexId>(j * 5 + i); }

TEST(CornerEscape, TrappedFormerPointHasNoNextRowStart) {
  const CLGraph g(grid5());
  engine::SpiralState s(g);
  // Bottom two rows used, Former Point at (0, 0) whose neighbours are all used.
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) s.mark_used(at(i, j));
  s.set_former_point(at(0, 0));
  EXPECT_FALSE(engine::start_next_row(s).has_value());
}

TEST(CornerEscape, StartsNearestToTheFormerPointAndRebuildsTheFormerRow) {
  const CLGraph g(grid5());
  engine::SpiralState s(g);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) s.mark_used(at(i, j));
  s.set_former_point(at(0, 0));
  const auto start = engine::corner_escape(s);
  ASSERT_TRUE(start.has_value());
  // Present Row = the unused vertices of row j = 2. None is in a corner (each has 2+ unused neighbours), so the
  // nearest to the Former Point (0, 0) is chosen: (0, 2).
  EXPECT_EQ(*start, at(0, 2));
  EXPECT_TRUE(s.used(at(0, 2)));
  EXPECT_EQ(*s.former_point(), at(0, 2));
  // Former Row = the used ends of used-unused edges: row j = 1, not row j = 0.
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(s.in_former_row(at(i, 1))) << i;
    EXPECT_FALSE(s.in_former_row(at(i, 0))) << i;
  }
}

TEST(CornerEscape, OfTwoCornersTheNearestWins) {
  const CLGraph g(grid5());
  engine::SpiralState s(g);
  // Everything used except (4, 4) and (3, 4): (4, 4) has one unused neighbour, (3, 4) too, both "in a corner";
  // from a Former Point at (0, 0) the nearer one, (3, 4), is chosen.
  for (VertexId v = 0; v < g.vertex_count(); ++v)
    if (v != at(4, 4) && v != at(3, 4)) s.mark_used(v);
  s.set_former_point(at(0, 0));
  const auto start = engine::corner_escape(s);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(*start, at(3, 4));
}

TEST(CornerEscape, CornerBeatsNearer) {
  const CLGraph g(grid5());
  engine::SpiralState s(g);
  // Used: everything but the top row j = 4 and (4, 3). In this triangulation (diagonals (i,j)-(i+1,j+1)) the
  // only unused neighbour of (4, 3) is (4, 4): a corner. From the Former Point (2, 3) the nearest Present Row
  // vertex is (2, 4) (two unused neighbours, not a corner); the corners are (4, 3) at 2 mm and (0, 4) at 2.24.
  for (VertexId v = 0; v < g.vertex_count(); ++v)
    if (v / 5 != 4 && v != at(4, 3)) s.mark_used(v);
  s.set_former_point(at(2, 3));
  ASSERT_EQ(s.unused_neighbours(at(4, 3)), 1u);
  ASSERT_EQ(s.unused_neighbours(at(2, 4)), 2u);
  const auto start = engine::corner_escape(s);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(*start, at(4, 3));  // farther than (2, 4) from the Former Point, but in a corner
}

TEST(CornerEscape, NothingWhenTheAreaIsFinished) {
  const CLGraph g(grid5());
  engine::SpiralState s(g);
  for (VertexId v = 0; v < g.vertex_count(); ++v) s.mark_used(v);
  s.set_former_point(at(2, 2));
  EXPECT_FALSE(engine::corner_escape(s).has_value());
}

}  // namespace
