#include "engine/verify/verify_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/mesh/height_field_mesh.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

// Ball passes along the level lines of a plane tilted 40 degrees about Y, s = 1.2 mm apart on the plane: the
// scallop between them stands h = r - sqrt(r^2 - s^2 / 4) along the plane's normal, h / cos 40 along Z.
TEST(VerifyMoves, ReportsTheScallopOfAFlankAlongItsNormalAndAlongZ) {
  const double r = 4, s = 1.2, theta = 40 * M_PI / 180, cell = 0.05;
  const double h = r - std::sqrt(r * r - s * s / 4);  // 0.0454 mm
  GridSpec spec;
  spec.x_min_mm = 0, spec.x_max_mm = 20, spec.y_min_mm = 0, spec.y_max_mm = 10;
  spec.cells_x = 20, spec.cells_y = 10;
  const TriMesh plane = make_height_field_mesh([theta](double x, double) { return std::tan(theta) * x; }, spec);

  VerifyRequest request;
  request.radius_mm = r;
  request.allowance_mm = 0.05;
  request.grid_mm = cell;
  const Vec3 start = verify_start_tip_mm(plane, request);
  ToolPath path(start);
  path.move(rapid_to({-5, -6, start.z}));
  const Vec3 along_plane{std::cos(theta), 0, std::sin(theta)}, normal{-std::sin(theta), 0, std::cos(theta)};
  bool forward = true;
  for (double d = -4; d < 30; d += s) {  // contact points from before the part's edge to past its top
    const Vec3 centre = along_plane * d + normal * r;
    const Vec3 tip{centre.x, 0, centre.z - r};
    path.move(feed_to({tip.x, forward ? -6.0 : 16.0, tip.z}, 1000));
    path.move(feed_to({tip.x, forward ? 16.0 : -6.0, tip.z}, 1000));
    forward = !forward;
  }
  const VerifyResult result = verify_moves(plane, request, [&path](MoveSink& sink) { path.replay(sink); });
  const ErrorStats& st = result.stats;
  // A cell centre is within cell / 2 of the cusp, where the ball's slope across it is (s/2) / sqrt(r^2 - s^2/4).
  const double grid_error = cell / 2 * (s / 2) / std::sqrt(r * r - s * s / 4) / std::cos(theta) + 1e-6;
  EXPECT_NEAR(st.max_undercut_normal_mm, h, grid_error);
  EXPECT_NEAR(st.max_undercut_mm, h / std::cos(theta), grid_error);
  EXPECT_DOUBLE_EQ(st.within_allowance_normal_pct, 100.0);  // h < 0.05 along the normal...
  EXPECT_LT(st.within_allowance_pct, 99.0);                 // ...but 0.059 > 0.05 along Z by every cusp
  EXPECT_LT(st.max_overcut_mm, 1e-6);
}

}  // namespace
}  // namespace engine
