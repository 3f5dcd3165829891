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

#include "engine/core/vec3.h"
#include "engine/plan/tip_probe.h"

namespace engine {

struct GougeGuardOptions {
  double tolerance_mm = 0.002;       // MachineProfile::gouge_tolerance_mm
  int samples_per_segment = 3;       // at least this many interior samples on every segment
  double max_sample_spacing_mm = 0;  // and no farther apart than this in XY; 0: automatic, see below
  double refine_fraction = 0.5;      // refine until sampled depths <= this fraction of the tolerance (the
                                     // margin covers dips between samples)
  double min_segment_mm = 0.005;     // segments shorter than this in XY are not split further
  int max_depth = 16;                // recursion limit per branch
};

/// The automatic sample spacing s = sqrt(8 r (1 - refine_fraction) tol): between two samples a tip-height
/// surface bent no tighter than the ball (radius r) dips at most s^2 / (8 r) = (1 - refine_fraction) tol below
/// the line through them, so sampled depths <= refine_fraction tol keep the whole segment within tol.
/// Known limit: where the ball touches a steep wall its height bends tighter than r and a dip between samples
/// can exceed that bound.
double sample_spacing_mm(const GougeGuardOptions& options, double radius_mm);

/// Deepest amount (mm, >= 0) by which the tip segment a -> b runs below the probe's height at its samples.
double segment_gouge_mm(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options);

/// True when some sample of a -> b lies more than `depth_mm` below the probe (stops at the first one).
bool segment_dips_below(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options,
                        double depth_mm);

/// Appends to `inserted` (in order from a to b) the drop points that bring every sampled depth of the polyline
/// a -> ... -> b to refine_fraction * tolerance or below. Returns the deepest sampled depth before refinement
/// where it passes refine_fraction * tolerance, else 0 (shallower dips are not measured: the drops need only
/// look above that threshold). Known limit: when an end itself lies below the probe the depth next to it
/// cannot be removed; lift the ends first.
double refine_segment(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options,
                      std::vector<Vec3>& inserted);

}  // namespace engine
