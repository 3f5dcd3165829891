#include "engine/plan/level_loops.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/mesh/height_field_mesh.h"

namespace {

// A flat plate 40 mm across whose field is 10 - (distance from the centre) / 2: the level of value c is the
// circle of radius 20 - 2 c, and the field rises inwards.
struct RadialPlate {
  engine::TriMesh mesh;
  std::vector<engine::OffsetVertexData> data;
  std::vector<double> field;
  RadialPlate() {
    engine::GridSpec spec;
    spec.x_min_mm = spec.y_min_mm = -20;
    spec.x_max_mm = spec.y_max_mm = 20;
    spec.cells_x = spec.cells_y = 80;
    mesh = engine::make_height_field_mesh([](double, double) { return 0.0; }, spec);
    for (const auto v : mesh.vertices()) {
      const auto p = mesh.point(v);
      engine::OffsetVertexData d;
      d.contact = {p[0], p[1], p[2]};
      d.interval_mm = 1;
      data.push_back(d);
      field.push_back(10 - std::hypot(p[0], p[1]) / 2);
    }
  }
};

// Twice the signed area in XY (positive: counter-clockwise).
double signed_area2(const engine::LevelLoop& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.points.size(); ++i) {
    const auto& p = loop.points[i].cl_mm;
    const auto& q = loop.points[(i + 1) % loop.points.size()].cl_mm;
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

TEST(LevelLoops, ARadialFieldGivesOneClosedCircleALevelWithTheHigherFieldOnTheRight) {
  const RadialPlate plate;
  const auto loops = engine::extract_level_loops(plate.mesh, plate.data, plate.field, 1.5);
  // Values 1.5, 3, ..., 9 lie inside the plate (10 at the centre; the inscribed circle reaches value 0).
  ASSERT_EQ(loops.size(), 6u);
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const auto& loop = loops[k];
    EXPECT_EQ(loop.level, k + 1);
    const double radius = 20 - 2 * 1.5 * static_cast<double>(loop.level);
    for (const auto& p : loop.points) {
      // Linear along a 0.5 mm edge of a field that is linear in the radius: off the circle by under a tenth.
      EXPECT_NEAR(std::hypot(p.cl_mm.x, p.cl_mm.y), radius, 0.02) << "level " << loop.level;
      EXPECT_DOUBLE_EQ(p.interval_mm, 1.0);
    }
    // The loop goes round once: its area is the circle's, and it runs clockwise (the higher field inside,
    // on the right), as the boundary loops do.
    EXPECT_NEAR(-signed_area2(loop) / 2, M_PI * radius * radius, 0.02 * M_PI * radius * radius);
    for (std::size_t i = 0; i < loop.points.size(); ++i)
      EXPECT_LT(engine::distance(loop.points[i].cl_mm, loop.points[(i + 1) % loop.points.size()].cl_mm), 0.75);
  }
}

TEST(LevelLoops, MaxLevelStopsTheExtractionAndAFieldBelowTheSpacingHasNone) {
  const RadialPlate plate;
  const auto first = engine::extract_level_loops(plate.mesh, plate.data, plate.field, 1.5, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].level, 1u);
  EXPECT_TRUE(engine::extract_level_loops(plate.mesh, plate.data, plate.field, 11).empty());
  EXPECT_TRUE(engine::extract_level_loops(plate.mesh, plate.data, plate.field, 0).empty());
}

}  // namespace
