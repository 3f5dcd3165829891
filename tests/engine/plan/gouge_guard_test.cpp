#include "engine/plan/gouge_guard.h"

#include <gtest/gtest.h>

#include "plan_fixtures.h"

namespace {

TEST(GougeGuard, ChordOfASphereDipsAndIsRefinedBelowTheTolerance) {
  const plan_test::SphereProbe probe(20, 4);
  const engine::Vec3 a{-3, 0, *probe.tip_z_mm(-3, 0)}, b{3, 0, *probe.tip_z_mm(3, 0)};
  engine::GougeGuardOptions o;
  // Sagitta of a 6 mm chord on the ball-centre sphere of radius 24: about 6^2 / (8 * 24) = 0.19 mm.
  EXPECT_NEAR(engine::segment_gouge_mm(probe, a, b, o), 0.1875, 0.01);
  std::vector<engine::Vec3> inserted;
  const double before = engine::refine_segment(probe, a, b, o, inserted);
  EXPECT_GT(before, 0.18);
  ASSERT_FALSE(inserted.empty());
  engine::GougeGuardOptions dense;
  dense.samples_per_segment = 200;
  engine::Vec3 at = a;
  inserted.push_back(b);
  for (const auto& p : inserted) {
    EXPECT_GT(p.x, at.x);  // in order from a to b
    EXPECT_LE(engine::segment_gouge_mm(probe, at, p, dense), o.tolerance_mm + 1e-5);
    at = p;
  }
}

// A chord that dips within half the tolerance needs no refining and is reported as no dip at all; one just
// past it is refined and reported at its depth.
TEST(GougeGuard, ADipWithinHalfTheToleranceIsLeftAloneAndOnePastItIsRefined) {
  const plan_test::SphereProbe probe(20, 4);
  engine::GougeGuardOptions o;
  const double threshold = o.refine_fraction * o.tolerance_mm;
  // Sagitta d^2 / (8 * 24) of a chord of the ball-centre sphere: 0.0006 mm at d = 0.34, 0.0015 mm at d = 0.54.
  const auto chord = [&](double half) {
    return std::pair{engine::Vec3{-half, 0, *probe.tip_z_mm(-half, 0)},
                     engine::Vec3{half, 0, *probe.tip_z_mm(half, 0)}};
  };
  const auto [a, b] = chord(0.17);
  ASSERT_LT(engine::segment_gouge_mm(probe, a, b, o), threshold);
  std::vector<engine::Vec3> inserted;
  EXPECT_EQ(engine::refine_segment(probe, a, b, o, inserted), 0);
  EXPECT_TRUE(inserted.empty());
  const auto [c, d] = chord(0.27);
  const double dip = engine::segment_gouge_mm(probe, c, d, o);
  ASSERT_GT(dip, threshold);
  EXPECT_DOUBLE_EQ(engine::refine_segment(probe, c, d, o, inserted), dip);
  EXPECT_FALSE(inserted.empty());
}

TEST(GougeGuard, ASegmentAboveThePartIsLeftAlone) {
  const plan_test::SphereProbe probe(20, 4);
  std::vector<engine::Vec3> inserted;
  EXPECT_EQ(engine::refine_segment(probe, {-3, 0, 5}, {3, 0, 5}, {}, inserted), 0);
  EXPECT_TRUE(inserted.empty());
}

TEST(GougeGuard, MissesOfTheProbeAreNoMaterial) {
  const plan_test::SphereProbe probe(5, 1);  // the ball misses beyond |xy| = 6
  std::vector<engine::Vec3> inserted;
  EXPECT_EQ(engine::refine_segment(probe, {-20, 0, -30}, {-10, 0, -30}, {}, inserted), 0);
}

}  // namespace
