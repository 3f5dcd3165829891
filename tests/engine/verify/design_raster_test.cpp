#include "engine/verify/design_raster.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"

namespace engine {
namespace {

TEST(DesignRasterTest, APlaneIsExactAtEveryCellCentreWithoutCracks) {
  GridSpec spec;
  spec.x_min_mm = -10, spec.x_max_mm = 10, spec.y_min_mm = -5, spec.y_max_mm = 5;
  spec.cells_x = 7, spec.cells_y = 3;
  spec.jitter = 0.3;
  const TriMesh mesh = make_height_field_mesh([](double x, double y) { return 0.3 * x - 0.2 * y + 1; }, spec);
  const ZMapGrid grid = ZMapGrid::covering(-10, 10, -5, 5, 0.1);
  const std::vector<double> top = rasterise_design(mesh, grid);
  for (int j = 0; j < grid.cells_y; ++j) {
    for (int i = 0; i < grid.cells_x; ++i) {
      const double expected = 0.3 * grid.x_mm(i) - 0.2 * grid.y_mm(j) + 1;
      ASSERT_FALSE(std::isnan(top[grid.index(i, j)])) << "crack at " << i << "," << j;
      EXPECT_NEAR(top[grid.index(i, j)], expected, 1e-9);
    }
  }
}

TEST(DesignRasterTest, NormalZIsTheCosineOfTheSlopeOfTheTopTriangle) {
  // A 30 degree flank (x < 0) beside a flat floor (x >= 0): each cell carries its own triangle's cos(slope).
  GridSpec spec;
  spec.x_min_mm = -10, spec.x_max_mm = 10, spec.y_min_mm = -5, spec.y_max_mm = 5;
  spec.cells_x = 20, spec.cells_y = 10;
  const double t = std::tan(30 * M_PI / 180);
  const TriMesh mesh = make_height_field_mesh([t](double x, double) { return x < 0 ? -t * x : 0.0; }, spec,
                                              [](double x, double) { return x < 8; });
  const ZMapGrid grid = ZMapGrid::covering(-10, 10, -5, 5, 0.25);
  std::vector<float> normal_z;
  const std::vector<double> top = rasterise_design(mesh, grid, &normal_z);
  ASSERT_EQ(normal_z.size(), grid.cell_count());
  for (int j = 0; j < grid.cells_y; ++j) {
    for (int i = 0; i < grid.cells_x; ++i) {
      const double x = grid.x_mm(i);
      const float nz = normal_z[grid.index(i, j)];
      if (x > 8.01) {
        EXPECT_TRUE(std::isnan(nz) && std::isnan(top[grid.index(i, j)])) << "off the part at x " << x;
      } else if (x < -0.01) {
        EXPECT_NEAR(nz, std::cos(30 * M_PI / 180), 1e-6) << "flank at x " << x;
      } else if (x > 0.01) {
        EXPECT_NEAR(nz, 1.0, 1e-6) << "floor at x " << x;
      }
    }
  }
}

TEST(DesignRasterTest, CellsOffThePartAreNaNAndBoundsAreTheVertices) {
  GridSpec spec;
  spec.x_min_mm = 0, spec.x_max_mm = 10, spec.y_min_mm = 0, spec.y_max_mm = 10;
  spec.cells_x = 10, spec.cells_y = 10;
  // A plate with the cells of x > 5 dropped: the right half of a wider grid is off the part.
  const TriMesh mesh =
      make_height_field_mesh([](double, double) { return 2.0; }, spec, [](double x, double) { return x < 5; });
  const MeshBounds b = mesh_bounds(mesh);
  EXPECT_EQ(b.x_max_mm, 5);
  EXPECT_EQ(b.z_min_mm, 2);
  const ZMapGrid grid = ZMapGrid::covering(0, 10, 0, 10, 0.5);
  const std::vector<double> top = rasterise_design(mesh, grid);
  EXPECT_EQ(top[grid.index(2, 2)], 2.0);
  EXPECT_TRUE(std::isnan(top[grid.index(15, 2)]));
}

TEST(DesignRasterTest, DomeFollowsItsFunctionWithinTheTriangulationError) {
  const TriMesh mesh = make_named_surface("dome", 200);
  const MeshBounds b = mesh_bounds(mesh);
  const ZMapGrid grid = ZMapGrid::covering(b.x_min_mm, b.x_max_mm, b.y_min_mm, b.y_max_mm, 0.5);
  const std::vector<double> top = rasterise_design(mesh, grid);
  double worst = 0;
  for (int j = 0; j < grid.cells_y; ++j) {
    for (int i = 0; i < grid.cells_x; ++i) {
      const double x = grid.x_mm(i), y = grid.y_mm(j);
      const double sphere = std::sqrt(80.0 * 80.0 - x * x - y * y);
      worst = std::max(worst, std::abs(top[grid.index(i, j)] - (sphere - 80.0)));
    }
  }
  // Linear triangles over 0.5 mm cells sag below the sphere by at most f'' d^2 / 8 with d the cell diagonal
  // and f'' = 80^2 / (80^2 - r^2)^1.5 = 0.122 /mm at the corners (r = 70.7): 0.0076 mm.
  EXPECT_LT(worst, 0.008);
  EXPECT_GT(worst, 0.0005);  // and the rasteriser really samples the triangles, not the function
}

TEST(DesignRasterTest, AnEmptyMeshIsAnInputError) { EXPECT_THROW(mesh_bounds(TriMesh()), common::InputError); }

}  // namespace
}  // namespace engine
