// edge_is_long: the split rule the local subdivision and the remesher share.
#include "engine/subdivide/triangle_list.h"

#include <gtest/gtest.h>

namespace {

// Two vertices 0.5 mm apart as CL points whose contacts lie 3 mm apart (a contact jump), interval 1 mm.
engine::TriangleList jumping_edge(bool unreachable) {
  engine::TriangleList list;
  list.add_vertex({0, 0, 4}, {-1.5, 0, 0}, 1.0, -3.0, unreachable);
  list.add_vertex({0.5, 0, 4}, {1.5, 0, 0}, 1.0, -3.0, false);
  return list;
}

TEST(TriangleList, AnEdgeIsLongWhenItsContactsAreFartherApartThanTheInterval) {
  const engine::TriangleList list = jumping_edge(false);
  EXPECT_NEAR(engine::edge_over_interval(list, 0, 1), 3.0, 1e-12);
  EXPECT_TRUE(engine::edge_is_long(list, 0, 1)) << "contacts 3 intervals apart must be split";
}

TEST(TriangleList, WhereTheBallCannotFitTheHollowOnlyTheClLengthCounts) {
  // At a vertex flagged concave_unreachable the ball bridges the hollow: its contact jumps from wall to wall
  // however close the CL points come, so splitting on contacts would only pile up vertices there.
  engine::TriangleList list = jumping_edge(true);
  EXPECT_FALSE(engine::edge_is_long(list, 0, 1)) << "a 0.5 mm CL edge within a 1 mm interval is not long";
  list.cl_points[1] = {1.2, 0, 4};
  EXPECT_TRUE(engine::edge_is_long(list, 0, 1)) << "a 1.2 mm CL edge is long even there";
}

}  // namespace
