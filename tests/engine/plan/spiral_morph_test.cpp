#include "engine/plan/spiral_morph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using engine::ContourPoint;
using engine::Vec3;

constexpr double kIntervalMm = 1.2;

ContourPoint at(double x, double y) { return {{x, y, 0}, {x, y, -4}, kIntervalMm, 0}; }

// A circle of `n` points, counter-clockwise from angle `phase`.
std::vector<ContourPoint> circle(double radius_mm, int n, double phase = 0) {
  std::vector<ContourPoint> loop;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * std::numbers::pi * i / n;
    loop.push_back(at(radius_mm * std::cos(a), radius_mm * std::sin(a)));
  }
  return loop;
}

// A square of half-side `half_mm`, counter-clockwise, `per_side` points a side, from its corner (-h, -h).
std::vector<ContourPoint> square(double half_mm, int per_side) {
  std::vector<ContourPoint> loop;
  const double c[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < per_side; ++i) {
      const double t = static_cast<double>(i) / per_side;
      loop.push_back(
          at(half_mm * (c[s][0] + (c[s + 1][0] - c[s][0]) * t), half_mm * (c[s][1] + (c[s + 1][1] - c[s][1]) * t)));
    }
  return loop;
}

double radius_of(const ContourPoint& p) { return std::hypot(p.cl.x, p.cl.y); }

TEST(SpiralMorph, ARingStartsAtItsStartAndItsParameterRisesBelowOne) {
  const auto ring = engine::ring_from_start(circle(10, 40), 7);
  ASSERT_EQ(ring.points.size(), 40u);
  EXPECT_EQ(ring.param.front(), 0.0);
  for (std::size_t k = 1; k < ring.param.size(); ++k) EXPECT_GT(ring.param[k], ring.param[k - 1]);
  EXPECT_LT(ring.param.back(), 1.0);
  EXPECT_NEAR(ring.param[10], 0.25, 1e-9);  // a quarter of the way round
}

// Between concentric circles 1 mm apart the revolution runs from the outer one to the inner one with its
// radius falling steadily (monotone progress), in steps no longer than the points' own, and the next
// revolution begins where it ends (continuity).
TEST(SpiralMorph, ARevolutionRunsSteadilyFromOneLevelToTheNextAndTheNextBeginsWhereItEnds) {
  const auto outer = engine::ring_from_start(circle(20, 120), 0);
  std::vector<ContourPoint> feet1, feet2;
  const auto middle = engine::inherit_ring(outer, circle(19, 114, 0.3), 2, &feet1);
  const auto rev1 = engine::morph_revolution(middle, feet1);
  const auto inner = engine::inherit_ring(middle, circle(18, 108, 1.1), 2, &feet2);
  const auto rev2 = engine::morph_revolution(inner, feet2);
  ASSERT_FALSE(rev1.empty());
  EXPECT_NEAR(radius_of(rev1.front()), 20, 0.02);
  EXPECT_NEAR(radius_of(rev1.back()), 19, 0.02);
  for (std::size_t k = 1; k < rev1.size(); ++k) {
    EXPECT_LE(radius_of(rev1[k]), radius_of(rev1[k - 1]) + 1e-9) << k;
    EXPECT_LT(engine::distance(rev1[k].cl, rev1[k - 1].cl), 1.2) << k;
  }
  EXPECT_LT(engine::distance(rev1.back().cl, rev2.front().cl), 1.2);
  // One level apart all round: at every angle the second revolution lies 1 mm inside the first (at the seam,
  // where the first ends as the second begins, against the first's turn outside it).
  for (const ContourPoint& p : rev2) {
    const double angle = std::atan2(p.cl.y, p.cl.x);
    double nearest = INFINITY;
    for (const ContourPoint& q : rev1)
      if (std::abs(std::remainder(std::atan2(q.cl.y, q.cl.x) - angle, 2 * std::numbers::pi)) < 0.03 &&
          radius_of(q) > radius_of(p) + 0.5)
        nearest = std::min(nearest, radius_of(q) - radius_of(p));
    if (std::isfinite(nearest)) {
      EXPECT_NEAR(nearest, 1.0, 0.06) << angle;
    }
  }
}

// At a corner the inner square's corner is as near two sides of the outer one: its feet jump from one side
// to the other. The revolution pairs the outer corner with it and turns the corner as both squares do
// (a point on the diagonal), instead of cutting across it.
TEST(SpiralMorph, ARevolutionTurnsTheCornersOfSquareLevels) {
  const auto outer = engine::ring_from_start(square(10, 20), 0);
  std::vector<ContourPoint> feet;
  const auto inner = engine::inherit_ring(outer, square(9, 18), 2, &feet);
  const auto rev = engine::morph_revolution(inner, feet);
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      double on_diagonal = INFINITY;
      for (const ContourPoint& p : rev)
        if (p.cl.x * sx > 8.9 && p.cl.y * sy > 8.9)
          on_diagonal = std::min(on_diagonal, std::abs(p.cl.x * sx - p.cl.y * sy));
      EXPECT_LT(on_diagonal, 0.05) << sx << " " << sy;
    }
  for (const ContourPoint& p : rev) {
    const double chebyshev = std::max(std::abs(p.cl.x), std::abs(p.cl.y));
    EXPECT_GE(chebyshev, 9 - 1e-9);
    EXPECT_LE(chebyshev, 10 + 1e-9);
  }
}

TEST(SpiralMorph, AnInnerLoopRunningTheOtherWayIsTurnedRound) {
  const auto outer = engine::ring_from_start(circle(20, 120), 0);
  auto reversed = circle(19, 114);
  std::reverse(reversed.begin(), reversed.end());
  std::vector<ContourPoint> feet;
  const auto inner = engine::inherit_ring(outer, reversed, 2, &feet);
  for (std::size_t k = 1; k < inner.param.size(); ++k) EXPECT_GE(inner.param[k], inner.param[k - 1]);
  EXPECT_GT(inner.param.back(), 0.95);
  // Counter-clockwise, as the outer loop.
  const Vec3 a = inner.points[0].cl, b = inner.points[10].cl;
  EXPECT_GT(a.x * b.y - a.y * b.x, 0);
}

}  // namespace
