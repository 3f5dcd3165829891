#pragma once
// Contour strategy STEP 3 (contour_planner.h): coverage. Every face of the offset mesh is sampled on a coarse
// barycentric grid, and again finely where a sample's material comes near the allowance (the patches left
// where the levels turn a corner are about a tenth of an interval across). A sample is a point of the design
// itself (its contact, interpolated over the face, set onto the design's facets) with the CL point
// interpolated there. The material a cut step leaves at it is measured exactly, as the distance from the
// ball's swept capsule (residue_mm): no scallop model, so it holds where the curvature between vertices
// exceeds their estimate and over a coarse design's flat facets, which lie below the smooth surface the
// interval (Eq. 2-4) is judged by. A sample left with more than the allowance gets a spur: from a row point
// out towards the sample's CL point, ending short of it by kSpurAim x the placement limit in contact distance
// (or reaching it, where that does not cover it); most material first, each spur covering its neighbours.
#include <cstddef>
#include <utility>
#include <vector>

#include "engine/offset/refine_offset.h"
#include "engine/plan/contour_rows.h"
#include "engine/plan/tip_probe.h"

namespace engine {

/// The row steps of `rows` in bins of half the largest interval: one ring around a point holds every step
/// within half an interval of it.
CutStepBins row_step_bins(const std::vector<ContourRow>& rows, double max_interval_mm);

/// What the coverage test allows and how spurs are placed.
struct CoverageLimits {
  double allowed_mm = 0;    // the most material a point may keep
  double radius_mm = 0;     // of the ball
  double spur_limit = 0;    // intervals of contact distance: where a spur's end is placed (kSpurAim)
  double chord_sag_mm = 0;  // a spur is split until no piece's chord sags more (the gouge guard lifts it)
};

/// The samples of `refined`'s faces (contact on the design by `probe` where it knows the surface) left with
/// more than limits.allowed_mm by every step in `bins`, with that material, most first (ties in face order:
/// the result does not depend on how the faces were shared out). Samples the ball cannot reach at all (a ball at their
/// own CL point, and at each corner of their face, leaves them over the allowance: a hollow narrower than the
/// ball) are left out and counted in *unreachable when given.
std::vector<std::pair<double, ContourPoint>> uncovered_points(const RefinedOffset& refined, const CutStepBins& bins,
                                                              const CoverageLimits& limits, const TipProbe& probe,
                                                              std::size_t* unreachable = nullptr);

/// Adds a spur for every point of `open` still uncovered when its turn comes (to rows and bins); returns
/// how many points of `open` are left over the allowance after all of them (0 unless no row point lies near
/// one: the planner reports it, never drops it silently).
std::size_t add_coverage_spurs(std::vector<ContourRow>& rows, CutStepBins& bins,
                               const std::vector<std::pair<double, ContourPoint>>& open, const CoverageLimits& limits,
                               const TipProbe& probe);

}  // namespace engine
