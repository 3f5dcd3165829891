#pragma once
// ProbeSegmentGuard: the post-processor's gouge re-check of merged segments (engine::SegmentGuard), answered
// with the planner's TipProbe (the exact drop-cutter over the design mesh).
#include "engine/gcode/segment_guard.h"
#include "engine/plan/gouge_guard.h"

namespace engine {

class ProbeSegmentGuard : public SegmentGuard {
 public:
  /// Keeps a reference to `probe`, which must outlive the guard.
  ProbeSegmentGuard(const TipProbe& probe, GougeGuardOptions options) : probe_(probe), options_(options) {}
  /// Clear when no sample dips more than refine_fraction x tolerance below the probe: the samples' spacing
  /// (sample_spacing_mm) keeps the dips between them within the rest of the tolerance, as in the planner.
  bool segment_clear(const Vec3& from_tip, const Vec3& to_tip) const override {
    return !segment_dips_below(probe_, from_tip, to_tip, options_, options_.refine_fraction * options_.tolerance_mm);
  }

 private:
  const TipProbe& probe_;
  GougeGuardOptions options_;
};

}  // namespace engine
