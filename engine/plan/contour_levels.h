#pragma once
// Contour strategy STEPS 1-2 (contour_planner.h): the rows. Level 0 is the boundary loops; level k + 1 is
// where the contact distance from level k reaches the spacing on its inner side (level_loops.h), each level
// measured from the one before as cut (re-dropped, exact contacts), so the spacing does not drift as a global
// distance field's first-order error would (one did, by up to 8 %).
#include <cstddef>
#include <vector>

#include "engine/offset/refine_offset.h"
#include "engine/plan/contour_rows.h"
#include "engine/plan/tip_probe.h"

namespace engine {

/// The rows of `refined` at `spacing` intervals, levels in order; points re-dropped by `probe` in parallel;
/// `cell_mm` (>= the largest interval) bins the steps. A part left inside a level whose farthest point is
/// beyond `limit` (the coverage limit, intervals) but within `spacing` gets a ridge loop at half that distance
/// instead of spurs along it; one whose farthest point lies less than limit / 2 beyond `spacing` gets its last
/// loop at that distance less `limit` (or half of it, if more), not a sliver at `spacing` round its ridge.
/// *areas gets the mesh's connected areas. InputError for an area without boundary (a closed surface). With
/// `thinning`, each level is thinned (thin_path) before the next is measured from it.
std::vector<ContourRow> level_rows(const RefinedOffset& refined, double spacing, double limit, const TipProbe& probe,
                                   double cell_mm, std::size_t* areas, const PathThinning* thinning = nullptr);

}  // namespace engine
