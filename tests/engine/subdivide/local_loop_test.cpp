#include "engine/subdivide/local_loop.h"

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <gtest/gtest.h>

#include "engine/subdivide/list_of_mesh.h"

#include <algorithm>
#include <set>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"

namespace {

using engine::TriangleList;

TriangleList list_of(const engine::TriMesh& mesh, double interval_mm) {
  return engine_test::list_of_mesh(mesh, interval_mm);
}

// Index of the vertex of `mesh` at `p` (within 1e-9 mm), or -1.
int find_vertex(const engine::TriMesh& mesh, const OpenMesh::Vec3d& p) {
  for (const auto v : mesh.vertices()) {
    if ((mesh.point(v) - p).norm() < 1e-9) return v.idx();
  }
  return -1;
}

TEST(LocalLoop, EveryEdgeLongIsUniformLoopSubdivision) {
  engine::GridSpec grid;
  grid.cells_x = 4;
  grid.cells_y = 3;
  engine::TriMesh mesh =
      engine::make_height_field_mesh([](double x, double y) { return 0.002 * x * x - 0.001 * x * y; }, grid);
  TriangleList list = list_of(mesh, 1);
  engine::LocalLoopOptions options;
  const std::size_t added = engine::local_loop_generation(
      list, [](std::uint32_t, std::uint32_t) { return true; }, options, nullptr);
  EXPECT_EQ(added, mesh.n_edges());

  OpenMesh::Subdivider::Uniform::LoopT<engine::TriMesh> loop;
  loop.attach(mesh);
  loop(1);
  loop.detach();
  ASSERT_EQ(list.vertex_count(), mesh.n_vertices());
  ASSERT_EQ(list.triangles.size(), mesh.n_faces());
  std::vector<int> to_reference(list.vertex_count());
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {
    to_reference[v] = find_vertex(mesh, list.cl_points[v]);
    ASSERT_GE(to_reference[v], 0) << "vertex " << v << " at " << list.cl_points[v] << " is not a LoopT vertex";
  }
  std::set<std::array<int, 3>> reference_faces, our_faces;
  const auto canonical = [](std::array<int, 3> t) {  // rotation keeping orientation
    while (t[0] != std::min({t[0], t[1], t[2]})) t = {t[1], t[2], t[0]};
    return t;
  };
  for (const auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) t[k++] = v.idx();
    reference_faces.insert(canonical(t));
  }
  for (const auto& t : list.triangles) {
    our_faces.insert(canonical({to_reference[t[0]], to_reference[t[1]], to_reference[t[2]]}));
  }
  EXPECT_EQ(our_faces, reference_faces);
}

// Two triangles a b c and b a d sharing the edge ab.
TriangleList two_triangles() {
  TriangleList list;
  list.add_vertex({0, 0, 0}, {0, 0, 0}, 1, 1e9, false);    // a
  list.add_vertex({4, 0, 0}, {4, 0, 0}, 1, 1e9, false);    // b
  list.add_vertex({2, 1, 1}, {2, 1, 1}, 0.5, 20, true);    // c
  list.add_vertex({2, -1, 0}, {2, -1, 0}, 2, 1e9, false);  // d
  list.triangles = {{0, 1, 2}, {1, 0, 3}};
  return list;
}

TEST(LocalLoop, OneLongEdgeUsesStandardOddWeightsAndAppendsFourTriangles) {
  TriangleList list = two_triangles();
  engine::LocalLoopOptions options;
  options.update_even_vertices = false;
  const auto is_ab = [](std::uint32_t a, std::uint32_t b) { return std::min(a, b) == 0 && std::max(a, b) == 1; };
  ASSERT_EQ(engine::local_loop_generation(list, is_ab, options, nullptr), 1u);
  // 3/8 (a + b) + 1/8 (c + d), NOT the seed's printed 1/8 (a + b) + 3/8 (c + d).
  EXPECT_NEAR((list.cl_points[4] - OpenMesh::Vec3d(2, 0, 0.125)).norm(), 0, 1e-12);
  EXPECT_EQ(list.interval_mm[4], 1);  // the smaller parent interval
  ASSERT_EQ(list.triangles.size(), 4u);
  for (const auto& t : list.triangles) EXPECT_NE(std::find(t.begin(), t.end(), 4u), t.end());
}

