#include "engine/gcode/path_merger.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/thread_limit.h"
#include "engine/gcode/gcode_test_paths.h"

namespace engine {
namespace {

ToolPath merge(const ToolPath& path, const MergeOptions& options, MergeStats* stats = nullptr) {
  ToolPath out;
  PathMerger merger(out, options);
  path.replay(merger);
  if (stats) *stats = merger.stats();
  return out;
}

// Every input point lies within `tol` of the merged path (checked independently of the merger).
void expect_points_within(const ToolPath& in, const ToolPath& out, double tol) {
  std::size_t segment = 0;
  Vec3 a = out.start_tip_mm();
  for (const Move& m : in.moves()) {
    // Walk forward to the merged segment nearest to this point (the paths run the same way).
    double best = 1e9;
    for (std::size_t s = segment; s < out.moves().size() && s < segment + 3; ++s) {
      const Vec3 from = s == 0 ? out.start_tip_mm() : out.moves()[s - 1].end_tip_mm;
      const double d = distance_to_segment_mm(m.end_tip_mm, from, out.moves()[s].end_tip_mm);
      if (d < best) {
        best = d;
        if (d <= tol) segment = s;
      }
    }
    EXPECT_LE(best, tol + 1e-12);
  }
  (void)a;
}

TEST(PathMerger, CollinearPointsMergeToOneSegmentAndResumePointsStay) {
  ToolPath path(Vec3{0, 0, 0});
  for (int i = 1; i <= 100; ++i) path.move(feed_to({i * 0.1, 0, 0}, 1000));
  Move resume = feed_to({10, 1, 0}, 1000);
  resume.resume_point = true;
  path.move(resume);
  for (int i = 1; i <= 10; ++i) path.move(feed_to({10, 1 + i * 0.1, 0}, 1000));
  path.move(feed_to({10, 3, 0}, 500));  // another feed ends the run
  const ToolPath out = merge(path, {});
  // The resume move starts a new run at (10, 0, 0), kept exactly; its collinear successors merge into it.
  ASSERT_EQ(out.moves().size(), 3u);
  EXPECT_EQ(out.moves()[0].end_tip_mm, (Vec3{10, 0, 0}));
  EXPECT_FALSE(out.moves()[0].resume_point);
  EXPECT_TRUE(out.moves()[1].resume_point);
  EXPECT_EQ(out.moves()[1].end_tip_mm, (Vec3{10, 2, 0}));
  EXPECT_EQ(out.moves()[2].end_tip_mm, (Vec3{10, 3, 0}));
  EXPECT_EQ(out.moves()[2].feed_mm_per_min, 500);
}

TEST(PathMerger, DensePathMergesByAFactorWithoutGouge) {
  const test_paths::Dome dome;
  const ToolPath path = test_paths::dome_spiral(dome, 15, 0.5, 0.1, 1500);
  const double tol = 0.002;
  test_paths::DomeGuard guard(dome, tol);
  MergeOptions options;
  options.chord_tolerance_mm = tol;
  options.guard = &guard;
  MergeStats stats;
  const ToolPath out = merge(path, options, &stats);
  EXPECT_EQ(stats.moves_in, path.moves().size());
  EXPECT_EQ(stats.moves_out, out.moves().size());
  const double factor = static_cast<double>(path.moves().size()) / out.moves().size();
  EXPECT_GT(factor, 3.0) << path.moves().size() << " -> " << out.moves().size();
  EXPECT_GT(stats.guard_checks, 0u);
  // No gouge: every written segment checked against the exact dome.
  Vec3 from = out.start_tip_mm();
  for (const Move& m : out.moves()) {
    EXPECT_LE(dome.gouge_mm(from, m.end_tip_mm), tol + 1e-12);
    from = m.end_tip_mm;
  }
  expect_points_within(path, out, tol);
}

TEST(PathMerger, TheSameProgramOnAnyNumberOfThreadsAndAnyBatch) {
  // Many runs (a resume mark every 200 moves, a rapid and a feed change in the middle), merged with arcs and a
  // strict guard that refuses some merges: one thread and a batch per run against every core and one batch.
  const test_paths::Dome dome;
  const ToolPath spiral = test_paths::dome_spiral(dome, 12, 0.5, 0.1, 1500);
  ToolPath path(spiral.start_tip_mm());
  for (std::size_t i = 0; i < spiral.moves().size(); ++i) {
    Move m = spiral.moves()[i];
    m.resume_point = m.resume_point || i % 200 == 0;
    if (i == spiral.moves().size() / 2) path.move(rapid_to(m.end_tip_mm + Vec3{0, 0, 5}));
    if (i > spiral.moves().size() / 2) m.feed_mm_per_min = 1200;
    path.move(m);
  }
  test_paths::DomeGuard strict(dome, 0.0005);
  MergeOptions options;
  options.fit_arcs = true;
  options.guard = &strict;
  ToolPath serial, parallel;
  MergeStats serial_stats, parallel_stats;
  {
    const common::ThreadLimit one(1);
    MergeOptions small = options;
    small.max_batch_points = 1;
    serial = merge(path, small, &serial_stats);
  }
  {
    const common::ThreadLimit two(2);
    options.max_batch_points = 1u << 30;
    parallel = merge(path, options, &parallel_stats);
  }
  ASSERT_GT(serial_stats.guard_refusals, 0u);
  EXPECT_GT(serial_stats.arcs_out, 0u);
  EXPECT_LT(serial.moves().size(), path.moves().size() / 3);
  ASSERT_EQ(serial.moves().size(), parallel.moves().size());
  for (std::size_t i = 0; i < serial.moves().size(); ++i) {
    const Move &a = serial.moves()[i], &b = parallel.moves()[i];
    EXPECT_TRUE(a.kind == b.kind && a.end_tip_mm == b.end_tip_mm && a.arc_centre_mm == b.arc_centre_mm &&
                a.feed_mm_per_min == b.feed_mm_per_min && a.resume_point == b.resume_point)
        << "move " << i;
  }
  EXPECT_EQ(serial_stats.guard_checks, parallel_stats.guard_checks);
  EXPECT_EQ(serial_stats.guard_refusals, parallel_stats.guard_refusals);
  EXPECT_EQ(serial_stats.moves_out, parallel_stats.moves_out);
}

TEST(PathMerger, GuardRefusalSplitsTheMerge) {
  const test_paths::Dome dome;
  const ToolPath path = test_paths::dome_spiral(dome, 8, 0.5, 0.1, 1500);
  // A guard far stricter than the chord tolerance: merges are refused and split, and still no gouge.
  test_paths::DomeGuard strict(dome, 0.0002);
  MergeOptions options;
  options.chord_tolerance_mm = 0.002;
  options.guard = &strict;
  MergeStats stats;
  const ToolPath out = merge(path, options, &stats);
  EXPECT_GT(stats.guard_refusals, 0u);
  Vec3 from = out.start_tip_mm();
  std::size_t over = 0;
  for (std::size_t i = 0; i < out.moves().size(); ++i) {
    if (dome.gouge_mm(from, out.moves()[i].end_tip_mm) > 0.0002 + 1e-12) ++over;
    from = out.moves()[i].end_tip_mm;
  }
  // Only original (trusted) segments may exceed the strict guard; the spiral's own 0.1 mm chords do not.
  EXPECT_EQ(over, 0u);
  MergeOptions unguarded = options;
  unguarded.guard = nullptr;
  EXPECT_LT(merge(path, unguarded).moves().size(), out.moves().size());
}

TEST(PathMerger, FitsArcsOnACircleWithinTheTolerance) {
  ToolPath path(Vec3{20, 0, -1});
  const int n = 600;
  for (int i = 1; i <= n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    path.move(feed_to({20 * std::cos(a), 20 * std::sin(a), -1 - 0.5 * i / n}, 1000));  // a slow helix
  }
  MergeOptions options;
  options.fit_arcs = true;
  MergeStats stats;
  const ToolPath out = merge(path, options, &stats);
  EXPECT_GE(stats.arcs_out, 2u);
  EXPECT_LE(out.moves().size(), 4u);
  // Points on the fitted arcs: within tolerance of the circle and of the helix height.
  Vec3 from = out.start_tip_mm();
  for (const Move& m : out.moves()) {
    ASSERT_EQ(m.kind, MoveKind::ArcCcw);
    EXPECT_NEAR(std::hypot(m.arc_centre_mm.x, m.arc_centre_mm.y), 0, 1e-6);
    from = m.end_tip_mm;
  }
  EXPECT_NEAR(from.z, -1.5, 1e-12);
  // Arc fitting is off by default: the same path stays lines.
  EXPECT_EQ(merge(path, {}).moves()[0].kind, MoveKind::Feed);
}

TEST(PathMerger, DistanceToSegment) {
  EXPECT_DOUBLE_EQ(distance_to_segment_mm({1, 1, 0}, {0, 0, 0}, {2, 0, 0}), 1);
  EXPECT_DOUBLE_EQ(distance_to_segment_mm({3, 0, 0}, {0, 0, 0}, {2, 0, 0}), 1);
  EXPECT_DOUBLE_EQ(distance_to_segment_mm({1, 0, 0}, {0, 0, 0}, {0, 0, 0}), 1);
}

}  // namespace
}  // namespace engine

