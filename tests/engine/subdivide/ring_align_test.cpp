#include "engine/subdivide/ring_align.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/mesh/height_field_mesh.h"
#include "engine/subdivide/boundary_distance.h"
#include "engine/subdivide/list_of_mesh.h"

namespace {

constexpr double kHalf = 15;     // the square [-15, 15]^2
constexpr double kInterval = 1;  // L everywhere

engine::TriangleList flat_square(int cells) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -kHalf;
  grid.x_max_mm = grid.y_max_mm = kHalf;
  grid.cells_x = grid.cells_y = cells;
  return engine_test::list_of_mesh(engine::make_height_field_mesh([](double, double) { return 0.0; }, grid), kInterval);
}

// The exact distance from (x, y) to the square's outline.
double to_outline(const OpenMesh::Vec3d& p) { return kHalf - std::max(std::abs(p[0]), std::abs(p[1])); }

TEST(BoundaryDistance, FastMarchingFollowsTheDistanceToTheOutlineOfASquare) {
  const engine::TriangleList list = flat_square(60);
  engine::TriMesh mesh;
  ASSERT_EQ(engine::build_tri_mesh(list, &mesh), 0u);
  const auto t = engine::boundary_distance_in_intervals(mesh, list);
  double worst = 0, sum = 0;
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {
    const double exact = to_outline(list.cl_points[v]) / kInterval;
    if (exact == 0) {
      EXPECT_EQ(t[v], 0);
    }
    worst = std::max(worst, std::abs(t[v] - exact));
    sum += std::abs(t[v] - exact);
  }
  // First order: the error is within a cell (0.5 mm) where fronts from two sides meet (the diagonals), and
  // small elsewhere.
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(sum / static_cast<double>(list.vertex_count()), 0.08);
}

TEST(RingAlign, PutsEveryVertexOnARingParallelToTheOutlineAndKeepsTheSurfaceWhole) {
  engine::TriangleList list = flat_square(75);  // 0.4 mm cells, L = 1 mm
  const engine::RingAlignOptions options;
  const auto result = engine::align_to_boundary_rings(list, options);
  ASSERT_GT(result.vertices_after, 0u);
  EXPECT_EQ(result.vertices_after, list.vertex_count());
  EXPECT_GE(result.levels, static_cast<std::size_t>(kHalf / options.ring_spacing) - 1);
  EXPECT_LT(list.vertex_count(), result.vertices_before);  // fewer vertices than the fine input
  EXPECT_EQ(result.faces_refused, 0u);

  // Vertices on their levels: the distance to the outline is a multiple of the spacing (within the fast
  // marching error and the snap), for all but the few the rules kept between levels.
  std::size_t on_level = 0;
  for (const auto& p : list.cl_points) {
    const double d = to_outline(p) / (kInterval * options.ring_spacing);
    if (std::abs(d - std::round(d)) < 0.25) ++on_level;  // the field is first order near the diagonals
  }
  EXPECT_GE(on_level + result.off_level_left, list.vertex_count());
  EXPECT_GT(static_cast<double>(on_level), 0.97 * static_cast<double>(list.vertex_count()));

  // No hole, no fold: every triangle faces +Z and together they tile the square.
  double area = 0;
  for (const auto& t : list.triangles) {
    const auto n =
        OpenMesh::cross(list.cl_points[t[1]] - list.cl_points[t[0]], list.cl_points[t[2]] - list.cl_points[t[0]]);
    EXPECT_GT(n[2], 0);
    area += n[2] / 2;
  }
  EXPECT_NEAR(area, 4 * kHalf * kHalf, 1e-6);

  // Every edge within the interval; along-ring steps not far below it.
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> edges;
  for (const auto& t : list.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      edges[{a, b}] = engine::edge_over_interval(list, a, b);
    }
  for (const auto& [edge, ratio] : edges) EXPECT_LE(ratio, options.max_ratio + 1e-9);
}

TEST(RingAlign, ANonManifoldListIsLeftAsItIs) {
  engine::TriangleList list = flat_square(4);
  list.triangles.push_back(list.triangles.front());  // the same face twice: OpenMesh refuses it
  const auto before = list.vertex_count();
  const auto result = engine::align_to_boundary_rings(list, engine::RingAlignOptions{});
  EXPECT_EQ(result.vertices_after, 0u);
  EXPECT_EQ(list.vertex_count(), before);
}

}  // namespace