TEST(LocalLoop, EvenVerticesFollowBoundaryRuleAndBoundaryOddIsMidpoint) {
  TriangleList list = two_triangles();
  engine::LocalLoopOptions options;
  const auto is_ac = [](std::uint32_t a, std::uint32_t b) { return std::min(a, b) == 0 && std::max(a, b) == 2; };
  ASSERT_EQ(engine::local_loop_generation(list, is_ac, options, nullptr), 1u);
  EXPECT_NEAR((list.cl_points[4] - OpenMesh::Vec3d(1, 0.5, 0.5)).norm(), 0, 1e-12);  // boundary edge: midpoint
  // a is a boundary vertex with boundary neighbours c and d: 3/4 a + 1/8 (c + d).
  EXPECT_NEAR((list.cl_points[0] - OpenMesh::Vec3d(0.5, 0, 0.125)).norm(), 0, 1e-12);
  EXPECT_EQ(list.triangles.size(), 3u);                                   // abc -> 2, abd untouched
  EXPECT_EQ(list.triangles[0], (std::array<std::uint32_t, 3>{1, 0, 3}));  // unsplit first, new ones appended
  EXPECT_EQ(list.concave_unreachable[4], 1);
}

// Triangle abc (0 1 2) with neighbours across each edge (d across ab, e across bc, f across ca).
TriangleList triangle_with_three_neighbours() {
  TriangleList list;
  for (const auto& p : {OpenMesh::Vec3d(0, 0, 0), OpenMesh::Vec3d(4, 0, 0), OpenMesh::Vec3d(2, 3, 0),
                        OpenMesh::Vec3d(2, -3, 0), OpenMesh::Vec3d(5, 3, 0), OpenMesh::Vec3d(-1, 3, 0)}) {
    list.add_vertex(p, p, 1, 1e9, false);
  }
  list.triangles = {{0, 1, 2}, {1, 0, 3}, {2, 1, 4}, {0, 2, 5}};
  return list;
}

TEST(LocalLoop, TwoAndThreeLongEdgesGiveSevenAndTenTriangles) {
  for (const int long_edges : {2, 3}) {
    TriangleList list = triangle_with_three_neighbours();
    const auto is_long = [long_edges](std::uint32_t a, std::uint32_t b) {
      const auto lo = std::min(a, b), hi = std::max(a, b);
      return (lo == 0 && hi == 1) || (lo == 0 && hi == 2) || (long_edges == 3 && lo == 1 && hi == 2);
    };
    engine::local_loop_generation(list, is_long, engine::LocalLoopOptions{}, nullptr);
    EXPECT_EQ(list.triangles.size(), long_edges == 2 ? 8u : 10u) << long_edges;  // 7 new + bcf kept, or 10 new
    if (long_edges == 2) {
      EXPECT_EQ(list.triangles[0], (std::array<std::uint32_t, 3>{2, 1, 4}));
    }
  }
}

TEST(LocalLoop, RefinesUntilNoContactEdgeExceedsItsInterval) {
  engine::TriMesh mesh = engine::make_named_surface("dome", 8);
  TriangleList list = list_of(mesh, 3.0);
  const auto result = engine::local_loop_subdivide(list, engine::LocalLoopOptions{}, nullptr);
  EXPECT_GE(result.generations, 2u);
  std::size_t edges = 0;
  for (const auto& t : list.triangles) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(engine::edge_over_interval(list, t[k], t[(k + 1) % 3]), 1.0);
      ++edges;
    }
  }
  EXPECT_GT(edges, 3 * 128u);
}

TEST(LocalLoop, VertexLimitFailsWithClearInputError) {
  engine::TriMesh mesh = engine::make_named_surface("dome", 8);
  TriangleList list = list_of(mesh, 0.5);
  engine::LocalLoopOptions options;
  options.vertex_limit = 500;
  try {
    engine::local_loop_subdivide(list, options, nullptr);
    FAIL() << "no error";
  } catch (const common::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("vertex_limit = 500"), std::string::npos) << error.what();
  }
  EXPECT_LE(list.vertex_count(), 500u);
}

}  // namespace