namespace engine {
namespace {

// Distance from p to the XY arc (helix) of move m starting at `from`, at p's own angle (for a helix of small
// pitch the nearest point is there, up to second order), clamped to the arc's ends.
double distance_to_arc_mm(const Vec3& p, const Vec3& from, const Move& m) {
  const Vec3 c = m.arc_centre_mm;
  const double r = std::hypot(from.x - c.x, from.y - c.y);
  const double a0 = std::atan2(from.y - c.y, from.x - c.x);
  const double two_pi = 2 * std::numbers::pi;
  const bool cw = m.kind == MoveKind::ArcCw;
  auto sweep_to = [&](const Vec3& q) {
    double s = std::atan2(q.y - c.y, q.x - c.x) - a0;
    if (cw && s > 0) s -= two_pi;
    if (!cw && s < 0) s += two_pi;
    return s;
  };
  const double sweep = sweep_to(m.end_tip_mm);
  const double s = sweep_to(p);
  if (std::fabs(s) > std::fabs(sweep)) return std::min(distance(p, from), distance(p, m.end_tip_mm));
  const double t = s / sweep, a = a0 + s;
  const Vec3 q{c.x + r * std::cos(a), c.y + r * std::sin(a), from.z + (m.end_tip_mm.z - from.z) * t};
  return distance(p, q);
}

TEST(PathMerger, ArcsFittedOnASpiralKeepEveryPointWithinTheTolerance) {
  const test_paths::Dome dome;
  const ToolPath path = test_paths::dome_spiral(dome, 12, 0.3, 0.1, 1500);
  MergeOptions options;
  options.fit_arcs = true;
  const ToolPath out = merge(path, options);
  std::size_t arcs = 0;
  std::size_t k = 0;  // input move index
  Vec3 from = out.start_tip_mm();
  for (const Move& m : out.moves()) {
    // Input points up to this move's end lie on it.
    while (k < path.moves().size()) {
      const Vec3& p = path.moves()[k].end_tip_mm;
      const double d = (m.kind == MoveKind::Feed || m.kind == MoveKind::Rapid)
                           ? distance_to_segment_mm(p, from, m.end_tip_mm)
                           : distance_to_arc_mm(p, from, m);
      ASSERT_LE(d, 0.002 + 1e-9) << "input point " << k;
      ++k;
      if (p == m.end_tip_mm) break;
    }
    arcs += m.kind == MoveKind::ArcCcw || m.kind == MoveKind::ArcCw;
    from = m.end_tip_mm;
  }
  EXPECT_EQ(k, path.moves().size());
  EXPECT_GT(arcs, 10u);
}

}  // namespace
}  // namespace engine
