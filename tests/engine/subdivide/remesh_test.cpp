#include "engine/subdivide/remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "engine/geometry/path_interval.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/subdivide/coarsen.h"
#include "engine/subdivide/list_of_mesh.h"

namespace {

// The CL surface of a ball of radius r over the dome z = sqrt(R^2 - x^2 - y^2) - R (height_field_mesh's "dome":
// sphere of radius 80 centred at z = -80): a sphere of radius R + r, contacts on the dome, L from Eq. 2.
constexpr double kSphere = 80, kBall = 4, kScallop = 0.05;

std::optional<engine::SurfaceSample> dome_sample(double x, double y) {
  const double reach = kSphere + kBall;
  const double rr = reach * reach - x * x - y * y;
  if (rr < 0) return std::nullopt;
  engine::SurfaceSample s;
  s.cl_point = {x, y, -kSphere + std::sqrt(rr)};
  const OpenMesh::Vec3d centre(0, 0, -kSphere);
  s.contact = centre + (s.cl_point - centre) * (kSphere / reach);
  s.interval_mm = engine::path_interval_mm(kBall, kScallop, kSphere, engine::IntervalModel::exact_eq2);
  s.curvature_radius_mm = kSphere;
  return s;
}

// A dense grid of exact samples over the dome (cells of 100 / cells mm).
engine::TriangleList dense_dome(int cells) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -30;
  grid.x_max_mm = grid.y_max_mm = 30;
  grid.cells_x = grid.cells_y = cells;
  const engine::TriMesh mesh = engine::make_height_field_mesh([](double, double) { return 0.0; }, grid);
  return engine_test::list_of_mesh(mesh, [](engine::TriangleList& list, const OpenMesh::Vec3d& p) {
    const auto s = dome_sample(p[0], p[1]);
    list.add_vertex(s->cl_point, s->contact, s->interval_mm, s->curvature_radius_mm, false);
  });
}

std::vector<double> edge_ratios(const engine::TriangleList& list) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> edges;
  for (const auto& t : list.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      edges[{a, b}] = engine::edge_over_interval(list, a, b);
    }
  std::vector<double> ratios;
  for (const auto& [edge, ratio] : edges) ratios.push_back(ratio);
  std::sort(ratios.begin(), ratios.end());
  return ratios;
}

TEST(Remesh, TakesADenseExactMeshTowardsTheIntervalWithEveryVertexOnTheSurface) {
  engine::TriangleList list = dense_dome(150);  // 0.4 mm cells against L ~ 1.3 mm
  const auto before = edge_ratios(list);
  const std::size_t vertices_before = list.vertex_count();
  const auto result = engine::remesh_towards_interval(list, dome_sample, engine::RemeshOptions{});
  EXPECT_EQ(result.vertices_before, vertices_before);
  EXPECT_EQ(result.vertices_after, list.vertex_count());
  EXPECT_GT(result.collapses, 0u);
  EXPECT_GT(result.flips, 0u);
  EXPECT_GT(result.moves, 0u);
  const auto after = edge_ratios(list);
  EXPECT_LT(before[before.size() / 2], 0.45);
  EXPECT_GT(after[after.size() / 2], 0.65) << "median edge / interval after remeshing";
  EXPECT_LE(after.back(), 1.0 + 1e-12);
  EXPECT_LT(list.vertex_count() * 3, vertices_before);
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {  // every vertex an exact sample (or unmoved)
    const auto exact = dome_sample(list.cl_points[v][0], list.cl_points[v][1]);
    ASSERT_TRUE(exact);
    EXPECT_NEAR((list.cl_points[v] - exact->cl_point).norm(), 0, 1e-9);
    EXPECT_NEAR((list.contacts[v] - exact->contact).norm(), 0, 1e-9);
  }
  // Still one disc, every face facing up, the square outline kept.
  engine::TriMesh mesh;
  ASSERT_EQ(engine::build_tri_mesh(list, &mesh), 0u);
  EXPECT_EQ(
      static_cast<long>(mesh.n_vertices()) - static_cast<long>(mesh.n_edges()) + static_cast<long>(mesh.n_faces()), 1);
  for (const auto f : mesh.faces()) EXPECT_GT(mesh.calc_face_normal(f)[2], 0.5);
  for (const auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v)) continue;
    const auto p = mesh.point(v);
    const double to_outline = std::min({std::abs(std::abs(p[0]) - 30), std::abs(std::abs(p[1]) - 30)});
    EXPECT_LT(to_outline, 1e-9) << "boundary vertex off the outline at " << p[0] << ", " << p[1];
  }
}

TEST(Remesh, SplitsEdgesOverTheIntervalOnTheSurface) {
  engine::TriangleList list = dense_dome(30);  // 2 mm cells: every edge over L
  const auto result = engine::remesh_towards_interval(list, dome_sample, engine::RemeshOptions{});
  EXPECT_GT(result.splits, 0u);
  EXPECT_LE(edge_ratios(list).back(), 1.0 + 1e-12);
}

// A CAD export's needles (here 15 x 0.1 mm): splitting them first would turn each into more needles (the
// count tripled a pass); their short sides are merged as they go, so the result is about as fine as the
// interval asks, not ten times finer.
TEST(Remesh, NeedlesEndNearTheIntervalNotManyTimesFiner) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -30;
  grid.x_max_mm = grid.y_max_mm = 30;
  grid.cells_x = 4;
  grid.cells_y = 600;
  const engine::TriMesh mesh = engine::make_height_field_mesh([](double, double) { return 0.0; }, grid);
  engine::TriangleList list = engine_test::list_of_mesh(mesh, [](engine::TriangleList& l, const OpenMesh::Vec3d& p) {
    const auto s = dome_sample(p[0], p[1]);
    l.add_vertex(s->cl_point, s->contact, s->interval_mm, s->curvature_radius_mm, false);
  });
  // As the offset stage does: coarsening first (it merges the short sides of needles too), then remeshing.
  const std::size_t removed = engine::coarsen_offset(list, engine::CoarsenOptions{}).vertices_removed;
  EXPECT_GT(removed, list.vertex_count());
  engine::remesh_towards_interval(list, dome_sample, engine::RemeshOptions{});
  const auto after = edge_ratios(list);
  EXPECT_LE(after.back(), 1.0 + 1e-12);
  EXPECT_GT(after[after.size() / 2], 0.5) << "median edge / interval";
  // An isotropic mesh at 0.7 L over the 60 x 60 mm square has about 3,600 / (0.87 (0.7 L)^2) vertices.
  const double interval = dome_sample(0, 0)->interval_mm;
  const double isotropic = 3600 / (0.87 * std::pow(0.7 * interval, 2));
  EXPECT_LT(static_cast<double>(list.vertex_count()), 2 * isotropic);
}

TEST(Remesh, ASamplerThatFindsNothingMovesNoVertex) {
  engine::TriangleList list = dense_dome(40);
  const engine::TriangleList original = list;
  const auto nothing = [](double, double) -> std::optional<engine::SurfaceSample> { return std::nullopt; };
  const auto result = engine::remesh_towards_interval(list, nothing, engine::RemeshOptions{});
  EXPECT_EQ(result.splits + result.moves, 0u);
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {  // survivors are original vertices, unmoved
    bool found = false;
    for (std::size_t w = 0; w < original.vertex_count() && !found; ++w)
      found = list.cl_points[v] == original.cl_points[w];
    EXPECT_TRUE(found);
  }
}

}  // namespace
