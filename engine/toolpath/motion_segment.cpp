#include "engine/toolpath/motion_segment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

constexpr double kUnlimited = std::numeric_limits<double>::infinity();

double axis_accel(const common::MachineDynamics& d, int axis) {
  return axis == 0 ? d.accel_x_mm_per_s2 : axis == 1 ? d.accel_y_mm_per_s2 : d.accel_z_mm_per_s2;
}

double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// Along direction u the path may accelerate until the first axis reaches its own limit.
double path_accel(const Vec3& u, const common::MachineDynamics& d) {
  double a = kUnlimited;
  for (int k = 0; k < 3; ++k) {
    const double share = std::fabs(component(u, k));
    if (share > 1e-12) a = std::min(a, axis_accel(d, k) / share);
  }
  return std::isfinite(a) ? a : std::min({d.accel_x_mm_per_s2, d.accel_y_mm_per_s2, d.accel_z_mm_per_s2});
}

Vec3 unit(const Vec3& v) {
  const double n = v.norm();
  return n > 0 ? v * (1.0 / n) : Vec3{};
}

// Tangent of an XY arc (helix over dz) at `p`, in the direction of travel.
Vec3 arc_tangent(const Vec3& p, const Move& m, double planar_mm, double dz_mm) {
  const double rx = p.x - m.arc_centre_mm.x, ry = p.y - m.arc_centre_mm.y;
  const double sign = m.kind == MoveKind::ArcCcw ? 1.0 : -1.0;
  Vec3 t{-ry * sign, rx * sign, 0};
  t = unit(t);
  if (planar_mm > 0) t.z = dz_mm / planar_mm;
  return unit(t);
}

}  // namespace

MotionSegment motion_segment(const Vec3& from_tip_mm, const Move& move, double cruise_mm_per_min, bool exact_stop,
                             double blend_mm, const common::MachineDynamics& dynamics) {
  MotionSegment s;
  s.length_mm = move_length_mm(from_tip_mm, move);
  s.cruise_mm_per_s = std::max(0.0, cruise_mm_per_min) / 60.0;
  s.stop_at_end = exact_stop;
  s.blend_mm = blend_mm;
  if (move.kind == MoveKind::Rapid || move.kind == MoveKind::Feed) {
    s.start_dir = s.end_dir = unit(move.end_tip_mm - from_tip_mm);
    s.accel_mm_per_s2 = path_accel(s.start_dir, dynamics);
    return s;
  }
  const double radius = std::hypot(from_tip_mm.x - move.arc_centre_mm.x, from_tip_mm.y - move.arc_centre_mm.y);
  const double dz = move.end_tip_mm.z - from_tip_mm.z;
  const double planar = std::sqrt(std::max(0.0, s.length_mm * s.length_mm - dz * dz));
  s.start_dir = arc_tangent(from_tip_mm, move, planar, dz);
  s.end_dir = arc_tangent(move.end_tip_mm, move, planar, dz);
  // The tangent turns all round the plane: its weakest axis limits both the path and the centripetal share.
  double a = std::min(dynamics.accel_x_mm_per_s2, dynamics.accel_y_mm_per_s2);
  if (s.length_mm > 0 && std::fabs(dz) > 0) a = std::min(a, dynamics.accel_z_mm_per_s2 * s.length_mm / std::fabs(dz));
  s.accel_mm_per_s2 = a;
  if (radius > 0) s.cruise_mm_per_s = std::min(s.cruise_mm_per_s, std::sqrt(a * radius));
  return s;
}

double junction_speed_mm_per_s(const MotionSegment& a, const MotionSegment& b, const common::MachineDynamics& d) {
  if (a.stop_at_end) return 0;
  double v = std::min(a.cruise_mm_per_s, b.cruise_mm_per_s);
  const double cos_turn = std::clamp(a.end_dir.dot(b.start_dir), -1.0, 1.0);
  if (cos_turn > 1 - 1e-12) return v;  // straight on
  if (a.blend_mm > 0) {
    // G641: a blend circle tangent to both blocks within the smoothing distance (and within half of each block).
    const double turn = std::acos(cos_turn);
    const double reach = std::min({a.blend_mm, a.length_mm / 2, b.length_mm / 2});
    const double radius = reach / std::tan(turn / 2);
    const double accel = std::min(a.accel_mm_per_s2, b.accel_mm_per_s2);
    return std::min(v, std::sqrt(std::max(0.0, accel * radius)));
  }
  // G64: each axis jumps in speed by at most its acceleration over the corner time.
  const double jump_s = d.corner_jump_ms / 1000.0;
  const Vec3 change = b.start_dir - a.end_dir;
  for (int k = 0; k < 3; ++k) {
    const double c = std::fabs(component(change, k));
    if (c > 1e-12) v = std::min(v, axis_accel(d, k) * jump_s / c);
  }
  return v;
}

double exit_speed_mm_per_s(const MotionSegment& current, double entry_mm_per_s, const std::vector<MotionSegment>& ahead,
                           const common::MachineDynamics& dynamics) {
  if (current.stop_at_end || ahead.empty()) return 0;
  // Backward pass: from standstill after the last block seen (or its exact stop) to the entry of ahead[0].
  std::size_t last = 0;
  while (last + 1 < ahead.size() && !ahead[last].stop_at_end) ++last;
  double v_after = 0;  // speed allowed at the end of ahead[j]
  for (std::size_t j = last + 1; j-- > 0;) {
    const MotionSegment& s = ahead[j];
    double entry = std::min(s.cruise_mm_per_s, std::sqrt(v_after * v_after + 2 * s.accel_mm_per_s2 * s.length_mm));
    if (j > 0) entry = std::min(entry, junction_speed_mm_per_s(ahead[j - 1], s, dynamics));
    v_after = entry;
  }
  const double reachable = std::sqrt(entry_mm_per_s * entry_mm_per_s + 2 * current.accel_mm_per_s2 * current.length_mm);
  return std::min({v_after, reachable, junction_speed_mm_per_s(current, ahead[0], dynamics)});
}

double segment_time_s(const MotionSegment& s, double entry_mm_per_s, double exit_mm_per_s) {
  if (s.length_mm <= 0) return 0;
  const double a = s.accel_mm_per_s2;
  const double vi = std::min(entry_mm_per_s, s.cruise_mm_per_s), vo = std::min(exit_mm_per_s, s.cruise_mm_per_s);
  if (!(a > 0) || !std::isfinite(a)) return s.cruise_mm_per_s > 0 ? s.length_mm / s.cruise_mm_per_s : 0;
  // Peak speed: cruise, or where the accelerating and braking ramps meet.
  const double peak = std::min(s.cruise_mm_per_s, std::sqrt((2 * a * s.length_mm + vi * vi + vo * vo) / 2));
  if (!(peak > 0)) return 0;
  const double ramps_mm = (2 * peak * peak - vi * vi - vo * vo) / (2 * a);
  const double cruise_mm = std::max(0.0, s.length_mm - ramps_mm);
  return std::max(0.0, peak - vi) / a + std::max(0.0, peak - vo) / a + cruise_mm / peak;
}

MotionSegment at_override(MotionSegment s, double rate, bool rapid) {
  s.cruise_mm_per_s *= rapid ? std::min(rate, 1.0) : rate;
  return s;
}

}  // namespace engine
