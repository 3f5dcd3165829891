#include "engine/toolpath/tool_path.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace engine {

void ToolPath::replay(MoveSink& sink) const {
  sink.begin(start_tip_mm_);
  for (const auto& m : moves_) sink.move(m);
  sink.end();
}

double move_length_mm(const Vec3& from, const Move& m) {
  if (m.kind == MoveKind::Rapid || m.kind == MoveKind::Feed) return distance(from, m.end_tip_mm);
  // Arc in XY about the centre: swept angle in the move's direction, then the helix over the Z change.
  const double ax = from.x - m.arc_centre_mm.x, ay = from.y - m.arc_centre_mm.y;
  const double bx = m.end_tip_mm.x - m.arc_centre_mm.x, by = m.end_tip_mm.y - m.arc_centre_mm.y;
  const double radius = std::hypot(ax, ay);
  double sweep = std::atan2(ax * by - ay * bx, ax * bx + ay * by);  // CCW positive, in (-pi, pi]
  if (m.kind == MoveKind::ArcCw) sweep = -sweep;
  if (sweep <= 0) sweep += 2 * std::numbers::pi;  // same start and end: a full circle
  const double planar = radius * sweep;
  return std::hypot(planar, m.end_tip_mm.z - from.z);
}

ToolPathTotals ToolPath::totals(double rapid_mm_per_min) const {
  ToolPathTotals t;
  Vec3 at = start_tip_mm_;
  for (const auto& m : moves_) {
    const double length = move_length_mm(at, m);
    if (m.kind == MoveKind::Rapid) {
      t.rapid_length_mm += length;
      ++t.rapid_moves;
      if (rapid_mm_per_min > 0) t.machining_time_s += length / rapid_mm_per_min * 60.0;
    } else {
      t.feed_length_mm += length;
      ++t.feed_moves;
      if (m.feed_mm_per_min > 0) t.machining_time_s += length / m.feed_mm_per_min * 60.0;
    }
    if (m.resume_point) ++t.resume_points;
    at = m.end_tip_mm;
  }
  return t;
}

std::size_t count_sharp_turns(const ToolPath& path, double degrees, double min_chord_mm) {
  const double cos_limit = std::cos(degrees * std::numbers::pi / 180);
  std::size_t turns = 0;
  std::vector<Vec3> run;  // the points of one cutting run, each at least min_chord_mm from the one before
  const auto judge = [&] {
    for (std::size_t i = 1; i + 1 < run.size(); ++i) {
      const Vec3 a = run[i] - run[i - 1], b = run[i + 1] - run[i];
      if (a.dot(b) < cos_limit * a.norm() * b.norm()) ++turns;
    }
    run.clear();
  };
  Vec3 at = path.start_tip_mm();
  bool plunge_next = true;  // the first feed after a rapid is the plunge: no joint of the cut
  for (const Move& m : path.moves()) {
    if (m.kind == MoveKind::Rapid) {
      judge();
      plunge_next = true;
    } else if (plunge_next) {
      plunge_next = false;
      run.push_back(m.end_tip_mm);
    } else {
      if (run.empty()) run.push_back(at);
      if (distance(run.back(), m.end_tip_mm) >= min_chord_mm) run.push_back(m.end_tip_mm);
    }
    at = m.end_tip_mm;
  }
  judge();
  return turns;
}

}  // namespace engine
