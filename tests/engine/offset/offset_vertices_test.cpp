// compute_vertex_intervals: which curvature the interval and the ball's fit are judged by.
#include "engine/offset/offset_vertices.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/mesh/height_field_mesh.h"

namespace {

using engine::CurvatureMeasure;
using engine::IntervalModel;

// A cylinder along y of signed radius R (> 0 a ridge, < 0 a groove), 4 mm wide, 0.1 mm cells.
engine::TriMesh cylinder(double radius_mm) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -2;
  grid.x_max_mm = grid.y_max_mm = 2;
  grid.cells_x = grid.cells_y = 40;
  const double r = std::abs(radius_mm), sign = radius_mm > 0 ? 1 : -1;
  return engine::make_height_field_mesh([=](double x, double) { return sign * std::sqrt(r * r - x * x); }, grid);
}

// The value at the design vertex nearest to the origin.
template <typename T>
T at_centre(const engine::TriMesh& mesh, const std::vector<T>& values) {
  std::size_t best = 0;
  double best_d = 1e300;
  for (const auto v : mesh.vertices()) {
    const double d = std::hypot(mesh.point(v)[0], mesh.point(v)[1]);
    if (d < best_d) best_d = d, best = static_cast<std::size_t>(v.idx());
  }
  return values[best];
}

TEST(VertexIntervals, OnARidgeTheIntervalIsJudgedByTheConvexDirection) {
  // Ridge R 10, ball r 4, h 0.05: across it L(10); Eq. 1's mean (R 20) would allow L(20), which leaves
  // (L(20) / L(10))^2 = 1.14 h across the ridge.
  const engine::TriMesh mesh = cylinder(10);
  const auto principal = engine::compute_vertex_intervals(mesh, 4, 0.05, IntervalModel::exact_eq2);
  const auto mean = engine::compute_vertex_intervals(mesh, 4, 0.05, IntervalModel::exact_eq2, CurvatureMeasure::mean);
  const double l10 = engine::path_interval_mm(4, 0.05, 10, IntervalModel::exact_eq2);
  const double l20 = engine::path_interval_mm(4, 0.05, 20, IntervalModel::exact_eq2);
  EXPECT_NEAR(at_centre(mesh, principal.curvature_radius_mm), 10, 0.2);
  EXPECT_NEAR(at_centre(mesh, principal.interval_mm), l10, 0.002);
  EXPECT_NEAR(at_centre(mesh, mean.curvature_radius_mm), 20, 0.4);
  EXPECT_NEAR(at_centre(mesh, mean.interval_mm), l20, 0.002);
}

TEST(VertexIntervals, AGrooveNarrowerThanTheBallIsFlaggedByItsConcaveDirection) {
  // Groove R 3 under a ball of r 4: the ball cannot reach its bottom. The mean radius is -6, which a 4 mm
  // ball would fit, so only the concave direction tells.
  const engine::TriMesh mesh = cylinder(-3);
  const auto principal = engine::compute_vertex_intervals(mesh, 4, 0.05, IntervalModel::exact_eq2);
  const auto mean = engine::compute_vertex_intervals(mesh, 4, 0.05, IntervalModel::exact_eq2, CurvatureMeasure::mean);
  EXPECT_EQ(at_centre(mesh, principal.concave_unreachable), 1);
  EXPECT_GT(principal.concave_flags, mesh.n_vertices() / 2);
  EXPECT_EQ(at_centre(mesh, mean.concave_unreachable), 0);
  // Along the groove the surface is straight: the interval is the flat one, not the groove's wider one.
  EXPECT_GT(std::abs(at_centre(mesh, principal.curvature_radius_mm)), 1e6);
}

}  // namespace
