#include "engine/plan/visible_region.h"

#include <gtest/gtest.h>

#include "engine/mesh/height_field_mesh.h"

namespace {

engine::GridSpec grid(int cells) {
  engine::GridSpec g;
  g.x_min_mm = g.y_min_mm = -10;
  g.x_max_mm = g.y_max_mm = 10;
  g.cells_x = g.cells_y = cells;
  return g;
}

TEST(VisibleRegion, AnOpenHeightFieldIsKeptWhole) {
  const auto mesh = engine::make_height_field_mesh([](double x, double y) { return 0.01 * (x * x - y * y); }, grid(10));
  const auto v = engine::extract_visible_from_top(mesh);
  EXPECT_TRUE(v.whole);
  EXPECT_EQ(&v.mesh_of(mesh), &mesh);  // the input itself, not a copy
  EXPECT_EQ(v.mesh.n_faces(), 0u);
  EXPECT_EQ(v.faces_left_out, 0u);
  EXPECT_DOUBLE_EQ(v.area_left_out_mm2, 0);
  EXPECT_GT(v.area_in_mm2, 400);
}

TEST(VisibleRegion, AnIsolatedVertexMakesTheRegionACopyWithoutIt) {
  // Every face kept, but a vertex no face uses (a degenerate triangle's, dropped by the loader) would become
  // a CL point no row can reach: the region is rebuilt without it.
  auto mesh = engine::make_height_field_mesh([](double x, double y) { return 0.01 * (x * x + y * y); }, grid(6));
  mesh.add_vertex({0, 0, 50});
  const auto v = engine::extract_visible_from_top(mesh);
  EXPECT_FALSE(v.whole);
  EXPECT_EQ(v.faces_left_out, 0u);
  EXPECT_EQ(v.mesh_of(mesh).n_faces(), mesh.n_faces());
  EXPECT_EQ(v.mesh_of(mesh).n_vertices(), mesh.n_vertices() - 1);
}

TEST(VisibleRegion, AClosedBoxKeepsOnlyItsTop) {
  // A closed box 20 x 20 x 5: top (visible), bottom (facing down), four walls (vertical): only the top stays.
  engine::TriMesh box;
  std::vector<engine::TriMesh::VertexHandle> v;
  for (int k = 0; k < 8; ++k)
    v.push_back(box.add_vertex({(k & 1) ? 10.0 : -10.0, (k & 2) ? 10.0 : -10.0, (k & 4) ? 5.0 : 0.0}));
  auto quad = [&](int a, int b, int c, int d) { box.add_face(v[a], v[b], v[c]), box.add_face(v[a], v[c], v[d]); };
  quad(4, 5, 7, 6);  // top, counter-clockwise from +Z
  quad(0, 2, 3, 1);  // bottom
  quad(0, 1, 5, 4);
  quad(1, 3, 7, 5);
  quad(3, 2, 6, 7);
  quad(2, 0, 4, 6);
  const auto r = engine::extract_visible_from_top(box);
  EXPECT_FALSE(r.whole);
  EXPECT_EQ(r.mesh_of(box).n_faces(), 2u);
  EXPECT_EQ(r.faces_left_out, 10u);
  EXPECT_NEAR(r.area_in_mm2, 2 * 400 + 4 * 100, 1e-9);
  EXPECT_NEAR(r.area_left_out_mm2, 400 + 4 * 100, 1e-9);
}

TEST(VisibleRegion, AFaceUnderAnOverhangIsLeftOut) {
  // Two horizontal plates facing up, one above the other and overlapping: the lower one's covered part is
  // left out, its uncovered part kept.
  engine::TriMesh m;
  auto plate = [&](double x0, double x1, double z) {
    const auto a = m.add_vertex({x0, -5, z}), b = m.add_vertex({x1, -5, z});
    const auto c = m.add_vertex({x1, 5, z}), d = m.add_vertex({x0, 5, z});
    m.add_face(a, b, c), m.add_face(a, c, d);
  };
  plate(0, 10, 0);   // lower, two faces centred at x ~ 3.3 and 6.7... both under the upper plate
  plate(-2, 12, 3);  // upper covers it
  plate(20, 30, 0);  // lower, not covered
  const auto r = engine::extract_visible_from_top(m);
  EXPECT_EQ(r.faces_left_out, 2u);
  EXPECT_EQ(r.mesh.n_faces(), 4u);
  EXPECT_NEAR(r.area_left_out_mm2, 100, 1e-9);
}

}  // namespace
