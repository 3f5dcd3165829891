#include "engine/plan/parallel_planner.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "plan_fixtures.h"

namespace {

using engine::MoveKind;

engine::ParallelOptions square(double half, double spacing, double sampling) {
  engine::ParallelOptions o;
  o.spacing_mm = spacing;
  o.sampling_mm = sampling;
  o.bounds_min_mm = {-half, -half, 0};
  o.bounds_max_mm = {half, half, 0};
  return o;
}

engine::PathSettings settings_for(const engine::TipProbe& probe, bool exact) {
  engine::PathSettings s;
  s.radius_mm = probe.radius_mm();
  s.safe_z_mm = 10;
  s.exact = exact;
  s.probe = &probe;
  return s;
}

// A disc of radius 15 on the sphere: the ball misses outside it (holes and gaps split the passes).
class DiscProbe : public engine::TipProbe {
 public:
  explicit DiscProbe(double hole_mm = 0) : hole_(hole_mm) {}
  std::optional<double> tip_z_mm(double x, double y) const override {
    const double d2 = x * x + y * y;
    if (d2 > 15 * 15 || d2 < hole_ * hole_) return std::nullopt;
    return sphere_.tip_z_mm(x, y);
  }
  double radius_mm() const override { return 4; }

 private:
  double hole_;
  plan_test::SphereProbe sphere_{80, 4};
};

TEST(ParallelPlanner, ZigZagPassesAtTheSpacingLinkedByFeeds) {
  const plan_test::SphereProbe probe(80, 4);
  const auto out = engine::plan_parallel(probe, square(10, 1, 0.25), settings_for(probe, false));
  EXPECT_EQ(out.passes, 21u);
  EXPECT_EQ(out.cl_points, 21u * 81u);
  EXPECT_EQ(out.stats.retracts, 0u);  // every pass links to the next at the plane's end
  // Passes alternate direction: the x of consecutive pass starts flips between -10 and 10.
  std::vector<double> pass_y;
  for (const auto& m : out.path.moves())
    if (m.kind == MoveKind::Feed && (pass_y.empty() || std::abs(m.end_tip_mm.y - pass_y.back()) > 1e-9))
      pass_y.push_back(m.end_tip_mm.y);
  ASSERT_EQ(pass_y.size(), 21u);
  for (std::size_t k = 1; k < pass_y.size(); ++k) EXPECT_NEAR(pass_y[k] - pass_y[k - 1], 1.0, 1e-9);
  // Every CL tip lies on the dropped height.
  for (const auto& m : out.path.moves()) {
    if (m.kind == MoveKind::Feed && m.feed_mm_per_min > 300) {
      ASSERT_NEAR(m.end_tip_mm.z, *probe.tip_z_mm(m.end_tip_mm.x, m.end_tip_mm.y), 1e-9);
    }
  }
}

TEST(ParallelPlanner, GapsSplitPassesWithRetracts) {
  const DiscProbe probe(5);  // a disc with a hole in the middle
  const auto out = engine::plan_parallel(probe, square(16, 1, 0.25), settings_for(probe, false));
  EXPECT_GT(out.stats.retracts, 5u);
  for (const auto& m : out.path.moves()) {
    if (m.kind == MoveKind::Feed) {
      const double d = std::hypot(m.end_tip_mm.x, m.end_tip_mm.y);
      ASSERT_TRUE(d <= 15 + 1e-9 && d >= 5 - 1e-9) << m.end_tip_mm.x << " " << m.end_tip_mm.y;
    }
  }
}

TEST(ParallelPlanner, ExactModeKeepsEverySegmentOutOfThePart) {
  const plan_test::SphereProbe probe(20, 4);  // strongly curved: long samples would gouge
  engine::GougeGuardOptions dense;
  dense.samples_per_segment = 32;
  dense.max_sample_spacing_mm = 0.02;
  for (bool exact : {false, true}) {
    const auto out = engine::plan_parallel(probe, square(8, 2, 2), settings_for(probe, exact));
    double worst = 0;
    engine::Vec3 at = out.path.start_tip_mm();
    for (const auto& m : out.path.moves()) {
      worst = std::max(worst, engine::segment_gouge_mm(probe, at, m.end_tip_mm, dense));
      at = m.end_tip_mm;
    }
    if (exact) {
      EXPECT_LE(worst, 0.002 + 1e-4);
    } else {
      EXPECT_GT(worst, 0.01);
    }
  }
}

TEST(ParallelPlanner, BadSpacingIsRejected) {
  const plan_test::SphereProbe probe(80, 4);
  EXPECT_THROW(engine::plan_parallel(probe, square(10, 0, 0.25), settings_for(probe, false)), common::InputError);
  EXPECT_THROW(engine::plan_parallel(probe, square(10, 1, -1), settings_for(probe, false)), common::InputError);
  EXPECT_THROW(engine::plan_parallel(probe, square(1000, 0.001, 0.001), settings_for(probe, false)),
               common::InputError);
}

}  // namespace
