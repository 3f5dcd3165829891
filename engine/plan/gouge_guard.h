#pragma once
// Gouge guard (exact mode): a straight move between two valid tool positions can still cut into the part, as
// the chord of a convex offset surface does. The segment is sampled against the TipProbe; where it runs below
// the dropped height by more than the tolerance, the exact drop point at the deepest sample is inserted and
// both halves are checked again:
//
//     probe  . - ~ ~ ~ - .            a ------ q ------ b      q = (x, y, probe(x, y)) at the deepest sample
//          a ------------- b    ->      \    /   \    /        recursion until every sampled depth <= tol
//            (chord dips)                 (halves re-checked)
#include <vector>

#include "engine/geometry/vec3.h"
#include "engine/plan/tip_probe.h"

namespace engine {

struct GougeGuardOptions {
  double tolerance_mm = 0.002;          // MachineProfile::gouge_tolerance_mm
  int samples_per_segment = 8;          // at least this many interior samples on every segment
  double max_sample_spacing_mm = 0.25;  // and no farther apart than this in XY
  double refine_fraction = 0.5;         // refine until sampled depths <= this fraction of the tolerance (the
                                        // margin covers dips between samples)
  double min_segment_mm = 0.005;        // segments shorter than this in XY are not split further
  int max_depth = 16;                   // recursion limit per branch
};

/// Deepest amount (mm, >= 0) by which the tip segment a -> b runs below the probe's height at its samples.
double segment_gouge_mm(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip,
                        const GougeGuardOptions& options);

/// Appends to `inserted` (in order from a to b) the drop points that bring every sampled depth of the polyline
/// a -> ... -> b to refine_fraction * tolerance or below. Returns the depth found before refinement. Known limit: when an end
/// itself lies below the probe the depth next to it cannot be removed; lift the ends first.
double refine_segment(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options,
                      std::vector<Vec3>& inserted);

}  // namespace engine
