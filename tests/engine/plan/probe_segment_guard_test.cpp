#include "engine/plan/probe_segment_guard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plan_fixtures.h"

namespace {

// A chord of the ball-centre sphere (radius 20 + 4) of XY length c, centred on the pole: it dips c^2 / 192 mm
// below the tip surface at its middle.
struct Chord {
  engine::Vec3 a, b;
};
Chord chord(const plan_test::SphereProbe& probe, double c) {
  return {{-c / 2, 0, *probe.tip_z_mm(-c / 2, 0)}, {c / 2, 0, *probe.tip_z_mm(c / 2, 0)}};
}

TEST(ProbeSegmentGuard, RefusesAMergedLineWhoseSamplesDipMoreThanTheRefineFraction) {
  // The post's re-check uses the planner's sample spacing, which keeps dips between samples within
  // (1 - refine_fraction) x tolerance only if the samples themselves stay within refine_fraction x tolerance.
  const plan_test::SphereProbe probe(20, 4);
  engine::GougeGuardOptions o;  // tolerance 0.002, refine_fraction 0.5
  const engine::ProbeSegmentGuard guard(probe, o);
  const Chord deep = chord(probe, std::sqrt(0.0016 * 192));     // dips 0.0016 mm: under the tolerance, over half
  const Chord shallow = chord(probe, std::sqrt(0.0008 * 192));  // dips 0.0008 mm
  EXPECT_FALSE(guard.segment_clear(deep.a, deep.b));
  EXPECT_TRUE(guard.segment_clear(shallow.a, shallow.b));
}

TEST(ProbeSegmentGuard, EveryLineItAcceptsStaysWithinTheToleranceBetweenItsSamples) {
  // A tip surface bent as tightly as the ball allows (a ball-centre sphere of radius 1 + 4): between samples
  // a line dips up to s^2 / (8 x 5) = 0.0008 mm more than at them.
  const plan_test::SphereProbe probe(1, 4);
  engine::GougeGuardOptions o;
  const engine::ProbeSegmentGuard guard(probe, o);
  engine::GougeGuardOptions dense = o;
  dense.samples_per_segment = 400;
  int accepted = 0;
  for (double c = 0.05; c < 1.5; c += 0.01) {
    for (const double tilt : {0.0, 0.3, 0.7}) {  // lines off the pole too
      const double x0 = tilt * 4 - c / 2, x1 = tilt * 4 + c / 2;
      const engine::Vec3 a{x0, 1, *probe.tip_z_mm(x0, 1)}, b{x1, 1, *probe.tip_z_mm(x1, 1)};
      if (!guard.segment_clear(a, b)) continue;
      ++accepted;
      EXPECT_LE(engine::segment_gouge_mm(probe, a, b, dense), o.tolerance_mm) << c << " " << tilt;
    }
  }
  EXPECT_GT(accepted, 20);
}

}  // namespace
