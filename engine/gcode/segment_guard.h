#pragma once
// SegmentGuard: the gouge re-check of a merged segment, implemented by whoever owns the surface (the planner
// with the drop-cutter in target `engine`; tests with an analytic surface). The G-code module cannot link the
// drop-cutter, so the writer only sees this interface.
#include "engine/core/vec3.h"

namespace engine {

class SegmentGuard {
 public:
  virtual ~SegmentGuard() = default;
  /// True when the cutter moving in a straight line from `from_tip` to `to_tip` (tool-tip positions, mm)
  /// cuts nowhere below the design surface by more than the job's gouge tolerance.
  virtual bool segment_clear(const Vec3& from_tip, const Vec3& to_tip) const = 0;

  /// True when an XY arc (G17) about `centre_mm` from `from_tip` to `to_tip` is clear. The default checks
  /// the arc's chords with a sagitta of at most `chord_tolerance_mm` / 4 through segment_clear().
  virtual bool arc_clear(const Vec3& from_tip, const Vec3& to_tip, const Vec3& centre_mm, bool clockwise,
                         double chord_tolerance_mm) const;
};

}  // namespace engine
