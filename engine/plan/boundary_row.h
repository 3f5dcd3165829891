#pragma once
// The first row of a connected area (paper Sec. 3, "boundary tool-path", sub-steps 1-3):
//   1. a boundary edge (in one triangle only): both ends used, both into the Former Row, one is the Former Point;
//   2. the boundary edge from the Former Point to an unused vertex: that vertex becomes used, Former Point and
//      part of the Former Row;
//   3. repeat 2 until no such edge exists: the boundary is the first row.
//
//       b ---- c ---- d          start edge (a, b); Former Point walks b -> c -> d -> ... along boundary
//       |             |          edges until the next boundary vertex is used (back at a).
//       a ---- f ---- e
#include "engine/plan/spiral_state.h"

namespace engine {

/// Walks boundary loop `loop` of the graph (its vertices in walking order) starting with the edge
/// (loop[start], loop[start+1]); marks the vertices used, sets Former Row and Former Point. The loop's
/// vertices must all be unused (a new area). Returns the row (entry FromSafeHeight or CornerEscape by caller).
PlannedRow plan_boundary_row(SpiralState& state, const std::vector<VertexId>& loop, std::size_t start);

/// For an area with no boundary (a closed piece) or a single vertex: the row is `start` alone and the Former
/// Row is that vertex, from which the ordinary row rule grows the next rows.
PlannedRow plan_point_row(SpiralState& state, VertexId start);

}  // namespace engine
