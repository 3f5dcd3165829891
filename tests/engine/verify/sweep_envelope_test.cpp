#include "engine/verify/sweep_envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace engine {
namespace {

// Brute force: the lowest surface point over many samples of the move parameter.
template <typename TipAt>
double sampled_envelope(const CutterProfile& profile, double qx, double qy, TipAt tip_at, int samples) {
  double best = kNotReached;
  for (int k = 0; k <= samples; ++k) {
    const Vec3 p = tip_at(static_cast<double>(k) / samples);
    const double d = std::hypot(qx - p.x, qy - p.y);
    if (d <= profile.radius_mm()) best = std::min(best, p.z + profile.height_mm(d));
  }
  return best;
}

TEST(BallLineSweepTest, ClosedFormCapsuleMatchesGenericConvexMinimum) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  const BallCutter ball(2.0);
  int reached = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    const Vec3 b = trial % 5 == 0 ? Vec3{a.x, a.y, u(rng)} : Vec3{u(rng), u(rng), u(rng)};  // some plunges
    const double qx = u(rng), qy = u(rng);
    const double closed = BallLineSweep(2.0, a, b).envelope_mm(qx, qy);
    const double generic = line_envelope_mm(ball, qx, qy, a, b);
    if (generic == kNotReached) {
      EXPECT_EQ(closed, kNotReached);
      continue;
    }
    ++reached;
    EXPECT_NEAR(closed, generic, 1e-7) << "trial " << trial;
  }
  EXPECT_GT(reached, 1000);
}

TEST(BallLineSweepTest, CylinderRowRangesHoldEveryPointWhereTheCylinderIsValid) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  int valid_points = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    const double len = trial % 2 == 0 ? 0.05 : 3.0;  // short moves like a dense program, and long ones
    Vec3 b = a + Vec3{u(rng), u(rng), u(rng)} * (len / 3);
    if (trial % 3 == 0) b.z = a.z;  // level moves: t is linear in x, a double root
    const BallLineSweep sweep(2.0, a, b);
    for (int row = 0; row < 40; ++row) {
      const double y = -5 + row * 0.25;
      double lo[3], hi[3];
      const int pieces = sweep.cylinder_x_ranges(y, lo, hi);
      for (int k = 0; k < 2000; ++k) {
        const double x = -6 + k * 0.006;
        if (sweep.cylinder_mm(x, y) == kNotReached) continue;
        ++valid_points;
        bool inside = false;
        for (int p = 0; p < pieces; ++p) inside = inside || (x >= lo[p] - 1e-9 && x <= hi[p] + 1e-9);
        EXPECT_TRUE(inside) << "trial " << trial << " y " << y << " x " << x;
      }
    }
  }
  EXPECT_GT(valid_points, 10000);
}

TEST(BallLineSweepTest, HorizontalMoveLeavesACylindricalGroove) {
  const BallLineSweep sweep(4.0, {0, 0, 0}, {10, 0, 0});
  EXPECT_NEAR(sweep.envelope_mm(5, 0), 0, 1e-12);
  EXPECT_NEAR(sweep.envelope_mm(5, 2), 4 - std::sqrt(12.0), 1e-12);
  EXPECT_EQ(sweep.envelope_mm(5, 4.1), kNotReached);
  EXPECT_NEAR(sweep.envelope_mm(12, 0), 4 - std::sqrt(12.0), 1e-12);  // past the end: the end ball
}

TEST(LineEnvelopeTest, FlatAndBullNoseMatchDenseSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  const FlatCutter flat(1.5);
  const BullNoseCutter bull(2.0, 0.5);
  for (const CutterProfile* profile :
       {static_cast<const CutterProfile*>(&flat), static_cast<const CutterProfile*>(&bull)}) {
    for (int trial = 0; trial < 300; ++trial) {
      const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
      const double qx = u(rng), qy = u(rng);
      const double exact = line_envelope_mm(*profile, qx, qy, a, b);
      const double sampled = sampled_envelope(
          *profile, qx, qy, [&](double t) { return a + (b - a) * t; }, 20000);
      if (sampled == kNotReached) continue;  // may still be reached between samples
      ASSERT_NE(exact, kNotReached) << profile->name();
      EXPECT_LE(exact, sampled + 1e-9) << profile->name();
      EXPECT_NEAR(exact, sampled, 2e-3) << profile->name() << " trial " << trial;
    }
  }
}

TEST(ArcEnvelopeTest, PlanarArcIsExactAndRespectsTheSweptAngles) {
  const BallCutter ball(1.0);
  // G3 quarter circle about the origin, radius 10, from (10, 0) to (0, 10) at z = 0.
  const ArcSweep arc = ArcSweep::from_move({10, 0, 0}, arc_to(false, {0, 10, 0}, {0, 0, 0}, 500));
  EXPECT_NEAR(arc.sweep_rad, std::numbers::pi / 2, 1e-12);
  const double c = std::cos(std::numbers::pi / 4), s = std::sin(std::numbers::pi / 4);
  EXPECT_NEAR(arc_envelope_mm(ball, 10.5 * c, 10.5 * s, arc), 1 - std::sqrt(0.75), 1e-12);
  EXPECT_EQ(arc_envelope_mm(ball, -10 * c, -10 * s, arc), kNotReached);  // opposite side: not swept
  // The same quarter as G2 goes the other way round: three quarters, through (0, -10).
  const ArcSweep cw = ArcSweep::from_move({10, 0, 0}, arc_to(true, {0, 10, 0}, {0, 0, 0}, 500));
  EXPECT_NEAR(cw.sweep_rad, -1.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(arc_envelope_mm(ball, 0, -10, cw), 0, 1e-12);
  EXPECT_EQ(arc_envelope_mm(ball, 10.5 * c, 10.5 * s, cw), kNotReached);
}

TEST(ArcEnvelopeTest, HelicalArcMatchesDenseSampling) {
  const BallCutter ball(2.0);
  const ArcSweep arc = ArcSweep::from_move({5, 0, 3}, arc_to(false, {-5, 0, -1}, {0, 0, 0}, 500));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-7, 7);
  int reached = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const double qx = u(rng), qy = u(rng);
    const double sampled = sampled_envelope(
        ball, qx, qy, [&](double t) { return arc.point_mm(t); }, 100000);
    const double exact = arc_envelope_mm(ball, qx, qy, arc);
    if (sampled == kNotReached) continue;
    ++reached;
    EXPECT_LE(exact, sampled + 1e-9) << qx << " " << qy;
    EXPECT_NEAR(exact, sampled, 1e-4) << qx << " " << qy;
  }
  EXPECT_GT(reached, 20);
}

}  // namespace
}  // namespace engine
