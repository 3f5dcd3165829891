#include "engine/mesh/height_field_mesh.h"

#include <gtest/gtest.h>

namespace {

TEST(HeightFieldMesh, GridHasTwoFacesPerCellFacingUp) {
  engine::GridSpec grid;
  grid.cells_x = 4;
  grid.cells_y = 3;
  auto mesh = engine::make_height_field_mesh([](double x, double) { return 0.1 * x; }, grid);
  EXPECT_EQ(mesh.n_faces(), 24u);
  EXPECT_EQ(mesh.n_vertices(), 20u);
  for (auto f : mesh.faces()) EXPECT_GT(mesh.normal(f)[2], 0.9);
}

TEST(HeightFieldMesh, FilterMakesSeparateAreasAndHoles) {
  auto two = engine::make_named_surface("two-areas", 20);
  auto full = engine::make_named_surface("dome", 20);
  EXPECT_LT(two.n_faces(), full.n_faces());
  // The two areas share no vertex: no vertex lies in the removed band |x| <= 10 except on its border.
  for (auto v : two.vertices()) EXPECT_GE(std::abs(two.point(v)[0]), 10.0 - 1e-9);
  auto holed = engine::make_named_surface("holed", 20);
  for (auto f : holed.faces()) {
    const auto c = holed.calc_face_centroid(f);
    EXPECT_GT(c[0] * c[0] + c[1] * c[1], 15.0 * 15.0 - 1e-9);
  }
}

TEST(HeightFieldMesh, EveryNamedSurfaceBuilds) {
  for (const auto& name : engine::named_surfaces()) {
    auto mesh = engine::make_named_surface(name, 10);
    EXPECT_GT(mesh.n_faces(), 50u) << name;
  }
  EXPECT_THROW(engine::make_named_surface("teapot", 10), std::invalid_argument);
}

}  // namespace
