#include "engine/subdivide/coarsen.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/thread_limit.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/subdivide/list_of_mesh.h"

namespace {

engine::TriangleList dense_plate(int cells, double interval_mm) {
  engine::GridSpec grid;
  grid.cells_x = grid.cells_y = cells;
  const engine::TriMesh mesh = engine::make_height_field_mesh([](double x, double) { return 0.2 * x; }, grid);
  return engine_test::list_of_mesh(mesh, interval_mm);
}

TEST(Coarsen, CollapsesShortEdgesBelowTheTargetAndKeepsTheOutline) {
  engine::TriangleList list = dense_plate(50, 10.0);  // 2 mm cells, L = 10 mm
  const std::size_t before = list.vertex_count();
  const auto result = engine::coarsen_offset(list, engine::CoarsenOptions{});
  EXPECT_EQ(result.vertices_removed + list.vertex_count(), before);
  EXPECT_LT(list.vertex_count() * 5, before);
  double max_ratio = 0;
  std::vector<double> ratios;
  for (const auto& t : list.triangles) {
    for (int k = 0; k < 3; ++k) ratios.push_back(engine::edge_over_interval(list, t[k], t[(k + 1) % 3]));
  }
  max_ratio = *std::max_element(ratios.begin(), ratios.end());
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  EXPECT_LE(max_ratio, 0.9 + 1e-12);
  EXPECT_GT(ratios[ratios.size() / 2], 0.4);
  // The four corners survive, and every vertex still lies on the plate's rim or inside it.
  int corners = 0;
  for (const auto& p : list.cl_points) {
    if (std::abs(std::abs(p[0]) - 50) < 1e-9 && std::abs(std::abs(p[1]) - 50) < 1e-9) ++corners;
    EXPECT_LE(std::max(std::abs(p[0]), std::abs(p[1])), 50 + 1e-9);
  }
  EXPECT_EQ(corners, 4);
}

// Edge ratios of `list`: the largest and the median.
std::pair<double, double> largest_and_median_ratio(const engine::TriangleList& list) {
  std::vector<double> ratios;
  for (const auto& t : list.triangles)
    for (int k = 0; k < 3; ++k) ratios.push_back(engine::edge_over_interval(list, t[k], t[(k + 1) % 3]));
  const double largest = *std::max_element(ratios.begin(), ratios.end());
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  return {largest, ratios[ratios.size() / 2]};
}

TEST(Coarsen, TheSameMeshOnAnyNumberOfThreadsAndNoDenseSeamsBetweenTiles) {
  // 0.5 mm cells, L = 1 mm: about forty tiles of 16 L, collapsed four colours at a time.
  const engine::TriangleList dense = dense_plate(200, 1.0);
  std::vector<engine::TriangleList> results;
  for (const unsigned threads : {1u, 2u, 3u}) {
    const common::ThreadLimit limit(threads);
    engine::TriangleList list = dense;
    engine::coarsen_offset(list, engine::CoarsenOptions{});
    results.push_back(std::move(list));
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    EXPECT_EQ(results[k].cl_points, results[0].cl_points) << k;
    EXPECT_EQ(results[k].triangles, results[0].triangles) << k;
    EXPECT_EQ(results[k].interval_mm, results[0].interval_mm) << k;
  }
  const auto [largest, median] = largest_and_median_ratio(results[0]);
  EXPECT_LE(largest, 0.9 + 1e-12);
  EXPECT_GT(median, 0.4);
  // The seams of the tiles are collapsed as far as the insides: every 10 mm square keeps about as many
  // vertices as any other.
  std::vector<int> per_square(100, 0);
  for (const auto& p : results[0].cl_points) {
    const int i = std::clamp(static_cast<int>((p[0] + 50) / 10), 0, 9),
              j = std::clamp(static_cast<int>((p[1] + 50) / 10), 0, 9);
    ++per_square[j * 10 + i];
  }
  const auto [fewest, most] = std::minmax_element(per_square.begin() + 11, per_square.end() - 11);
  EXPECT_LT(*most, 2 * *fewest) << "a tile seam was left dense";
}

TEST(Coarsen, LeavesEdgesNearTheIntervalAlone) {
  engine::TriangleList list = dense_plate(10, 10.0);  // 10 mm cells: every edge is at or above 0.5 L
  const auto result = engine::coarsen_offset(list, engine::CoarsenOptions{});
  EXPECT_EQ(result.vertices_removed, 0u);
  EXPECT_EQ(list.triangles.size(), 200u);
}

TEST(Coarsen, ASmallerIntervalIsInheritedNeverLost) {
  engine::TriangleList list = dense_plate(50, 10.0);
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {
    if (std::abs(list.cl_points[v][0]) < 1e-9 && std::abs(list.cl_points[v][1]) < 1e-9) list.interval_mm[v] = 3;
  }
  engine::coarsen_offset(list, engine::CoarsenOptions{});
  EXPECT_EQ(*std::min_element(list.interval_mm.begin(), list.interval_mm.end()), 3);
}

}  // namespace
