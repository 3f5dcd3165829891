#pragma once
// Contour strategy STEP 4 (contour_planner.h): the tool's walk. Levels outside in; each loop entered at its
// point nearest the tool by one feed step (within an interval in CL and contact distance), after cutting on
// along the last loop (up to kOverrunIntervals) where that brings the next in reach; otherwise a retract and
// re-entry (PathWriter). Each loop is walked once round, its spurs out and back after their points.
#include <vector>

#include "engine/plan/contour_planner.h"
#include "engine/plan/contour_rows.h"

namespace engine {

/// Writes `rows` as moves with `settings` into out.path / out.stats and counts rows, spurs, CL points and the
/// largest step in `out`.
void walk_contour_rows(const std::vector<ContourRow>& rows, const PathSettings& settings, ContourToolPath& out);

}  // namespace engine
