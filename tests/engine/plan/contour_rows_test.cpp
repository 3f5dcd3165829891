#include "engine/plan/contour_rows.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/drop_cutter.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/plan/drop_cutter_probe.h"

namespace {

constexpr double kRadiusMm = 4, kSagMm = 0.002;

// The point of the CL surface over (x, y), with its exact contact.
engine::ContourPoint on_surface(const engine::TipProbe& probe, double x, double y) {
  engine::ContourPoint p;
  p.cl = {x, y, 0};
  p.interval_mm = 1.2;
  engine::redrop(p, probe);
  return p;
}

// How far the CL surface rises above the chord a-b at its middle (what the gouge guard would lift it by).
double lift_at_middle_mm(const engine::TipProbe& probe, const engine::ContourPoint& a, const engine::ContourPoint& b) {
  const engine::Vec3 m = (a.cl + b.cl) * 0.5;
  return *probe.tip_z_mm(m.x, m.y) + kRadiusMm - m.z;
}

// A roof: two planes meeting at a convex crease along y, which the ball rolls over on a cylinder of radius r.
// A straight step across it sags below that cylinder; split until no piece's chord sags more than the
// tolerance, each piece's middle measured by the drop-cutter.
TEST(ContourRows, AStepOverACreaseIsSplitUntilNoChordSagsMoreThanTheTolerance) {
  engine::GridSpec spec;
  spec.x_min_mm = spec.y_min_mm = -10;
  spec.x_max_mm = spec.y_max_mm = 10;
  spec.cells_x = spec.cells_y = 20;
  const auto roof = engine::make_height_field_mesh([](double x, double) { return 5 - 0.5 * std::abs(x); }, spec);
  const engine::DropCutter cutter(roof, kRadiusMm);
  const engine::DropCutterProbe probe(cutter);
  const engine::ContourPoint a = on_surface(probe, -1.0, 0), b = on_surface(probe, 1.0, 0);
  ASSERT_GT(lift_at_middle_mm(probe, a, b), 5 * kSagMm) << "the whole step sags: the case is meaningful";
  EXPECT_GT(engine::chord_sag_mm(a, b, kRadiusMm), kSagMm);

  std::vector<engine::ContourPoint> pieces{a};
  engine::append_split(pieces, a, b, kRadiusMm, kSagMm, INFINITY, probe);
  pieces.push_back(b);
  ASSERT_GT(pieces.size(), 3u);
  for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
    EXPECT_LT(pieces[k].cl.x, pieces[k + 1].cl.x) << "in order from a to b";
    EXPECT_LE(lift_at_middle_mm(probe, pieces[k], pieces[k + 1]), kSagMm + 1e-4) << k;
  }
  // On one plane nothing bends: no split.
  const engine::ContourPoint c = on_surface(probe, 3.0, 0), d = on_surface(probe, 5.0, 1.0);
  std::vector<engine::ContourPoint> flat;
  engine::append_split(flat, c, d, kRadiusMm, kSagMm, INFINITY, probe);
  EXPECT_TRUE(flat.empty());
  // The step limit halves a long step on a plane too.
  engine::append_split(flat, c, d, kRadiusMm, kSagMm, 0.9, probe);
  EXPECT_EQ(flat.size(), 3u);  // 2.45 mm in CL over 1.2 mm intervals: four pieces of 0.61
}

}  // namespace
