#include "engine/gcode/segment_guard.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace engine {

bool SegmentGuard::arc_clear(const Vec3& from_tip, const Vec3& to_tip, const Vec3& centre_mm, bool clockwise,
                             double chord_tolerance_mm) const {
  const double r = std::hypot(from_tip.x - centre_mm.x, from_tip.y - centre_mm.y);
  const double a0 = std::atan2(from_tip.y - centre_mm.y, from_tip.x - centre_mm.x);
  double a1 = std::atan2(to_tip.y - centre_mm.y, to_tip.x - centre_mm.x);
  double sweep = a1 - a0;
  const double two_pi = 2 * std::numbers::pi;
  if (clockwise) {
    while (sweep >= 0) sweep -= two_pi;
  } else {
    while (sweep <= 0) sweep += two_pi;
  }
  // Chord of half-angle h has sagitta r (1 - cos h); keep it <= tol / 4.
  const double sagitta_mm = std::max(chord_tolerance_mm / 4, 1e-6);
  const double half_step = r > sagitta_mm ? std::acos(1 - sagitta_mm / r) : std::numbers::pi / 2;
  const int steps = std::clamp(static_cast<int>(std::ceil(std::fabs(sweep) / (2 * half_step))), 1, 100000);
  Vec3 prev = from_tip;
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double a = a0 + sweep * t;
    const Vec3 p = i == steps ? to_tip
                              : Vec3{centre_mm.x + r * std::cos(a), centre_mm.y + r * std::sin(a),
                                     from_tip.z + (to_tip.z - from_tip.z) * t};
    if (!segment_clear(prev, p)) return false;
    prev = p;
  }
  return true;
}

}  // namespace engine
