#pragma once
// Tool paths for the G-code tests: a dense spiral on a dome (the planner's kind of path) and a parallel
// raster with retracts, both in tool-tip coordinates, plus the dome's exact gouge measure.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/gcode/segment_guard.h"
#include "engine/toolpath/tool_path.h"

namespace engine::test_paths {

// A sphere of radius R centred at (0, 0, -R + top_z) machined with a ball of radius r: the ball centre lies
// on the sphere of radius R + r, so the tip is at centre - r.
struct Dome {
  double radius_mm = 50;
  double top_z_mm = 0;
  double ball_radius_mm = 4;
  Vec3 centre() const { return {0, 0, top_z_mm - radius_mm}; }
  double tip_z(double x, double y) const {
    const double rr = radius_mm + ball_radius_mm;
    return centre().z + std::sqrt(rr * rr - x * x - y * y) - ball_radius_mm;
  }
  // Deepest cut below the dome of a straight tip move a->b: how far the ball centre segment enters the
  // offset sphere (closest approach of the centre to the segment, analytically).
  double gouge_mm(const Vec3& a, const Vec3& b) const {
    const Vec3 lift{0, 0, ball_radius_mm};
    const Vec3 p = a + lift, q = b + lift, c = centre();
    const Vec3 d = q - p;
    const double len2 = d.dot(d);
    const double t = len2 > 0 ? std::clamp((c - p).dot(d) / len2, 0.0, 1.0) : 0.0;
    return std::max(0.0, radius_mm + ball_radius_mm - distance(c, p + d * t));
  }
};

class DomeGuard : public SegmentGuard {
 public:
  DomeGuard(Dome dome, double gouge_tolerance_mm) : dome_(dome), tolerance_mm_(gouge_tolerance_mm) {}
  bool segment_clear(const Vec3& from_tip, const Vec3& to_tip) const override {
    return dome_.gouge_mm(from_tip, to_tip) <= tolerance_mm_;
  }

 private:
  Dome dome_;
  double tolerance_mm_;
};

/// Archimedean spiral from the dome's top outwards, `step_over_mm` between turns, sampled every `step_mm`.
inline ToolPath dome_spiral(const Dome& dome, double max_radius_mm, double step_over_mm, double step_mm,
                            double feed_mm_per_min) {
  ToolPath path(Vec3{0, 0, 10});
  Move first = feed_to({0, 0, dome.tip_z(0, 0)}, feed_mm_per_min / 4);
  first.resume_point = true;
  path.move(first);
  const double a = step_over_mm / (2 * std::numbers::pi);
  double theta = 0;
  while (a * theta < max_radius_mm) {
    const double r = std::max(a * theta, 1e-9);
    theta += step_mm / std::hypot(r, a);  // ds = sqrt(r^2 + a^2) dtheta
    const double rr = a * theta;
    const double x = rr * std::cos(theta), y = rr * std::sin(theta);
    Move m = feed_to({x, y, dome.tip_z(x, y)}, feed_mm_per_min);
    m.cl_index = static_cast<std::int64_t>(path.moves().size());
    path.move(m);
  }
  path.move(feed_to({path.moves().back().end_tip_mm.x, path.moves().back().end_tip_mm.y, 10}, feed_mm_per_min));
  return path;
}

/// Rows along X at a wavy height, each entered from the safe height (a resume point at every row start).
inline ToolPath parallel_rows(int rows, double row_length_mm, double step_over_mm, double step_mm, double feed) {
  ToolPath path(Vec3{0, 0, 10});
  for (int row = 0; row < rows; ++row) {
    const double y = row * step_over_mm;
    const bool forward = row % 2 == 0;
    auto height = [](double x, double yy) { return 2 * std::sin(x / 7) * std::cos(yy / 5) - 3; };
    const double x0 = forward ? 0 : row_length_mm;
    if (row > 0) path.move(rapid_to({x0, y, 10}));  // row 0 starts where the approach ends
    Move down = feed_to({x0, y, height(x0, y)}, feed / 3);
    down.resume_point = true;
    path.move(down);
    const int n = static_cast<int>(std::round(row_length_mm / step_mm));
    for (int i = 1; i <= n; ++i) {
      const double x = forward ? i * step_mm : row_length_mm - i * step_mm;
      path.move(feed_to({x, y, height(x, y)}, feed));
    }
    path.move(rapid_to({forward ? row_length_mm : 0, y, 10}));
  }
  return path;
}

}  // namespace engine::test_paths
