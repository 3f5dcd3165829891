#include "engine/plan/surface_link.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plan_fixtures.h"

namespace {

using engine::VertexId;

// A flat 6 x 6 cell grid (1 mm cells, CL plane at z = 4), its vertices found by their (x, y).
struct Plate {
  engine::GridSpec grid;
  engine::TriMesh mesh;
  std::unique_ptr<engine::CLGraph> graph;
  std::vector<std::uint8_t> cut;
  Plate() {
    grid.x_min_mm = grid.y_min_mm = 0;
    grid.x_max_mm = grid.y_max_mm = 6;
    grid.cells_x = grid.cells_y = 6;
    mesh = plan_test::flat_offset_mesh(grid, 4);
    graph = std::make_unique<engine::CLGraph>(mesh);
    cut.assign(graph->vertex_count(), 0);
  }
  VertexId at(int i, int j) const {
    for (VertexId v = 0; v < graph->vertex_count(); ++v)
      if (graph->cl_mm(v).x == i && graph->cl_mm(v).y == j) return v;
    ADD_FAILURE() << "no vertex at " << i << ", " << j;
    return 0;
  }
  double length(VertexId from, const std::vector<VertexId>& chain) const {
    double mm = 0;
    for (const VertexId v : chain) mm += engine::distance(graph->cl_mm(from), graph->cl_mm(v)), from = v;
    return mm;
  }
};

TEST(SurfaceLink, TheShortestChainOfEdgesThroughCutVerticesOnly) {
  Plate p;
  // Row y = 0 and column x = 0 are cut; the link from (5, 0) to (0, 4) must go round by the corner (0, 0):
  // 5 + 4 = 9 mm of edges; the diagonal shortcut through uncut vertices is refused.
  for (int i = 0; i <= 6; ++i) p.cut[p.at(i, 0)] = p.cut[p.at(0, i)] = 1;
  const auto chain = engine::find_surface_link(*p.graph, p.cut, p.at(5, 0), p.at(0, 4), 20);
  ASSERT_FALSE(chain.empty());
  EXPECT_EQ(chain.back(), p.at(0, 4));
  VertexId from = p.at(5, 0);
  for (const VertexId v : chain) {
    EXPECT_TRUE(p.graph->adjacent(from, v));
    if (v != chain.back()) {
      EXPECT_EQ(p.cut[v], 1) << "an uncut vertex on the link";
    }
    from = v;
  }
  EXPECT_NEAR(p.length(p.at(5, 0), chain), 9.0, 1e-9);

  // With the interior cut too, the grid's diagonal edges shorten a link along their direction: 4 diagonals and
  // one straight edge instead of 9 straight ones.
  std::fill(p.cut.begin(), p.cut.end(), 1);
  const bool rising = p.graph->adjacent(p.at(0, 0), p.at(1, 1));
  const VertexId start = rising ? p.at(0, 0) : p.at(4, 0), end = rising ? p.at(4, 5) : p.at(0, 5);
  const auto diagonal = engine::find_surface_link(*p.graph, p.cut, start, end, 20);
  EXPECT_NEAR(p.length(start, diagonal), 4 * std::sqrt(2.0) + 1, 1e-9);
}

TEST(SurfaceLink, NoneBeyondTheLengthLimitOrWithoutACutChain) {
  Plate p;
  for (int i = 0; i <= 6; ++i) p.cut[p.at(i, 0)] = 1;
  EXPECT_EQ(engine::find_surface_link(*p.graph, p.cut, p.at(0, 0), p.at(6, 0), 6).size(), 6u);
  EXPECT_TRUE(engine::find_surface_link(*p.graph, p.cut, p.at(0, 0), p.at(6, 0), 5.9).empty());
  // (3, 3) is reachable only through uncut vertices; the target itself need not be cut.
  EXPECT_TRUE(engine::find_surface_link(*p.graph, p.cut, p.at(0, 0), p.at(3, 3), 50).empty());
  EXPECT_EQ(engine::find_surface_link(*p.graph, p.cut, p.at(2, 0), p.at(3, 1), 50).size(), 1u);
  EXPECT_TRUE(engine::find_surface_link(*p.graph, p.cut, p.at(2, 0), p.at(2, 0), 50).empty());
}

}  // namespace
