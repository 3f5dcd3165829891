#pragma once
// Contour strategy STEP 3 (contour_planner.h): coverage. Every face of the offset mesh is sampled on a coarse
// barycentric grid, and again finely where a sample comes near the limit (the patches left where the levels
// turn a corner are about a tenth of an interval across). A point farther than the limit from every cut step
// (contact distance, in intervals) gets a spur: from the nearest row point out towards it, ending
// kSpurAim x limit short of it (judged by its exact, re-dropped contact); farthest points first, each spur
// covering its neighbours.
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

/// The sample points of `refined`'s faces farther than `limit` (intervals) from every step in `bins`, with
/// that distance, farthest first (ties by position: the result does not depend on `threads`).
std::vector<std::pair<double, ContourPoint>> uncovered_points(const RefinedOffset& refined, const CutStepBins& bins,
                                                              double limit, unsigned threads);

/// Adds a spur for every point of `open` still uncovered when its turn comes (to rows and bins); returns
/// how many.
std::size_t add_coverage_spurs(std::vector<ContourRow>& rows, CutStepBins& bins,
                               const std::vector<std::pair<double, ContourPoint>>& open, double limit,
                               const TipProbe& probe);

}  // namespace engine
